// Texturing on both backends against expectations worked out here from the Vulkan specification's
// formulas, not from either backend (issue 5, "exact expectations"):
// - mip level selection: a texture whose every level is one distinct colour, on squares facing a
//   perspective camera at distances where the spec's λ = log2(texels per pixel) is k + 1/4 or k + 3/4; with
//   mipmap mode nearest (d = ceil(λ + 1/2) - 1) each square must show exactly level k or k + 1;
// - address modes: a 16x16 texture of distinct texels through a texture matrix taking uv to [-1, 2], nearest
//   filtering, orthographic, one texel per 4/3 pixel: every pixel must show the texel the spec's wrapping
//   operation picks, byte for byte (pixel centres are >= 1/8 texel from any texel edge, so rounding cannot
//   move a fetch);
// - sRGB decode: an R8G8B8A8_SRGB texel of 188 drawn unlit to a UNORM target stores round(255 · EOTF(188)).
// Unlit materials, so the stored value is the texel (no shading); UNORM textures and targets where the
// bytes must survive exactly.
#include "render_fixture.h"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace rtr::test {
namespace {

class TextureExact : public BackendRenderTest {};

// A square in the XY plane, x, y in [-s, s], facing +Z; uv (0, 0) at the top left (-s, s).
scene::Mesh square(float s) {
  scene::Mesh m;
  m.name = "square";
  const glm::vec2 corners[4] = {{-1, 1}, {1, 1}, {-1, -1}, {1, -1}};
  for (const glm::vec2 c : corners) {
    gfx::Vertex v;
    v.position = glm::vec3(s * c, 0.0f);
    v.normal = {0, 0, 1};
    v.uv0 = {0.5f * (c.x + 1.0f), 0.5f * (1.0f - c.y)};
    m.vertices.push_back(v);
  }
  m.indices = {0, 2, 1, 1, 2, 3};
  m.boundsMin = {-s, -s, 0};
  m.boundsMax = {s, s, 0};
  return m;
}

TextureImage solidLevels(int size, const std::vector<glm::u8vec4>& colours) {
  TextureImage t;
  t.width = t.height = size;
  t.format = TexelFormat::RGBA8_UNORM;
  for (int l = 0; l < mipLevelCount(size, size); ++l) {
    MipLevel level{mipSize(size, l), mipSize(size, l), {}};
    for (int i = 0; i < level.width * level.height; ++i)
      for (int c = 0; c < 4; ++c) level.bytes.push_back(colours[size_t(l)][c]);
    t.levels.push_back(std::move(level));
  }
  return t;
}

scene::Material unlitTextured(int texture, const gfx::SamplerDesc& sampler) {
  scene::Material m;
  m.name = "textured";
  m.unlit = true;
  m.baseColor = glm::vec4(1.0f);
  m.slot(scene::TextureSlotId::BaseColor).texture = texture;
  m.slot(scene::TextureSlotId::BaseColor).sampler = sampler;
  return m;
}

render::FrameOptions unormFrame(int w, int h) {
  render::FrameOptions f;
  f.width = w;
  f.height = h;
  f.format = gfx::ColorFormat::RGBA8_UNORM;
  f.clear = glm::vec4(0.0f);
  return f;
}

glm::u8vec4 pixel(const Image& im, int x, int y) {
  return {im.u8[im.index(x, y, 0)], im.u8[im.index(x, y, 1)], im.u8[im.index(x, y, 2)],
          im.u8[im.index(x, y, 3)]};
}

TEST_P(TextureExact, MipLevelIsTheOneLambdaSelects) {
  const int size = 256; // levels 0..8
  const std::vector<glm::u8vec4> colours = {{255, 0, 0, 255},   {0, 255, 0, 255},   {0, 0, 255, 255},
                                            {255, 255, 0, 255}, {0, 255, 255, 255}, {255, 0, 255, 255},
                                            {128, 0, 0, 255},   {0, 128, 0, 255},   {0, 0, 128, 255}};
  scene::Scene s;
  s.textures.push_back({"levels", solidLevels(size, colours), scene::MipSource::Image});
  gfx::SamplerDesc sampler;
  sampler.magFilter = sampler.minFilter = gfx::Filter::Nearest;
  sampler.mipmapMode = gfx::MipmapMode::Nearest;
  s.materials.push_back(unlitTextured(0, sampler));
  const float half = 0.5f; // squares of side 1
  s.meshes.push_back(square(half));
  // Camera at the origin looking down -Z, vertical fov 60°, 512x512: a square of side 1 at distance z
  // covers H / (2 z tan 30°) pixels, so texels per pixel rho = 256 · 2 z tan 30° / 512 = z tan 30°.
  const int width = 512, height = 512;
  scene::Camera cam;
  cam.yfov = glm::radians(60.0f);
  cam.znear = 0.05f;
  cam.zfar = 200.0f;
  s.cameras.push_back(cam);
  const float tan30 = std::tan(glm::radians(30.0f));
  struct Case {
    float lambda;
    int level;
  };
  // mipmap nearest: d = ceil(λ + 0.5) - 1 -> λ = k + 1/4 gives k, λ = k + 3/4 gives k + 1.
  const Case cases[] = {{0.25f, 0}, {1.25f, 1}, {1.75f, 2}, {2.25f, 2}, {3.75f, 4}};
  // Each square spans 1 / 2^λ in NDC (256 texels at 2^λ texels per pixel of 512); these centres keep them
  // apart on screen.
  const glm::vec2 ndc[] = {{-0.5f, 0.5f}, {0.5f, 0.5f}, {-0.5f, -0.5f}, {0.5f, -0.5f}, {0.0f, 0.0f}};
  static_assert(std::size(ndc) == std::size(cases));
  std::vector<glm::vec2> centres;
  for (size_t i = 0; i < std::size(cases); ++i) {
    const float z = std::exp2(cases[i].lambda) / tan30;
    scene::Object o;
    o.name = "square" + std::to_string(i);
    o.mesh = 0;
    o.material = 0;
    o.transforms = {glm::translate(glm::mat4(1.0f), glm::vec3(ndc[i] * z * tan30, -z))};
    s.objects.push_back(o);
    centres.push_back({(ndc[i].x + 1.0f) * 0.5f * float(width), (1.0f - ndc[i].y) * 0.5f * float(height)});
  }
  const Image im = renderOk(s, unormFrame(width, height));
  for (size_t i = 0; i < std::size(cases); ++i) {
    const glm::u8vec4 expected = colours[size_t(cases[i].level)];
    const glm::u8vec4 got = pixel(im, int(centres[i].x), int(centres[i].y));
    EXPECT_EQ(got, expected) << "square " << i << " at lambda " << cases[i].lambda << " should show level "
                             << cases[i].level;
  }
}

// The spec's wrapping operation on an integer texel coordinate (Vulkan 1.3, "Wrapping Operation").
int wrap(gfx::AddressMode mode, int i, int size) {
  const auto mirror = [](int a) { return a >= 0 ? a : -(1 + a); };
  switch (mode) {
  case gfx::AddressMode::Repeat:
    return ((i % size) + size) % size;
  case gfx::AddressMode::MirroredRepeat: {
    const int t = ((i % (2 * size)) + 2 * size) % (2 * size) - size;
    return (size - 1) - mirror(t);
  }
  case gfx::AddressMode::ClampToEdge:
    return std::clamp(i, 0, size - 1);
  case gfx::AddressMode::ClampToBorder:
    return i < 0 || i >= size ? -1 : i;
  case gfx::AddressMode::MirrorClampToEdge:
    return std::clamp(mirror(i), 0, size - 1);
  default:
    return -1;
  }
}

TEST_P(TextureExact, AddressModesFetchTheTexelsTheSpecWraps) {
  const int size = 16, pixels = 64;
  TextureImage t;
  t.width = t.height = size;
  t.format = TexelFormat::RGBA8_UNORM;
  MipLevel level{size, size, {}};
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x)
      for (const int c : {16 * x + 8, 16 * y + 8, 255 - 8 * (x + y), 255}) level.bytes.push_back(uint8_t(c));
  t.levels.push_back(std::move(level));
  const glm::u8vec4 border(0, 0, 0, 255); // FloatOpaqueBlack
  for (int m = 0; m < int(gfx::AddressMode::Count); ++m) {
    const auto mode = gfx::AddressMode(m);
    SCOPED_TRACE(gfx::EnumNames<gfx::AddressMode>::values[m]);
    scene::Scene s;
    s.textures.push_back({"grid", t, scene::MipSource::None});
    gfx::SamplerDesc sampler;
    sampler.magFilter = sampler.minFilter = gfx::Filter::Nearest;
    sampler.addressU = sampler.addressV = mode;
    sampler.borderColor = gfx::BorderColor::FloatOpaqueBlack;
    scene::Material mat = unlitTextured(0, sampler);
    // The corresponder's texture matrix: uv' = 3 uv - 1, so the square shows uv' in [-1, 2].
    mat.slot(scene::TextureSlotId::BaseColor).transform = glm::mat3(3, 0, 0, 0, 3, 0, -1, -1, 1);
    s.materials.push_back(mat);
    s.meshes.push_back(square(1.0f));
    s.objects.push_back({"square", 0, 0});
    scene::Camera cam;
    cam.projection = scene::ProjectionType::Orthographic;
    cam.cameraToWorld = glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, 2));
    s.cameras.push_back(cam);
    const Image im = renderOk(s, unormFrame(pixels, pixels));
    int wrong = 0;
    for (int y = 0; y < pixels && wrong < 5; ++y)
      for (int x = 0; x < pixels && wrong < 5; ++x) {
        // Pixel centre -> uv = (x + 1/2) / 64 -> texel coordinate 16 (3 uv - 1) = 0.75 (x + 1/2) - 16.
        const int i = int(std::floor(0.75 * (x + 0.5) - 16.0)), j = int(std::floor(0.75 * (y + 0.5) - 16.0));
        const int wi = wrap(mode, i, size), wj = wrap(mode, j, size);
        const glm::u8vec4 expected =
            wi < 0 || wj < 0 ? border : glm::u8vec4(16 * wi + 8, 16 * wj + 8, 255 - 8 * (wi + wj), 255);
        const glm::u8vec4 got = pixel(im, x, y);
        if (got != expected) {
          ++wrong;
          ADD_FAILURE() << "pixel (" << x << ", " << y << ") texel (" << i << ", " << j << ") -> (" << wi
                        << ", " << wj << "): got " << glm::ivec4(got).x << "," << int(got.y) << ","
                        << int(got.z) << " expected " << int(expected.x) << "," << int(expected.y) << ","
                        << int(expected.z);
        }
      }
  }
}

