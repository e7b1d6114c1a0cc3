#include "render/texture_plan.h"

namespace rtr::render {
namespace {

gfx::GpuTextureSlot slotRecord(const scene::TextureSlot& s) {
  gfx::GpuTextureSlot g;
  // glm::mat3 is column-major: row r is (m[0][r], m[1][r], m[2][r]).
  g.row0 = glm::vec4(s.transform[0][0], s.transform[1][0], s.transform[2][0], float(s.texCoord));
  g.row1 = glm::vec4(s.transform[0][1], s.transform[1][1], s.transform[2][1], s.scale);
  return g;
}

} // namespace

Result<TextureSet> textureSetFor(const scene::Scene& scene, const scene::Material& m) {
  TextureSet set;
  static const char* const kSlotNames[] = {"base colour", "emissive", "occlusion", "normal", "detail"};
  static_assert(std::size(kSlotNames) == scene::kTextureSlots);
  const auto where = [&](int slot) { return "material '" + m.name + "': " + kSlotNames[slot] + " texture "; };
  for (int s = 0; s < scene::kTextureSlots; ++s) {
    const scene::TextureSlot& slot = m.textures[size_t(s)];
    set.block.slot[s] = slotRecord(slot);
    if (slot.texture < 0) continue;
    if (slot.texture >= int(scene.textures.size()))
      return makeError(where(s) + std::to_string(slot.texture) + " does not exist");
    const TextureImage& image = scene.textures[size_t(slot.texture)].image;
    const bool cubeSlot = s == int(scene::TextureSlotId::BaseColor) && m.projector == scene::Projector::Cube;
    if (image.cube != cubeSlot)
      return makeError(where(s) + "'" + scene.textures[size_t(slot.texture)].name + "' is " +
                       (image.cube
                            ? "a cube map: only the base colour slot with the cube projector samples one"
                            : "not a cube map, which the cube projector needs"));
    if (!image.cube && image.layers != 1)
      return makeError(where(s) + "'" + scene.textures[size_t(slot.texture)].name +
                       "' is a 2D array, which the lit effect does not sample");
    const int binding = cubeSlot ? int(gfx::kCubeTextureBinding) : s;
    set.texture[size_t(binding)] = slot.texture;
    set.sampler[size_t(binding)] = slot.sampler;
    set.bits |= 1 << s;
    if (s == int(scene::TextureSlotId::BaseColor))
      set.block.tableOffset = scene.textures[size_t(slot.texture)].tableOffset;
    if (s == int(scene::TextureSlotId::BaseColor))
      set.block.size = glm::vec4(float(image.width), float(image.height), 1.0f / float(image.width),
                                 1.0f / float(image.height));
  }
  const bool base = (set.bits & 1) != 0;
  if (!base && m.projector == scene::Projector::Cube)
    return makeError("material '" + m.name + "': the cube projector needs a base colour cube map");
  set.projector = base ? int32_t(m.projector) : 0;
  set.filter = base ? int32_t(m.filter) : 0;
  set.block.projector = m.projectorMatrix;
  return set;
}

} // namespace rtr::render
