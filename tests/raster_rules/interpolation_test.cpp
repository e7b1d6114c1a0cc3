// Varying interpolation (note §2.4.1; the reference follows llvmpipe's plane equations,
// engine/reference/interpolation.h): triangles whose vertices carry different colours and different clip
// w (perspective-correct interpolation), at target sizes nobody tuned (odd 333x187, prime 257x149), drawn
// by lavapipe and by the reference, must store the same bytes at every pixel, at 1 and 4 samples. A colour
// channel rounds to its byte as v * 255 to nearest, so any pixel whose interpolated value is within an
// ulp or two of a rounding boundary shows a difference in the interpolation arithmetic, and at 4 samples
// every edge pixel whose samples' bytes sum to 2 mod 4 checks the resolve's rounding (halves to even
// differed from lavapipe's float mean on ~1.5 % of these pixels); thousands of pixels make both certain.
// Tolerance: none.
#include "rules_support.h"

#include <random>
#include <string>

namespace rtr::rules {
namespace {

// 60 random triangles inside the view volume: vertices anywhere on the target (1/256 px grid not
// required), colours and w (0.5 .. 4) independent per vertex.
DrawRequest randomTriangles(uint32_t w, uint32_t h, uint32_t samples, uint32_t seed) {
  DrawRequest r = makeRequest(w, h, Blend::Off, samples);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> px(0.0, double(w)), py(0.0, double(h));
  std::uniform_real_distribution<float> unit(0.0f, 1.0f), wDist(0.5f, 4.0f);
  for (int t = 0; t < 60; ++t)
    for (int k = 0; k < 3; ++k) {
      const glm::vec4 colour(unit(rng), unit(rng), unit(rng), 1.0f);
      r.vertices.push_back({clipAt(r, px(rng), py(rng), unit(rng), wDist(rng)), colour});
    }
  return r;
}

TEST(InterpolationAgreement, SmoothColoursMatchLavapipeBitForBitAtUntunedSizes) {
  struct Size {
    uint32_t w, h;
  };
  for (const Size s : {Size{333, 187}, Size{257, 149}})
    for (uint32_t samples : {1u, 4u})
      for (uint32_t seed : {1u, 2u}) {
        SCOPED_TRACE(std::to_string(s.w) + "x" + std::to_string(s.h) + ", samples " +
                     std::to_string(samples) + ", seed " + std::to_string(seed));
        const DrawRequest r = randomTriangles(s.w, s.h, samples, seed);
        const Image vk = renderOn(Which::Vulkan, r), ref = renderOn(Which::Reference, r);
        ASSERT_FALSE(vk.empty());
        EXPECT_EQ(compareImages(vk, ref), "");
      }
}

} // namespace
} // namespace rtr::rules
