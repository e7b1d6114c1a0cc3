#include "app/scripted_input.h"

#include <GLFW/glfw3.h>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace rtr::app {

Result<KeyScript> parseKeyScript(const std::string& text, const std::string& what) {
  static const std::map<std::string, int> named = {{"space", GLFW_KEY_SPACE}, {"period", GLFW_KEY_PERIOD},
                                                   {"comma", GLFW_KEY_COMMA}, {"home", GLFW_KEY_HOME},
                                                   {"f5", GLFW_KEY_F5},       {"f6", GLFW_KEY_F6},
                                                   {"f12", GLFW_KEY_F12},     {"escape", GLFW_KEY_ESCAPE}};
  KeyScript script;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    const auto colon = item.find(':');
    char* end = nullptr;
    const long frame = colon == std::string::npos ? -1 : std::strtol(item.c_str(), &end, 10);
    const std::string key = colon == std::string::npos ? "" : item.substr(colon + 1);
    int code = -1;
    if (key.size() == 1 && std::isalnum(static_cast<unsigned char>(key[0])))
      code = std::toupper(static_cast<unsigned char>(key[0])); // GLFW's letter and digit codes are ASCII
    else if (auto it = named.find(key); it != named.end())
      code = it->second;
    if (frame < 0 || end != item.c_str() + colon || code < 0)
      return makeError(what +
                       ": expected F:KEY,... (KEY a letter, digit, space, period, comma, home, f5, f6, "
                       "f12 or escape)");
    script.emplace(int(frame), code);
  }
  return script;
}

Result<ResizeAt> parseResizeAt(const std::string& text, const std::string& what) {
  ResizeAt r;
  char tail = 0;
  if (std::sscanf(text.c_str(), "%d:%dx%d%c", &r.frame, &r.width, &r.height, &tail) != 3 || r.frame < 0 ||
      r.width <= 0 || r.height <= 0)
    return makeError(what + ": expected F:WxH (frame index, new window size)");
  return r;
}

} // namespace rtr::app
