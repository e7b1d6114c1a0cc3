#pragma once
// OpenImageIO's error messages may span lines; rtr's errors are one line, so lines are joined with "; ".
// Shared by the image writer/reader (image_io.cpp) and the texture loader (texture_image.cpp).
#include <string>

namespace rtr {

inline std::string oiioOneLine(const std::string& s) {
  std::string out;
  size_t start = 0;
  while (start < s.size()) {
    size_t end = s.find_first_of("\r\n", start);
    if (end == std::string::npos) end = s.size();
    if (end > start) out += (out.empty() ? "" : "; ") + s.substr(start, end - start);
    start = end + 1;
  }
  return out.empty() ? std::string("unknown OpenImageIO error") : out;
}

} // namespace rtr
