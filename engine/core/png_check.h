#pragma once
// A structural check of PNG files made before OpenImageIO sees them. Why: OpenImageIO 2.4.7's PNG reader
// (png_pvt.h, rderr_handler) records libpng's error but returns instead of longjmp-ing, so libpng's own
// png_default_error also prints "libpng error: ..." to stderr and a bad PNG gave two lines where rtr
// promises one. Every structural fault that libpng would report is found here first, with one line naming
// the chunk and its byte offset, and the bytes are then never given to libpng.
//
// What is checked (PNG specification, 3rd ed., §5 "Datastream structure" and §11.2 "Critical chunks"):
//  - the 8-byte signature; then chunks of 4-byte big-endian length (<= 2^31-1), 4-byte type (ASCII
//    letters), data, 4-byte CRC, each wholly inside the bytes; the walk stops at IEND (bytes after it are
//    ignored, as libpng does) and a missing IEND is "truncated";
//  - IHDR first and only once, 13 bytes: width and height 1..2^31-1 and within libpng's default user
//    limit (1000000, past which libpng refuses the file), a bit depth allowed for the colour type,
//    compression 0, filter 0, interlace 0 or 1;
//  - PLTE at most once and before the first IDAT; for colour type 3 it is required and holds 1..256
//    entries (a multiple of 3 bytes); at least one IDAT, all IDATs consecutive; no unknown critical chunk
//    (upper-case first letter), which libpng refuses;
//  - the CRC-32 (ISO 3309) of every critical chunk (IHDR, PLTE, IDAT, IEND), which catches nearly every
//    corruption of stored bytes (bit flips, overwritten or shifted ranges). Ancillary chunks' CRCs are
//    not checked: libpng drops such a chunk silently and reads the image, and so does rtr.
// Limits: the compressed image data is not inflated (zlib is linked only inside libpng, not by rtr_core,
// and is not added for this), so a zlib stream that is corrupt but carries a correct CRC (an encoder's bug,
// or a deliberate edit with the CRC recomputed), a bad scanline filter byte, or too little/too much image
// data still reaches libpng. Then the load still fails with one rtr line, but libpng prints one line of its
// own first, once ("libpng error: IDAT: incorrect data check", "... IDAT: unknown compression method",
// "... bad adaptive filter value", "... Not enough image data"; seen with libpng 1.6.39 under OpenImageIO
// 2.4.7, and tests/core/png_check_test.cpp holds the case). A corruption of stored bytes is caught by the
// CRC instead, so this needs a file whose CRCs were computed over already-bad data.
#include "core/result.h"

#include <cstddef>
#include <cstdint>
#include <filesystem>

namespace rtr {

struct PngHeader {
  uint32_t width = 0;
  uint32_t height = 0;
  int bitDepth = 0;
  int colorType = 0; // 0 grey, 2 RGB, 3 palette, 4 grey+alpha, 6 RGBA
};

// Whether `bytes` start with PNG's 8-byte signature (89 50 4E 47 0D 0A 1A 0A).
bool isPng(const uint8_t* bytes, size_t size);

// Checks `size` bytes of a PNG as the file comment says (bytes without the signature fail). On failure the
// one line says why and where, without a name: "truncated PNG (chunk IDAT at byte 1234, 5000 data bytes,
// runs past the end of the data at byte 3000)". On success returns the IHDR fields.
Result<PngHeader> checkPng(const uint8_t* bytes, size_t size);

// The same for a file, read in pieces (never held whole); messages say "the file" instead of "the data".
// A file that does not start with the PNG signature is not checked: the result is then ok with isPng false
// (the caller's reader judges other formats). Fails for a PNG that breaks the rules, or for a file that
// cannot be opened or read ("cannot read the file").
struct PngFileCheck {
  bool isPng = false;
  PngHeader header; // when isPng
};
Result<PngFileCheck> checkPngFile(const std::filesystem::path& path);

} // namespace rtr
