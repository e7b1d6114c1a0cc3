#include "core/byte_source.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <memory>
#include <string>

namespace rtr {

ByteSource memorySource(const uint8_t* bytes, size_t size) {
  ByteSource src;
  src.size = bytes ? size : 0;
  const uint64_t total = src.size;
  src.read = [bytes, total](uint64_t offset, size_t n, uint8_t* out) {
    if (offset > total || n > total - offset) return false;
    std::copy(bytes + offset, bytes + offset + n, out);
    return true;
  };
  return src;
}

Result<ByteSource> fileSource(const std::filesystem::path& path) {
  errno = 0;
  auto in = std::make_shared<std::ifstream>(path, std::ios::binary | std::ios::ate);
  if (!*in)
    return makeError(std::string("cannot read the file") +
                     (errno ? std::string(" (") + std::strerror(errno) + ")" : ""));
  const std::streamoff size = in->tellg();
  if (size < 0) return makeError("cannot read the file");
  ByteSource src;
  src.size = uint64_t(size);
  src.noun = "the file";
  src.read = [in](uint64_t offset, size_t n, uint8_t* out) {
    in->clear();
    in->seekg(std::streamoff(offset));
    return bool(in->read(reinterpret_cast<char*>(out), std::streamsize(n)));
  };
  return src;
}

} // namespace rtr
