#pragma once
#include "core/result.h"
#include "scene/scene.h"

#include <filesystem>

namespace rtr::scene {

// Loads rtr scene JSON (.json) or glTF 2.0 (.gltf, .glb), chosen by extension.
Result<Scene> loadScene(const std::filesystem::path& path);

// rtr's scene JSON (docs/scene-format.md). Messages as in effect.h.
Result<Scene> parseSceneJson(const std::string& jsonText, const std::filesystem::path& file);

// glTF 2.0 (scene/gltf_import.cpp).
Result<Scene> importGltf(const std::filesystem::path& path);

} // namespace rtr::scene
