#pragma once
// Shared pieces of the rasterization-rules tests: the fixture parameterised over the two backends, draw
// requests in the suite's standard states, framebuffer -> clip-space helpers, and exact comparisons of a
// read-back image with an expectation (failure output names the first mismatching pixels).
#include "expect.h"
#include "harness.h"

#include <functional>
#include <gtest/gtest.h>
#include <ostream>
#include <string>

namespace rtr::rules {

enum class Which { Vulkan, Reference };
std::string backendName(Which w);
inline void PrintTo(Which w, std::ostream* os) {
  *os << backendName(w);
}

class RulesTest : public ::testing::TestWithParam<Which> {
protected:
  // Draws on the parameter's backend; a failed draw or any validation message is a test failure and
  // returns an empty image.
  Image render(const DrawRequest& request);
};

// Draws on the given backend with the same failure rules as RulesTest::render (used where the two
// backends are compared with each other).
Image renderOn(Which which, const DrawRequest& request);

// Names the gtest variants "vulkan" and "reference".
#define RTR_RULES_INSTANTIATE(Suite)                                                                         \
  INSTANTIATE_TEST_SUITE_P(Backends, Suite, ::testing::Values(Which::Vulkan, Which::Reference),              \
                           [](const ::testing::TestParamInfo<Which>& i) { return backendName(i.param); })

// Blend presets. Additive: every covering triangle adds its colour (the suite uses 1/255, so the stored
// byte counts coverage up to 255). Half: c = 0.5 * src + 0.5 * dst through the source alpha 0.5.
enum class Blend { Off, Additive, Half };

// An RGBA8_UNORM target of w x h, cleared to transparent black, triangle list, no culling, no depth.
DrawRequest makeRequest(uint32_t w, uint32_t h, Blend blend, uint32_t samples = 1);

// Clip-space position (w = 1, or scaled by `w`) of a framebuffer position in pixels; exact in float32 for
// power-of-two target sizes and positions on the 1/256 px grid.
glm::vec4 clipAt(const DrawRequest& r, double fx, double fy, float z = 0.5f, float w = 1.0f);

// Appends a triangle given in framebuffer pixels with one colour.
void addTriangle(DrawRequest& r, std::array<glm::dvec2, 3> fb, glm::vec4 color, float z = 0.5f);

inline constexpr float kOne = 1.0f / 255.0f; // one step of an 8-bit UNORM channel
inline const glm::vec4 kCount{kOne, kOne, kOne, kOne};

// Compares the image's channel `c` at every pixel with expected(x, y); all pixels must match exactly.
// Returns an empty string on success, else the count and the first mismatches "(x,y) expected E got A".
std::string compareChannel(const Image& im, int c, const std::function<int(uint32_t, uint32_t)>& expected);
// Compares all four channels of two images exactly; same reporting.
std::string compareImages(const Image& a, const Image& b);

// Number of samples of pixel (x, y) covered at least once.
int coveredSamples(const CoverageCounts& c, uint32_t x, uint32_t y);
// The resolved 8-bit value of a pixel whose k of 4 samples hold 255 and the rest 0: the mean of the
// stored values rounded to nearest, halves up (0, 64, 128, 191, 255).
int resolvedLevel(int k, int samples);

} // namespace rtr::rules
