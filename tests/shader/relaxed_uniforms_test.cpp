// CompileOptions::relaxedUniforms: loose `uniform float x;` declarations compile into one std140 block at
// the chosen set and binding, reflected like any block; without the option they stay an error.
#include "shader/compiler.h"

#include <gtest/gtest.h>

namespace rtr::shader {
namespace {

const char* kLoose = R"(#version 450
layout(set = 0, binding = 0) uniform Fixed { float t; };
uniform float speed;
uniform vec3 tint;
uniform mat3 basis;
uniform int count;
uniform bool flag;
uniform vec2 offsets[3];
layout(location = 0) out vec4 color;
void main() {
  color = vec4(tint * speed * t + basis[1] + float(count) + vec3(offsets[1], 0.0), flag ? 1.0 : 0.0);
}
)";

CompileOptions relaxed() {
  CompileOptions o;
  o.stage = Stage::Fragment;
  o.fileName = "loose.frag";
  o.relaxedUniforms = CompileOptions::GlobalUniformBlock{0, 6, "rtr_UserUniforms"};
  return o;
}

TEST(RelaxedUniforms, LooseUniformsAreAnErrorWithoutTheOption) {
  CompileOptions o = relaxed();
  o.relaxedUniforms.reset();
  Compilation c = compileGlslDetailed(kLoose, o);
  ASSERT_FALSE(c.ok());
  EXPECT_EQ(c.errors.front().line, 3) << formatDiagnostics(c.errors);
}

// Found by the shadertoy fuzz harness (tests/fuzz/corpus/shadertoy/bug-uniform-retype.glsl): glslang 12
// segfaults on a loose uniform redeclared with another type under relaxed rules; the compiler reports it.
TEST(RelaxedUniforms, ARetypedLooseUniformIsAnErrorNotACrash) {
  const char* retyped = R"(#version 450
uniform vec4 amplitude; /* uniform vec3 amplitude; in a comment is not a declaration */
layout(location = 0) out vec4 color;
#define X uniform vec2 amplitude
uniform Block { vec2 amplitude; } b;
void main() { color = vec4(1.0); }
  uniform highp vec3 other, amplitude[2];
)";
  Compilation c = compileGlslDetailed(retyped, relaxed());
  ASSERT_EQ(c.errors.size(), 1u) << formatDiagnostics(c.errors);
  EXPECT_EQ(
      formatDiagnostic(c.errors[0]),
      "loose.frag:7:29: error: 'amplitude' : loose uniform redeclared as vec3 (declared vec4 on line 2)");
  EXPECT_TRUE(c.spirv.words.empty());
  // The same type twice is left to glslang, which does not crash on it.
  Compilation same =
      compileGlslDetailed("#version 450\nuniform vec3 a;\nuniform vec3 a;\nvoid main() {}\n", relaxed());
  for (const auto& e : same.errors) EXPECT_EQ(e.message.find("loose uniform redeclared"), std::string::npos);
}

// The same against the preamble's declarations (bug-uniform-retype-preamble.glsl: `uniform vec4 iChannel3;`).
TEST(RelaxedUniforms, RetypingAPreambleUniformIsAnErrorNotACrash) {
  CompileOptions o = relaxed();
  o.preamble = "layout(set = 0, binding = 4) uniform sampler2D iChannel3;\n";
  Compilation c = compileGlslDetailed("#version 450\nuniform vec4 iChannel3;\nvoid main() {}\n", o);
  ASSERT_EQ(c.errors.size(), 1u) << formatDiagnostics(c.errors);
  EXPECT_EQ(
      formatDiagnostic(c.errors[0]),
      "loose.frag:2:14: error: 'iChannel3' : loose uniform redeclared as vec4 (declared sampler2D by the "
      "preamble)");
}

TEST(RelaxedUniforms, LooseUniformsFormOneStd140BlockAtTheGivenBinding) {
  Compilation c = compileGlslDetailed(kLoose, relaxed());
  ASSERT_TRUE(c.ok()) << formatDiagnostics(c.errors);
  const Block* b = c.spirv.reflection.findUniformBlock("rtr_UserUniforms");
  ASSERT_NE(b, nullptr);
  EXPECT_EQ(b->set, 0u);
  EXPECT_EQ(b->binding, 6u);
  // std140 by hand: speed 0; tint 16 (vec3 aligns to 16); basis 32 (3 columns of 16); count 80; flag 84;
  // offsets 96 (array elements padded to 16), 3 * 16 bytes; size 144.
  struct Want {
    const char* name;
    uint32_t offset;
    const char* glsl;
  };
  const Want want[] = {{"speed", 0, "float"}, {"tint", 16, "vec3"}, {"basis", 32, "mat3"},
                       {"count", 80, "int"},  {"flag", 84, "bool"}, {"offsets", 96, "vec2"}};
  ASSERT_EQ(b->members.size(), std::size(want));
  for (size_t i = 0; i < std::size(want); ++i) {
    EXPECT_EQ(b->members[i].name, want[i].name);
    EXPECT_EQ(b->members[i].offset, want[i].offset) << want[i].name;
    EXPECT_EQ(b->members[i].type.glsl, want[i].glsl) << want[i].name;
  }
  // Not checked: the arrayStride glslang 12 reflects for this block (8, where the SPIR-V says 16); the
  // playground therefore offers no sliders for loose arrays (playground/user_uniforms.h).
  EXPECT_EQ(b->members[5].arraySize, 3u);
  EXPECT_EQ(b->size, 144u);
  // The declared block keeps its own binding.
  const Block* fixed = c.spirv.reflection.findUniformBlock("Fixed");
  ASSERT_NE(fixed, nullptr);
  EXPECT_EQ(fixed->binding, 0u);
}

TEST(RelaxedUniforms, NoLooseUniformNoBlock) {
  const char* src = "#version 450\nlayout(location = 0) out vec4 c;\nvoid main() { c = vec4(1.0); }\n";
  Compilation c = compileGlslDetailed(src, relaxed());
  ASSERT_TRUE(c.ok()) << formatDiagnostics(c.errors);
  EXPECT_EQ(c.spirv.reflection.findUniformBlock("rtr_UserUniforms"), nullptr);
}

} // namespace
} // namespace rtr::shader
