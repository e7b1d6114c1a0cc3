// The "objects" of a scene file: procedural meshes (one shared Mesh per distinct parameter set), meshes
// imported from glTF files, material references, transforms and instances (note §2.3.1, §3.4).
#include "scene/load.h"
#include "scene/meshes.h"
#include "scene/scene_json_parts.h"

#include <algorithm>
#include <cstdio>
#include <system_error>

namespace rtr::scene::detail {

using json::ObjectReader;
using json::Value;

namespace {

constexpr int kMaxSegments = 1024; // bounds memory: a 1024 x 1024 sphere is about 50 MB of vertices

std::string keyOf(const char* format, double a, double b = 0, double c = 0, double d = 0) {
  char buf[160];
  std::snprintf(buf, sizeof buf, format, a, b, c, d); // %.9g: distinct floats give distinct keys
  return buf;
}

int addShared(SceneBuild& build, const std::string& key, Mesh (*make)(const float*, const int*),
              const float* f, const int* n) {
  if (auto it = build.proceduralMeshes.find(key); it != build.proceduralMeshes.end()) return it->second;
  const int index = int(build.scene.meshes.size());
  build.scene.meshes.push_back(make(f, n));
  build.proceduralMeshes[key] = index;
  return index;
}

// Reads {"type": ..., parameters} and returns the index of the (possibly shared) mesh, or -1 on error.
int readProcedural(const Value& v, SceneBuild& build) {
  static const char* const kTypes[] = {"cube", "sphere", "plane", "torus", "cylinder", "cone"};
  auto it = v.json().find("type");
  if (it == v.json().end()) return v.fail("missing required key 'type' (or give \"gltf\": \"file.glb\")"), -1;
  size_t type = 0;
  if (!Value(v.doc(), *it, json::memberPath(v.path(), "type")).readName(kTypes, std::size(kTypes), type))
    return -1;
  const json::Range segments = json::closed(3, kMaxSegments);
  float f[2] = {};
  int n[2] = {};
  bool flag = true;
  switch (type) {
  case 0: { // cube
    auto o = ObjectReader::open(v, {"type", "size"});
    f[0] = 1.0f;
    if (!o || !o->opt("size", f[0], json::positive())) return -1;
    return addShared(
        build, keyOf("cube %.9g", f[0]), [](const float* f, const int*) { return makeCube(f[0]); }, f, n);
  }
  case 1: { // sphere
    auto o = ObjectReader::open(v, {"type", "radius", "slices", "stacks"});
    f[0] = 0.5f, n[0] = 32, n[1] = 16;
    if (!o || !o->opt("radius", f[0], json::positive()) || !o->opt("slices", n[0], segments) ||
        !o->opt("stacks", n[1], json::closed(2, kMaxSegments)))
      return -1;
    return addShared(
        build, keyOf("sphere %.9g %g %g", f[0], n[0], n[1]),
        [](const float* f, const int* n) { return makeUvSphere(f[0], n[0], n[1]); }, f, n);
  }
  case 2: { // plane
    auto o = ObjectReader::open(v, {"type", "size", "divisions"});
    f[0] = f[1] = 1.0f, n[0] = 1;
    if (!o) return -1;
    if (!o->optFloatsOrScalar("size", f, 2, json::positive()) ||
        !o->opt("divisions", n[0], json::closed(1, kMaxSegments)))
      return -1;
    return addShared(
        build, keyOf("plane %.9g %.9g %g", f[0], f[1], n[0]),
        [](const float* f, const int* n) { return makePlane(f[0], f[1], n[0]); }, f, n);
  }
  case 3: { // torus
    auto o =
        ObjectReader::open(v, {"type", "major_radius", "minor_radius", "major_segments", "minor_segments"});
    f[0] = 0.5f, f[1] = 0.2f, n[0] = 48, n[1] = 24;
    if (!o || !o->opt("major_radius", f[0], json::positive()) ||
        !o->opt("minor_radius", f[1], json::positive()) || !o->opt("major_segments", n[0], segments) ||
        !o->opt("minor_segments", n[1], segments))
      return -1;
    // A tube wider than the ring self-intersects and turns part of its surface inside out.
    if (!(f[1] < f[0])) return o->fail("minor_radius must be < major_radius"), -1;
    return addShared(
        build, keyOf("torus %.9g %.9g %g %g", f[0], f[1], n[0], n[1]),
        [](const float* f, const int* n) { return makeTorus(f[0], f[1], n[0], n[1]); }, f, n);
  }
  default: { // cylinder, cone
    const bool cone = type == 5;
    const char* capKey = cone ? "cap" : "caps";
    auto o = ObjectReader::open(v, {"type", "radius", "height", "slices", capKey});
    f[0] = 0.5f, f[1] = 1.0f, n[0] = 32;
    if (!o || !o->opt("radius", f[0], json::positive()) || !o->opt("height", f[1], json::positive()) ||
        !o->opt("slices", n[0], segments) || !o->opt(capKey, flag))
      return -1;
    n[1] = flag ? 1 : 0;
    if (cone)
      return addShared(
          build, keyOf("cone %.9g %.9g %g %g", f[0], f[1], n[0], n[1]),
          [](const float* f, const int* n) { return makeCone(f[0], f[1], n[0], n[1] != 0); }, f, n);
    return addShared(
        build, keyOf("cylinder %.9g %.9g %g %g", f[0], f[1], n[0], n[1]),
        [](const float* f, const int* n) { return makeCylinder(f[0], f[1], n[0], n[1] != 0); }, f, n);
  }
  }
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
  for (Mesh& m : imported->meshes) build.scene.meshes.push_back(std::move(m));
  for (Material& m : imported->materials) build.scene.materials.push_back(std::move(m));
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
bool readPlacements(const ObjectReader& o, std::vector<glm::mat4>& out) {
  glm::mat4 base(1.0f);
  if (auto t = o.get("transform"); t && !readTransform(*t, base)) return false;
  auto inst = o.get("instances");
  if (!inst) {
    out = {base};
    return true;
  }
  if (!inst->isArray()) return inst->expected("an array of transforms");
  if (inst->size() == 0) return inst->fail("must list at least one transform");
  out.clear();
  for (size_t i = 0; i < inst->size(); ++i) {
    glm::mat4 m(1.0f);
    if (!readTransform(inst->at(i), m)) return false;
    out.push_back(base * m);
  }
  return true;
}

} // namespace

bool readObject(const Value& v, SceneBuild& build, size_t index) {
  auto o = ObjectReader::open(v, {"name", "mesh", "material", "transform", "instances"});
  if (!o) return false;
  Object obj;
  obj.name = "object" + std::to_string(index);
  auto meshV = o->require("mesh");
  if (!meshV || !o->opt("name", obj.name) || !readPlacements(*o, obj.transforms)) return false;
  int material = -1;
  if (auto m = o->get("material"); m && !readMaterialRef(*m, build, material)) return false;
  if (!meshV->isObject()) return meshV->expected("an object");

  if (!meshV->json().contains("gltf")) {
    obj.mesh = readProcedural(*meshV, build);
    if (obj.mesh < 0) return false;
    obj.material = material >= 0 ? material : defaultMaterial(build);
    build.scene.objects.push_back(std::move(obj));
    return true;
  }
  const SceneBuild::Imported* imported = readGltf(*meshV, build);
  if (!imported) return false;
  for (const Object& g : imported->objects) {
    if (g.mesh < 0) continue;
    Object part;
    part.name = obj.name + "/" + g.name;
    part.mesh = g.mesh + imported->meshBase;
    part.material = material >= 0     ? material
                    : g.material >= 0 ? g.material + imported->materialBase
                                      : defaultMaterial(build);
    part.transforms.clear();
    for (const glm::mat4& placement : obj.transforms)
      for (const glm::mat4& local : g.transforms) part.transforms.push_back(placement * local);
    build.scene.objects.push_back(std::move(part));
  }
  return true;
}

} // namespace rtr::scene::detail
