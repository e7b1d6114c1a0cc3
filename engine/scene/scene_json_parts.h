#pragma once
// Internal to the scene JSON reader (scene_json*.cpp, transform_json.cpp): the pieces that read one part
// of a scene file each. Every reader returns false after recording the first error in the Document.
// docs/scene-format.md is the user-facing description of every key read here.
#include "scene/json_reader.h"
#include "scene/scene.h"

#include <filesystem>
#include <glm/mat4x4.hpp>
#include <map>
#include <string>

namespace rtr::scene::detail {

// {"translate": [x,y,z], "rotate": {...}, "scale": s | [x,y,z]} -> T·R·S (scale first, then rotate, then
// translate, as glTF). allowScale = false for cameras, whose frame must stay orthonormal.
bool readTransform(const json::Value& v, glm::mat4& out, bool allowScale = true);

// {"euler_deg": [x,y,z]} = Rz(z)·Ry(y)·Rx(x) (about X first, then Y, then Z, fixed axes),
// {"axis": [x,y,z], "angle_deg": a} (right-hand rule), or {"quaternion": [x,y,z,w]} (normalised).
bool readRotation(const json::Value& v, glm::mat4& out);

// "camera": {...} or "cameras": [{...}, ...] into scene.cameras.
bool readCameras(const json::ObjectReader& root, Scene& scene);

// "lights": [{...}] into scene.lights.
bool readLights(const json::Value& v, Scene& scene);

// State shared while reading the objects of one scene file.
struct SceneBuild {
  Scene& scene;
  std::filesystem::path dir;                   // the scene file's directory (absolute)
  std::map<std::string, int> materialByName;   // materials defined in the file
  std::map<std::string, int> proceduralMeshes; // mesh key ("sphere r=.. 32x16") -> mesh index
  struct Imported {
    int meshBase = 0, materialBase = 0; // where its meshes/materials start in scene
    std::vector<Object> objects;        // its objects, indices not yet offset
  };
  std::map<std::string, Imported> gltfFiles; // absolute path -> what it added
};

// One entry of "objects": appends one Object (procedural mesh) or one per glTF object ({"gltf": ...}).
bool readObject(const json::Value& v, SceneBuild& build, size_t index);

} // namespace rtr::scene::detail
