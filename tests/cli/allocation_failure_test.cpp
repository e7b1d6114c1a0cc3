// Failed requests (ErrorTier::Failed, exit 1) as a user meets them, and every Vulkan allocation site of
// real runs made to fail through the test-only seam of engine/vk/allocation.h:
//   RTR_TEST_ALLOCATION_LOG=FILE lists a run's counted calls ("N file:line call: what");
//   RTR_TEST_FAIL_ALLOCATION=N makes the Nth fail with VK_ERROR_OUT_OF_DEVICE_MEMORY.
// For each command the count run must succeed; then the first call of every distinct call site (the
// source line making it) is failed once, plus an even sample of all calls up to a budget (the same site
// reached for other objects: other callers' error paths), and each run must: exit 1, print exactly one
// stderr line "rtr CMD: out of device memory: ...
// (CALL: VK_ERROR_OUT_OF_DEVICE_MEMORY)" naming the failed call, leave no output or temporary file, and
// (run with --validate) print no validation message.
#include "support/paths.h"
#include "support/run_cli.h"
#include "support/xvfb.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <map>
#include <sstream>

namespace rtr::test {
namespace {

namespace fs = std::filesystem;

struct Call {
  long long n = 0;
  std::string site, call, what; // site: "resources.cpp:123"
};

std::vector<Call> readLog(const fs::path& log) {
  std::vector<Call> calls;
  std::ifstream in(log);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream ss(line);
    Call c;
    ss >> c.n >> c.site >> c.call;
    if (!c.call.empty() && c.call.back() == ':') c.call.pop_back();
    std::getline(ss, c.what);
    if (!c.what.empty() && c.what[0] == ' ') c.what.erase(0, 1);
    calls.push_back(c);
  }
  return calls;
}

struct Pick {
  bool everySite = true;          // the first call of every site (of `files` only, when given)
  std::string focus;              // and every call whose `what` contains one of these '|'-separated words
  size_t extra = 0;               // and this many more, spread evenly over the run
  std::vector<std::string> files; // source files whose sites count; empty: all
};

std::vector<long long> pick(const std::vector<Call>& calls, const Pick& p, size_t* sites) {
  std::map<std::string, long long> first;
  for (const Call& c : calls) first.emplace(c.site, c.n);
  *sites = first.size();
  std::vector<long long> out;
  auto wanted = [&](const std::string& site) {
    if (p.files.empty()) return true;
    const std::string file = site.substr(0, site.find(':'));
    return std::find(p.files.begin(), p.files.end(), file) != p.files.end();
  };
  if (p.everySite)
    for (const auto& [site, n] : first)
      if (wanted(site)) out.push_back(n);
  std::istringstream words(p.focus);
  for (std::string w; std::getline(words, w, '|');)
    for (const Call& c : calls)
      if (!w.empty() && c.what.find(w) != std::string::npos &&
          std::find(out.begin(), out.end(), c.n) == out.end())
        out.push_back(c.n);
  const size_t extra = p.extra;
  for (size_t i = 0; i < extra && !calls.empty(); ++i) {
    const long long n = calls[i * calls.size() / extra].n;
    if (std::find(out.begin(), out.end(), n) == out.end()) out.push_back(n);
  }
  std::sort(out.begin(), out.end());
  return out;
}

// Everything in `dir` except the inputs named in `keep`: what a failed run must not leave.
std::vector<std::string> leftovers(const fs::path& dir, const std::vector<std::string>& keep) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (std::find(keep.begin(), keep.end(), name) == keep.end()) out.push_back(name);
  }
  return out;
}

