// Hot reload through LiveShader + ImagePass, headless, as the window does it: a good -> broken -> fixed
// sequence keeps the last good image and reports the broken file's line, then recovers; saves by atomic
// rename and by writing in place are both picked up; a change to an #included file rebuilds; user uniform
// values survive a reload. Waits are for an event with a generous timeout (10 s), never a timed check.
#include "playground/live_shader.h"
#include "playground/shadertoy_source.h"
#include "playground/user_uniforms.h"
#include "playground_support.h"

#include <cstring>
#include <filesystem>
#include <gtest/gtest.h>

namespace rtr::test {
namespace {

namespace fs = std::filesystem;
using playground::LiveShader;
using playground::ShadertoyCompile;
using namespace std::chrono_literals;

constexpr auto kTimeout = 10s;

std::string solid(const char* rgb) {
  return std::string("void mainImage(out vec4 fragColor, in vec2 fragCoord) {\n  fragColor = vec4(") + rgb +
         ", 1.0);\n}\n";
}

// What an editor does on save: write a temporary file beside the target, rename it over the target.
void saveByRename(const fs::path& path, const std::string& text) {
  const fs::path tmp = path.parent_path() / (".#" + path.filename().string() + ".tmp");
  writeText(tmp, text);
  fs::rename(tmp, path);
}

class Reload : public PlaygroundVkTest {
protected:
  // The frame's top-left pixel with the pass as it is (RGBA8).
  std::array<int, 3> pixel() {
    auto rendered = pass_->render(playground::ShadertoyInputs{{4, 4, 1}}, true);
    if (!rendered || rendered->empty()) return {-1, -1, -1};
    const rtr::Image& im = *rendered;
    return {im.u8[0], im.u8[1], im.u8[2]};
  }
  // Swaps the pass when the update succeeded (what the render thread does); false when it failed.
  bool apply(const LiveShader::Update& u) {
    if (!u.ok) return false;
    auto pass =
        playground::ImagePass::create(ctx(), {4, 4}, u.as<ShadertoyCompile>()->compilation.spirv.words);
    EXPECT_TRUE(pass.ok()) << (pass.ok() ? "" : pass.error().message);
    if (!pass) return false;
    pass_ = std::move(*pass);
    return true;
  }
  std::unique_ptr<LiveShader> start(const fs::path& file) {
    playground::LiveShaderOptions o;
    o.printToStderr = false;
    auto live = LiveShader::start(playground::shadertoyBuild(file), o);
    EXPECT_TRUE(live.ok()) << (live.ok() ? "" : live.error().message);
    return live ? std::move(*live) : nullptr;
  }

