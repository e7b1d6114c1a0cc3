#pragma once
// Internal to the scene JSON reader (scene_json*.cpp, transform_json.cpp): the pieces that read one part
// of a scene file each. Every reader returns false after recording the first error in the Document.
// docs/scene-format.md is the user-facing description of every key read here.
#include "scene/json_reader.h"
#include "scene/scene.h"

#include <filesystem>
#include <functional>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace rtr::scene::detail {

// A transform as read: T, R, S (R both as the matrix the file's form gives and as a quaternion for nodes),
// or a fixed matrix.
struct NodeTransform {
  glm::vec3 translation{0.0f};
  glm::mat4 rotationMatrix{1.0f};
  glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};
  glm::vec3 scale{1.0f};
  std::optional<glm::mat4> matrix;
  glm::mat4 toMatrix() const; // T·R·S, or the matrix
};

// {"translate": [x,y,z], "rotate": {...}, "scale": s | [x,y,z]} -> T·R·S (scale first, then rotate, then
// translate, as glTF), or {"matrix": [16 numbers, column-major]} (affine, determinant > 0).
// allowScale = false for cameras, whose frame must stay orthonormal (and then no "matrix" either).
bool readTransform(const json::Value& v, NodeTransform& out, bool allowScale = true);
bool readTransform(const json::Value& v, glm::mat4& out, bool allowScale = true);

// {"euler_deg": [x,y,z]} = Rz(z)·Ry(y)·Rx(x) (about X first, then Y, then Z, fixed axes),
// {"hpr_deg": [h,p,r]} = the note's E(h,p,r) = Rz(r)·Rx(p)·Ry(h),
// {"axis": [x,y,z], "angle_deg": a} (right-hand rule), or {"quaternion": [x,y,z,w]} (normalised); or an
// array of these objects, applied in the listed order (R = R_n ... R_1).
bool readRotation(const json::Value& v, glm::mat4& out);
bool readRotation(const json::Value& v, glm::quat& out);
glm::mat4 hprMatrix(float hDeg, float pDeg, float rDeg);
glm::quat hprQuat(float hDeg, float pDeg, float rDeg);

// "camera": {...} or "cameras": [{...}, ...] into scene.cameras.
bool readCameras(const json::ObjectReader& root, Scene& scene);

// "lights": [{...}] into scene.lights.
bool readLights(const json::Value& v, Scene& scene);

struct SceneBuild;

// "textures": {name: {...}} into scene.textures (scene_json_textures.cpp): files resolved against the
// scene's folder, procedural textures, cube maps, summed-area tables; mip chains made as each asks.
bool readTextures(const json::Value& v, SceneBuild& build);

// The texture keys of a material (scene_json_texture_slots.cpp), all optional: "base_color_texture",
// "emissive_texture", "occlusion_texture", "normal_texture", "detail_texture", "projector", "filter". Reads
// them from a material opened with those keys allowed; names resolve through build.textureByName.
bool readMaterialTextures(const json::ObjectReader& o, SceneBuild& build, Material& m);

// State shared while reading the objects of one scene file.
struct SceneBuild {
  Scene& scene;
  std::filesystem::path dir;                   // the scene file's directory (absolute)
  std::map<std::string, int> materialByName;   // materials defined in the file
  std::map<std::string, int> textureByName;    // "textures" defined in the file -> Scene::textures index
  std::vector<bool> textureIsSat;              // per Scene::textures entry: a summed-area table ("sat_of")
  std::map<std::string, int> proceduralMeshes; // mesh key ("sphere r=.. 32x16") -> mesh index
  struct Imported {
    int meshBase = 0, materialBase = 0; // where its meshes/materials start in scene
    std::vector<Object> objects;        // its objects, mesh/material indices not yet offset
    // Its hierarchy, copied (offset) once per entry that uses the file: each use has its own placement.
    std::vector<Node> nodes;
    std::vector<Skin> skins;
    std::vector<Animation> animations;
  };
  std::map<std::string, Imported> gltfFiles; // absolute path -> what it added
  std::map<int, int> meshBones;              // procedural skinned cylinder mesh index -> bone count

  // One entry of "objects", as read by readObject and completed by buildHierarchy.
  struct Entry {
    std::string name;
    std::optional<json::Value> self;   // the entry itself ("$.objects[3]"), for messages
    std::optional<json::Value> parent; // the "parent" value
    std::string parentName;
    NodeTransform local; // "transform"
    bool instanced = false;
    bool group = false;                   // no mesh: a transform node only
    const Imported* gltf = nullptr;       // {"gltf": ...} entries that are not instanced
    std::vector<int> objects;             // what it added to Scene::objects
    std::vector<int> gltfObjects;         // glTF entries: per object, its index in gltf->objects
    std::optional<json::Value> animation; // "animation", "skin": read once the node exists
    std::optional<json::Value> skin;
    int parentEntry = -1; // resolved by buildHierarchy
    int node = -1;
  };
  std::vector<Entry> entries;
};

// One entry of "objects": appends one Object (procedural mesh) or one per glTF object ({"gltf": ...}), and
// its Entry (a group, an entry without a mesh, adds no Object).
bool readObject(const json::Value& v, SceneBuild& build, size_t index);

// After all objects: resolves "parent" names (unknown names and cycles are errors), builds Scene::nodes
// (parents first) for the entries that need one, merges glTF hierarchies, reads "animation" and "skin",
// and poses the scene at t = 0.
bool buildHierarchy(SceneBuild& build);

// "animation" of an entry whose node is `node` (scene_json_animation.cpp): one Scene::Animation named
// `name`; also writes each property's value at the first key into the node (the pose at t = 0).
bool readAnimation(const json::Value& v, SceneBuild& build, int node, const std::string& name,
                   int morphTargets);

// "skin" of an entry with a node (scene_json_skin.cpp): joint nodes, a Skin, and its animation.
bool readSkin(const json::Value& v, SceneBuild& build, SceneBuild::Entry& entry);

// Key frames of angles sampled into quaternion keys (scene_json_animation.cpp), shared by "rotation_space":
// "euler" and by the skin's twist/bend: `times` and `values` (`components` per key) are interpolated with
// `interp` (cubic: the same tangents as every cubic track), and each sample becomes a quaternion through
// `toQuat`. Step keeps one key per time; linear and cubic sample each interval densely (LINEAR output).
// Returns false with an error at `where` when the sampling would exceed the key limit.
bool sampleAngles(const json::Value& where, const std::vector<float>& times, const std::vector<float>& values,
                  int components, Interpolation interp, const std::function<glm::quat(const float*)>& toQuat,
                  AnimationSampler& out);

// Reads "times": an array of at least one number >= 0, strictly increasing.
bool readKeyTimes(const json::Value& v, std::vector<float>& out);
// Reads "interpolation": "step" | "linear" | "cubic".
bool readInterpolation(const json::Value& v, Interpolation& out);
// Reads a key array of exactly `keys` numbers (one per key time).
bool readKeyNumbers(const json::Value& v, size_t keys, std::vector<float>& out);

} // namespace rtr::scene::detail
