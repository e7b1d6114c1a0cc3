// vk::spirvInputLocations: the vertex attributes the pipeline supplies. Checked on the built-in shader, on a
// runtime-compiled one, on a hand-assembled module (so the expectation does not come from any compiler),
// and on truncated and garbage word arrays placed right before an inaccessible page, so that a single
// read past the end crashes the test instead of passing unnoticed.
#include "shader/compiler.h"
#include "shaders/builtin.h"
#include "vk/spirv_inputs.h"

#include <cstring>
#include <gtest/gtest.h>
#include <random>
#include <sys/mman.h>
#include <unistd.h>
#include <vector>

namespace rtr::vk {
namespace {

using Locations = std::set<uint32_t>;

TEST(SpirvInputs, BuiltinLitVertexShaderReadsPositionNormalColourAndInstanceStreams) {
  const auto words = shaders::builtinSpirv("lit.vert.glsl");
  ASSERT_GT(words.size(), 5u) << "built-in lit.vert.glsl is missing";
  // Attributes 0..3 (position, normal, colour, TEXCOORD_0), the model matrix (mat4: locations 4..7), the
  // normal matrix (mat3: 8..10), the skinning streams JOINTS_0 (11) and WEIGHTS_0 (12), and TEXCOORD_1 (13).
  EXPECT_EQ(spirvInputLocations(words), (Locations{0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13}));
}

TEST(SpirvInputs, OutputsAndBuiltinsAreNotInputs) {
  // The fragment shader's inputs are its varyings 0..3; its output at location 0 is not an input.
  EXPECT_EQ(spirvInputLocations(shaders::builtinSpirv("lit.frag.glsl")), (Locations{0, 1, 2, 3}));
  // A vertex shader reading only built-ins has no attribute inputs.
  shader::CompileOptions o;
  o.stage = shader::Stage::Vertex;
  auto spv = shader::compileGlsl(
      "#version 450\nlayout(location = 4) out vec4 o;\n"
      "void main() { o = vec4(gl_VertexIndex, gl_InstanceIndex, 0, 1); gl_Position = o; }\n",
      o);
  ASSERT_TRUE(spv.ok()) << spv.error().message;
  EXPECT_EQ(spirvInputLocations(spv->words), Locations{});
}

TEST(SpirvInputs, RuntimeCompiledShaderWithGapInLocations) {
  shader::CompileOptions o;
  o.stage = shader::Stage::Vertex;
  auto spv = shader::compileGlsl("#version 450\n"
                                 "layout(location = 0) in vec3 p;\n"
                                 "layout(location = 3) in vec2 uv;\n"
                                 "layout(location = 0) out vec2 vUv;\n"
                                 "void main() { vUv = uv; gl_Position = vec4(p, 1.0); }\n",
                                 o);
  ASSERT_TRUE(spv.ok()) << spv.error().message;
  EXPECT_EQ(spirvInputLocations(spv->words), (Locations{0, 3}));
}

// A minimal module by hand: the header, then OpDecorate / OpVariable with the SPIR-V opcode numbers from
// the specification (OpDecorate = 71, OpVariable = 59, Location = 30, BuiltIn = 11, Input = 1, Output = 3).
uint32_t op(uint32_t count, uint32_t opcode) {
  return count << 16 | opcode;
}

std::vector<uint32_t> handModule() {
  return {
      0x07230203, 0x00010600, 0,  100, 0, // magic, version 1.6, generator, bound, schema
      op(4, 71),  10,         30, 7,      // OpDecorate %10 Location 7
      op(4, 71),  11,         30, 3,      // OpDecorate %11 Location 3
      op(4, 71),  12,         11, 42,     // OpDecorate %12 BuiltIn VertexIndex (not a Location)
      op(4, 71),  13,         30, 5,      // OpDecorate %13 Location 5 (an Output below)
      op(4, 59),  20,         10, 1,      // %10 = OpVariable %20 Input
      op(4, 59),  20,         11, 1,      // %11 = OpVariable %20 Input
      op(4, 59),  21,         12, 1,      // %12 = OpVariable %21 Input (built-in)
      op(4, 59),  22,         13, 3,      // %13 = OpVariable %22 Output
      op(4, 59),  23,         14, 1,      // %14 = OpVariable %23 Input, no Location decoration
  };
}

TEST(SpirvInputs, HandAssembledModule) {
  EXPECT_EQ(spirvInputLocations(handModule()), (Locations{3, 7}));
}

// Words copied so that the last one ends exactly where a PROT_NONE page begins.
class GuardedWords {
public:
  explicit GuardedWords(std::span<const uint32_t> words) {
    page_ = size_t(sysconf(_SC_PAGESIZE));
    const size_t bytes = words.size_bytes();
    dataPages_ = (bytes + page_ - 1) / page_ + 1;
    void* m =
        mmap(nullptr, (dataPages_ + 1) * page_, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (m == MAP_FAILED) return;
    base_ = static_cast<char*>(m);
    mprotect(base_ + dataPages_ * page_, page_, PROT_NONE);
    char* end = base_ + dataPages_ * page_;
    begin_ = reinterpret_cast<uint32_t*>(end - bytes);
    if (bytes) std::memcpy(begin_, words.data(), bytes);
    size_ = words.size();
  }
  ~GuardedWords() {
    if (base_) munmap(base_, (dataPages_ + 1) * page_);
  }
  GuardedWords(const GuardedWords&) = delete;
  GuardedWords& operator=(const GuardedWords&) = delete;
  bool ok() const { return base_ != nullptr; }
  std::span<const uint32_t> span() const { return {begin_, size_}; }

private:
  size_t page_ = 0, dataPages_ = 0, size_ = 0;
  char* base_ = nullptr;
  uint32_t* begin_ = nullptr;
};

bool isSubset(const Locations& a, const Locations& b) {
  return std::includes(b.begin(), b.end(), a.begin(), a.end());
}

TEST(SpirvInputsDeathTest, TheGuardPageFaultsOnTheFirstWordPastTheEnd) {
  // The harness itself: without this, the bounds tests below would prove nothing.
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  const std::vector<uint32_t> words = {1, 2, 3};
  GuardedWords g(words);
  ASSERT_TRUE(g.ok());
  EXPECT_EQ(g.span()[2], 3u); // the last word is readable
  EXPECT_DEATH(
      {
        const volatile uint32_t* p = g.span().data();
        volatile uint32_t x = p[3];
        (void)x;
      },
      "");
}

TEST(SpirvInputs, EveryTruncationOfTheBuiltinShaderStaysInBounds) {
  const auto words = shaders::builtinSpirv("lit.vert.glsl");
  ASSERT_GT(words.size(), 5u);
  const Locations full = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13};
  for (size_t n = 0; n <= words.size(); ++n) {
    GuardedWords g(words.first(n));
    ASSERT_TRUE(g.ok());
    const Locations got = spirvInputLocations(g.span()); // a read past the end faults here
    EXPECT_TRUE(isSubset(got, full)) << "prefix of " << n << " words invented a location";
    if (n == words.size()) {
      EXPECT_EQ(got, full);
    }
  }
}

TEST(SpirvInputs, MalformedInstructionsStopTheScanInBounds) {
  const std::vector<uint32_t> header = {0x07230203, 0x00010600, 0, 100, 0};
  auto with = [&](std::vector<uint32_t> tail) {
    std::vector<uint32_t> w = header;
    w.insert(w.end(), tail.begin(), tail.end());
    return w;
  };
  const std::vector<std::vector<uint32_t>> cases = {
      {},                                              // empty
      {0x07230203},                                    // header cut short
      header,                                          // header only
      with({op(0, 71), 10, 30, 7}),                    // word count 0: would loop forever if not caught
      with({op(4, 71), 10, 30}),                       // OpDecorate claims 4 words, 3 remain
      with({op(0xffff, 59), 20, 10, 1}),               // huge word count
      with({op(2, 71), 10}),                           // OpDecorate too short to hold a decoration
      with({op(3, 59), 20, 10}),                       // OpVariable without its storage class
      with({op(4, 71), 10, 30, 7, op(4, 59), 20, 10}), // the variable is cut off: no input found
  };
  for (size_t k = 0; k < cases.size(); ++k) {
    GuardedWords g(cases[k]);
    ASSERT_TRUE(g.ok());
    EXPECT_EQ(spirvInputLocations(g.span()), Locations{}) << "case " << k;
  }
}

TEST(SpirvInputs, RandomGarbageStaysInBounds) {
  std::mt19937 rng(12345); // fixed seed: the same 2000 arrays on every run
  std::uniform_int_distribution<uint32_t> any;
  std::uniform_int_distribution<int> len(0, 64), small(0, 8);
  for (int round = 0; round < 2000; ++round) {
    std::vector<uint32_t> w(size_t(len(rng)));
    for (auto& x : w) {
      // Mostly plausible instruction words (small counts, the two opcodes the scan reads) and plain noise.
      const int kind = small(rng);
      if (kind < 3)
        x = op(uint32_t(small(rng)), kind == 0 ? 71 : 59);
      else if (kind < 5)
        x = uint32_t(small(rng));
      else
        x = any(rng);
    }
    GuardedWords g(w);
    ASSERT_TRUE(g.ok());
    (void)spirvInputLocations(g.span()); // the property is "returns without faulting"
  }
  SUCCEED() << "2000 random arrays scanned without a fault";
}

} // namespace
} // namespace rtr::vk
