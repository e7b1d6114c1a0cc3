// rtr's scene JSON (docs/scene-format.md): the top level, materials; textures are in scene_json_textures.cpp
// and the materials' texture keys in scene_json_texture_slots.cpp; cameras and lights are in
// scene_json_view.cpp, objects and meshes in scene_json_objects.cpp, transforms in transform_json.cpp,
// parents and nodes in scene_json_hierarchy.cpp, key frames in scene_json_animation.cpp, skins in
// scene_json_skin.cpp.
#include "scene/effect.h"
#include "scene/load.h"
#include "scene/scene_json_parts.h"

#include <system_error>

namespace rtr::scene {

using json::ObjectReader;
using json::Value;

namespace {

const char* const kShadingNames[] = {"flat", "gouraud", "phong"};
const char* const kAlphaModeNames[] = {"opaque", "mask", "blend", "coverage"};
static_assert(std::size(kShadingNames) == size_t(ShadingFrequency::Count));
static_assert(std::size(kAlphaModeNames) == size_t(AlphaMode::Count));

std::filesystem::path absoluteNormal(const std::filesystem::path& p) {
  std::error_code ec;
  std::filesystem::path a = std::filesystem::absolute(p, ec);
  return (ec ? p : a).lexically_normal();
}

// "lit" | "unlit" | a path to an effect file (ends in .json), resolved against the scene's folder.
bool readEffectName(const Value& v, const std::filesystem::path& dir, std::string& out) {
  std::string s;
  if (!v.read(s)) return false;
  if (s == "lit" || s == "unlit") {
    out = s;
    return true;
  }
  const std::filesystem::path p(s);
  if (p.extension() != ".json")
    return v.fail(json::unknownNameMessage("effect", s, {"lit", "unlit"}) +
                  "; or give a path to an effect .json file");
  const std::filesystem::path resolved = absoluteNormal(p.is_absolute() ? p : dir / p);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(resolved, ec))
    return v.fail("no such effect file '" + resolved.string() + "'");
  out = resolved.string();
  return true;
}

bool readBaseColor(const Value& v, glm::vec4& out) {
  float c[4] = {0, 0, 0, 1};
  if (!v.isArray() || (v.size() != 3 && v.size() != 4))
    return v.isArray()
               ? v.fail("expected an array of 3 or 4 numbers, got an array of " + std::to_string(v.size()))
               : v.expected("an array of 3 or 4 numbers");
  if (!v.readFloats(c, v.size(), json::closed(0.0, 1.0))) return false;
  out = {c[0], c[1], c[2], c[3]};
  return true;
}

bool readMaterial(const Value& v, detail::SceneBuild& build, Material& m) {
  auto o = ObjectReader::open(v, {"effect", "base_color", "specular", "shininess", "emissive", "shading",
                                  "alpha_mode", "alpha_cutoff", "double_sided", "unlit",
                                  // textures (scene_json_texture_slots.cpp)
                                  "base_color_texture", "emissive_texture", "occlusion_texture",
                                  "normal_texture", "detail_texture", "projector", "filter"});
  if (!o) return false;
  if (auto e = o->get("effect"); e && !readEffectName(*e, build.dir, m.effect)) return false;
  if (m.effect != "lit" && m.effect != "unlit") {
    auto effect = loadEffect(m.effect);
    if (!effect) return o->get("effect")->fail(effect.error().message);
    applyEffectDefaults(*effect, m);
  }
  if (auto c = o->get("base_color"); c && !readBaseColor(*c, m.baseColor)) return false;
  size_t shading = size_t(m.shading), alphaMode = size_t(m.alphaMode);
  if (auto s = o->get("shading"); s && !s->readName(kShadingNames, std::size(kShadingNames), shading))
    return false;
  if (auto a = o->get("alpha_mode");
      a && !a->readName(kAlphaModeNames, std::size(kAlphaModeNames), alphaMode))
    return false;
  m.shading = ShadingFrequency(shading);
  m.alphaMode = AlphaMode(alphaMode);
  return o->optFloatsOrScalar("specular", &m.specular[0], 3, json::closed(0.0, 1.0)) &&
         o->opt("shininess", m.shininess, json::nonNegative()) &&
         o->optFloats("emissive", &m.emissive[0], 3, json::nonNegative()) &&
         o->opt("alpha_cutoff", m.alphaCutoff, json::closed(0.0, 1.0)) &&
         o->opt("double_sided", m.doubleSided) && o->opt("unlit", m.unlit) &&
         detail::readMaterialTextures(*o, build, m);
}

bool readMaterials(const Value& v, detail::SceneBuild& build) {
  if (!v.isObject()) return v.expected("an object of named materials");
  for (const auto& item : v.json().items()) {
    const Value mv(v.doc(), item.value(), json::memberPath(v.path(), item.key()));
    if (item.key().empty()) return mv.fail("material names must not be empty");
    Material m;
    m.name = item.key();
    if (!readMaterial(mv, build, m)) return false;
    build.materialByName[m.name] = int(build.scene.materials.size());
    build.scene.materials.push_back(m);
  }
  return true;
}

bool readColorOrScalar(const ObjectReader& o, std::string_view key, float* out, size_t n) {
  return o.optFloatsOrScalar(key, out, n, json::nonNegative());
}

bool readScene(const Value& root, detail::SceneBuild& build) {
  auto o = ObjectReader::open(root, {"description", "camera", "cameras", "lights", "ambient", "clear",
                                     "textures", "materials", "objects"});
  if (!o) return false;
  Scene& scene = build.scene;
  std::string description;
  if (!o->opt("description", description) || !detail::readCameras(*o, scene)) return false;
  if (auto l = o->get("lights"); l && !detail::readLights(*l, scene)) return false;
  if (!readColorOrScalar(*o, "ambient", &scene.ambient[0], 3)) return false;
  if (auto c = o->get("clear")) {
    glm::vec4 clear(0, 0, 0, 1);
    if (!c->isArray() || (c->size() != 3 && c->size() != 4))
      return c->isArray() ? c->fail("expected an array of 3 or 4 numbers, got an array of " +
                                    std::to_string(c->size()))
                          : c->expected("an array of 3 or 4 numbers");
    if (!c->readFloats(&clear[0], c->size(), json::nonNegative())) return false;
    if (clear.a > 1.0f) return c->at(3).fail("alpha must be in [0, 1]");
    scene.clearColor = clear;
  }
  if (auto t = o->get("textures"); t && !detail::readTextures(*t, build)) return false;
  if (auto m = o->get("materials"); m && !readMaterials(*m, build)) return false;
  auto objects = o->require("objects");
  if (!objects) return false;
  if (!objects->isArray()) return objects->expected("an array of objects");
  for (size_t i = 0; i < objects->size(); ++i)
    if (!detail::readObject(objects->at(i), build, i)) return false;
  return detail::buildHierarchy(build);
}

} // namespace

