// Hot reload through the real window path (inotify watcher, worker rebuild, swap, present), driven by
// the RTR_PLAY_AFTER_RELOAD hook: the window writes the first frame presented after a successful reload
// and exits. A saver thread edits the watched file the way editors do (write a temporary file, rename it
// over), first with a broken version, then repeatedly with the fixed one until the window is gone, so
// the outcome does not depend on when the window started watching: the frame written must be the fixed
// version's, never the broken one (which does not compile) nor the first (which was good).
#include "core/image_io.h"
#include "support/run_cli.h"
#include "window_fixture.h"

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <thread>

namespace rtr::test {
namespace {

namespace fs = std::filesystem;

void saveByRename(const fs::path& file, const std::string& text) {
  const fs::path tmp = file.parent_path() / ("." + file.filename().string() + ".swp");
  writeText(tmp, text);
  fs::rename(tmp, file);
}

// Saves `broken` once after 0.8 s, then `fixed` every 0.4 s until `stop` (at most 40 s).
std::thread saver(const fs::path& file, std::string broken, std::string fixed, std::atomic<bool>& stop) {
  return std::thread([=, &stop] {
    using namespace std::chrono_literals;
    std::this_thread::sleep_for(800ms);
    if (!stop) saveByRename(file, broken);
    for (int i = 0; i < 100 && !stop; ++i) {
      std::this_thread::sleep_for(400ms);
      if (!stop) saveByRename(file, fixed);
    }
  });
}

std::array<int, 3> centre(const fs::path& png) {
  auto img = readImage(png);
  if (!img || img->type != PixelType::U8) return {-1, -1, -1};
  const size_t i = (size_t(img->height / 2) * size_t(img->width) + size_t(img->width / 2)) * 4;
  return {img->u8[i], img->u8[i + 1], img->u8[i + 2]};
}

CliRun runUntilReloaded(const fs::path& file, const fs::path& out, const std::vector<std::string>& opts,
                        const std::string& broken, const std::string& fixed) {
  std::atomic<bool> stop{false};
  ::setenv("RTR_PLAY_AFTER_RELOAD", out.string().c_str(), 1);
  std::thread t = saver(file, broken, fixed, stop);
  std::vector<std::string> args = {"play",    file.string(), "--validate", "--no-ui",
                                   "--width", "64",          "--height",   "36"};
  args.insert(args.end(), opts.begin(), opts.end());
  CliRun r = runCli(args, 60);
  stop = true;
  t.join();
  ::unsetenv("RTR_PLAY_AFTER_RELOAD");
  return r;
}

using PlayReloadWindowTest = XvfbSuite;

TEST_F(PlayReloadWindowTest, ShadertoyEditIsOnScreenAfterASaveByRename) {
  const fs::path dir = scratchDir("window_reload", "shadertoy");
  const fs::path file = dir / "flat.glsl";
  auto shader = [](const char* colour) {
    return std::string("void mainImage(out vec4 c, in vec2 p) {\n  c = vec4(") + colour + ", 1.0);\n}\n";
  };
  writeText(file, shader("1.0, 0.0, 0.0"));
  const CliRun r =
      runUntilReloaded(file, dir / "after.png", {}, shader("0.0, 1.0, nothing"), shader("0.0, 1.0, 0.0"));
  ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
  // The broken save, when the window saw it, is reported with its line; nothing else reaches stderr.
  if (!r.err.empty()) EXPECT_NE(r.err.find("flat.glsl:2:"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("validation"), std::string::npos) << r.err;
  EXPECT_EQ(centre(dir / "after.png"), (std::array<int, 3>{0, 255, 0})) << "the fixed version, unencoded";
}

TEST_F(PlayReloadWindowTest, EffectStateEditIsOnScreenAfterASaveByRename) {
  // A flat-colour effect on the sphere: culling back faces shows the red outside; the edit culls the
  // front faces instead, so the sphere's inside (the same shader, green on back faces) shows.
  const fs::path dir = scratchDir("window_reload", "effect");
  writeText(dir / "flat.vert.glsl",
            "#version 450\n#include \"lib/shading.glsl\"\n#include \"lib/interface.glsl\"\n"
            "#include \"lib/vertex_inputs.glsl\"\nlayout(location = 0) in vec3 inPosition;\n"
            "void main() { gl_Position = frame.viewProj * (inModel * vec4(inPosition, 1.0)); }\n");
  writeText(dir / "flat.frag.glsl",
            "#version 450\nlayout(location = 0) out vec4 outColor;\n"
            "void main() { outColor = gl_FrontFacing ? vec4(1, 0, 0, 1) : vec4(0, 1, 0, 1); }\n");
  auto effect = [](const char* cull) {
    return std::string(
               R"({"vertex": "flat.vert.glsl", "fragment": "flat.frag.glsl", "state": {"raster": {"cull": ")") +
           cull + R"("}, "depth": {"test": true, "write": true}}})";
  };
  const fs::path file = dir / "flat.json";
  writeText(file, effect("back"));
  const CliRun r =
      runUntilReloaded(file, dir / "after.png", {"--format", "unorm"}, effect("frnot"), effect("front"));
  ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
  if (!r.err.empty()) EXPECT_NE(r.err.find("$.state.raster.cull"), std::string::npos) << r.err;
  EXPECT_EQ(centre(dir / "after.png"), (std::array<int, 3>{0, 255, 0})) << "back faces after the edit";
}

} // namespace
} // namespace rtr::test
