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
