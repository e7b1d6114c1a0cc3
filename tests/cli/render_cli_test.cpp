// `rtr render` as a user runs it: a good scene writes its file quietly; device choice; a missing
// XDG_RUNTIME_DIR stays quiet; a validation message fails the command (exit 1) and shows the message.
#include "support/paths.h"
#include "support/run_cli.h"

#include <cstdlib>
#include <gtest/gtest.h>

namespace rtr::test {
namespace {

const char* kCube = R"({ "objects": [ { "mesh": { "type": "cube" } } ] })";

std::vector<std::string> renderArgs(const std::filesystem::path& dir, std::vector<std::string> extra = {}) {
  std::vector<std::string> a = {
      "render", (dir / "ok.json").string(), "-o", (dir / "ok.png").string(), "--width", "64", "--height",
      "48"};
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}

TEST(RenderCli, GoodSceneWritesFileAndNothingOnStderr) {
  const auto dir = scratchDir("cli", "render-good");
  writeText(dir / "ok.json", kCube);
  CliRun r = runCli(renderArgs(dir, {"--validate"}));
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(dir / "ok.png"));
  EXPECT_TRUE(r.err.empty()) << r.err;
}

TEST(RenderCli, VerbosePrintsTheDevice) {
  const auto dir = scratchDir("cli", "render-verbose");
  writeText(dir / "ok.json", kCube);
  CliRun r = runCli(renderArgs(dir, {"--verbose"}));
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("device: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("driver "), std::string::npos) << r.out;
}

TEST(RenderCli, DeviceByIndexAndByName) {
  const auto dir = scratchDir("cli", "render-device");
  writeText(dir / "ok.json", kCube);
  EXPECT_EQ(runCli(renderArgs(dir, {"--device", "0"})).exitCode, 0);
  EXPECT_EQ(runCli(renderArgs(dir, {"--device", "LLVMPIPE"})).exitCode, 0) << "name match ignores case";
  for (const char* bad : {"7", "no-such-gpu"}) {
    std::filesystem::remove(dir / "ok.png");
    CliRun r = runCli(renderArgs(dir, {"--device", bad}));
    EXPECT_EQ(r.exitCode, 2) << bad;
    EXPECT_EQ(r.errLines(), 1) << r.err;
    EXPECT_NE(r.err.find("devices: 0: "), std::string::npos) << "the message lists the devices: " << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "ok.png"));
  }
}

TEST(RenderCli, NoRuntimeDirIsQuiet) {
  const auto dir = scratchDir("cli", "render-noxdg");
  writeText(dir / "ok.json", kCube);
  const char* saved = std::getenv("XDG_RUNTIME_DIR");
  const std::string keep = saved ? saved : "";
  ::unsetenv("XDG_RUNTIME_DIR");
  CliRun r = runCli(renderArgs(dir));
  if (saved) ::setenv("XDG_RUNTIME_DIR", keep.c_str(), 1);
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << "stderr without XDG_RUNTIME_DIR: " << r.err;
}

// ok.json: a cube whose material is the effect fx.json, a pass-through vertex shader and `fragment`.
void writeCubeWithEffect(const std::filesystem::path& dir, const std::string& fragment) {
  writeText(dir / "v.vert.glsl", "#version 450\nlayout(location = 0) in vec3 p;\n"
                                 "void main() { gl_Position = vec4(p, 1.0); }\n");
  writeText(dir / "f.frag.glsl", fragment);
  writeText(dir / "fx.json", R"({ "vertex": "v.vert.glsl", "fragment": "f.frag.glsl" })");
  writeText(dir / "ok.json", R"({ "materials": { "m": { "effect": "fx.json" } },
                                  "objects": [ { "mesh": { "type": "cube" }, "material": "m" } ] })");
}

// A user effect whose pixel shader reads an input the vertex shader never writes: only the validation
// layer sees it. With --validate the command must fail, show the message, and write nothing.
TEST(RenderCli, ValidationMessageFailsTheCommand) {
  const auto dir = scratchDir("cli", "render-validation");
  writeCubeWithEffect(dir, "#version 450\nlayout(location = 5) in vec4 never;\n"
                           "layout(location = 0) out vec4 c;\nvoid main() { c = never; }\n");
  CliRun r = runCli(renderArgs(dir, {"--validate"}));
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_NE(r.err.find("validation error"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("location 5"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "ok.png"));
}

TEST(RenderCli, ShaderCompileErrorNamesFileLineColumn) {
  const auto dir = scratchDir("cli", "render-shader-error");
  writeCubeWithEffect(dir, "#version 450\nlayout(location = 0) out vec4 c;\n"
                           "void main() {\n  c = vec4(undefinedThing);\n}\n");
  CliRun r = runCli(renderArgs(dir));
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_NE(r.err.find("f.frag.glsl:4:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("undefinedThing"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "ok.png"));
}

TEST(RenderCli, CpuBackendWritesTheSameKindOfFile) {
  const auto dir = scratchDir("cli", "render-cpu");
  writeText(dir / "ok.json", kCube);
  for (const char* format : {"srgb", "float"}) {
    const std::string out =
        (dir / (std::string("cpu-") + format + (format[0] == 'f' ? ".exr" : ".png"))).string();
    CliRun r = runCli({"render", (dir / "ok.json").string(), "-o", out, "--width", "64", "--height", "48",
                       "--backend", "cpu", "--samples", "4", "--format", format});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(r.err.empty()) << r.err;
    EXPECT_TRUE(std::filesystem::exists(out)) << out;
  }
}

// The CPU reference has C++ twins of the built-in shaders only: a scene with its own GLSL is one line,
// exit 2.
TEST(RenderCli, CpuBackendRefusesAnEffectWithItsOwnShaders) {
  const auto dir = scratchDir("cli", "render-cpu-effect");
  writeCubeWithEffect(dir,
                      "#version 450\nlayout(location = 0) out vec4 c;\nvoid main() { c = vec4(1.0); }\n");
  CliRun r = runCli(renderArgs(dir, {"--backend", "cpu"}));
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_EQ(r.errLines(), 1) << r.err;
  EXPECT_NE(r.err.find("fx.json"), std::string::npos) << "names the effect: " << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "ok.png"));
}

} // namespace
} // namespace rtr::test
