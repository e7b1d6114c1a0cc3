// Multipass programs on the GPU, each property written into pixels of a float target and read back:
// buffer self-feedback after N frames, Shadertoy's run order (earlier buffers this frame, itself and
// later buffers last frame), restart, and a Common file shared by the passes.
#include "multipass_support.h"

namespace rtr::test {
namespace {

class Multipass : public MultipassVkTest {};

const char* kShowA = "void mainImage(out vec4 c, in vec2 p) { c = texelFetch(iChannel0, ivec2(p), 0); }\n";

TEST_F(Multipass, BufferFeedbackAddsOneStepPerFrame) {
  // A adds 1/256 to what it held last frame; 1/256 steps are exact in half floats up to 2048/256.
  const auto dir = scratchDir("multipass", "feedback");
  auto m = build(dir,
                 {{"buffer_a.glsl", "void mainImage(out vec4 c, in vec2 p) {\n"
                                    "  c = texelFetch(iChannel0, ivec2(p), 0) + vec4(1.0 / 256.0);\n}\n"},
                  {"image.glsl", kShowA}},
                 "", 3, 2);
  ASSERT_TRUE(m);
  const Image im = run(*m, 37);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 3; ++x) EXPECT_EQ(im.channel(x, y, 0), 37.0f / 256.0f) << x << "," << y;
  // The buffer starts from 0 again after a restart.
  ASSERT_TRUE(m->restart().ok());
  EXPECT_EQ(run(*m, 5).channel(1, 1, 0), 5.0f / 256.0f);
}

TEST_F(Multipass, EarlierBuffersAreThisFramesLaterOnesLastFrames) {
  // B = iFrame; A copies B (B runs after A, so A sees B's last frame); the Image pass sees both as
  // written this frame.
  const auto dir = scratchDir("multipass", "order");
  auto m = build(
      dir,
      {{"a.glsl", "void mainImage(out vec4 c, in vec2 p) { c = texelFetch(iChannel0, ivec2(p), 0); }\n"},
       {"b.glsl", "void mainImage(out vec4 c, in vec2 p) { c = vec4(float(iFrame)); }\n"},
       {"image.glsl",
        "void mainImage(out vec4 c, in vec2 p) {\n"
        "  c = vec4(texelFetch(iChannel0, ivec2(p), 0).r, texelFetch(iChannel1, ivec2(p), 0).r, 0, 0);\n}\n"},
       {"m.json", R"({"buffers": {"A": {"file": "a.glsl", "channels": [{"buffer": "B"}]},
                                             "B": {"file": "b.glsl"}},
                                 "image": {"file": "image.glsl", "channels": [{"buffer": "A"}, {"buffer": "B"}]}})"}},
      "m.json", 2, 1);
  ASSERT_TRUE(m);
  const Image first = run(*m, 1);
  EXPECT_EQ(first.channel(0, 0, 0), 0.0f) << "A read B before B's first frame: cleared to 0";
  EXPECT_EQ(first.channel(0, 0, 1), 0.0f);
  ASSERT_TRUE(m->restart().ok());
  const Image im = run(*m, 6); // last frame iFrame 5
  EXPECT_EQ(im.channel(1, 0, 0), 4.0f) << "A saw B of the previous frame";
  EXPECT_EQ(im.channel(1, 0, 1), 5.0f) << "the Image pass saw B of this frame";
}

TEST_F(Multipass, CommonCodeIsSharedAndItsErrorsNameIt) {
  const auto dir = scratchDir("multipass", "common");
  auto m = build(dir,
                 {{"common.glsl", "float twice(float x) { return 2.0 * x; }\n"},
                  {"image.glsl", "void mainImage(out vec4 c, in vec2 p) { c = vec4(twice(1.25)); }\n"}},
                 "", 1, 1);
  ASSERT_TRUE(m);
  EXPECT_EQ(run(*m, 1).channel(0, 0, 0), 2.5f);
  writeText(dir / "common.glsl", "\nfloat twice(float x) { return 2.0 * y; }\n");
  auto desc = playground::loadMultipassDirectory(dir);
  ASSERT_TRUE(desc.ok());
  auto compiled = playground::compileMultipass(*desc);
  ASSERT_FALSE(compiled.ok());
  const auto& e = compiled.passes[playground::kImagePass]->compilation.errors.front();
  EXPECT_NE(e.file.find("common.glsl"), std::string::npos) << e.file;
  EXPECT_EQ(e.line, 2) << "the Common file's own line numbers";
}

} // namespace
} // namespace rtr::test
