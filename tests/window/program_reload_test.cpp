// Hot reload of a whole multipass program as the window runs it (playground/program_load.h's build
// function under LiveShader), headless: a broken pass is reported with its file:line and the build holds
// no program; fixing it recovers; a change to the Common file, to channels.json or a new buffer file in a
// directory program rebuilds; the watched set covers every file the program reads.
#include "playground/program_load.h"
#include "support/run_cli.h"

#include <algorithm>
#include <filesystem>
#include <gtest/gtest.h>

namespace rtr::test {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

// An editor's save: a temporary file beside the target renamed over it.
void save(const fs::path& path, const std::string& text) {
  writeText(path.string() + ".tmp", text);
  fs::rename(path.string() + ".tmp", path);
}

const char* kCommon = "vec3 tint() { return vec3(1.0, 0.5, 0.25); }\n";
const char* kImage =
    "void mainImage(out vec4 c, in vec2 p) { c = vec4(tint() * texture(iChannel0, p).x, 1.0); }\n";
const char* kBufferA = "void mainImage(out vec4 c, in vec2 p) { c = vec4(0.5); }\n";

std::shared_ptr<const playground::ProgramBuild> program(const playground::LiveShader::Update& u) {
  return u.as<playground::ProgramBuild>();
}

const std::string kNoChannels[4];

TEST(ProgramReload, ABrokenPassIsReportedByLineAndAFixRecovers) {
  const fs::path dir = scratchDir("window_reload", "broken_pass");
  writeText(dir / "common.glsl", kCommon);
  writeText(dir / "buffer_a.glsl", kBufferA);
  writeText(dir / "image.glsl", kImage);
  auto live = playground::LiveShader::start(
      playground::programBuildFunction(dir, playground::PlayMode::Multipass, kNoChannels),
      {std::chrono::milliseconds(20), /*printToStderr=*/false});
  ASSERT_TRUE(live) << live.error().message;
  auto first = (*live)->poll();
  ASSERT_TRUE(first && first->ok) << (first ? first->messages : "no build");
  EXPECT_TRUE(program(*first)->desc.passes[0].present); // Buffer A found in the directory

  save(dir / "buffer_a.glsl", "void mainImage(out vec4 c, in vec2 p) {\n  c = vec4(missing);\n}\n");
  auto broken = (*live)->waitForUpdate(3000ms);
  ASSERT_TRUE(broken);
  EXPECT_FALSE(broken->ok);
  EXPECT_NE(broken->messages.find("buffer_a.glsl:2:"), std::string::npos) << broken->messages;
  EXPECT_FALSE(program(*broken)->ok());

  save(dir / "buffer_a.glsl", kBufferA);
  auto fixed = (*live)->waitForUpdate(3000ms);
  ASSERT_TRUE(fixed);
  EXPECT_TRUE(fixed->ok) << fixed->messages;
  EXPECT_EQ(fixed->messages, "");
}

TEST(ProgramReload, CommonChannelsJsonAndANewBufferFileRebuild) {
  const fs::path dir = scratchDir("window_reload", "other_files");
  writeText(dir / "common.glsl", kCommon);
  writeText(dir / "image.glsl", kImage);
  auto live = playground::LiveShader::start(
      playground::programBuildFunction(dir, playground::PlayMode::Multipass, kNoChannels),
      {std::chrono::milliseconds(20), false});
  ASSERT_TRUE(live) << live.error().message;
  ASSERT_TRUE((*live)->poll()->ok);

  save(dir / "common.glsl", "vec3 tint() { return vec3(oops); }\n"); // breaks every pass that includes it
  auto u = (*live)->waitForUpdate(3000ms);
  ASSERT_TRUE(u);
  EXPECT_FALSE(u->ok);
  EXPECT_NE(u->messages.find("common.glsl:1:"), std::string::npos) << u->messages;
  save(dir / "common.glsl", kCommon);
  u = (*live)->waitForUpdate(3000ms);
  ASSERT_TRUE(u && u->ok);

  save(dir / "buffer_a.glsl", kBufferA); // a new file the directory format reads
  u = (*live)->waitForUpdate(3000ms);
  ASSERT_TRUE(u && u->ok) << (u ? u->messages : "no rebuild for a new buffer_a.glsl");
  EXPECT_TRUE(program(*u)->desc.passes[0].present);

  save(dir / "channels.json", R"({"image": [{"buffer": "Z"}]})"); // a content error: one line
  u = (*live)->waitForUpdate(3000ms);
  ASSERT_TRUE(u);
  EXPECT_FALSE(u->ok);
  EXPECT_NE(u->messages.find("channels.json"), std::string::npos) << u->messages;
  EXPECT_EQ(std::count(u->messages.begin(), u->messages.end(), '\n'), 1) << u->messages;
}

TEST(ProgramReload, TheWatchedSetHoldsEveryFileTheProgramReads) {
  const fs::path dir = scratchDir("window_reload", "watched");
  writeText(dir / "common.glsl", kCommon);
  writeText(dir / "inc.glsl", "float half_() { return 0.5; }\n");
  writeText(dir / "a.glsl",
            "#include \"inc.glsl\"\nvoid mainImage(out vec4 c, in vec2 p) { c = vec4(half_()); }\n");
  writeText(dir / "image.glsl", kImage);
  writeText(dir / "prog.json", R"({"common": "common.glsl", "buffers": {"A": {"file": "a.glsl"}},
                                   "image": {"file": "image.glsl", "channels": [{"buffer": "A"}]}})");
  const auto build =
      playground::buildProgram(dir / "prog.json", playground::PlayMode::Multipass, kNoChannels);
  ASSERT_TRUE(build.ok()) << build.messages();
  const auto files = playground::programFiles(dir / "prog.json", build);
  for (const char* name : {"prog.json", "common.glsl", "a.glsl", "inc.glsl", "image.glsl"})
    EXPECT_NE(std::find(files.begin(), files.end(), fs::absolute(dir / name).lexically_normal()), files.end())
        << name;
}

} // namespace
} // namespace rtr::test
