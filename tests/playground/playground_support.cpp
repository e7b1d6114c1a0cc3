#include "playground_support.h"

#include "playground/shadertoy_source.h"
#include "support/paths.h"

#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sys/stat.h>
#include <unistd.h>

namespace rtr::test {

std::unique_ptr<vk::Context> PlaygroundVkTest::ctx_;
std::string PlaygroundVkTest::createError_;

namespace {

// Vulkan's loader and Mesa want XDG_RUNTIME_DIR; ctest does not set it.
void ensureXdgRuntimeDir() {
  const char* existing = std::getenv("XDG_RUNTIME_DIR");
  if (existing && *existing) return;
  char dir[] = "/tmp/rtr-playtests-XXXXXX";
  if (mkdtemp(dir)) {
    chmod(dir, 0700);
    setenv("XDG_RUNTIME_DIR", dir, 1);
  }
}

} // namespace

void PlaygroundVkTest::SetUpTestSuite() {
  if (ctx_) return;
  ensureXdgRuntimeDir();
  auto c = vk::Context::create({"", true, {}, {}});
  if (!c) {
    createError_ = c.error().message;
    return;
  }
  ctx_ = std::move(*c);
}

void PlaygroundVkTest::TearDownTestSuite() {
  ctx_.reset();
}

void PlaygroundVkTest::SetUp() {
  ASSERT_TRUE(ctx_) << "vk::Context::create with validation failed: " << createError_;
  ASSERT_TRUE(ctx_->validating());
  messagesBefore_ = ctx_->messages().size();
}

void PlaygroundVkTest::TearDown() {
  if (!ctx_) return;
  const auto all = ctx_->messages();
  EXPECT_EQ(all.size(), messagesBefore_) << "validation: " << (all.empty() ? "" : all.back());
}

Image PlaygroundVkTest::render(const std::string& source, const playground::HeadlessClock& clock,
                               gfx::ColorFormat format) {
  auto compiled = playground::compileShadertoy(source, "test.glsl");
  EXPECT_TRUE(compiled.ok()) << shader::formatDiagnostics(compiled.compilation.errors);
  if (!compiled.ok()) return {};
  Image last;
  int frames = 0;
  auto run = playground::runHeadless(*ctx_, compiled.compilation.spirv.words, clock, format, false,
                                     [&](int, const Image& im) -> Result<void> {
                                       last = im;
                                       ++frames;
                                       return {};
                                     });
  EXPECT_TRUE(run.ok()) << (run.ok() ? "" : run.error().message);
  EXPECT_EQ(frames, 1) << "only the last frame is handed out";
  return last;
}

} // namespace rtr::test
