// Properties of each backend's output that must hold whatever the goldens say: determinism, the sRGB
// encode of the target (note §5.8), float targets holding linear radiance, the clear colour, and MSAA
// resolving edges to intermediate values while leaving interiors untouched. Every test runs on Vulkan and
// on the CPU reference backend (RenderProperties.<Test>/vulkan, /cpu); the scenes use only the built-in
// effects, which both backends implement. On the CPU, determinism also covers its worker threads (tiles
// are shaded concurrently; the result must not depend on which thread finishes first).
#include "core/image_io.h"
#include "render_fixture.h"
#include "scene/meshes.h"

#include <cmath>
#include <fstream>
#include <glm/gtc/matrix_transform.hpp>
#include <iterator>

namespace rtr::test {
namespace {

float srgbDecode(float s) {
  return s <= 0.04045f ? s / 12.92f : std::pow((s + 0.055f) / 1.055f, 2.4f);
}
float srgbEncode(float l) {
  return l <= 0.0031308f ? l * 12.92f : 1.055f * std::pow(l, 1.0f / 2.4f) - 0.055f;
}

class RenderProperties : public BackendRenderTest {};
RTR_ON_BOTH_BACKENDS(RenderProperties);

std::string fileBytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST_P(RenderProperties, SameSceneTwiceGivesByteIdenticalPngs) {
  scene::Scene s = loadAsset("scenes/default.json");
  Image a = renderOk(s, smallFrame());
  Image b = renderOk(s, smallFrame());
  ASSERT_EQ(a.u8, b.u8);
  const auto dir = testOutputDir() / ("determinism-" + backendName(GetParam()));
  std::filesystem::create_directories(dir);
  ASSERT_TRUE(writeImage(dir / "determinism-a.png", a).ok());
  ASSERT_TRUE(writeImage(dir / "determinism-b.png", b).ok());
  EXPECT_EQ(fileBytes(dir / "determinism-a.png"), fileBytes(dir / "determinism-b.png"));
}

// An sRGB target stores encode(L); a UNORM target stores L. Decoding the first must give the second within
// the two roundings (0.5/255 each, the sRGB one stretched by the decode's slope <= 2.3): 2/255.
TEST_P(RenderProperties, SrgbTargetStoresTheEncodedLinearValue) {
  scene::Scene s = loadAsset("scenes/default.json");
  render::FrameOptions f = smallFrame();
  Image srgb = renderOk(s, f);
  f.format = gfx::ColorFormat::RGBA8_UNORM;
  Image unorm = renderOk(s, f);
  ASSERT_EQ(srgb.u8.size(), unorm.u8.size());
  long over = 0, differ = 0;
  for (size_t i = 0; i < srgb.u8.size(); ++i) {
    if (i % 4 == 3) continue; // alpha is linear in both
    const float decoded = srgbDecode(srgb.u8[i] / 255.0f);
    over += std::abs(decoded - unorm.u8[i] / 255.0f) > 2.0f / 255.0f;
    differ += srgb.u8[i] != unorm.u8[i];
  }
  EXPECT_LE(double(over) / (srgb.u8.size() * 3 / 4), 0.001);
  EXPECT_GT(differ, long(srgb.u8.size() / 8)) << "an sRGB target must not store the same bytes as UNORM";
}

// A float target holds linear radiance (no encode): equal to the UNORM bytes within their rounding.
TEST_P(RenderProperties, FloatTargetHoldsLinearRadiance) {
  scene::Scene s = loadAsset("scenes/default.json");
  render::FrameOptions f = smallFrame();
  f.format = gfx::ColorFormat::RGBA8_UNORM;
  Image unorm = renderOk(s, f);
  f.format = gfx::ColorFormat::RGBA16_SFLOAT;
  Image linear = renderOk(s, f);
  ASSERT_EQ(linear.type, PixelType::F32);
  long over = 0;
  for (size_t i = 0; i < linear.f32.size(); ++i)
    over += std::abs(std::min(linear.f32[i], 1.0f) - unorm.u8[i] / 255.0f) > 1.0f / 255.0f;
  EXPECT_LE(double(over) / linear.f32.size(), 0.001);
}

TEST_P(RenderProperties, ClearColourIsLinearAndEncodedOnStore) {
  render::FrameOptions f = smallFrame();
  f.clear = glm::vec4(0.2f, 0.4f, 0.6f, 1.0f);
  Image image = renderOk(cubeScene(), f);
  for (int c = 0; c < 3; ++c) {
    const float expected = srgbEncode((*f.clear)[c]) * 255.0f;
    EXPECT_NEAR(image.u8[image.index(0, 0, c)], expected, 1.0) << "channel " << c;
  }
  EXPECT_EQ(image.u8[image.index(0, 0, 3)], 255);
}

// 4x MSAA: pixels well inside the cube or the background are unchanged; along the silhouette some pixels
// take values between object and background (coverage-weighted resolve, note §5.6.2).
TEST_P(RenderProperties, Msaa4ResolvesEdgesOnly) {
  Image one = renderOk(cubeScene(), smallFrame(1));
  Image four = renderOk(cubeScene(), smallFrame(4));
  long changed = 0, interiorChanged = 0;
  for (int y = 1; y < one.height - 1; ++y)
    for (int x = 1; x < one.width - 1; ++x) {
      bool diff = false, flat = true;
      for (int c = 0; c < 3; ++c) {
        diff |= one.u8[one.index(x, y, c)] != four.u8[four.index(x, y, c)];
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx)
            flat &= one.u8[one.index(x + dx, y + dy, c)] == one.u8[one.index(x, y, c)];
      }
      changed += diff;
      interiorChanged += diff && flat;
    }
  EXPECT_GT(changed, 50) << "a 4x resolve must soften the silhouette";
  EXPECT_LT(double(interiorChanged) / (one.width * one.height), 0.001);
}

} // namespace
} // namespace rtr::test
