// Varying interpolation (note §2.4.1; the reference follows llvmpipe's plane equations,
// engine/reference/interpolation.h): triangles whose vertices carry different colours and different clip
// w (perspective-correct interpolation), at target sizes nobody tuned (odd 333x187, prime 257x149), drawn
// by lavapipe and by the reference, must store the same bytes at every pixel at 1 sample. A colour channel
// rounds to its byte as v * 255 to nearest, so any pixel whose interpolated value is within an ulp or two
// of a rounding boundary shows a difference in the interpolation arithmetic; thousands of pixels make
// that certain.
// Tolerance: none at 1 sample. At 4 samples lavapipe's resolved bytes are not followed bit for bit yet
// (about 1.5 % of these pixels read one level higher on lavapipe, interior pixels included, though
// constant colours and the centre offset agree): there every byte must be within 1/255.
#include "rules_support.h"

#include <algorithm>
#include <cstdlib>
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
        ASSERT_EQ(vk.u8.size(), ref.u8.size());
        if (samples == 1) {
          EXPECT_EQ(compareImages(vk, ref), "");
          continue;
        }
        int worst = 0;
        for (size_t i = 0; i < vk.u8.size(); ++i)
          worst = std::max(worst, std::abs(int(vk.u8[i]) - int(ref.u8[i])));
        EXPECT_LE(worst, 1) << "largest byte difference at 4 samples";
      }
}

} // namespace
} // namespace rtr::rules
