// PNG structure check (see png_check.h for what is checked and why). One walk over the chunks, reading
// through a small source interface so that a file is read in pieces and memory is read in place.
#include "core/png_check.h"

#include "core/byte_source.h"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

namespace rtr {
namespace {

constexpr uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
constexpr uint32_t kMaxLength = 0x7FFFFFFFu;   // PNG §7.1: lengths and sizes are at most 2^31-1
constexpr uint32_t kLibpngUserLimit = 1000000; // libpng 1.6's default PNG_USER_WIDTH_MAX / HEIGHT_MAX
constexpr size_t kPiece = 64 * 1024;           // CRC read size for files

// CRC-32 of ISO 3309 / ITU-T V.42 (PNG §5.5, Annex D), table-driven.
constexpr std::array<uint32_t, 256> makeCrcTable() {
  std::array<uint32_t, 256> t{};
  for (uint32_t n = 0; n < 256; ++n) {
    uint32_t c = n;
    for (int k = 0; k < 8; ++k) c = (c & 1u) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    t[n] = c;
  }
  return t;
}
constexpr std::array<uint32_t, 256> kCrcTable = makeCrcTable();

uint32_t crcUpdate(uint32_t crc, const uint8_t* b, size_t n) {
  for (size_t i = 0; i < n; ++i) crc = kCrcTable[(crc ^ b[i]) & 0xFFu] ^ (crc >> 8);
  return crc;
}

uint32_t be32(const uint8_t* b) {
  return uint32_t(b[0]) << 24 | uint32_t(b[1]) << 16 | uint32_t(b[2]) << 8 | uint32_t(b[3]);
}

// The bytes being checked: `read` copies n bytes at `offset` (inside [0, size)) or returns false.
using Source = ByteSource;

std::string hex32(uint32_t v) {
  char s[16];
  std::snprintf(s, sizeof s, "0x%08x", unsigned(v));
  return s;
}

// A chunk type for a message: letters as they are, anything else as \xNN (an invalid type).
std::string typeName(const uint8_t* t) {
  std::string s;
  for (int i = 0; i < 4; ++i) {
    const uint8_t c = t[i];
    if ((c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z')) {
      s += char(c);
    } else {
      char e[8];
      std::snprintf(e, sizeof e, "\\x%02x", unsigned(c));
      s += e;
    }
  }
  return s;
}

bool isLetter(uint8_t c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z');
}

Error pngError(const char* kind, const std::string& detail) {
  return makeError(std::string(kind) + " PNG (" + detail + ")");
}

// The bit depths PNG §11.2.2 Table 11.1 allows for each colour type ("" for an unknown colour type).
const char* allowedDepths(int colorType) {
  switch (colorType) {
  case 0:
    return "1, 2, 4, 8 or 16";
  case 3:
    return "1, 2, 4 or 8";
  case 2:
  case 4:
  case 6:
    return "8 or 16";
  default:
    return "";
  }
}

bool depthAllowed(int colorType, int depth) {
  const bool low = depth == 1 || depth == 2 || depth == 4;
  switch (colorType) {
  case 0:
    return low || depth == 8 || depth == 16;
  case 3:
    return low || depth == 8;
  case 2:
  case 4:
  case 6:
    return depth == 8 || depth == 16;
  default:
    return false;
  }
}

Result<PngHeader> readIhdr(const uint8_t* d, uint32_t length, const std::string& at) {
  if (length != 13) return pngError("invalid", at + ": length " + std::to_string(length) + ", not 13");
  PngHeader h{be32(d), be32(d + 4), d[8], d[9]};
  const std::string size = std::to_string(h.width) + "x" + std::to_string(h.height);
  if (h.width == 0 || h.height == 0) return pngError("invalid", at + ": image has zero size, " + size);
  if (h.width > kMaxLength || h.height > kMaxLength)
    return pngError("invalid", at + ": " + size + " exceeds PNG's limit of 2^31-1");
  if (h.width > kLibpngUserLimit || h.height > kLibpngUserLimit)
    return pngError("invalid", at + ": " + size + " exceeds libpng's limit of " +
                                   std::to_string(kLibpngUserLimit) + " per side");
  if (*allowedDepths(h.colorType) == '\0')
    return pngError("invalid",
                    at + ": colour type " + std::to_string(h.colorType) + " (PNG has 0, 2, 3, 4 and 6)");
  if (!depthAllowed(h.colorType, h.bitDepth))
    return pngError("invalid", at + ": bit depth " + std::to_string(h.bitDepth) +
                                   " is not allowed for colour type " + std::to_string(h.colorType) + " (" +
                                   allowedDepths(h.colorType) + ")");
  if (d[10] != 0)
    return pngError("invalid", at + ": compression method " + std::to_string(d[10]) + ", not 0");
  if (d[11] != 0) return pngError("invalid", at + ": filter method " + std::to_string(d[11]) + ", not 0");
  if (d[12] > 1)
    return pngError("invalid", at + ": interlace method " + std::to_string(d[12]) + ", not 0 or 1");
  return h;
}

// CRC of a chunk's type and data (the `length` bytes from `offset` + 8), compared with the stored one.
Result<void> checkCrc(const Source& src, uint64_t offset, uint32_t length, const uint8_t* type,
                      const std::string& at) {
  uint32_t crc = crcUpdate(0xFFFFFFFFu, type, 4);
  std::vector<uint8_t> piece(std::min<size_t>(kPiece, std::max<uint32_t>(length, 4)));
  for (uint64_t done = 0; done < length;) {
    const size_t n = size_t(std::min<uint64_t>(piece.size(), length - done));
    if (!src.read(offset + 8 + done, n, piece.data()))
      return makeError(std::string("cannot read ") + src.noun + " at byte " +
                       std::to_string(offset + 8 + done));
    crc = crcUpdate(crc, piece.data(), n);
    done += n;
  }
  uint8_t stored[4];
  if (!src.read(offset + 8 + length, 4, stored))
    return makeError(std::string("cannot read ") + src.noun + " at byte " +
                     std::to_string(offset + 8 + length));
  crc ^= 0xFFFFFFFFu;
  if (crc != be32(stored))
    return pngError("corrupt",
                    at + ": CRC mismatch, stored " + hex32(be32(stored)) + ", computed " + hex32(crc));
  return {};
}

// Where the walk is, for the ordering rules.
struct Walk {
  bool ihdr = false, plte = false;
  int idat = 0; // 0 none yet, 1 in the run of IDATs, 2 the run has ended
  PngHeader header;
  std::string last; // "chunk X at byte N" of the last complete chunk
};

// The rules of one critical or ancillary chunk past its CRC. Returns true at IEND.
Result<bool> chunkRules(Walk& w, const std::string& type, const std::string& at, uint32_t length) {
  if (type != "IDAT" && w.idat == 1) w.idat = 2;
  if (type == "IHDR") return pngError("invalid", "a second " + at);
  if (type == "PLTE") {
    if (w.plte) return pngError("invalid", "a second " + at);
    if (w.idat != 0) return pngError("invalid", at + " after the image data (PLTE must precede IDAT)");
    if (w.header.colorType == 3 && (length == 0 || length % 3 != 0 || length > 3 * 256))
      return pngError("invalid", at + ": " + std::to_string(length) +
                                     " bytes (a palette is 1 to 256 entries of 3 bytes)");
    w.plte = true;
  } else if (type == "IDAT") {
    if (w.idat == 2)
      return pngError("invalid", at + " after other chunks that follow the image data (IDAT chunks must be "
                                      "consecutive)");
    if (w.header.colorType == 3 && !w.plte)
      return pngError("invalid", at + ": colour type 3 (palette) needs a PLTE chunk before the image data");
    w.idat = 1;
  } else if (type == "IEND") {
    if (w.idat == 0) return pngError("invalid", "no IDAT chunk (image data) before " + at);
    return true;
  } else if (type[0] >= 'A' && type[0] <= 'Z') {
    return pngError("invalid", at + ": unknown critical chunk (decoders must refuse it)");
  }
  return false;
}

Result<PngHeader> walk(const Source& src) {
  uint8_t sig[8];
  if (src.size < 8 || !src.read(0, 8, sig) || !std::equal(sig, sig + 8, kSignature))
    return makeError("not a PNG (no PNG signature)");
  Walk w;
  const std::string end = std::string("the end of ") + src.noun;
  for (uint64_t offset = 8;;) {
    if (offset == src.size)
      return pngError("truncated", w.ihdr ? "no IEND chunk; " + end + " follows " + w.last
                                          : "no chunks after the signature");
    if (src.size - offset < 8)
      return pngError("truncated", end + " at byte " + std::to_string(src.size) +
                                       " cuts the header of the chunk at byte " + std::to_string(offset));
    uint8_t head[8];
    if (!src.read(offset, 8, head))
      return makeError(std::string("cannot read ") + src.noun + " at byte " + std::to_string(offset));
    const uint32_t length = be32(head);
    const uint8_t* t = head + 4;
    const std::string type = typeName(t);
    const std::string at = "chunk " + type + " at byte " + std::to_string(offset);
    if (!isLetter(t[0]) || !isLetter(t[1]) || !isLetter(t[2]) || !isLetter(t[3]))
      return pngError("invalid",
                      "the chunk at byte " + std::to_string(offset) + " has an invalid type '" + type + "'");
    if (length > kMaxLength)
      return pngError("invalid", at + ": length " + std::to_string(length) + " exceeds 2^31-1");
    if (uint64_t(length) + 12 > src.size - offset)
      return pngError("truncated", at + ", " + std::to_string(length) + " data bytes, runs past " + end +
                                       " at byte " + std::to_string(src.size));
    if (!w.ihdr && type != "IHDR")
      return pngError("invalid",
                      "the first chunk is " + type + " at byte " + std::to_string(offset) + ", not IHDR");
    const bool critical = t[0] >= 'A' && t[0] <= 'Z';
    if (critical) RTR_TRY(checkCrc(src, offset, length, t, at));
    if (!w.ihdr) {
      uint8_t d[13];
      if (length == 13 && !src.read(offset + 8, 13, d))
        return makeError(std::string("cannot read ") + src.noun + " at byte " + std::to_string(offset + 8));
      auto h = readIhdr(d, length, "IHDR at byte " + std::to_string(offset));
      RTR_TRY(h);
      w.header = *h;
      w.ihdr = true;
    } else {
      auto done = chunkRules(w, type, at, length);
      RTR_TRY(done);
      if (*done) return w.header;
    }
    w.last = at;
    offset += uint64_t(length) + 12;
  }
}

} // namespace

bool isPng(const uint8_t* bytes, size_t size) {
  return bytes != nullptr && size >= 8 && std::equal(bytes, bytes + 8, kSignature);
}

Result<PngHeader> checkPng(const uint8_t* bytes, size_t size) {
  return walk(memorySource(bytes, size));
}

Result<PngFileCheck> checkPngFile(const std::filesystem::path& path) {
  auto src = fileSource(path);
  RTR_TRY(src);
  uint8_t sig[8];
  if (src->size < 8 || !src->read(0, 8, sig) || !isPng(sig, 8)) return PngFileCheck{};
  auto header = walk(*src);
  RTR_TRY(header);
  return PngFileCheck{true, *header};
}

} // namespace rtr
