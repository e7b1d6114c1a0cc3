// `rtr play` as a user runs it: headless output is deterministic byte for byte, a %04d pattern writes
// every frame, a compile error exits 2 with the mapped messages and no file, bad options exit 2 with one
// line. Runs under --validate, so any validation message fails the run (exit 1).
#include "playground_support.h"
#include "support/paths.h"
#include "support/xvfb.h"

#include <gtest/gtest.h>

namespace rtr::test {
namespace {

std::string example(const char* name) {
  return (sourceDir() / "assets" / "playground" / name).string();
}

int nonEmptyLines(const std::string& s) {
  int n = 0;
  bool content = false;
  for (char c : s) {
    if (c == '\n') {
      n += content;
      content = false;
    } else {
      content = true;
    }
  }
  return n + content;
}

TEST(PlayCli, TwoRunsAreByteIdentical) {
  const auto dir = scratchDir("playground", "determinism");
  const std::vector<std::string> common = {"play",      example("sdf_raymarch.glsl"),
                                           "--width",   "96",
                                           "--height",  "54",
                                           "--time",    "1.5",
                                           "--frames",  "3",
                                           "--validate"};
  auto a = common, b = common, other = common;
  a.insert(a.end(), {"-o", (dir / "a.png").string()});
  b.insert(b.end(), {"-o", (dir / "b.png").string()});
  other.insert(other.end(), {"-o", (dir / "c.png").string(), "--fps", "2"});
  for (const auto& args : {a, b, other}) {
    CliRun r = runCli(args);
    ASSERT_EQ(r.exitCode, 0) << r.err;
  }
  const std::string bytesA = readBytes(dir / "a.png");
  ASSERT_GT(bytesA.size(), 100u);
  EXPECT_TRUE(bytesA == readBytes(dir / "b.png")) << "two identical runs differ";
  // The comparison can fail: another iTime (1.5 + 2/2 instead of 1.5 + 2/60) moves the camera.
  EXPECT_FALSE(bytesA == readBytes(dir / "c.png")) << "--fps did not change the last frame";
}

TEST(PlayCli, PatternWritesEveryFrame) {
  const auto dir = scratchDir("playground", "pattern");
  CliRun r = runCli({"play", example("gradient.glsl"), "-o", (dir / "f_%04d.png").string(), "--width", "16",
                     "--height", "8", "--frames", "3", "--fps", "1"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  for (const char* f : {"f_0000.png", "f_0001.png", "f_0002.png"})
    EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
  EXPECT_FALSE(std::filesystem::exists(dir / "f_0003.png"));
  EXPECT_FALSE(readBytes(dir / "f_0000.png") == readBytes(dir / "f_0001.png")) << "iTime did not advance";
}

TEST(PlayCli, CompileErrorExitsTwoWithMappedLinesAndNoFile) {
  const auto dir = scratchDir("playground", "compile-error");
  const auto shader = dir / "broken.glsl";
  writeText(shader,
            "// a comment line\nvoid mainImage(out vec4 c, in vec2 p)\n{\n  c = vec4(p, nothing, 1.0);\n}\n");
  const auto out = dir / "out.png";
  CliRun r = runCli({"play", shader.string(), "-o", out.string()});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_FALSE(std::filesystem::exists(out));
  const std::string expected = shader.string() + ":4:15: error: 'nothing': undeclared identifier\n"
                                                 "  c = vec4(p, nothing, 1.0);\n"
                                                 "              ^\n";
  EXPECT_EQ(r.err.rfind(expected, 0), 0u) << r.err;
}

TEST(PlayCli, BadOptionsAreOneLineExitTwo) {
  // No display, whatever the developer's session has: `rtr play FILE` without -o opens a window otherwise.
  const ScopedDisplay noDisplay(std::nullopt);
  const auto dir = scratchDir("playground", "bad-options");
  const std::string out = (dir / "x.png").string();
  const std::string src = example("gradient.glsl");
  const std::vector<std::vector<std::string>> cases = {
      {"play", src, "-o", out, "--format", "hdr"},
      {"play", src, "-o", out, "--mouse", "1,2,3"},
      {"play", src, "-o", out, "--mouse", "1,2,3,x"},
      {"play", src, "-o", out, "--frames", "0"},
      {"play", src, "-o", out, "--fps", "-1"},
      {"play", src, "-o", out, "--width", "0"},
      {"play", src, "-o", out, "--date", "2023-02-30"},
      {"play", src, "-o", (dir / "x.bmpx").string()},
      {"play", src, "-o", (dir / "f_%d_%d.png").string()},
      {"play", (dir / "missing.glsl").string(), "-o", out},
      {"play", src},
      {"play", src, "-o", out, "--screenshot-ui"},      // window-only options with -o
      {"play", src, "-o", out, "--present", "mailbox"}, //
  };
  for (const auto& args : cases) {
    CliRun r = runCli(args);
    std::string joined;
    for (const auto& a : args) joined += a + " ";
    EXPECT_EQ(r.exitCode, 2) << joined << "\n" << r.err;
    EXPECT_EQ(nonEmptyLines(r.err), args[1].find("missing") != std::string::npos ? 2 : 1) << joined << "\n"
                                                                                          << r.err;
    EXPECT_FALSE(std::filesystem::exists(out)) << joined;
  }
}

} // namespace
} // namespace rtr::test
