#pragma once
// Golden-image checks for image tests, built on compareImages (the same code as `rtr diff`).
//   EXPECT_TRUE(rtr::test::matchesGolden(image, "scenes/triangle", {}, "lavapipe 22.3.6"));
// The golden is sourceDir()/tests/golden/<name>.png. The actual image is compared as a PNG would store
// it (F32 images sRGB-encoded to 8 bits, see core/image_convert.h), so recording and checking agree.
//   RTR_UPDATE_GOLDEN=1  write the golden (and <name>.json holding `provenance`, if given) and pass.
//   golden missing       fail, and write testOutputDir()/<name>.actual.png to look at.
//   mismatch             fail with formatDiffStats, and write <name>.actual.png and <name>.diff.png.
//   pass                 write nothing (stale .actual/.diff files from an earlier failure are removed).
// Every comparison (pass or fail, and a missing golden) is recorded for the report (support/report.h).
// A recorded golden must be looked at by a person before it is committed; pair it with looksBlank()
// (support/image_checks.h) so that a black or flat image is never recorded unseen.
#include "core/image.h"

#include <gtest/gtest.h>
#include <string>

namespace rtr::test {

struct GoldenRule {
  double threshold = 2.0 / 255; // a pixel is "over" when any channel differs by more than this
  double maxShareOver = 0.001;  // pass when at most this share of pixels is over
};

::testing::AssertionResult matchesGolden(const rtr::Image& actual, const std::string& name,
                                         const GoldenRule& rule = {}, const std::string& provenance = "");

// Compares two images in memory (e.g. the Vulkan and the CPU backend's frames of one scene) with
// compareImages on stored values, as they are (no 8-bit conversion), records the comparison for the
// report and fails with formatDiffStats. Sizes must match. Writes no full-size files.
::testing::AssertionResult imagesMatch(const rtr::Image& expected, const rtr::Image& actual,
                                       const std::string& label, const GoldenRule& rule = {});

// The CPU-vs-Vulkan rule for the demo scene `scene` (assets/scenes/<scene>.json) at `samples`, shared by
// the cross-backend suite and the scene goldens' CPU check (issues 3 and 5):
// - 4 samples: at most 0.1 % of pixels over 8/255;
// - 1 sample: <= 2/255 on >= 99.9 % of pixels, except scenes with trilinear or anisotropic minification,
//   or with edges drawn from a filtered alpha or distance field (their coverage ramps amplify the
//   backends' 8-bit filter rounding): <= 4/255 on >= 99.5 %.
GoldenRule crossBackendRule(const std::string& scene, int samples);
// Scenes whose coverage depends on a texture's alpha (discard, alpha to coverage, distance-field
// blending): a pixel at the clear colour on one backend may be a level off it on the other, so the
// cross-backend suite does not require exactly equal coverage there (the colour rule still bounds them).
bool alphaDecidesCoverage(const std::string& scene);

} // namespace rtr::test
