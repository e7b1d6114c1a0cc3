#include "playground/play_mode.h"

#include "scene/json_reader.h"

#include <algorithm>
#include <cctype>
#include <system_error>

namespace rtr::playground {

const char* playModeName(PlayMode mode) {
  switch (mode) {
  case PlayMode::Shadertoy:
    return "shadertoy";
  case PlayMode::Multipass:
    return "multipass";
  case PlayMode::Effect:
    return "effect";
  }
  return "?";
}

Result<PlayMode> detectPlayMode(const std::filesystem::path& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) return PlayMode::Multipass;
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  if (ext != ".json") return PlayMode::Shadertoy;
  if (!std::filesystem::exists(path, ec)) return makeError(path.string() + ": no such file");
  auto text = scene::json::readTextFile(path);
  if (!text) return text.error();
  auto json = scene::json::parse(*text, path);
  if (!json) return json.error();
  if (json->is_object()) {
    if (json->contains("image") || json->contains("buffers")) return PlayMode::Multipass;
    if (json->contains("vertex") || json->contains("fragment")) return PlayMode::Effect;
  }
  return makeError(path.string() + ": $: not a playground file: expected a multipass program (\"image\", "
                                   "\"buffers\") or an effect (\"vertex\", \"fragment\")");
}

} // namespace rtr::playground
