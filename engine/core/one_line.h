#pragma once
// Error messages are one line (core/result.h), but they quote what the user wrote: a JSON key or string
// may hold an escaped control character ("ras\rt"), a glTF name a newline. escapeControl() writes such
// characters as C escapes (\n, \r, \t, \xNN), so a quoted value can never break the line; every other byte
// (UTF-8 included) is kept as it is. Found by the fuzz harnesses (docs/reliability.md).
#include <cstdio>
#include <string>
#include <string_view>

namespace rtr {

inline std::string escapeControl(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (u >= 0x20 && u != 0x7f) {
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\r') {
      out += "\\r";
    } else if (c == '\t') {
      out += "\\t";
    } else {
      char hex[5];
      std::snprintf(hex, sizeof hex, "\\x%02x", u);
      out += hex;
    }
  }
  return out;
}

} // namespace rtr