  std::unique_ptr<playground::ImagePass> pass_;
};

TEST_F(Reload, GoodBrokenFixedKeepsTheLastGoodImageAndRecovers) {
  const fs::path dir = scratchDir("reload", "good_broken_fixed");
  const fs::path file = dir / "shader.glsl";
  writeText(file, solid("1.0, 0.0, 0.0"));
  auto live = start(file);
  ASSERT_TRUE(live);
  auto first = live->poll();
  ASSERT_TRUE(first && first->generation == 1);
  ASSERT_TRUE(apply(*first)) << first->messages;
  EXPECT_EQ(pixel(), (std::array<int, 3>{255, 0, 0}));

  saveByRename(file, "void mainImage(out vec4 fragColor, in vec2 fragCoord) {\n"
                     "  fragColor = vec4(1.0, 0.0, 0.0, 1.0);\n"
                     "  fragColor.rgb = notDeclared;\n"
                     "}\n");
  auto broken = live->waitForUpdate(kTimeout);
  ASSERT_TRUE(broken) << "no rebuild after the save";
  EXPECT_FALSE(broken->ok);
  EXPECT_EQ(broken->messages.rfind(file.string() + ":3:", 0), 0u) << broken->messages;
  EXPECT_NE(broken->messages.find("  fragColor.rgb = notDeclared;\n"), std::string::npos) << broken->messages;
  EXPECT_EQ(live->errors(), broken->messages);
  EXPECT_FALSE(apply(*broken));
  EXPECT_EQ(pixel(), (std::array<int, 3>{255, 0, 0})) << "the last good image stays";

  saveByRename(file, solid("0.0, 1.0, 0.0"));
  auto fixed = live->waitForUpdate(kTimeout);
  ASSERT_TRUE(fixed);
  ASSERT_TRUE(apply(*fixed)) << fixed->messages;
  EXPECT_EQ(live->errors(), "");
  EXPECT_EQ(pixel(), (std::array<int, 3>{0, 255, 0}));
  EXPECT_EQ(fixed->generation, 3u);
}

TEST_F(Reload, WritingInPlaceIsPickedUpToo) {
  const fs::path dir = scratchDir("reload", "in_place");
  const fs::path file = dir / "shader.glsl";
  writeText(file, solid("0.0, 0.0, 1.0"));
  auto live = start(file);
  ASSERT_TRUE(live);
  ASSERT_TRUE(apply(*live->poll()));
  writeText(file, solid("1.0, 1.0, 0.0")); // truncate + write + close: IN_CLOSE_WRITE
  auto u = live->waitForUpdate(kTimeout);
  ASSERT_TRUE(u);
  ASSERT_TRUE(apply(*u)) << u->messages;
  EXPECT_EQ(pixel(), (std::array<int, 3>{255, 255, 0}));
}

TEST_F(Reload, OtherFilesInTheDirectoryTriggerNothing) {
  const fs::path dir = scratchDir("reload", "other_files");
  const fs::path file = dir / "shader.glsl";
  writeText(file, solid("0.0, 0.0, 1.0"));
  auto live = start(file);
  ASSERT_TRUE(live);
  ASSERT_TRUE(live->poll());
  saveByRename(dir / "unrelated.glsl", solid("1.0, 1.0, 1.0"));
  writeText(dir / "notes.txt", "x");
  EXPECT_FALSE(live->waitForUpdate(1s)) << "a file outside the watched set rebuilt the shader";
  EXPECT_EQ(live->generation(), 1u);
}

TEST_F(Reload, ChangingAnIncludedFileRebuilds) {
  const fs::path dir = scratchDir("reload", "include");
  const fs::path file = dir / "shader.glsl";
  fs::create_directories(dir / "lib");
  writeText(dir / "lib" / "colour.glsl", "vec3 colour() { return vec3(1.0, 0.0, 1.0); }\n");
  writeText(file,
            "#include \"lib/colour.glsl\"\n"
            "void mainImage(out vec4 fragColor, in vec2 fragCoord) { fragColor = vec4(colour(), 1.0); }\n");
  auto live = start(file);
  ASSERT_TRUE(live);
  auto first = live->poll();
  ASSERT_TRUE(first);
  ASSERT_TRUE(apply(*first)) << first->messages;
  EXPECT_EQ(pixel(), (std::array<int, 3>{255, 0, 255}));

  // Break the include: the error names the included file; fixing it (not the main file) rebuilds.
  saveByRename(dir / "lib" / "colour.glsl", "vec3 colour() { return vec3(1.0, 0.0, 1.0) }\n");
  auto broken = live->waitForUpdate(kTimeout);
  ASSERT_TRUE(broken);
  EXPECT_FALSE(broken->ok);
  EXPECT_NE(broken->messages.find("colour.glsl:1:"), std::string::npos) << broken->messages;
  EXPECT_EQ(pixel(), (std::array<int, 3>{255, 0, 255}));

  saveByRename(dir / "lib" / "colour.glsl", "vec3 colour() { return vec3(0.0, 1.0, 1.0); }\n");
  auto fixed = live->waitForUpdate(kTimeout);
  ASSERT_TRUE(fixed);
  ASSERT_TRUE(apply(*fixed)) << fixed->messages;
  EXPECT_EQ(pixel(), (std::array<int, 3>{0, 255, 255}));
}

TEST_F(Reload, AMissingFileIsReportedAndItsReturnRebuilds) {
  const fs::path dir = scratchDir("reload", "missing");
  const fs::path file = dir / "shader.glsl";
  writeText(file, solid("1.0, 0.0, 0.0"));
  auto live = start(file);
  ASSERT_TRUE(live);
  ASSERT_TRUE(apply(*live->poll()));
  fs::remove(file);
  auto gone = live->waitForUpdate(kTimeout);
  ASSERT_TRUE(gone);
  EXPECT_FALSE(gone->ok);
  EXPECT_NE(gone->messages.find("cannot read the file"), std::string::npos) << gone->messages;
  EXPECT_EQ(pixel(), (std::array<int, 3>{255, 0, 0}));
  saveByRename(file, solid("0.0, 0.0, 1.0"));
  auto back = live->waitForUpdate(kTimeout);
  ASSERT_TRUE(back);
  ASSERT_TRUE(apply(*back)) << back->messages;
  EXPECT_EQ(pixel(), (std::array<int, 3>{0, 0, 255}));
}

TEST_F(Reload, UserUniformValuesSurviveAReload) {
  const fs::path dir = scratchDir("reload", "user_uniforms");
  const fs::path file = dir / "shader.glsl";
  writeText(file, "uniform float level; // 0.0, 1.0, 0.25\n"
                  "void mainImage(out vec4 c, in vec2 p) { c = vec4(level, 0.0, 0.0, 1.0); }\n");
  auto live = start(file);
  ASSERT_TRUE(live);
  auto first = live->poll();
  ASSERT_TRUE(first && first->ok) << (first ? first->messages : "");
  playground::UserUniforms uniforms;
  const auto* c1 = first->as<ShadertoyCompile>().get();
  uniforms.update(c1->compilation.spirv.reflection, c1->source);
  ASSERT_NE(uniforms.find("level"), nullptr);
  EXPECT_EQ(uniforms.find("level")->value[0], 0.25f);
  const float edited[] = {0.75f};
  ASSERT_TRUE(uniforms.set("level", edited));

  // The reload adds a uniform before it (level moves to offset 4) and changes the colour expression.
  saveByRename(file, "uniform float gain; // 0.0, 2.0, 1.0\n"
                     "uniform float level; // 0.0, 1.0, 0.25\n"
                     "void mainImage(out vec4 c, in vec2 p) { c = vec4(0.0, level * gain, 0.0, 1.0); }\n");
  auto next = live->waitForUpdate(kTimeout);
  ASSERT_TRUE(next && next->ok) << (next ? next->messages : "");
  const auto* c2 = next->as<ShadertoyCompile>().get();
  uniforms.update(c2->compilation.spirv.reflection, c2->source);
  ASSERT_NE(uniforms.find("level"), nullptr);
  EXPECT_EQ(uniforms.find("level")->value[0], 0.75f);
  EXPECT_EQ(uniforms.find("level")->offset, 4u);
  EXPECT_EQ(uniforms.find("gain")->value[0], 1.0f);
  const auto bytes = uniforms.pack();
  float level = 0;
  ASSERT_EQ(bytes.size(), 8u);
  std::memcpy(&level, bytes.data() + 4, 4);
  EXPECT_EQ(level, 0.75f);

  // And on screen: green = level * gain = 0.75 -> 191 in RGBA8 (0.75 * 255 = 191.25).
  auto pass = playground::ImagePass::create(
      ctx(), {4, 4, gfx::ColorFormat::RGBA8_UNORM, uniforms.blockSize()}, c2->compilation.spirv.words);
  ASSERT_TRUE(pass.ok()) << pass.error().message;
  auto rendered = (*pass)->render(playground::ShadertoyInputs{{4, 4, 1}}, bytes, true);
  ASSERT_TRUE(rendered.ok()) << rendered.error().message;
  const rtr::Image& im = *rendered;
  ASSERT_FALSE(im.empty());
  EXPECT_EQ(int(im.u8[0]), 0);
  EXPECT_EQ(int(im.u8[1]), 191);
}

} // namespace
} // namespace rtr::test
