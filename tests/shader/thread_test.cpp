#include "shader/compiler.h"

#include <atomic>
#include <gtest/gtest.h>
#include <thread>

namespace rtr::shader {
namespace {

// Each worker compiles its own stage and text, including a virtual file, many times over.
struct Job {
  Stage stage;
  std::string source;
};

CompileOptions optionsFor(Stage stage) {
  CompileOptions o;
  o.stage = stage;
  o.fileName = stage == Stage::Vertex ? "worker.vert" : "worker.frag";
  o.defines = {{"SCALE", "2.0"}};
  o.virtualFiles = [](const std::string& name) -> std::optional<std::string> {
    if (name == "rtr/common.glsl") return std::string("vec3 scaled(vec3 v) { return v * SCALE; }\n");
    return std::nullopt;
  };
  return o;
}

const Job kJobs[2] = {
    {Stage::Vertex, "#version 450\n#include <rtr/common.glsl>\nlayout(location = 0) in vec3 p;\n"
                    "void main() { gl_Position = vec4(scaled(p), 1.0); }\n"},
    {Stage::Fragment, "#version 450\n#include \"rtr/common.glsl\"\nlayout(location = 0) out vec4 c;\n"
                      "layout(set = 0, binding = 0) uniform U { vec3 tint; } u;\n"
                      "void main() { c = vec4(scaled(u.tint), 1.0); }\n"},
};

// ctest runs each test in a fresh process, so the two workers' first compiles also race to initialise
// glslang. The SPIR-V of every round is compared with a compile done on the main thread afterwards.
TEST(ShaderThreads, TwoThreadsCompileConcurrently) {
  constexpr int kRounds = 40;
  std::atomic<int> ready{0};
  int succeeded[2] = {0, 0};
  std::vector<std::vector<uint32_t>> words[2];
  std::string firstError[2];
  auto work = [&](int j) {
    ready.fetch_add(1);
    while (ready.load() < 2) std::this_thread::yield(); // start together
    for (int i = 0; i < kRounds; ++i) {
      Result<Spirv> r = compileGlsl(kJobs[j].source, optionsFor(kJobs[j].stage));
      if (!r.ok()) {
        if (firstError[j].empty()) firstError[j] = r.error().message;
        continue;
      }
      ++succeeded[j];
      words[j].push_back(std::move(r->words));
      // Every other round also fails on purpose, to run the error path concurrently.
      if (i % 2 == 0) {
        Result<Spirv> bad =
            compileGlsl("#version 450\nvoid main() { nope(); }\n", optionsFor(kJobs[j].stage));
        if (bad.ok()) firstError[j] = "a broken shader compiled";
      }
    }
  };
  std::thread a(work, 0), b(work, 1);
  a.join();
  b.join();
  for (int j = 0; j < 2; ++j) {
    EXPECT_EQ(succeeded[j], kRounds) << firstError[j];
    EXPECT_TRUE(firstError[j].empty()) << firstError[j];
    Result<Spirv> reference = compileGlsl(kJobs[j].source, optionsFor(kJobs[j].stage));
    ASSERT_TRUE(reference.ok()) << reference.error().message;
    ASSERT_EQ(reference->words[0], kSpirvMagic);
    int identical = 0;
    for (const std::vector<uint32_t>& w : words[j]) identical += w == reference->words;
    EXPECT_EQ(identical, kRounds) << "thread " << j << " produced different SPIR-V";
  }
}

} // namespace
} // namespace rtr::shader
