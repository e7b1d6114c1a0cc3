#include "scene/load.h"

#include "scene/json_reader.h"

#include <algorithm>
#include <cctype>
#include <system_error>

namespace rtr::scene {

Result<Scene> loadScene(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return makeError(path.string() + ": no such file");
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  if (ext == ".gltf" || ext == ".glb") return importGltf(path);
  if (ext != ".json")
    return makeError(path.string() + ": " +
                     (ext.empty() ? std::string("no file extension") : "unknown extension '" + ext + "'") +
                     " (scenes are .json, .gltf or .glb)");
  auto text = json::readTextFile(path);
  if (!text) return text.error();
  return parseSceneJson(*text, path);
}

} // namespace rtr::scene
