// Every full-pipeline example in assets/playground/effects/ (an effect JSON with its shaders) rendered on
// the default mesh (a sphere) at 320x180, sRGB target, as `rtr play EFFECT.json -o OUT.png --width 320
// --height 180 --format srgb` writes it, against its reviewed golden tests/golden/playground/effects/
// <name>.png with the image tests' rule (<= 2/255 on >= 99.9 % of pixels). A new example without a golden
// fails here (run with RTR_UPDATE_GOLDEN=1, then look at the picture).
#include "full_pipeline_support.h"
#include "support/golden.h"
#include "support/image_checks.h"
#include "support/paths.h"

namespace rtr::test {
namespace {

class FullPipelineExamples : public FullPipelineTest {};

TEST_F(FullPipelineExamples, EveryEffectExampleMatchesItsGolden) {
  int count = 0;
  for (const auto& entry :
       std::filesystem::directory_iterator(sourceDir() / "assets" / "playground" / "effects")) {
    if (entry.path().extension() != ".json") continue;
    ++count;
    const std::string name = entry.path().stem().string();
    SCOPED_TRACE(name);
    const Image frame = renderEffect(entry.path(), 320, 180);
    ASSERT_FALSE(frame.empty());
    EXPECT_FALSE(looksBlank(frame, 0.02)) << "a flat image: the effect drew nothing";
    EXPECT_TRUE(matchesGolden(frame, "playground/effects/" + name, {},
                              "lavapipe (rtr play EFFECT.json, headless, srgb, sphere)"));
  }
  EXPECT_GE(count, 2) << "assets/playground/effects/ holds the full-pipeline examples";
}

} // namespace
} // namespace rtr::test
