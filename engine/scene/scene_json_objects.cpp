// The "objects" of a scene file: procedural meshes (one shared Mesh per distinct parameter set), meshes
// imported from glTF files, material references, transforms and instances (note §2.3.1, §3.4).
#include "scene/load.h"
#include "scene/meshes.h"
#include "scene/scene_json_parts.h"

#include <algorithm>
#include <cstdio>
#include <functional>
#include <system_error>

namespace rtr::scene::detail {

using json::ObjectReader;
using json::Value;

namespace {

constexpr int kMaxSegments = 1024;   // bounds memory: a 1024 x 1024 sphere is about 50 MB of vertices
constexpr int kMaxInstances = 65536; // one instanced draw; a transform (64 bytes) each
constexpr int kMaxBones = 64;        // a chain, one joint matrix each; the renderers' palettes stay small

std::string keyOf(const char* format, double a, double b = 0, double c = 0, double d = 0) {
  char buf[160];
  std::snprintf(buf, sizeof buf, format, a, b, c, d); // %.9g: distinct floats give distinct keys
  return buf;
}

// A procedural mesh as read: its sharing key and how to build it. Bones and morph targets are added by the
// caller (they are part of the key too).
struct MeshRecipe {
  std::string key;
  std::function<Mesh()> make;
  int bones = 0; // cylinder "bones"
};

// "morph": one target shape {"type": "sphere"|"cube", "radius"|"size"} or an array of them.
bool readMorphTargets(const Value& v, std::vector<std::pair<MorphShape, float>>& out) {
  auto one = [&](const Value& t) {
    static const char* const kShapes[] = {"sphere", "cube"};
    if (!t.isObject()) return t.expected("an object {\"type\": \"sphere\" or \"cube\", ...}");
    auto typeIt = t.json().find("type");
    if (typeIt == t.json().end()) return t.fail("missing required key 'type'");
    size_t type = 0;
    if (!Value(t.doc(), *typeIt, json::memberPath(t.path(), "type")).readName(kShapes, 2, type)) return false;
    float size = type == 0 ? 0.5f : 1.0f;
    auto o = type == 0 ? ObjectReader::open(t, {"type", "radius"}) : ObjectReader::open(t, {"type", "size"});
    if (!o || !o->opt(type == 0 ? "radius" : "size", size, json::positive())) return false;
    out.emplace_back(type == 0 ? MorphShape::Sphere : MorphShape::Cube, size);
    return true;
  };
  if (!v.isArray()) return one(v);
  if (v.size() == 0) return v.fail("must list at least one target shape");
  for (size_t i = 0; i < v.size(); ++i)
    if (!one(v.at(i))) return false;
  return true;
}

bool readRecipe(const Value& v, size_t type, MeshRecipe& r) {
  const json::Range segments = json::closed(3, kMaxSegments);
  switch (type) {
  case 0: { // cube
    auto o = ObjectReader::open(v, {"type", "size", "morph"});
    float size = 1.0f;
    if (!o || !o->opt("size", size, json::positive())) return false;
    r = {keyOf("cube %.9g", size), [=] { return makeCube(size); }};
    return true;
  }
  case 1: { // sphere
    auto o = ObjectReader::open(v, {"type", "radius", "slices", "stacks", "morph"});
    float radius = 0.5f;
    int slices = 32, stacks = 16;
    if (!o || !o->opt("radius", radius, json::positive()) || !o->opt("slices", slices, segments) ||
        !o->opt("stacks", stacks, json::closed(2, kMaxSegments)))
      return false;
    r = {keyOf("sphere %.9g %g %g", radius, slices, stacks),
         [=] { return makeUvSphere(radius, slices, stacks); }};
    return true;
  }
  case 2: { // plane
    auto o = ObjectReader::open(v, {"type", "size", "divisions", "morph"});
    float size[2] = {1.0f, 1.0f};
    int divisions = 1;
    if (!o || !o->optFloatsOrScalar("size", size, 2, json::positive()) ||
        !o->opt("divisions", divisions, json::closed(1, kMaxSegments)))
      return false;
    const float sx = size[0], sz = size[1];
    r = {keyOf("plane %.9g %.9g %g", sx, sz, divisions), [=] { return makePlane(sx, sz, divisions); }};
    return true;
  }
  case 3: { // torus
    auto o = ObjectReader::open(
        v, {"type", "major_radius", "minor_radius", "major_segments", "minor_segments", "morph"});
    float major = 0.5f, minor = 0.2f;
    int majorSegments = 48, minorSegments = 24;
    if (!o || !o->opt("major_radius", major, json::positive()) ||
        !o->opt("minor_radius", minor, json::positive()) ||
        !o->opt("major_segments", majorSegments, segments) ||
        !o->opt("minor_segments", minorSegments, segments))
      return false;
    // A tube wider than the ring self-intersects and turns part of its surface inside out.
    if (!(minor < major)) return o->fail("minor_radius must be < major_radius");
    r = {keyOf("torus %.9g %.9g %g %g", major, minor, majorSegments, minorSegments),
         [=] { return makeTorus(major, minor, majorSegments, minorSegments); }};
    return true;
  }
  case 4: { // cylinder
    auto o =
        ObjectReader::open(v, {"type", "radius", "height", "slices", "caps", "stacks", "bones", "morph"});
    float radius = 0.5f, height = 1.0f;
    int slices = 32, stacks = 1, bones = 0;
    bool caps = true;
    if (!o || !o->opt("radius", radius, json::positive()) || !o->opt("height", height, json::positive()) ||
        !o->opt("slices", slices, segments) || !o->opt("caps", caps) ||
        !o->opt("bones", bones, json::closed(2, kMaxBones)))
      return false;
    if (bones > 0) stacks = std::min(8 * bones, kMaxSegments); // rings enough to bend smoothly
    if (!o->opt("stacks", stacks, json::closed(1, kMaxSegments))) return false;
    r = {keyOf("cylinder %.9g %.9g %g %g", radius, height, slices, caps ? 1 : 0) + keyOf(" %g", stacks),
         [=] { return makeCylinder(radius, height, slices, caps, stacks); }, bones};
    return true;
  }
  default: { // cone
    auto o = ObjectReader::open(v, {"type", "radius", "height", "slices", "cap", "morph"});
    float radius = 0.5f, height = 1.0f;
    int slices = 32;
    bool cap = true;
    if (!o || !o->opt("radius", radius, json::positive()) || !o->opt("height", height, json::positive()) ||
        !o->opt("slices", slices, segments) || !o->opt("cap", cap))
      return false;
    r = {keyOf("cone %.9g %.9g %g %g", radius, height, slices, cap ? 1 : 0),
         [=] { return makeCone(radius, height, slices, cap); }};
    return true;
  }
  }
}

// Reads {"type": ..., parameters} and returns the index of the (possibly shared) mesh, or -1 on error.
int readProcedural(const Value& v, SceneBuild& build) {
  static const char* const kTypes[] = {"cube", "sphere", "plane", "torus", "cylinder", "cone"};
  auto it = v.json().find("type");
  if (it == v.json().end()) return v.fail("missing required key 'type' (or give \"gltf\": \"file.glb\")"), -1;
  size_t type = 0;
  if (!Value(v.doc(), *it, json::memberPath(v.path(), "type")).readName(kTypes, std::size(kTypes), type))
    return -1;
  MeshRecipe recipe;
  if (!readRecipe(v, type, recipe)) return -1;
  std::vector<std::pair<MorphShape, float>> targets;
  if (auto m = v.json().find("morph");
      m != v.json().end() &&
      !readMorphTargets(Value(v.doc(), *m, json::memberPath(v.path(), "morph")), targets))
    return -1;
  std::string key = recipe.key;
  if (recipe.bones > 0) key += keyOf(" bones %g", recipe.bones);
  for (const auto& [shape, size] : targets)
    key += keyOf(shape == MorphShape::Sphere ? " ->sphere %.9g" : " ->cube %.9g", size);
  if (auto found = build.proceduralMeshes.find(key); found != build.proceduralMeshes.end())
    return found->second;
  Mesh mesh = recipe.make();
  if (recipe.bones > 0) addAxisBones(mesh, recipe.bones);
  for (const auto& [shape, size] : targets) addProjectedMorphTarget(mesh, shape, size);
  const int index = int(build.scene.meshes.size());
  build.scene.meshes.push_back(std::move(mesh));
  build.proceduralMeshes[key] = index;
  if (recipe.bones > 0) build.meshBones[index] = recipe.bones;
  return index;
}

// {"gltf": "file.glb"}: imports the file once per scene (its meshes and materials are appended) and returns
// its record, or nullptr on error.
const SceneBuild::Imported* readGltf(const Value& v, SceneBuild& build) {
  auto o = ObjectReader::open(v, {"gltf"});
  if (!o) return nullptr;
  auto fileV = o->require("gltf");
  std::string s;
  if (!fileV || !fileV->read(s)) return nullptr;
  std::filesystem::path p(s);
  p = (p.is_absolute() ? p : build.dir / p).lexically_normal();
  if (auto it = build.gltfFiles.find(p.string()); it != build.gltfFiles.end()) return &it->second;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(p, ec))
    return fileV->fail("no such file '" + p.string() + "'"), nullptr;
  Result<Scene> imported = importGltf(p);
  if (!imported) return fileV->fail(imported.error().message), nullptr;
  SceneBuild::Imported rec;
  rec.meshBase = int(build.scene.meshes.size());
  rec.materialBase = int(build.scene.materials.size());
  rec.objects = imported->objects;
  rec.nodes = imported->nodes;
  rec.skins = imported->skins;
  rec.animations = imported->animations;
  for (Mesh& m : imported->meshes) build.scene.meshes.push_back(std::move(m));
  // The file's textures are appended too; its materials' slots are offset to point at them.
  const int textureBase = int(build.scene.textures.size());
  for (Texture& t : imported->textures) {
    build.scene.textures.push_back(std::move(t));
    build.textureIsSat.push_back(false);
  }
  for (Material& m : imported->materials) {
    for (TextureSlot& slot : m.textures)
      if (slot.texture >= 0) slot.texture += textureBase;
    build.scene.materials.push_back(std::move(m));
  }
  for (std::string& w : imported->warnings) build.scene.warnings.push_back(std::move(w));
  if (rec.objects.empty()) build.scene.warnings.push_back(p.string() + ": no objects to draw");
  return &build.gltfFiles.emplace(p.string(), std::move(rec)).first->second;
}

// The material named "default" (the file's, or a built-in grey lit material added on first use).
int defaultMaterial(SceneBuild& build) {
  if (auto it = build.materialByName.find("default"); it != build.materialByName.end()) return it->second;
  Material m;
  m.name = "default";
  build.materialByName[m.name] = int(build.scene.materials.size());
  build.scene.materials.push_back(m);
  return build.materialByName[m.name];
}

bool readMaterialRef(const Value& v, SceneBuild& build, int& out) {
  std::string name;
  if (!v.read(name)) return false;
  if (auto it = build.materialByName.find(name); it != build.materialByName.end()) {
    out = it->second;
    return true;
  }
  std::vector<std::pair<int, std::string>> byIndex; // listed in file order
  for (const auto& [n, i] : build.materialByName) byIndex.emplace_back(i, n);
  std::sort(byIndex.begin(), byIndex.end());
  std::vector<std::string> names;
  for (auto& [i, n] : byIndex) names.push_back(std::move(n));
  if (names.empty()) return v.fail("unknown material '" + name + "' (the file defines no \"materials\")");
  return v.fail(json::unknownNameMessage("material", name, names));
}

// Placements of an object: its transform, times each instance transform when there are instances.
// "instances" is an array of transforms, or {"count": n, "step": transform, "start": transform}: copy k is
// step^k · start (each copy is the previous one moved by `step`).
bool readPlacements(const ObjectReader& o, const glm::mat4& base, std::vector<glm::mat4>& out) {
  auto inst = o.get("instances");
  if (!inst) {
    out = {base};
    return true;
  }
  out.clear();
  if (inst->isObject()) {
    auto g = ObjectReader::open(*inst, {"count", "step", "start"});
    int count = 0;
    glm::mat4 step(1.0f), start(1.0f);
    auto countV = g ? g->require("count") : std::nullopt;
    auto stepV = g ? g->require("step") : std::nullopt;
    if (!countV || !stepV || !countV->read(count, json::closed(1, kMaxInstances)) ||
        !readTransform(*stepV, step))
      return false;
    if (auto s = g->get("start"); s && !readTransform(*s, start)) return false;
    glm::mat4 m = start;
    for (int k = 0; k < count; ++k, m = step * m) out.push_back(base * m);
    return true;
  }
  if (!inst->isArray()) return inst->expected("an array of transforms or {\"count\", \"step\"}");
  if (inst->size() == 0) return inst->fail("must list at least one transform");
  for (size_t i = 0; i < inst->size(); ++i) {
    glm::mat4 m(1.0f);
    if (!readTransform(inst->at(i), m)) return false;
    out.push_back(base * m);
  }
  return true;
}

// "morph_weights": a number (one target) or one number per morph target of the mesh.
bool readMorphWeights(const Value& v, const Mesh& mesh, std::vector<float>& out) {
  const size_t n = mesh.morphTargets.size();
  if (n == 0) return v.fail("the mesh has no morph targets (give the mesh a \"morph\" shape)");
  out.assign(n, 0.0f);
  if (v.isNumber() && n != 1)
    return v.fail("expected an array of " + std::to_string(n) + " numbers (one per morph target)");
  return v.readFloatsOrScalar(out.data(), n);
}

// A {"gltf": ...} entry's objects. With instances they are flattened (each part drawn once per placement
// with the file's pose at load); otherwise they keep the file's nodes, attached under the entry's own node
// by buildHierarchy.
bool addGltfParts(const ObjectReader& o, const SceneBuild::Imported& imported, const Object& obj,
                  int material, SceneBuild& build, SceneBuild::Entry& entry) {
  if (entry.instanced && (!imported.skins.empty() || !imported.animations.empty()))
    return o.get("instances")
        ->fail("instances of a glTF file with skins or animations are not supported "
               "(they are drawn with fixed transforms)");
  if (!entry.instanced) entry.gltf = &imported;
  for (size_t i = 0; i < imported.objects.size(); ++i) {
    const Object& g = imported.objects[i];
    if (g.mesh < 0) continue;
    Object part = g;
    part.name = obj.name + "/" + g.name;
    part.mesh = g.mesh + imported.meshBase;
    part.material = material >= 0     ? material
                    : g.material >= 0 ? g.material + imported.materialBase
                                      : defaultMaterial(build);
    part.transforms.clear();
    for (const glm::mat4& placement : obj.transforms)
      for (const glm::mat4& local : g.transforms) part.transforms.push_back(placement * local);
    if (!entry.gltf) part.node = part.skin = -1; // flattened: fixed transforms
    entry.objects.push_back(int(build.scene.objects.size()));
    entry.gltfObjects.push_back(int(i));
    build.scene.objects.push_back(std::move(part));
  }
  return true;
}

} // namespace

