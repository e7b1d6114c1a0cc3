#include "playground_support.h"

#include "playground/shadertoy_source.h"
#include "support/paths.h"

#include <cstdlib>
#include <fstream>
#include <iterator>

namespace rtr::test {

Image PlaygroundVkTest::render(const std::string& source, const playground::HeadlessClock& clock,
                               gfx::ColorFormat format) {
  auto compiled = playground::compileShadertoy(source, "test.glsl");
  EXPECT_TRUE(compiled.ok()) << shader::formatDiagnostics(compiled.compilation.errors);
  if (!compiled.ok()) return {};
  Image last;
  int frames = 0;
  auto run = playground::runHeadless(ctx(), compiled.compilation.spirv.words, clock, format, false,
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
