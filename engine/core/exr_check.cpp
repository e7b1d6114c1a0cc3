#include "core/exr_check.h"

#include "core/byte_source.h"
#include "core/one_line.h"

#include <cstring>
#include <fstream>
#include <functional>
#include <string>

namespace rtr {
namespace {

constexpr uint8_t kMagic[4] = {0x76, 0x2f, 0x31, 0x01};
constexpr uint32_t kMultipartFlag = 0x1000;
constexpr size_t kMaxName = 256; // long names are at most 255 characters

using Source = ByteSource;

Error exrError(const std::string& why) {
  return makeError("OpenEXR header: " + why);
}

// Reads a NUL-terminated name at `pos` (advanced past the NUL).
Result<std::string> readName(const Source& src, uint64_t& pos, const char* what) {
  std::string name;
  for (size_t i = 0; i < kMaxName; ++i) {
    uint8_t c = 0;
    if (pos >= src.size || !src.read(pos, 1, &c))
      return exrError(std::string("truncated (") + what + " at byte " + std::to_string(pos) +
                      " runs past the end of " + src.noun + ")");
    ++pos;
    if (c == 0) return name;
    name += char(c);
  }
  return exrError(std::string(what) + " '" + escapeControl(name.substr(0, 32)) +
                  "...' is longer than 255 bytes");
}

Result<int32_t> readInt(const Source& src, uint64_t& pos) {
  uint8_t b[4];
  if (pos + 4 > src.size || !src.read(pos, 4, b))
    return exrError("truncated (attribute size at byte " + std::to_string(pos) + ")");
  pos += 4;
  return int32_t(uint32_t(b[0]) | uint32_t(b[1]) << 8 | uint32_t(b[2]) << 16 | uint32_t(b[3]) << 24);
}

// One part's attributes, up to and including the empty name that ends them.
Result<void> walkHeader(const Source& src, uint64_t& pos, bool first, ExrHeader& out) {
  for (;;) {
    auto name = readName(src, pos, "attribute name");
    RTR_TRY(name);
    if (name->empty()) return {};
    auto type = readName(src, pos, "attribute type");
    RTR_TRY(type);
    auto size = readInt(src, pos);
    RTR_TRY(size);
    const uint64_t left = src.size - pos;
    if (*size < 0 || uint64_t(*size) > left)
      return exrError("attribute '" + escapeControl(*name) + "' declares " + std::to_string(*size) +
                      " bytes, more than the " + std::to_string(left) + " left in " + src.noun);
    if (first && *name == "dataWindow" && *type == "box2i" && *size == 16) {
      uint64_t at = pos;
      int32_t box[4];
      for (int32_t& v : box) {
        auto value = readInt(src, at);
        RTR_TRY(value);
        v = *value;
      }
      if (box[2] < box[0] || box[3] < box[1])
        return exrError("dataWindow (" + std::to_string(box[0]) + ", " + std::to_string(box[1]) + ")-(" +
                        std::to_string(box[2]) + ", " + std::to_string(box[3]) + ") is empty");
      out.width = int64_t(box[2]) - box[0] + 1;
      out.height = int64_t(box[3]) - box[1] + 1;
    }
    pos += uint64_t(*size);
  }
}

Result<ExrHeader> walk(const Source& src) {
  uint8_t start[8];
  if (src.size < 8 || !src.read(0, 8, start) || std::memcmp(start, kMagic, 4) != 0)
    return exrError(std::string("no OpenEXR magic number at the start of ") + src.noun);
  const uint32_t flags =
      uint32_t(start[4]) | uint32_t(start[5]) << 8 | uint32_t(start[6]) << 16 | uint32_t(start[7]) << 24;
  uint64_t pos = 8;
  ExrHeader header;
  for (bool first = true;; first = false) {
    RTR_TRY(walkHeader(src, pos, first, header));
    if (!(flags & kMultipartFlag)) return header;
    uint8_t next = 0;
    if (pos >= src.size || !src.read(pos, 1, &next))
      return exrError(std::string("truncated (header list runs past the end of ") + src.noun + ")");
    if (next == 0) return header; // the empty header that ends a multi-part list
  }
}

} // namespace

bool isExr(const uint8_t* bytes, size_t size) {
  return size >= 4 && std::memcmp(bytes, kMagic, 4) == 0;
}

Result<ExrHeader> checkExr(const uint8_t* bytes, size_t size) {
  return walk(memorySource(bytes, size));
}

Result<ExrFileCheck> checkExrFile(const std::filesystem::path& path) {
  auto src = fileSource(path);
  RTR_TRY(src);
  uint8_t magic[4];
  if (src->size < 4 || !src->read(0, 4, magic) || !isExr(magic, 4)) return ExrFileCheck{};
  auto header = walk(*src);
  RTR_TRY(header);
  return ExrFileCheck{true, *header};
}

} // namespace rtr
