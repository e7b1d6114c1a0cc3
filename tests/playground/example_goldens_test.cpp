// Every example shader in assets/playground/ rendered headless (as `rtr play FILE -o OUT.png --width 320
// --height 180 --time 1` writes it: UNORM target, alpha 1) against its reviewed golden,
// tests/golden/playground/<name>.png, with the image tests' rule (<= 2/255 on >= 99.9 % of pixels).
// A new example without a golden fails here (run with RTR_UPDATE_GOLDEN=1, then look at the picture).
#include "playground/shadertoy_source.h"
#include "playground_support.h"
#include "support/golden.h"
#include "support/paths.h"

#include <fstream>
#include <sstream>

namespace rtr::test {
namespace {

class PlaygroundExamples : public PlaygroundVkTest {};

TEST_F(PlaygroundExamples, EveryExampleMatchesItsGolden) {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(sourceDir() / "assets" / "playground")) {
    if (entry.path().extension() != ".glsl") continue;
    ++count;
    const std::string name = entry.path().stem().string();
    SCOPED_TRACE(name);
    std::ifstream in(entry.path());
    std::stringstream text;
    text << in.rdbuf();
    playground::HeadlessClock clock;
    clock.width = 320;
    clock.height = 180;
    clock.startTime = 1.0;
    const Image frame = render(text.str(), clock, gfx::ColorFormat::RGBA8_UNORM);
    ASSERT_FALSE(frame.empty());
    const Image written = playground::imageForFile(frame, entry.path().stem().string() + ".png");
    EXPECT_TRUE(matchesGolden(written, "playground/" + name, {}, "lavapipe (rtr play, headless)"));
  }
  EXPECT_GE(count, 3) << "assets/playground/ holds the examples";
}

} // namespace
} // namespace rtr::test
