// Multipass files as a user gets them wrong: each bad JSON is one line "file: $.path: message" (or
// file:line:column for syntax), exit 2, no output file; and the mode each kind of file selects.
#include "playground/multipass_desc.h"
#include "playground/play_mode.h"
#include "playground_support.h"

namespace rtr::test {
namespace {

struct BadCase {
  const char* json;
  const char* expected; // a part of the message after "file: "
};

TEST(MultipassJson, BadFilesAreOneLineWithTheJsonPathExitTwoNoFile) {
  const auto dir = scratchDir("multipass", "bad-json");
  writeText(dir / "image.glsl", "void mainImage(out vec4 c, in vec2 p) { c = vec4(1); }\n");
  writeText(dir / "a.glsl", "void mainImage(out vec4 c, in vec2 p) { c = vec4(1); }\n");
  const BadCase cases[] = {
      {R"({"image": {"file": "image.glsl", "channels": [null, {"buffer": "B"}]}})",
       "$.image.channels[1]: buffer 'B' is not defined in $.buffers"},
      {R"({"buffers": {"A": {"file": "a.glsl", "channels": [null, {"imgae": "x.png"}]}}, "image": {"file": "image.glsl"}})",
       "$.buffers.A.channels[1]: unknown key 'imgae' (did you mean 'image'?)"},
      {R"({"image": {"file": "image.glsl", "channels": [{"image": "x.png", "filter": "bilinear"}]}})",
       "$.image.channels[0].filter: "},
      {R"({"image": {"file": "image.glsl", "channels": [null, null, null, null, null]}})",
       "$.image.channels: at most 4 channels"},
      {R"({"buffers": {"E": {"file": "a.glsl"}}, "image": {"file": "image.glsl"}})",
       "$.buffers: unknown key 'E'"},
      {R"({"buffers": {"A": {"file": "a.glsl", "channels": [{"buffer": "A", "vflip": false}]}}, "image": {"file": "image.glsl"}})",
       "$.buffers.A.channels[0].vflip: 'vflip' applies to image channels only"},
      {R"({"image": {"file": "image.glsl", "channels": [{"buffer": "A", "keyboard": true}]}})",
       "$.image.channels[0]: expected exactly one of"},
      {R"({"buffers": {}})", "$: missing required key 'image'"},
      {R"({"image": {"file": "image.glsl", "channels": [{"cube": "nowhere"}]}})",
       "$.image.channels[0].cube: cube directory"},
  };
  const auto out = dir / "out.png";
  for (const auto& c : cases) {
    const auto file = dir / "m.json";
    writeText(file, c.json);
    CliRun r = runCli({"play", file.string(), "-o", out.string()});
    EXPECT_EQ(r.exitCode, 2) << c.json << "\n" << r.err;
    EXPECT_EQ(r.errLines(), 1) << r.err;
    EXPECT_NE(r.err.find(file.string() + ": " + c.expected), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(out)) << c.json;
  }
  // Syntax: file:line:column.
  writeText(dir / "syntax.json", "{\n  \"image\": {\"file\": \"image.glsl\",}\n}\n");
  CliRun r = runCli({"play", (dir / "syntax.json").string(), "-o", out.string()});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_EQ(r.errLines(), 1) << r.err;
  EXPECT_NE(r.err.find((dir / "syntax.json").string() + ":2:"), std::string::npos) << r.err;
  // A missing channel image: one line naming it, after the compile, before any device work.
  writeText(dir / "m.json", R"({"image": {"file": "image.glsl", "channels": [{"image": "missing.png"}]}})");
  r = runCli({"play", (dir / "m.json").string(), "-o", out.string()});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_EQ(r.errLines(), 1) << r.err;
  EXPECT_NE(r.err.find("missing.png"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(MultipassJson, ChannelOptionsAreForSingleShadersOnly) {
  const auto dir = scratchDir("multipass", "channel-option");
  writeText(dir / "image.glsl", "void mainImage(out vec4 c, in vec2 p) { c = vec4(1); }\n");
  CliRun r = runCli({"play", dir.string(), "-o", (dir / "o.png").string(), "--channel0", "x.png"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_EQ(r.errLines(), 1) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "o.png"));
}

TEST(MultipassJson, DefaultsFollowShadertoy) {
  const auto dir = scratchDir("multipass", "defaults");
  writeText(dir / "image.glsl", "x");
  writeText(dir / "buffer_a.glsl", "x");
  writeText(dir / "m.json", R"({"buffers": {"A": {"file": "buffer_a.glsl"}}, "image": {"file": "image.glsl",
      "channels": [{"image": "t.png"}, {"buffer": "A"}, {"keyboard": true}]}})");
  auto d = playground::loadMultipassJson(dir / "m.json");
  ASSERT_TRUE(d.ok()) << d.error().message;
  const auto& ch = d->passes[playground::kImagePass].channels;
  EXPECT_EQ(ch[0].filter, playground::ChannelFilter::Mipmap);
  EXPECT_EQ(ch[0].wrap, playground::ChannelWrap::Repeat);
  EXPECT_TRUE(ch[0].vflip);
  EXPECT_EQ(ch[1].filter, playground::ChannelFilter::Linear);
  EXPECT_EQ(ch[1].wrap, playground::ChannelWrap::Clamp);
  EXPECT_EQ(ch[2].filter, playground::ChannelFilter::Nearest);
  EXPECT_EQ(ch[3].type, playground::ChannelType::None);
  // The directory form without channels.json: every pass reads the present buffers on their channels.
  auto dd = playground::loadMultipassDirectory(dir);
  ASSERT_TRUE(dd.ok()) << dd.error().message;
  EXPECT_EQ(dd->passes[0].channels[0].type, playground::ChannelType::Buffer) << "A reads itself";
  EXPECT_EQ(dd->passes[playground::kImagePass].channels[0].type, playground::ChannelType::Buffer);
  EXPECT_EQ(dd->passes[playground::kImagePass].channels[1].type, playground::ChannelType::None);
}

TEST(PlayMode, TheFileChoosesTheMode) {
  const auto dir = scratchDir("multipass", "mode");
  writeText(dir / "m.json", R"({"image": {"file": "i.glsl"}})");
  writeText(dir / "e.json", R"({"vertex": "v.glsl", "fragment": "f.glsl"})");
  writeText(dir / "x.json", R"({"something": 1})");
  using playground::PlayMode;
  EXPECT_EQ(*playground::detectPlayMode(dir / "shader.glsl"), PlayMode::Shadertoy);
  EXPECT_EQ(*playground::detectPlayMode(dir / "shader.frag"), PlayMode::Shadertoy);
  EXPECT_EQ(*playground::detectPlayMode(dir), PlayMode::Multipass);
  EXPECT_EQ(*playground::detectPlayMode(dir / "m.json"), PlayMode::Multipass);
  EXPECT_EQ(*playground::detectPlayMode(dir / "e.json"), PlayMode::Effect);
  auto bad = playground::detectPlayMode(dir / "x.json");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().message.rfind((dir / "x.json").string() + ": $: not a playground file", 0), 0u);
  EXPECT_FALSE(playground::detectPlayMode(dir / "missing.json").ok());
}

} // namespace
} // namespace rtr::test
