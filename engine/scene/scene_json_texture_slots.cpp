// The texture keys of scene-file materials (docs/scene-format.md, "Textures on materials"): the five texture
// slots with their sampler and corresponder function (note §6.1), the projector function and the filter.
#include "scene/sampler_json.h"
#include "scene/scene_json_parts.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

namespace rtr::scene::detail {

using json::ObjectReader;
using json::Value;

namespace {

const char* const kSlotKeys[] = {"base_color_texture", "emissive_texture", "occlusion_texture",
                                 "normal_texture", "detail_texture"};
static_assert(std::size(kSlotKeys) == size_t(kTextureSlots));
const char* const kProjectorNames[] = {"uv", "planar", "spherical", "cylindrical", "cube"};
static_assert(std::size(kProjectorNames) == size_t(Projector::Count));
const char* const kFilterNames[] = {"hardware", "bicubic", "distance-field", "summed-area"};
static_assert(std::size(kFilterNames) == size_t(TextureFilter::Count));

// KHR_texture_transform's corresponder function uv' = T · R · S · (u, v, 1): scale first, then rotate, then
// offset. R is the matrix the extension's implementations and its sample model use (glTF issue #1563):
// u' = cos·u + sin·v, v' = −sin·u + cos·v, counter-clockwise in the v-down UV space.
glm::mat3 uvTransform(glm::vec2 offset, float rotationDeg, glm::vec2 scale) {
  const float r = glm::radians(rotationDeg), c = std::cos(r), s = std::sin(r);
  const glm::mat3 t(1, 0, 0, 0, 1, 0, offset.x, offset.y, 1);
  const glm::mat3 rot(c, -s, 0, s, c, 0, 0, 0, 1); // columns
  const glm::mat3 sc(scale.x, 0, 0, 0, scale.y, 0, 0, 0, 1);
  return t * rot * sc;
}

bool readUvTransform(const Value& v, glm::mat3& out) {
  auto o = ObjectReader::open(v, {"offset", "rotation_deg", "scale"});
  if (!o) return false;
  glm::vec2 offset(0.0f), scale(1.0f);
  float rotation = 0.0f;
  if (!o->optFloats("offset", &offset[0], 2) || !o->opt("rotation_deg", rotation) ||
      !o->optFloatsOrScalar("scale", &scale[0], 2))
    return false;
  out = uvTransform(offset, rotation, scale);
  return true;
}

bool readTextureName(const Value& v, const SceneBuild& build, int& out) {
  std::string name;
  if (!v.read(name)) return false;
  if (auto it = build.textureByName.find(name); it != build.textureByName.end()) {
    out = it->second;
    return true;
  }
  std::vector<std::pair<int, std::string>> byIndex; // in the order they were defined
  for (const auto& [n, i] : build.textureByName) byIndex.emplace_back(i, n);
  std::sort(byIndex.begin(), byIndex.end());
  std::vector<std::string> names;
  for (auto& [i, n] : byIndex) names.push_back(std::move(n));
  if (names.empty()) return v.fail("unknown texture '" + name + "' (the file defines no \"textures\")");
  return v.fail(json::unknownNameMessage("texture", name, names));
}

// "name" or {"texture", "sampler", "texcoord", "transform", and "scale" (normal) / "strength" (occlusion)}.
bool readSlot(const Value& v, TextureSlotId id, const SceneBuild& build, TextureSlot& slot) {
  if (v.isString()) return readTextureName(v, build, slot.texture);
  const char* extra = id == TextureSlotId::Normal      ? "scale"
                      : id == TextureSlotId::Occlusion ? "strength"
                                                       : "";
  auto o = *extra ? ObjectReader::open(v, {"texture", "sampler", "texcoord", "transform", extra})
                  : ObjectReader::open(v, {"texture", "sampler", "texcoord", "transform"});
  if (!o) return false;
  auto name = o->require("texture");
  if (!name || !readTextureName(*name, build, slot.texture)) return false;
  if (auto s = o->get("sampler"); s && !readSampler(*s, slot.sampler)) return false;
  if (auto t = o->get("transform"); t && !readUvTransform(*t, slot.transform)) return false;
  if (!o->opt("texcoord", slot.texCoord, json::closed(0, 1))) return false;
  if (id == TextureSlotId::Normal) return o->opt("scale", slot.scale);
  if (id == TextureSlotId::Occlusion) return o->opt("strength", slot.scale, json::closed(0.0, 1.0));
  return true;
}

// The rotation taking +Y to the unit vector a (the shortest arc; a half turn about X for a = −Y).
glm::mat4 rotateYTo(const glm::vec3& a) {
  const glm::vec3 y(0.0f, 1.0f, 0.0f);
  const float c = glm::dot(y, a);
  if (c > 1.0f - 1e-6f) return glm::mat4(1.0f);
  if (c < -1.0f + 1e-6f) return glm::rotate(glm::mat4(1.0f), glm::pi<float>(), glm::vec3(1, 0, 0));
  return glm::rotate(glm::mat4(1.0f), std::acos(std::clamp(c, -1.0f, 1.0f)),
                     glm::normalize(glm::cross(y, a)));
}

// "projector": "type" or {"type", "center", "axis", "scale"} or {"type", "transform"}. The projector's frame
// F = T(center) · R(+Y -> axis) · S(scale), or the transform; Material::projectorMatrix = F^-1.
bool readProjector(const Value& v, Material& m) {
  size_t type = 0;
  if (v.isString()) {
    if (!v.readName(kProjectorNames, std::size(kProjectorNames), type)) return false;
    m.projector = Projector(type);
    return true;
  }
  auto o = ObjectReader::open(v, {"type", "center", "axis", "scale", "transform"});
  if (!o) return false;
  auto t = o->require("type");
  if (!t || !t->readName(kProjectorNames, std::size(kProjectorNames), type)) return false;
  m.projector = Projector(type);
  glm::mat4 frame(1.0f);
  if (auto tr = o->get("transform")) {
    for (const char* key : {"center", "axis", "scale"})
      if (o->has(key)) return o->get(key)->fail("not together with \"transform\"");
    if (!readTransform(*tr, frame)) return false;
  } else {
    glm::vec3 center(0.0f), axis(0.0f, 1.0f, 0.0f), scale(1.0f);
    if (!o->optFloats("center", &center[0], 3) || !o->optFloats("axis", &axis[0], 3) ||
        !o->optFloatsOrScalar("scale", &scale[0], 3, json::positive()))
      return false;
    if (glm::length(axis) < 1e-12f) return o->get("axis")->fail("must not be zero");
    frame = glm::translate(glm::mat4(1.0f), center) * rotateYTo(glm::normalize(axis)) *
            glm::scale(glm::mat4(1.0f), scale);
  }
  if (m.projector == Projector::Uv &&
      o->has("center") + o->has("axis") + o->has("scale") + o->has("transform"))
    return v.fail("the \"uv\" projector reads the mesh's texture coordinates; it takes no frame");
  m.projectorMatrix = glm::inverse(frame);
  return true;
}

// Consistency of the slots with the projector and the filter (docs/scene-format.md lists these rules).
bool checkMaterial(const ObjectReader& o, SceneBuild& build, const Material& m) {
  const auto& tex = build.scene.textures;
  const TextureSlot& base = m.slot(TextureSlotId::BaseColor);
  for (int i = 0; i < kTextureSlots; ++i) {
    const TextureSlot& s = m.textures[size_t(i)];
    if (s.texture < 0) continue;
    const Texture& t = tex[size_t(s.texture)];
    const Value where = *o.get(kSlotKeys[i]);
    if (t.image.layers > 1 && !t.image.cube)
      return where.fail("texture '" + t.name + "' is a 2D array; material slots sample 2D textures");
    if (t.image.cube && (i != int(TextureSlotId::BaseColor) || m.projector != Projector::Cube))
      return where.fail("texture '" + t.name +
                        "' is a cube map: only as base_color_texture with "
                        "\"projector\": \"cube\"");
    const bool dataSlot = i == int(TextureSlotId::Occlusion) || i == int(TextureSlotId::Normal);
    if (dataSlot && t.image.format == TexelFormat::RGBA8_SRGB)
      build.scene.warnings.push_back(o.value().doc().file().string() + ": " + where.path() + ": texture '" +
                                     t.name + "' is sRGB-encoded, but " + kSlotKeys[i] +
                                     " holds linear data (give it \"colorspace\": \"linear\")");
    if (build.textureIsSat[size_t(s.texture)] &&
        (i != int(TextureSlotId::BaseColor) || m.filter != TextureFilter::SummedArea))
      build.scene.warnings.push_back(o.value().doc().file().string() + ": " + where.path() + ": texture '" +
                                     t.name +
                                     "' is a summed-area table; it only filters as base_color_texture "
                                     "with \"filter\": \"summed-area\"");
  }
  if (m.projector == Projector::Cube && (base.texture < 0 || !tex[size_t(base.texture)].image.cube))
    return o.get("projector")->fail("the cube projector needs a cube map as base_color_texture");
  if (m.projector != Projector::Uv && base.texture < 0)
    return o.get("projector")
        ->fail("a projector makes the base colour texture's coordinates: give "
               "base_color_texture");
  if (m.filter != TextureFilter::Hardware && base.texture < 0)
    return o.get("filter")->fail("filters the base colour texture: give base_color_texture");
  if (m.filter == TextureFilter::SummedArea && !build.textureIsSat[size_t(base.texture)])
    return o.get("filter")->fail(
        "needs a summed-area table (a texture with \"sat_of\") as base_color_texture");
  return true;
}

} // namespace

bool readMaterialTextures(const ObjectReader& o, SceneBuild& build, Material& m) {
  for (int i = 0; i < kTextureSlots; ++i)
    if (auto v = o.get(kSlotKeys[i]); v && !readSlot(*v, TextureSlotId(i), build, m.textures[size_t(i)]))
      return false;
  if (auto p = o.get("projector"); p && !readProjector(*p, m)) return false;
  size_t filter = 0;
  if (auto f = o.get("filter")) {
    if (!f->readName(kFilterNames, std::size(kFilterNames), filter)) return false;
    m.filter = TextureFilter(filter);
  }
  return checkMaterial(o, build, m);
}

} // namespace rtr::scene::detail
