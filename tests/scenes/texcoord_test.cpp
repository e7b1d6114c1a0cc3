// The second UV set, TEXCOORD_1 (scene::Mesh::uv1), on both backends, against expectations worked out here
// from where each pixel centre lies on the quad, not from either backend:
// - a base colour texture and a detail texture, each reading the UV set its slot names (texCoord 0 or 1),
//   on a quad whose uv1 is its uv0 turned half a turn (1 - u, 1 - v), beside a quad without uv1, where
//   texCoord 1 reads uv0 (glTF: a missing set reads as set 0 here, see scene::Mesh::uv1); both in one frame,
//   so the Vulkan backend switches the uv1 stream between draws;
// - a glTF file written here with TEXCOORD_1 and a baseColorTexture with texCoord 1, rendered the same way.
// Unlit materials, nearest filtering and texel-aligned geometry, so each pixel is one texel (of each
// texture) whose value is known exactly: pixel centres lie >= 1/64 texel from any texel edge.
#include "../scene/gltf_test_files.h"
#include "core/image_io.h"
#include "render_fixture.h"

#include <algorithm>
#include <fstream>
#include <glm/gtc/matrix_transform.hpp>
#include <iterator>

namespace rtr::test {
namespace {

namespace fs = std::filesystem;
namespace gltftest = scene::gltftest;
using json = nlohmann::json;

class TexCoord : public BackendRenderTest {};

// The frame: 128x64 pixels, orthographic over x in [-2, 2], y in [-1, 1]; two quads of side 2, the left
// one over pixels x in [0, 64), the right one over [64, 128). In quad q, pixel (x, y) has uv0
// ((x - 64 q + 1/2) / 64, (y + 1/2) / 64) (uv (0, 0) at the top left, as glTF has it).
constexpr int kWidth = 128, kHeight = 64, kQuadPixels = 64;

glm::vec2 pixelUv(int x, int y) {
  return glm::vec2(float(x % kQuadPixels) + 0.5f, float(y) + 0.5f) / float(kQuadPixels);
}
glm::vec2 turned(glm::vec2 uv) {
  return glm::vec2(1.0f) - uv;
}

// The texel that nearest filtering at uv fetches from a size x size texture (clamp-to-edge never triggers:
// uv stays in (0, 1)).
glm::ivec2 texelAt(glm::vec2 uv, int size) {
  return glm::ivec2(glm::floor(uv * float(size)));
}

// Base colour, 4x4: every texel distinct in any two of its three channels, all below 128 so that the
// detail texture's x2 cannot saturate.
glm::u8vec4 baseTexel(glm::ivec2 t) {
  return {uint8_t(10 + 30 * t.x), uint8_t(10 + 30 * t.y), uint8_t(120 - 7 * t.x - 25 * t.y), 255};
}
// Detail, 2x2: 255 or 0 per channel (the detail function 2 · detail · base then doubles a channel or zeroes
// it, exactly), four distinct patterns.
glm::u8vec4 detailTexel(glm::ivec2 t) {
  static const glm::u8vec4 patterns[4] = {
      {255, 255, 255, 255}, {0, 255, 255, 255}, {255, 0, 255, 255}, {255, 255, 0, 255}};
  return patterns[t.x + 2 * t.y];
}

template <class F>
TextureImage textureOf(int size, F texel) {
  TextureImage t;
  t.width = t.height = size;
  t.format = TexelFormat::RGBA8_UNORM;
  MipLevel level{size, size, {}};
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const glm::u8vec4 c = texel(glm::ivec2(x, y));
      for (int k = 0; k < 4; ++k) level.bytes.push_back(c[k]);
    }
  t.levels.push_back(std::move(level));
  return t;
}

// A square of side 2 centred at (cx, 0), facing +Z, uv0 (0, 0) at its top left; uv1 turned half a turn
// when `withUv1`.
scene::Mesh quad(float cx, bool withUv1) {
  scene::Mesh m;
  m.name = withUv1 ? "two-sets" : "one-set";
  const glm::vec2 corners[4] = {{-1, 1}, {1, 1}, {-1, -1}, {1, -1}};
  for (const glm::vec2 c : corners) {
    gfx::Vertex v;
    v.position = glm::vec3(cx + c.x, c.y, 0.0f);
    v.normal = {0, 0, 1};
    v.uv0 = {0.5f * (c.x + 1.0f), 0.5f * (1.0f - c.y)};
    m.vertices.push_back(v);
    if (withUv1) m.uv1.push_back(turned(v.uv0));
  }
  m.indices = {0, 2, 1, 1, 2, 3};
  m.boundsMin = {cx - 1, -1, 0};
  m.boundsMax = {cx + 1, 1, 0};
  return m;
}

gfx::SamplerDesc nearestClamp() {
  gfx::SamplerDesc s;
  s.magFilter = s.minFilter = gfx::Filter::Nearest;
  s.mipmapMode = gfx::MipmapMode::Nearest;
  s.addressU = s.addressV = gfx::AddressMode::ClampToEdge;
  return s;
}

scene::Camera orthoCamera() {
  scene::Camera cam;
  cam.projection = scene::ProjectionType::Orthographic;
  cam.cameraToWorld = glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, 2));
  return cam;
}

