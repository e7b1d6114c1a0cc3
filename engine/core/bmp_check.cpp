#include "core/bmp_check.h"

#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

namespace rtr {
namespace {

uint32_t u16(const uint8_t* p) {
  return uint32_t(p[0]) | uint32_t(p[1]) << 8;
}
uint32_t u32(const uint8_t* p) {
  return uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24;
}

Error bmpError(const std::string& why) {
  return makeError("BMP header: " + why);
}

// `head` holds the first bytes of a file of `total` bytes (at least the 14-byte file header).
Result<BmpHeader> checkHead(const uint8_t* head, size_t headSize, uint64_t total) {
  if (headSize < 26 || head[0] != 'B' || head[1] != 'M') return bmpError("truncated or no 'BM' signature");
  const uint32_t dib = u32(head + 14);
  if (dib != 12 && dib < 40) return bmpError("DIB header of " + std::to_string(dib) + " bytes (12 or >= 40)");
  if (14 + uint64_t(dib) > total || (dib >= 40 && headSize < 54))
    return bmpError("DIB header of " + std::to_string(dib) + " bytes runs past the end");
  int64_t width = 0, height = 0;
  uint32_t planes = 0, bits = 0, compression = 0;
  if (dib == 12) {
    width = u16(head + 18);
    height = u16(head + 20);
    planes = u16(head + 22);
    bits = u16(head + 24);
  } else {
    width = int32_t(u32(head + 18));
    height = int32_t(u32(head + 22));
    planes = u16(head + 26);
    bits = u16(head + 28);
    compression = u32(head + 30);
  }
  if (planes != 1) return bmpError(std::to_string(planes) + " planes (must be 1)");
  if (bits != 1 && bits != 4 && bits != 8 && bits != 16 && bits != 24 && bits != 32)
    return bmpError(std::to_string(bits) + " bits per pixel");
  const bool fits = compression == 0 || (compression == 1 && bits == 8) || (compression == 2 && bits == 4) ||
                    (compression == 3 && (bits == 16 || bits == 32));
  if (!fits)
    return bmpError("compression " + std::to_string(compression) + " with " + std::to_string(bits) +
                    " bits per pixel (RLE8 needs 8, RLE4 4, bit fields 16 or 32)");
  if (width <= 0 || height == 0)
    return bmpError("size " + std::to_string(width) + "x" + std::to_string(height) + " is empty or negative");
  if (u32(head + 10) > total)
    return bmpError("pixel data offset " + std::to_string(u32(head + 10)) + " past the end");
  return BmpHeader{width, std::llabs(height)};
}

} // namespace

bool isBmp(const uint8_t* bytes, size_t size) {
  return size >= 2 && bytes[0] == 'B' && bytes[1] == 'M';
}

Result<BmpHeader> checkBmp(const uint8_t* bytes, size_t size) {
  return checkHead(bytes, size, size);
}

Result<BmpFileCheck> checkBmpFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) return makeError("cannot read the file");
  const std::streamoff size = in.tellg();
  if (size < 0) return makeError("cannot read the file");
  std::vector<uint8_t> head(size_t(std::min<std::streamoff>(size, 54)));
  in.seekg(0);
  if (!in.read(reinterpret_cast<char*>(head.data()), std::streamsize(head.size()))) return BmpFileCheck{};
  if (!isBmp(head.data(), head.size())) return BmpFileCheck{};
  auto header = checkHead(head.data(), head.size(), uint64_t(size));
  RTR_TRY(header);
  return BmpFileCheck{true, *header};
}

} // namespace rtr
