#pragma once
// A walk over an OpenEXR file's header made before OpenImageIO sees it. Why: OpenEXR 3.1 (Debian 12)
// allocates what the header declares before reading it: a 257-byte file whose string attribute declares a
// 1.9 GB value made it allocate 1.9 GB (found by the texture fuzz harness, tests/fuzz/corpus/texture/
// bug-exr-attribute-size), and a dataWindow of 2^31 lines makes it size a line-offset table to match. This
// walk refuses such a file with one line and never lets OpenEXR read it.
//
// What is checked (OpenEXR file layout: magic 76 2f 31 01, 4-byte version/flags, then each part's header as
// attributes "name\0type\0" + int32 size + value, ended by an empty name; multi-part files end the header
// list with one more empty name): every name and type is NUL-terminated within 256 bytes; every declared
// size is >= 0 and fits in what is left of the bytes; the first part's dataWindow (box2i) has xMax >= xMin,
// yMax >= yMin. The dataWindow's width and height are returned for the caller's size limit.
// Limits: attribute values other than dataWindow are not parsed (OpenEXR reads them; their sizes are bounded
// by the file), nor the offset tables or pixel data (a short file then fails inside OpenEXR, with its line).
#include "core/result.h"

#include <cstddef>
#include <cstdint>
#include <filesystem>

namespace rtr {

struct ExrHeader {
  int64_t width = 0; // of the first part's dataWindow
  int64_t height = 0;
};

// Whether `bytes` start with OpenEXR's magic number.
bool isExr(const uint8_t* bytes, size_t size);

// Checks `size` bytes of an OpenEXR file as above; on failure one line without a name ("OpenEXR header
// attribute 'capDate' declares 1919120147 bytes, more than the 200 left in the data").
Result<ExrHeader> checkExr(const uint8_t* bytes, size_t size);

// The same for a file (read in pieces). A file that does not start with the magic is not checked: ok with
// isExr false.
struct ExrFileCheck {
  bool isExr = false;
  ExrHeader header; // when isExr
};
Result<ExrFileCheck> checkExrFile(const std::filesystem::path& path);

} // namespace rtr