render::FrameOptions frame(gfx::ColorFormat format) {
  render::FrameOptions f;
  f.width = kWidth;
  f.height = kHeight;
  f.format = format;
  f.clear = glm::vec4(0.0f);
  return f;
}

glm::u8vec4 pixel(const Image& im, int x, int y) {
  return {im.u8[im.index(x, y, 0)], im.u8[im.index(x, y, 1)], im.u8[im.index(x, y, 2)],
          im.u8[im.index(x, y, 3)]};
}

std::string str(glm::u8vec4 c) {
  return std::to_string(c.x) + "," + std::to_string(c.y) + "," + std::to_string(c.z) + "," +
         std::to_string(c.w);
}

// Every pixel against expected(x, y) within `tolerance` per channel; reports the first few that differ.
template <class F>
void expectPixels(const Image& im, F expected, int tolerance = 0) {
  ASSERT_EQ(im.type, PixelType::U8);
  ASSERT_EQ(im.width, kWidth);
  ASSERT_EQ(im.height, kHeight);
  int wrong = 0;
  for (int y = 0; y < kHeight && wrong < 5; ++y)
    for (int x = 0; x < kWidth && wrong < 5; ++x) {
      const glm::u8vec4 want = expected(x, y), got = pixel(im, x, y);
      const glm::ivec4 d = glm::abs(glm::ivec4(got) - glm::ivec4(want));
      if (std::max({d.x, d.y, d.z, d.w}) > tolerance) {
        ++wrong;
        ADD_FAILURE() << "pixel (" << x << ", " << y << "): got " << str(got) << ", expected " << str(want);
      }
    }
}

TEST_P(TexCoord, EachSlotReadsTheUvSetItNames) {
  scene::Scene s;
  s.textures.push_back({"base", textureOf(4, baseTexel), scene::MipSource::None});
  s.textures.push_back({"detail", textureOf(2, detailTexel), scene::MipSource::None});
  s.meshes.push_back(quad(-1.0f, true)); // left: uv1 = (1 - u, 1 - v)
  s.meshes.push_back(quad(1.0f, false)); // right: no uv1
  s.cameras.push_back(orthoCamera());
  struct Case {
    int baseSet, detailSet;
  };
  for (const Case c : {Case{1, 0}, Case{0, 1}, Case{1, 1}}) {
    SCOPED_TRACE("base colour texCoord " + std::to_string(c.baseSet) + ", detail texCoord " +
                 std::to_string(c.detailSet));
    scene::Scene frameScene = s;
    scene::Material m;
    m.name = "two-sets";
    m.unlit = true;
    m.baseColor = glm::vec4(1.0f);
    auto& base = m.slot(scene::TextureSlotId::BaseColor);
    base.texture = 0;
    base.sampler = nearestClamp();
    base.texCoord = c.baseSet;
    auto& detail = m.slot(scene::TextureSlotId::Detail);
    detail.texture = 1;
    detail.sampler = nearestClamp();
    detail.texCoord = c.detailSet;
    frameScene.materials = {m};
    // The quad with uv1 first: the Vulkan backend then rebinds the uv1 stream to the second mesh's uv0.
    frameScene.objects = {{"left", 0, 0}, {"right", 1, 0}};
    const Image im = renderOk(frameScene, frame(gfx::ColorFormat::RGBA8_UNORM));
    expectPixels(im, [&](int x, int y) {
      const bool hasUv1 = x < kQuadPixels;
      const glm::vec2 uv = pixelUv(x, y), uv1 = hasUv1 ? turned(uv) : uv;
      const glm::u8vec4 b = baseTexel(texelAt(c.baseSet == 1 ? uv1 : uv, 4));
      const glm::u8vec4 d = detailTexel(texelAt(c.detailSet == 1 ? uv1 : uv, 2));
      glm::u8vec4 out(0, 0, 0, 255);
      for (int k = 0; k < 3; ++k) out[k] = d[k] == 255 ? uint8_t(2 * b[k]) : 0;
      return out;
    });
  }
}

