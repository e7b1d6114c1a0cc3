// Every multipass example in assets/playground/ (a directory with image.glsl, or a JSON naming an
// "image" pass) rendered headless as `rtr play EXAMPLE -o OUT.png --width 320 --height 180 --time 1
// --frames 30` writes it (UNORM target; 30 frames so feedback buffers evolve), against its reviewed golden
// tests/golden/playground/<name>.png with the image tests' rule (<= 2/255 on >= 99.9 % of pixels).
// A new example without a golden fails here (run with RTR_UPDATE_GOLDEN=1, then look at the picture).
#include "playground/channel_textures.h"
#include "playground/multipass_compile.h"
#include "playground/play_mode.h"
#include "playground_support.h"
#include "support/golden.h"
#include "support/paths.h"

namespace rtr::test {
namespace {

class MultipassExamples : public PlaygroundVkTest {};

TEST_F(MultipassExamples, EveryExampleMatchesItsGolden) {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(sourceDir() / "assets" / "playground")) {
    const auto& path = entry.path();
    const bool dir = entry.is_directory() && std::filesystem::exists(path / "image.glsl");
    auto mode = playground::detectPlayMode(path);
    const bool json = path.extension() == ".json" && mode.ok() && *mode == playground::PlayMode::Multipass;
    if (!dir && !json) continue;
    ++count;
    const std::string name = path.stem().string();
    SCOPED_TRACE(name);
    auto desc = dir ? playground::loadMultipassDirectory(path) : playground::loadMultipassJson(path);
    ASSERT_TRUE(desc.ok()) << desc.error().message;
    auto compiled = playground::compileMultipass(*desc);
    ASSERT_TRUE(compiled.ok()) << compiled.diagnostics();
    ASSERT_TRUE(playground::loadChannelTextures(*desc).ok());
    auto m = playground::Multipass::create(ctx(), playground::makeProgram(*desc, compiled),
                                           {320, 180, gfx::ColorFormat::RGBA8_UNORM});
    ASSERT_TRUE(m.ok()) << m.error().message;
    playground::HeadlessClock clock;
    clock.width = 320;
    clock.height = 180;
    clock.startTime = 1.0;
    clock.frames = 30;
    Image frame;
    ASSERT_TRUE(playground::runHeadless(**m, clock, false, [&](int, const Image& im) -> Result<void> {
                  frame = im;
                  return {};
                }).ok());
    const Image written = playground::imageForFile(frame, name + ".png");
    EXPECT_TRUE(matchesGolden(written, "playground/" + name, {}, "lavapipe (rtr play, headless, 30 frames)"));
  }
  EXPECT_GE(count, 3) << "assets/playground/ holds the multipass examples";
}

} // namespace
} // namespace rtr::test