TEST_P(TextureExact, SrgbTexelDecodesToTheSpecValue) {
  scene::Scene s;
  TextureImage t;
  t.width = t.height = 1;
  t.format = TexelFormat::RGBA8_SRGB;
  t.levels.push_back({1, 1, {188, 64, 250, 255}});
  s.textures.push_back({"one", t, scene::MipSource::None});
  s.materials.push_back(unlitTextured(0, gfx::SamplerDesc{}));
  s.meshes.push_back(square(0.5f)); // the middle of the target; the clear colour around it
  s.objects.push_back({"square", 0, 0});
  scene::Camera cam;
  cam.projection = scene::ProjectionType::Orthographic;
  cam.cameraToWorld = glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, 2));
  s.cameras.push_back(cam);
  const auto eotf = [](double c) {
    c /= 255.0;
    return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
  };
  const int bytes[3] = {188, 64, 250};
  // A half-float target keeps the decoded value (11 significant bits): it must be the spec's EOTF within
  // 0.002. The decoders differ from the exact curve by at most 0.0012 (lavapipe's cubic fit,
  // reference/texture.h), half rounding adds at most 0.0005.
  render::FrameOptions f = unormFrame(8, 8);
  f.format = gfx::ColorFormat::RGBA16_SFLOAT;
  const Image linear = renderOk(s, f);
  ASSERT_EQ(linear.type, PixelType::F32);
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(linear.channel(4, 4, c), eotf(bytes[c]), 0.002) << "sRGB byte " << bytes[c];
  // An sRGB target re-encodes: the texel's bytes come back.
  f.format = gfx::ColorFormat::RGBA8_SRGB;
  const Image encoded = renderOk(s, f);
  for (int c = 0; c < 3; ++c) EXPECT_EQ(int(pixel(encoded, 4, 4)[c]), bytes[c]) << "channel " << c;
  // A UNORM target stores the linear value: round(255 · EOTF) = 128, 13, 244, give or take the decoder's
  // 0.3/255.
  const Image unorm = renderOk(s, unormFrame(8, 8));
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(int(pixel(unorm, 4, 4)[c]), 255 * eotf(bytes[c]), 0.5 + 0.31) << "channel " << c;
}

RTR_ON_BOTH_BACKENDS(TextureExact);

} // namespace
} // namespace rtr::test
