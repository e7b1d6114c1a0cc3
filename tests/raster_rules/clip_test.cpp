// Clipping (note §2.3.4; Vulkan "Primitive Clipping"): triangles with vertices far outside the viewport,
// crossing the near or far plane, and passing behind the eye (w < 0). What must be drawn is the part of
// the triangle with -w <= x, y <= w and 0 <= z <= w; lavapipe and the reference clip in float32 and snap
// the new vertices, so pixel centres very close to a clipped edge may go either way.
// Checks: (1) against expect.h's geometricCoverage in double, every pixel whose centre is at least 1/32 px
// from the region's boundary must match exactly (pixels nearer may be 0 or 1; they are counted and must
// stay few, <= 24 by default: a boundary of length L px has about L/16 centres that near, and these are
// < 400 px long; exceptions in clipCases()); (2) the two backends must agree exactly on every pixel and
// sample (ClipAgreement, the same cases at 1 and 4 samples).
#include "rules_support.h"

namespace rtr::rules {
namespace {

// A Vulkan-style perspective projection (y down in clip space, depth [0, 1]) with a 90 degree field of
// view, near 1 and far 100, applied to a right-handed view-space point (camera looking down -z).
glm::vec4 project(double x, double y, double z) {
  const double n = 1.0, f = 100.0;
  return glm::vec4(float(x), float(-y), float(f / (n - f) * z + n * f / (n - f)), float(-z));
}

struct ClipCase {
  const char* name;
  std::array<glm::vec4, 3> clip;
  bool drawsSomething;
  // How near (px) a centre may be to the region's boundary and still be checked, and how many such
  // unchecked centres are acceptable.
  double margin = 1.0 / 32.0;
  size_t maxNearEdge = 24;
};

// Float32 clipping of coordinates of size 1e6 lands the new vertices up to a few ulp(1e6) = 1/16 clip
// units off their plane, i.e. 2 px and more in a 64 px target (lavapipe interpolates clip positions in
// float32, draw_pipe_clip.c, and has no guard band): that case is checked 4 px away from its edges.
std::vector<ClipCase> clipCases() {
  return {
      {"huge-100", {{{-100, -100, 0.5f, 1}, {300, -100, 0.5f, 1}, {-100, 300, 0.5f, 1}}}, true},
      {"huge-1e4", {{{-1e4f, -1e4f, 0.5f, 1}, {3e4f, -1e4f, 0.5f, 1}, {-1e4f, 3e4f, 0.5f, 1}}}, true},
      {"huge-1e6",
       {{{-1e6f, -1e6f, 0.5f, 1}, {3e6f, -1e6f, 0.5f, 1}, {-1e6f, 3e6f, 0.5f, 1}}},
       true,
       4.0,
       64 * 16},
      {"one-vertex-far", {{{-0.8f, -0.6f, 0.5f, 1}, {0.7f, -0.9f, 0.5f, 1}, {40, 90, 0.5f, 1}}}, true},
      {"two-vertices-far", {{{-50, 0.1f, 0.5f, 1}, {60, -0.3f, 0.5f, 1}, {0.2f, 0.9f, 0.5f, 1}}}, true},
      {"crosses-near", {{project(-2, -1, -0.5), project(2, -1, -5), project(0, 2, -3)}}, true},
      {"crosses-far", {{project(-60, -30, -50), project(60, -40, -150), project(0, 70, -120)}}, true},
      // Its right edge runs exactly through a diagonal of pixel centres (x - y = 31 in pixels): many ties
      // on an edge whose vertex was made by clipping, which the geometric check leaves to ClipAgreement.
      {"one-behind-eye", {{project(-3, 1, 2), project(3, 1, -4), project(0, -2, -6)}}, true, 1.0 / 32.0, 64},
      {"one-behind-eye-skewed", {{project(-3, 1.1, 2), project(3.2, 0.9, -4), project(0.1, -2, -6)}}, true},
      {"two-behind-eye", {{project(-3, 1, 2), project(3, 1, 1), project(0, -2, -6)}}, true},
      {"all-behind-eye", {{project(-3, 1, 2), project(3, 1, 1), project(0, -2, 6)}}, false},
      {"through-the-eye", {{project(-3, 0, 2), project(3, 0, -4), project(0, 0, -6)}}, false},
  };
}

DrawRequest requestFor(const ClipCase& c, uint32_t samples) {
  DrawRequest r = makeRequest(64, 64, Blend::Additive, samples);
  for (const auto& v : c.clip) r.vertices.push_back({v, kCount});
  return r;
}

class Clip : public RulesTest {};

TEST_P(Clip, CoverageAwayFromEdgesMatchesGeometry) {
  for (const ClipCase& c : clipCases()) {
    SCOPED_TRACE(c.name);
    const DrawRequest r = requestFor(c, 1);
    const Image im = render(r);
    ASSERT_FALSE(im.empty());
    size_t nearEdge = 0, lit = 0;
    EXPECT_EQ(compareChannel(im, 0,
                             [&](uint32_t x, uint32_t y) {
                               const int g =
                                   geometricCoverage(c.clip, r.width, r.height, x + 0.5, y + 0.5, c.margin);
                               lit += im.u8[im.index(int(x), int(y), 0)] > 0;
                               if (g >= 0) return g;
                               ++nearEdge;
                               const int got = im.u8[im.index(int(x), int(y), 0)];
                               return got <= 1 ? got : 1; // either side of the edge, never twice
                             }),
              "");
    EXPECT_LE(nearEdge, c.maxNearEdge) << "too many centres near of an edge for the check to mean much";
    if (c.drawsSomething)
      EXPECT_GT(lit, 0u);
    else
      EXPECT_EQ(lit, 0u);
  }
}

TEST_P(Clip, HugeTriangleCoversEveryPixelOnce) {
  for (const ClipCase& c : clipCases()) {
    if (c.margin > 1.0 || std::string(c.name).rfind("huge", 0) != 0) continue; // see clipCases()
    SCOPED_TRACE(c.name);
    const Image im = render(requestFor(c, 1));
    EXPECT_EQ(compareChannel(im, 0, [](uint32_t, uint32_t) { return 1; }), "");
  }
}

RTR_RULES_INSTANTIATE(Clip);

// Not parameterised: lavapipe checks the reference and the reference checks lavapipe, pixel for pixel.
TEST(ClipAgreement, BackendsMatchExactly) {
  for (uint32_t samples : {1u, 4u})
    for (const ClipCase& c : clipCases()) {
      SCOPED_TRACE(std::string(c.name) + ", samples " + std::to_string(samples));
      DrawRequest r = requestFor(c, samples);
      if (samples == 4) r.vertices[0].color = r.vertices[1].color = r.vertices[2].color = glm::vec4(1.0f);
      const Image vk = renderOn(Which::Vulkan, r), ref = renderOn(Which::Reference, r);
      EXPECT_EQ(compareImages(vk, ref), "");
    }
}

} // namespace
} // namespace rtr::rules