bool readObject(const Value& v, SceneBuild& build, size_t index) {
  auto o = ObjectReader::open(v, {"name", "mesh", "material", "transform", "instances", "parent", "animation",
                                  "skin", "morph_weights", "skinning"});
  if (!o) return false;
  SceneBuild::Entry entry;
  entry.self = v;
  entry.name = "object" + std::to_string(index);
  if (!o->opt("name", entry.name)) return false;
  if (auto t = o->get("transform"); t && !readTransform(*t, entry.local)) return false;
  if (auto p = o->get("parent")) {
    if (!p->read(entry.parentName)) return false;
    entry.parent = p;
  }
  entry.animation = o->get("animation");
  entry.skin = o->get("skin");
  entry.instanced = o->has("instances");
  if (entry.instanced && (entry.parent || entry.animation || entry.skin))
    return o->get("instances")
        ->fail("an object with \"instances\" cannot also have \"parent\", "
               "\"animation\" or \"skin\" (its copies have fixed transforms)");
  if (!o->has("mesh")) {
    for (const char* key : {"material", "instances", "skin", "morph_weights", "skinning"})
      if (auto k = o->get(key))
        return k->fail(std::string("an entry without \"mesh\" is a group (a transform for its children) "
                                   "and has no \"") +
                       key + "\"");
    entry.group = true;
    build.entries.push_back(std::move(entry));
    return true;
  }
  auto meshV = o->get("mesh");
  Object obj;
  obj.name = entry.name;
  if (!readPlacements(*o, entry.local.toMatrix(), obj.transforms)) return false;
  int material = -1;
  if (auto m = o->get("material"); m && !readMaterialRef(*m, build, material)) return false;
  if (!meshV->isObject()) return meshV->expected("an object");

  if (!meshV->json().contains("gltf")) {
    if (auto k = o->get("skinning"))
      return k->fail("\"skinning\" picks the method for a glTF file's skins; a procedural mesh gives it as "
                     "\"skin\": {\"method\": ...}");
    obj.mesh = readProcedural(*meshV, build);
    if (obj.mesh < 0) return false;
    const Mesh& mesh = build.scene.meshes[size_t(obj.mesh)];
    obj.morphWeights = mesh.defaultWeights;
    if (auto w = o->get("morph_weights"); w && !readMorphWeights(*w, mesh, obj.morphWeights)) return false;
    if (build.meshBones.count(obj.mesh) && !entry.skin)
      return meshV->fail("a mesh with \"bones\" needs a \"skin\" on its object");
    obj.material = material >= 0 ? material : defaultMaterial(build);
    entry.objects.push_back(int(build.scene.objects.size()));
    build.scene.objects.push_back(std::move(obj));
    build.entries.push_back(std::move(entry));
    return true;
  }
  for (const char* key : {"skin", "morph_weights"})
    if (auto k = o->get(key))
      return k->fail(std::string("\"") + key + "\" applies to procedural meshes, not to glTF files");
  const SceneBuild::Imported* imported = readGltf(*meshV, build);
  if (!imported || !addGltfParts(*o, *imported, obj, material, build, entry)) return false;
  // "skinning": the vertex-blending method for the file's skins (note §4.4), LBS by default.
  if (auto k = o->get("skinning")) {
    std::string method;
    if (!k->read(method)) return false;
    SkinningMethod m;
    if (method == "linear")
      m = SkinningMethod::Linear;
    else if (method == "dual-quaternion")
      m = SkinningMethod::DualQuaternion;
    else
      return k->fail("expected \"linear\" or \"dual-quaternion\" (got \"" + method + "\")");
    if (imported->skins.empty()) return k->fail("the glTF file has no skins");
    for (int i : entry.objects) build.scene.objects[size_t(i)].skinning = m;
  }
  build.entries.push_back(std::move(entry));
  return true;
}

} // namespace rtr::scene::detail
