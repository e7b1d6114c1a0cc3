#pragma once
// Random-access bytes for the header walkers (png_check, exr_check, bmp_check): a buffer in memory or a
// file read on demand, so a header can be checked before a library sees it without reading the whole file.
#include "core/result.h"

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>

namespace rtr {

struct ByteSource {
  uint64_t size = 0;
  const char* noun = "the data"; // "the data" or "the file", for the messages
  // Copies n bytes at offset into out; false when they are not all there.
  std::function<bool(uint64_t offset, size_t n, uint8_t* out)> read;
};

// The bytes are not copied: they must outlive the source.
ByteSource memorySource(const uint8_t* bytes, size_t size);
// The source owns the open file. Error: "cannot read the file" (with the system's reason when there is one).
Result<ByteSource> fileSource(const std::filesystem::path& path);

} // namespace rtr