// Declared in scene/effect.h (the playground's full-pipeline mode builds materials from effects too).
void applyEffectDefaults(const Effect& e, Material& m) {
  auto take = [&](const char* name, float* dst, size_t n) {
    auto it = e.params.find(name);
    if (it == e.params.end()) return;
    const auto& v = it->second;
    for (size_t i = 0; i < n && i < v.size(); ++i) dst[i] = v[i];
    if (v.size() == 1)
      for (size_t i = 1; i < n && name != std::string_view("base_color"); ++i)
        dst[i] = v[0]; // a scalar colour
  };
  take("base_color", &m.baseColor[0], 4);
  take("specular", &m.specular[0], 3);
  take("shininess", &m.shininess, 1);
  take("emissive", &m.emissive[0], 3);
  take("alpha_cutoff", &m.alphaCutoff, 1);
}

Result<Scene> parseSceneJson(const std::string& jsonText, const std::filesystem::path& file) {
  auto parsed = json::parse(jsonText, file);
  if (!parsed) return parsed.error();
  json::Document doc(file);
  Scene scene;
  scene.source = file;
  detail::SceneBuild build{scene, absoluteNormal(file).parent_path()};
  if (!readScene(Value(doc, *parsed, "$"), build)) return doc.error();
  return scene;
}

} // namespace rtr::scene
