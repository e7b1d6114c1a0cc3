#pragma once
// A check of a BMP file's headers made before OpenImageIO sees it. Why: OpenImageIO 2.4 (Debian 12) reads
// a file whose compression does not fit its bit depth (RLE8 or RLE4 on a 24-bit image) out of bounds in
// BmpInput::read_native_scanline, a segmentation fault (found by the texture fuzz harness,
// tests/fuzz/corpus/texture/bug-bmp-rle-depth). Such files are refused here with one line.
// What is checked: the "BM" signature; a DIB header of 12 bytes (OS/2) or at least 40 that fits in the
// bytes; 1 plane; 1, 4, 8, 16, 24 or 32 bits per pixel; compression 0 (none), 1 (RLE8, 8 bits only), 2 (RLE4,
// 4 bits only) or 3 (bit fields, 16 or 32 bits only); a non-zero size; a pixel offset inside the bytes.
// Limits: the palette and pixel data are not checked (OpenImageIO reads them; a short file fails there).
#include "core/result.h"

#include <cstddef>
#include <cstdint>
#include <filesystem>

namespace rtr {

struct BmpHeader {
  int64_t width = 0;
  int64_t height = 0; // absolute (a negative height means top-down rows)
};

bool isBmp(const uint8_t* bytes, size_t size);
// Checks the headers at the start of `size` bytes (the whole file's size); one line without a name.
Result<BmpHeader> checkBmp(const uint8_t* bytes, size_t size);
// The same for a file; a file without the signature is not checked (ok, isBmp false).
struct BmpFileCheck {
  bool isBmp = false;
  BmpHeader header;
};
Result<BmpFileCheck> checkBmpFile(const std::filesystem::path& path);

} // namespace rtr
