#include "shader/compiler.h"

#include <gtest/gtest.h>

namespace rtr::shader {
namespace {

Reflection reflect(Stage stage, const std::string& source) {
  CompileOptions o;
  o.stage = stage;
  o.fileName = "reflect";
  Result<Spirv> r = compileGlsl(source, o);
  EXPECT_TRUE(r.ok()) << r.error().message;
  return r.ok() ? r->reflection : Reflection{};
}

const char* kFragment = R"(#version 450
layout(set = 1, binding = 2, std140) uniform Material {
  float roughness;
  vec3 albedo;
  float metallic;
  mat4 model;
  vec2 weights[3];
  float unusedLast;
} material;
layout(push_constant) uniform Push {
  mat4 mvp;
  vec3 tint;
  float exposure;
  vec2 offsets[2];
} pc;
layout(set = 0, binding = 3) uniform sampler2D albedoTex;
layout(set = 0, binding = 4) uniform texture2D looseTex;
layout(set = 0, binding = 5) uniform sampler looseSampler;
layout(set = 2, binding = 0, rgba8) uniform writeonly image2D outImage;
layout(std430, set = 0, binding = 6) buffer Particles { vec4 header; float data[]; } particles;
layout(location = 0) in vec2 uv;
layout(location = 1) out vec4 normalOut;
layout(location = 0) out vec4 color;
void main() {
  vec4 t = texture(albedoTex, uv) + texture(sampler2D(looseTex, looseSampler), uv);
  color = t * material.roughness + vec4(material.albedo * material.metallic, 1.0) * material.model
        + vec4(material.weights[1], pc.offsets[1]) * pc.exposure + vec4(pc.tint, 1.0) * pc.mvp
        + particles.header * particles.data[2];
  imageStore(outImage, ivec2(0), color);
  normalOut = vec4(0.0);
}
)";

TEST(ShaderReflection, UniformBlockMembersAtStd140Offsets) {
  const Reflection r = reflect(Stage::Fragment, kFragment);
  const Block* m = r.findUniformBlock("Material");
  ASSERT_NE(m, nullptr);
  EXPECT_EQ(m->set, 1u);
  EXPECT_EQ(m->binding, 2u);
  // std140 by hand: float@0; vec3 aligns to 16; a float fits in the vec3's last 4 bytes (28);
  // mat4 aligns to 16 (32, 64 bytes); array elements round up to 16 bytes (96, stride 16); then 144.
  struct Expect {
    const char* name;
    uint32_t offset, size, arraySize, arrayStride;
    const char* glsl;
  };
  const Expect expected[] = {{"roughness", 0, 4, 0, 0, "float"}, {"albedo", 16, 12, 0, 0, "vec3"},
                             {"metallic", 28, 4, 0, 0, "float"}, {"model", 32, 64, 0, 0, "mat4"},
                             {"weights", 96, 48, 3, 16, "vec2"}, {"unusedLast", 144, 4, 0, 0, "float"}};
  ASSERT_EQ(m->members.size(), std::size(expected));
  for (const Expect& e : expected) {
    const BlockMember* member = findMember(*m, e.name);
    ASSERT_NE(member, nullptr) << e.name;
    EXPECT_EQ(member->offset, e.offset) << e.name;
    EXPECT_EQ(member->size, e.size) << e.name;
    EXPECT_EQ(member->arraySize, e.arraySize) << e.name;
    EXPECT_EQ(member->arrayStride, e.arrayStride) << e.name;
    EXPECT_EQ(member->type.glsl, e.glsl) << e.name;
  }
  EXPECT_GE(m->size, 148u);
  EXPECT_LE(m->size, 160u);
  const BlockMember* model = findMember(*m, "model");
  EXPECT_EQ(model->type.scalar, ScalarType::Float);
  EXPECT_EQ(model->type.columns, 4);
  EXPECT_EQ(model->type.components, 4);
  EXPECT_FALSE(model->rowMajor);
}

TEST(ShaderReflection, PushConstantsUseStd430) {
  const Reflection r = reflect(Stage::Fragment, kFragment);
  ASSERT_TRUE(r.pushConstants.has_value());
  EXPECT_EQ(r.pushConstants->name, "Push");
  EXPECT_EQ(r.findUniformBlock("Push"), nullptr) << "push constants are not a descriptor";
  // std430 by hand: mat4@0 (64); vec3@64; float@76; vec2 array elements keep their 8-byte alignment.
  const BlockMember* tint = findMember(*r.pushConstants, "tint");
  const BlockMember* exposure = findMember(*r.pushConstants, "exposure");
  const BlockMember* offsets = findMember(*r.pushConstants, "offsets");
  ASSERT_TRUE(tint && exposure && offsets);
  EXPECT_EQ(tint->offset, 64u);
  EXPECT_EQ(exposure->offset, 76u);
  EXPECT_EQ(offsets->offset, 80u);
  EXPECT_EQ(offsets->arrayStride, 8u);
  EXPECT_EQ(r.pushConstants->size, 96u);
}

TEST(ShaderReflection, ResourcesWithSetBindingAndKind) {
  const Reflection r = reflect(Stage::Fragment, kFragment);
  struct Expect {
    const char* name;
    uint32_t set, binding;
    ResourceKind kind;
  };
  const Expect expected[] = {{"albedoTex", 0, 3, ResourceKind::CombinedImageSampler},
                             {"looseTex", 0, 4, ResourceKind::SampledImage},
                             {"looseSampler", 0, 5, ResourceKind::Sampler},
                             {"outImage", 2, 0, ResourceKind::StorageImage}};
  ASSERT_EQ(r.resources.size(), std::size(expected));
  for (size_t i = 0; i < std::size(expected); ++i) { // also checks the (set, binding) order
    EXPECT_EQ(r.resources[i].name, expected[i].name);
    EXPECT_EQ(r.resources[i].set, expected[i].set) << expected[i].name;
    EXPECT_EQ(r.resources[i].binding, expected[i].binding) << expected[i].name;
    EXPECT_EQ(r.resources[i].kind, expected[i].kind)
        << expected[i].name << ": " << resourceKindName(r.resources[i].kind);
  }
  EXPECT_EQ(r.findResource("albedoTex")->type.glsl, "sampler2D");
}

TEST(ShaderReflection, StorageBlockWithRuntimeArray) {
  const Reflection r = reflect(Stage::Fragment, kFragment);
  ASSERT_EQ(r.storageBlocks.size(), 1u);
  const Block& b = r.storageBlocks[0];
  EXPECT_EQ(b.name, "Particles");
  EXPECT_EQ(b.binding, 6u);
  const BlockMember* data = findMember(b, "data");
  ASSERT_NE(data, nullptr);
  EXPECT_EQ(data->offset, 16u);
  EXPECT_TRUE(data->runtimeArray);
  EXPECT_EQ(data->arrayStride, 4u);
  EXPECT_EQ(data->size, 0u);
}

TEST(ShaderReflection, FragmentOutputsByLocation) {
  const Reflection r = reflect(Stage::Fragment, kFragment);
  ASSERT_EQ(r.outputs.size(), 2u);
  EXPECT_EQ(r.outputs[0].name, "color");
  EXPECT_EQ(r.outputs[0].location, 0);
  EXPECT_EQ(r.outputs[1].name, "normalOut");
  EXPECT_EQ(r.outputs[1].location, 1);
  ASSERT_EQ(r.inputs.size(), 1u);
  EXPECT_EQ(r.inputs[0].type.glsl, "vec2");
}

TEST(ShaderReflection, VertexInputsWithLocationsNoBuiltIns) {
  const Reflection r = reflect(Stage::Vertex, R"(#version 450
layout(location = 3) in vec2 uv;        // declared first, but sorted by location
layout(location = 0) in vec3 position;
layout(location = 1) in ivec4 joints;
layout(location = 2) in vec4 unusedWeights;
layout(location = 0) out vec2 outUv;
void main() {
  gl_Position = vec4(position, 1.0) + vec4(joints) * float(gl_VertexIndex);
  outUv = uv;
}
)");
  struct Expect {
    const char* name;
    int location;
    const char* glsl;
    ScalarType scalar;
    int components;
  };
  const Expect expected[] = {{"position", 0, "vec3", ScalarType::Float, 3},
                             {"joints", 1, "ivec4", ScalarType::Int, 4},
                             {"unusedWeights", 2, "vec4", ScalarType::Float, 4},
                             {"uv", 3, "vec2", ScalarType::Float, 2}};
  ASSERT_EQ(r.inputs.size(), std::size(expected));
  for (size_t i = 0; i < std::size(expected); ++i) {
    EXPECT_EQ(r.inputs[i].name, expected[i].name);
    EXPECT_EQ(r.inputs[i].location, expected[i].location);
    EXPECT_EQ(r.inputs[i].type.glsl, expected[i].glsl);
    EXPECT_EQ(r.inputs[i].type.scalar, expected[i].scalar);
    EXPECT_EQ(r.inputs[i].type.components, expected[i].components);
  }
}

TEST(ShaderReflection, ComputeLocalSize) {
  const Reflection r = reflect(Stage::Compute, R"(#version 450
layout(local_size_x = 8, local_size_y = 4) in;
layout(std430, binding = 0) buffer Out { uint values[]; } outBuf;
void main() { outBuf.values[gl_GlobalInvocationID.x] = gl_LocalInvocationIndex; }
)");
  EXPECT_EQ(r.localSize, (std::array<uint32_t, 3>{8, 4, 1}));
}

} // namespace
} // namespace rtr::shader