// Runs `args` once counting its calls, then fails the picked ones. `output` is the file a good run
// writes (in `dir`, which holds nothing else).
void failEverySite(const std::string& command, const fs::path& dir, const fs::path& output,
                   const std::vector<std::string>& args, const Pick& which, int timeout = 0) {
  const auto t0 = std::chrono::steady_clock::now();
  const fs::path log = dir / "allocations.log";
  const CliRun counted = runCliWith("RTR_TEST_ALLOCATION_LOG='" + log.string() + "' ", args, timeout);
  ASSERT_EQ(counted.exitCode, 0) << counted.err;
  ASSERT_TRUE(fs::exists(output)) << "the count run writes its file";
  const std::vector<Call> calls = readLog(log);
  ASSERT_GT(calls.size(), 5u) << "counted calls of a real run";
  fs::remove(output);
  fs::remove(log);
  size_t sites = 0;
  const std::vector<long long> runs = pick(calls, which, &sites);
  for (long long n : runs) {
    const Call& c = calls[size_t(n - 1)];
    SCOPED_TRACE("call " + std::to_string(n) + " of " + std::to_string(calls.size()) + ": " + c.call + ": " +
                 c.what);
    const CliRun r = runCliWith("RTR_TEST_FAIL_ALLOCATION=" + std::to_string(n) + " ", args, timeout);
    EXPECT_EQ(r.exitCode, 1) << r.err;
    EXPECT_EQ(r.errLines(), 1) << r.err;
    const std::string head = "rtr " + command + ": out of device memory: ";
    EXPECT_EQ(r.err.rfind(head, 0), 0u) << r.err;
    EXPECT_NE(r.err.find("(" + c.call + ": VK_ERROR_OUT_OF_DEVICE_MEMORY)"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("validation error"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("validation warning"), std::string::npos) << r.err;
    EXPECT_EQ(leftovers(dir, {}), std::vector<std::string>{}) << "no output or temporary file";
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("rtr %s: %zu counted calls, %zu call sites, %zu failure runs, %.1f s\n", command.c_str(),
              calls.size(), sites, runs.size(), s);
}

fs::path scene(const std::string& name) {
  return sourceDir() / "assets" / "scenes" / name;
}

// A textured scene at a small size: textures (mip chains), meshes, descriptors, pipelines, the target.
std::vector<std::string> renderArgs(const fs::path& out, const std::string& samples) {
  return {"render",    scene("texture-minification.json").string(),
          "-o",        out.string(),
          "--width",   "48",
          "--height",  "32",
          "--samples", samples,
          "--validate"};
}

TEST(AllocationFailure, EveryRenderSiteAt1x) {
  const auto dir = scratchDir("cli", "alloc-render-1x");
  failEverySite("render", dir, dir / "out.png", renderArgs(dir / "out.png", "1"), {true, "", 4});
}

// 4x reaches the sites of 1x (checked there); what differs is the multisampled targets and their resolve.
TEST(AllocationFailure, MultisampledRenderTargets) {
  const auto dir = scratchDir("cli", "alloc-render-4x");
  failEverySite("render", dir, dir / "out.png", renderArgs(dir / "out.png", "4"),
                {false, " 4x |resolve target|frame's", 0});
}

TEST(AllocationFailure, EveryPlayMultipassSite) {
  const auto dir = scratchDir("cli", "alloc-play");
  const fs::path out = dir / "out.png";
  failEverySite("play", dir, out,
                {"play", (sourceDir() / "assets" / "playground" / "blur").string(), "-o", out.string(),
                 "--frames", "2", "--width", "32", "--height", "24", "--validate"},
                {true, "shadertoy", 2});
}

// The window's own sites (context with surface extensions, swapchain, presenter, overlay) and the
// renderer's frame inside the window; the renderer's other sites are those of the render tests.
TEST(AllocationFailure, EveryViewScreenshotSite) {
  if (Xvfb::binary().empty()) GTEST_SKIP() << "Xvfb is not installed";
  std::string why;
  auto x = Xvfb::start(&why);
  ASSERT_TRUE(x) << why;
  ScopedDisplay display(x->display());
  const auto dir = scratchDir("cli", "alloc-view");
  const fs::path out = dir / "out.png";
  failEverySite("view", dir, out,
                {"view", scene("texture-minification.json").string(), "--screenshot", out.string(),
                 "--frames", "2", "--width", "48", "--height", "32", "--validate"},
                {true,
                 "frame's|texture 'checker' upload",
                 2,
                 {"presenter.cpp", "swapchain.cpp", "imgui_layer.cpp", "present_record.cpp", "context.cpp"}},
                60);
}

// The case: a 4.0 GiB colour target is refused before Vulkan is asked (lavapipe's
// maxMemoryAllocationSize is 2 GiB), so this costs no memory and names what was asked.
TEST(FailedRequest, HugeMultisampledRenderIsOneLineExit1NoFile) {
  const auto dir = scratchDir("cli", "huge-render");
  const fs::path out = dir / "out.png";
  const CliRun r = runCli({"render", scene("default.json").string(), "-o", out.string(), "--width", "16384",
                           "--height", "16384", "--samples", "4"});
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_EQ(r.errLines(), 1) << r.err;
  EXPECT_EQ(r.err.rfind("rtr render: out of device memory: colour target 16384x16384 4x R8G8B8A8_SRGB needs "
                        "4.0 GiB",
                        0),
            0u)
      << r.err;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(leftovers(dir, {}), std::vector<std::string>{});
}

// Disk full mid-way, as a file-size limit does it (SIGXFSZ ignored: write() fails with EFBIG): the PNG of
// a noisy 512x512 frame is far larger than 16 KiB, so the write fails part-way.
TEST(FailedRequest, WriteFailingMidwayLeavesNoFile) {
  const auto dir = scratchDir("cli", "write-midway");
  const fs::path out = dir / "out.png";
  const CliRun r =
      runCliWith("ulimit -f 32; trap '' XFSZ; ", {"render", scene("texture-minification.json").string(), "-o",
                                                  out.string(), "--width", "512", "--height", "512"});
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_EQ(r.errLines(), 1) << r.err;
  EXPECT_EQ(r.err.rfind("rtr render: " + out.string() + ": cannot write: ", 0), 0u) << r.err;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(leftovers(dir, {}), std::vector<std::string>{}) << "the temporary file is removed";
}

// Host memory running out in the CPU reference (an address-space limit makes the allocation fail at once,
// without touching the machine's memory): one line, exit 1, no file.
TEST(FailedRequest, HostOutOfMemoryInTheCpuReference) {
  const auto dir = scratchDir("cli", "cpu-oom");
  const fs::path out = dir / "out.png";
  const CliRun r =
      runCliWith("ulimit -v 1500000; ",
                 {"render", scene("default.json").string(), "-o", out.string(), "--width", "16384",
                  "--height", "16384", "--samples", "4", "--backend", "cpu", "--threads", "2"});
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_EQ(r.errLines(), 1) << r.err;
  EXPECT_EQ(r.err.rfind("rtr render: out of host memory", 0), 0u) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

} // namespace
} // namespace rtr::test