// The glTF file: quads as above (left with TEXCOORD_1, right without), one unlit material whose
// baseColorTexture (a 4x4 PNG, so sRGB) reads texCoord 1 with NEAREST filters and CLAMP_TO_EDGE, and an
// orthographic camera (xmag 2, ymag 1) at z = 2.
fs::path texcoordGltf() {
  Image png = Image::makeU8(4, 4);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x)
      for (int k = 0; k < 4; ++k) png.u8[png.index(x, y, k)] = baseTexel({x, y})[k];
  const fs::path pngFile = gltftest::testDir() / "base.png";
  auto w = writeImage(pngFile, png);
  EXPECT_TRUE(w.ok()) << w.error().message;
  std::ifstream in(pngFile, std::ios::binary);
  const std::vector<uint8_t> pngBytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());

  gltftest::Bin bin;
  json views = json::array(), accessors = json::array();
  const auto add = [&](size_t offset, size_t bytes, int componentType, size_t count, const char* type) {
    views.push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", bytes}});
    accessors.push_back({{"bufferView", views.size() - 1},
                         {"componentType", componentType},
                         {"count", count},
                         {"type", type}});
    return int(accessors.size() - 1);
  };
  const int indices = add(bin.put<uint16_t>({0, 2, 1, 1, 2, 3}), 12, 5123, 6, "SCALAR");
  // uv0 of both quads; uv1 of the left one turned half a turn.
  const int uv0 = add(bin.put<float>({0, 0, 1, 0, 0, 1, 1, 1}), 32, 5126, 4, "VEC2");
  const int uv1 = add(bin.put<float>({1, 1, 0, 1, 1, 0, 0, 0}), 32, 5126, 4, "VEC2");
  json meshes = json::array();
  for (const float cx : {-1.0f, 1.0f}) {
    const size_t at = bin.put<float>({cx - 1, 1, 0, cx + 1, 1, 0, cx - 1, -1, 0, cx + 1, -1, 0});
    const int positions = add(at, 48, 5126, 4, "VEC3");
    accessors[size_t(positions)]["min"] = {cx - 1, -1, 0};
    accessors[size_t(positions)]["max"] = {cx + 1, 1, 0};
    json attributes = {{"POSITION", positions}, {"TEXCOORD_0", uv0}};
    if (cx < 0) attributes["TEXCOORD_1"] = uv1;
    meshes.push_back(
        {{"primitives", json::array({{{"attributes", attributes}, {"indices", indices}, {"material", 0}}})}});
  }
  json j = {
      {"asset", {{"version", "2.0"}}},
      {"extensionsUsed", {"KHR_materials_unlit"}},
      {"scene", 0},
      {"scenes", json::array({{{"nodes", {0, 1, 2}}}})},
      {"nodes", json::array({{{"mesh", 0}}, {{"mesh", 1}}, {{"camera", 0}, {"translation", {0, 0, 2}}}})},
      {"cameras",
       json::array({{{"type", "orthographic"},
                     {"orthographic", {{"xmag", 2}, {"ymag", 1}, {"znear", 0.1}, {"zfar", 10}}}}})},
      {"meshes", meshes},
      {"materials",
       json::array({{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}, {"texCoord", 1}}}}},
                     {"extensions", {{"KHR_materials_unlit", json::object()}}}}})},
      {"samplers",
       json::array({{{"magFilter", 9728}, {"minFilter", 9728}, {"wrapS", 33071}, {"wrapT", 33071}}})},
      {"images", json::array({{{"uri", "data:image/png;base64," + gltftest::base64(pngBytes)}}})},
      {"textures", json::array({{{"source", 0}, {"sampler", 0}}})},
      {"bufferViews", views},
      {"accessors", accessors},
      {"buffers", json::array({{{"byteLength", bin.bytes.size()}, {"uri", gltftest::dataUri(bin.bytes)}}})},
  };
  return gltftest::writeJson(j, "texcoord1.gltf");
}

TEST_P(TexCoord, GltfBaseColourTextureReadsTexcoord1) {
  const fs::path file = texcoordGltf();
  auto loaded = scene::loadScene(file);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  ASSERT_EQ(loaded->meshes.size(), 2u);
  ASSERT_EQ(loaded->meshes[0].uv1.size(), 4u) << "the importer should keep TEXCOORD_1";
  ASSERT_TRUE(loaded->meshes[1].uv1.empty());
  // The texture is sRGB and the target too: each texel's bytes come back, give or take 1 for the decoders'
  // approximations of the EOTF (reference/texture.h); any two texels differ by >= 30 in red or green.
  const Image im = renderOk(*loaded, frame(gfx::ColorFormat::RGBA8_SRGB));
  expectPixels(
      im,
      [&](int x, int y) {
        const glm::vec2 uv = pixelUv(x, y);
        return baseTexel(texelAt(x < kQuadPixels ? turned(uv) : uv, 4));
      },
      1);
}

RTR_ON_BOTH_BACKENDS(TexCoord);

} // namespace
} // namespace rtr::test
