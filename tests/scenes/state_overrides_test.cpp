// The viewer's pipeline toggles (FrameOptions::overrides) on both backends, checked by properties of the
// picture that follow from the state alone: lines cover a fraction of what filled triangles cover, culling
// front faces of a closed cube keeps its silhouette but shows the inside, additive blending over a grey
// clear only brightens. Also the renderer's GPU timestamps and rendering on a shared (caller's) device.
#include "render_fixture.h"
#include "scene/meshes.h"
#include "vk/context.h"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace rtr::test {
namespace {

render::FrameOptions greyFrame() {
  render::FrameOptions f = smallFrame();
  f.clear = glm::vec4(0.2f, 0.2f, 0.2f, 1.0f);
  return f;
}

bool samePixel(const Image& a, const Image& b, size_t p) {
  for (int c = 0; c < 3; ++c)
    if (a.u8[4 * p + c] != b.u8[4 * p + c]) return false;
  return true;
}

// Pixels whose colour differs from the clear colour's (taken from the corner, which the cube never covers).
size_t covered(const Image& im) {
  size_t n = 0;
  for (size_t p = 0; p < size_t(im.width) * im.height; ++p)
    for (int c = 0; c < 3; ++c)
      if (im.u8[4 * p + c] != im.u8[c]) {
        ++n;
        break;
      }
  return n;
}

class StateOverrides : public BackendRenderTest {};
RTR_ON_BOTH_BACKENDS(StateOverrides);

TEST_P(StateOverrides, LinePolygonModeCoversAFractionOfTheFilledCube) {
  const scene::Scene s = cubeScene();
  render::FrameOptions f = greyFrame();
  const size_t fill = covered(renderOk(s, f));
  f.overrides.polygon = gfx::PolygonMode::Line;
  const size_t line = covered(renderOk(s, f));
  EXPECT_GT(fill, 3000u) << "the cube covers about 8 % of 320x180";
  EXPECT_GT(line, 100u) << "edges must be drawn";
  EXPECT_LT(double(line), 0.35 * double(fill)) << "one-pixel edges of 6 quads cannot cover a third of them";
}

TEST_P(StateOverrides, CullingFrontFacesKeepsTheSilhouetteButShowsTheInside) {
  const scene::Scene s = cubeScene();
  render::FrameOptions f = greyFrame();
  const Image back = renderOk(s, f);
  f.overrides.cull = gfx::CullMode::Front;
  const Image front = renderOk(s, f);
  const size_t a = covered(back), b = covered(front);
  EXPECT_NEAR(double(b), double(a), 0.02 * double(a)) << "a convex closed mesh has the same outline";
  size_t differ = 0;
  for (size_t p = 0; p < size_t(back.width) * back.height; ++p) differ += !samePixel(back, front, p);
  EXPECT_GT(double(differ), 0.5 * double(a)) << "inside faces face away from the light and the eye";
}

TEST_P(StateOverrides, AdditiveBlendOverGreyOnlyBrightens) {
  const scene::Scene s = cubeScene();
  render::FrameOptions f = greyFrame();
  const Image opaque = renderOk(s, f);
  f.overrides.blend = render::BlendPreset::Additive;
  const Image added = renderOk(s, f);
  size_t darker = 0, brighter = 0;
  for (size_t i = 0; i < opaque.u8.size(); i += 4)
    for (int c = 0; c < 3; ++c) {
      darker += added.u8[i + c] + 1 < opaque.u8[i + c];
      brighter += added.u8[i + c] > opaque.u8[i + c] + 1;
    }
  EXPECT_EQ(darker, 0u) << "c_o = a_s c_s + c_d can only add to the opaque colour";
  EXPECT_GT(brighter, 3000u) << "the grey clear (0.2 linear) is added under every covered pixel";
}

TEST_P(StateOverrides, NoDepthTestLetsHiddenFacesWin) {
  // Without the depth test and culling, the last face drawn wins wherever faces overlap, so the picture
  // changes; with the test on it equals the culled render (nearest faces win either way).
  const scene::Scene s = cubeScene();
  render::FrameOptions f = greyFrame();
  f.overrides.cull = gfx::CullMode::None;
  const Image tested = renderOk(s, f);
  f.overrides.depthTest = false;
  const Image untested = renderOk(s, f);
  size_t differ = 0;
  for (size_t p = 0; p < size_t(tested.width) * tested.height; ++p) differ += !samePixel(tested, untested, p);
  EXPECT_GT(differ, 500u);
}

TEST_P(StateOverrides, GpuTimeIsMeasuredOnVulkanOnly) {
  const scene::Scene s = cubeScene(); // a recorded frame reads the scene until it is destroyed
  auto frame = renderer().record(s, greyFrame());
  ASSERT_TRUE(frame) << frame.error().message;
  EXPECT_FALSE((*frame)->gpuMilliseconds()) << "no time before the first submit";
  ASSERT_TRUE((*frame)->submit());
  const auto ms = (*frame)->gpuMilliseconds();
  if (GetParam() == render::Backend::Cpu) {
    EXPECT_FALSE(ms);
    return;
  }
  ASSERT_TRUE(ms) << "lavapipe's queue has timestamps";
  EXPECT_GT(*ms, 0.0);
  EXPECT_LT(*ms, 60000.0);
}

TEST(SharedContext, RendererOnTheCallersDeviceGivesTheSamePixels) {
  auto ctx = vk::Context::create({"", true, {}, {}});
  ASSERT_TRUE(ctx) << ctx.error().message;
  render::RendererOptions shared;
  shared.context = ctx->get();
  auto a = render::Renderer::create(shared);
  ASSERT_TRUE(a) << a.error().message;
  auto b = render::Renderer::create({}); // its own device
  ASSERT_TRUE(b) << b.error().message;
  const scene::Scene s = cubeScene();
  auto ia = (*a)->render(s, greyFrame());
  auto ib = (*b)->render(s, greyFrame());
  ASSERT_TRUE(ia && ib);
  EXPECT_EQ(ia->u8, ib->u8);
  EXPECT_TRUE((*a)->validationMessages().empty());
  EXPECT_TRUE((*ctx)->messages().empty());
}

} // namespace
} // namespace rtr::test
