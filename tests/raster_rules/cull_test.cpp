// Face culling (note §2.3.5 / Vulkan "Basic Polygon Rasterization"): the facing comes from the signed
// area in the y-down framebuffer, a = -1/2 sum(x_i y_(i+1) - x_(i+1) y_i); a > 0 is counter-clockwise,
// and frontFace says which of the two is front. Every cull mode with both front-face settings, on a list
// and on a strip (whose odd triangles are reordered so that all of them share one facing). Tolerance: none.
#include "rules_support.h"

namespace rtr::rules {
namespace {

class Cull : public RulesTest {};

TEST_P(Cull, EveryModeBothFrontFaces) {
  for (gfx::FrontFace front : {gfx::FrontFace::CounterClockwise, gfx::FrontFace::Clockwise})
    for (gfx::CullMode cull :
         {gfx::CullMode::None, gfx::CullMode::Front, gfx::CullMode::Back, gfx::CullMode::FrontAndBack}) {
      DrawRequest r = makeRequest(32, 32, Blend::Additive);
      r.desc.raster.cull = cull;
      r.desc.raster.front = front;
      // Left: on screen (y down) top-left -> bottom-left -> top-right, counter-clockwise (a > 0).
      addTriangle(r, {{{2, 2}, {2, 14}, {14, 2}}}, kCount);
      // Right: the same shape wound clockwise.
      addTriangle(r, {{{18, 2}, {30, 2}, {18, 14}}}, kCount);
      // Bottom: a strip of four triangles whose first triangle is counter-clockwise.
      DrawRequest s = r;
      s.vertices.clear();
      s.desc.inputAssembly.topology = gfx::PrimitiveTopology::TriangleStrip;
      for (int i = 0; i < 6; ++i)
        s.vertices.push_back({clipAt(s, 2.0 + 5.0 * i, 18.0 + 10.0 * (i % 2)), kCount});
      SCOPED_TRACE(std::string("cull ") + gfx::name(cull) + ", front " + gfx::name(front));

      const bool ccwIsFront = front == gfx::FrontFace::CounterClockwise;
      auto drawn = [&](bool ccw) {
        const bool isFront = ccw == ccwIsFront;
        return cull == gfx::CullMode::None || (cull == gfx::CullMode::Front && !isFront) ||
               (cull == gfx::CullMode::Back && isFront);
      };
      for (const DrawRequest* req : {&r, &s}) {
        auto want = expectedCoverage(*req);
        ASSERT_TRUE(want);
        const Image im = render(*req);
        ASSERT_FALSE(im.empty());
        EXPECT_EQ(compareChannel(im, 0, [&](uint32_t x, uint32_t y) { return int(want->at(x, y, 0)); }), "");
        if (req == &r) {
          EXPECT_EQ(im.u8[im.index(4, 4, 0)], drawn(true) ? 1 : 0) << "counter-clockwise triangle";
          EXPECT_EQ(im.u8[im.index(20, 4, 0)], drawn(false) ? 1 : 0) << "clockwise triangle";
        } else {
          // Strip vertices (2,18) (7,28) (12,18): on screen down to the bottom, then up to the right of
          // the start: counter-clockwise (a > 0). Triangle 1 is drawn as (v2, v1, v3), also
          // counter-clockwise.
          EXPECT_EQ(im.u8[im.index(7, 20, 0)], drawn(true) ? 1 : 0) << "strip triangle 0";
          EXPECT_EQ(im.u8[im.index(12, 26, 0)], drawn(true) ? 1 : 0) << "strip triangle 1 (reordered)";
        }
      }
    }
}

RTR_RULES_INSTANTIATE(Cull);

} // namespace
} // namespace rtr::rules
