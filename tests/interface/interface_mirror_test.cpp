// The GLSL interface blocks and their C++ mirrors, checked against each other by glslang's reflection
// (engine/shader/reflection.h), so that a change on one side cannot drift from the other:
// - every built-in shader (shaders/*.glsl, with the shaders/lib/ files they include), every effect shader
//   under assets/ (they include the same library) and the playground's Shadertoy preamble are compiled;
// - every uniform, storage and push-constant block they declare must have a registered C++ mirror (a new
//   block without one fails), with the same set and binding as the C++ constants, the same size as
//   sizeof(mirror) (runtime arrays: the element's size), and every reflected member at the offset and
//   with the size of its mirror field (offsetof/sizeof); every mirror field must be reflected too.
// Limits: vertex-stream layouts (gfx/vertex.h) are checked by tests/vk/spirv_inputs_test.cpp, not here;
// specialization constants have no reflection (their order is gfx::ShaderVariant's, by constant_id).
#include "gfx/shader_interface.h"
#include "playground/shadertoy_source.h"
#include "playground/shadertoy_uniforms.h"
#include "shader/compiler.h"
#include "support/paths.h"

#include <algorithm>
#include <cstddef>
#include <filesystem>
#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace rtr::test {
namespace {

namespace fs = std::filesystem;

struct MirrorField {
  std::string name; // as canonicalName gives the reflected one: "eye", "lights.toLight", "slot[1].row0"
  uint32_t offset = 0, size = 0;
};

struct Mirror {
  std::string cppName;             // for messages
  std::optional<uint32_t> set;     // none for push constants
  std::optional<uint32_t> binding; // none for push constants
  uint32_t size = 0;               // sizeof; for a block that is one runtime array, the element's size
  bool runtimeArray = false;
  std::vector<MirrorField> fields;
};

#define RTR_FIELD(Struct, glslName, member)                                                                  \
  MirrorField {                                                                                              \
    glslName, uint32_t(offsetof(Struct, member)), uint32_t(sizeof(Struct::member))                           \
  }

// gfx::GpuTextureBlock: every slot's rows (the reflection lists an array of structs element by element),
// then the projector and the filter values.
std::vector<MirrorField> textureBlockFields() {
  using gfx::GpuTextureBlock, gfx::GpuTextureSlot;
  std::vector<MirrorField> f;
  for (uint32_t i = 0; i < gfx::kTextureSlotCount; ++i) {
    const std::string slot = i == 0 ? "slot." : "slot[" + std::to_string(i) + "].";
    const uint32_t at = uint32_t(offsetof(GpuTextureBlock, slot) + i * sizeof(GpuTextureSlot));
    f.push_back({slot + "row0", at + uint32_t(offsetof(GpuTextureSlot, row0)), sizeof(GpuTextureSlot::row0)});
    f.push_back({slot + "row1", at + uint32_t(offsetof(GpuTextureSlot, row1)), sizeof(GpuTextureSlot::row1)});
  }
  f.push_back(RTR_FIELD(GpuTextureBlock, "projector", projector));
  f.push_back(RTR_FIELD(GpuTextureBlock, "size", size));
  f.push_back(RTR_FIELD(GpuTextureBlock, "tableOffset", tableOffset));
  return f;
}

// The registry: GLSL block name -> its C++ mirror. Add a block here when a shader declares a new one.
const std::map<std::string, Mirror>& mirrors() {
  using namespace gfx;
  using playground::ShadertoyBlock;
  static const std::map<std::string, Mirror> m = {
      {"FrameBlock",
       {"gfx::GpuFrame",
        0u,
        0u,
        sizeof(GpuFrame),
        false,
        {RTR_FIELD(GpuFrame, "view", view), RTR_FIELD(GpuFrame, "proj", proj),
         RTR_FIELD(GpuFrame, "viewProj", viewProj), RTR_FIELD(GpuFrame, "eye", eye),
         RTR_FIELD(GpuFrame, "ambient", ambient), RTR_FIELD(GpuFrame, "counts", counts)}}},
      // One light at the specialization constant's default (kLightCount = 1); the element's layout is
      // checked through its members and the block size.
      {"LightBlock",
       {"gfx::GpuLight[kLightCount]",
        0u,
        1u,
        sizeof(GpuLight),
        false,
        {MirrorField{"lights.toLight", uint32_t(offsetof(GpuLight, toLight)), sizeof(GpuLight::toLight)},
         MirrorField{"lights.irradiance", uint32_t(offsetof(GpuLight, irradiance)),
                     sizeof(GpuLight::irradiance)}}}},
      {"MaterialBlock",
       {"gfx::GpuMaterial",
        std::nullopt,
        std::nullopt,
        sizeof(GpuMaterial),
        false,
        {RTR_FIELD(GpuMaterial, "baseColor", baseColor), RTR_FIELD(GpuMaterial, "Kd", Kd),
         RTR_FIELD(GpuMaterial, "Ks", Ks), RTR_FIELD(GpuMaterial, "Ka", Ka),
         RTR_FIELD(GpuMaterial, "emissive", emissive), RTR_FIELD(GpuMaterial, "draw", draw)}}},
      {"TextureBlock",
       {"gfx::GpuTextureBlock", kTextureSet, kTextureBlockBinding, sizeof(GpuTextureBlock), false,
        textureBlockFields()}},
      // The storage buffers of vertex blending and morphing: one runtime array each, of vec4 / float.
      {"SkinningBlock",
       {"glm::vec4[] (kLbsVec4PerJoint / kDqsVec4PerJoint per joint)",
        0u,
        kSkinningBinding,
        sizeof(glm::vec4),
        true,
        {MirrorField{"skinning", 0u, 0u}}}},
      {"MorphDeltaBlock",
       {"glm::vec4[] (kVec4PerMorphDelta per vertex and target)",
        0u,
        kMorphDeltasBinding,
        sizeof(glm::vec4),
        true,
        {MirrorField{"morphDeltas", 0u, 0u}}}},
      {"MorphWeightBlock",
       {"float[]", 0u, kMorphWeightsBinding, sizeof(float), true, {MirrorField{"morphWeights", 0u, 0u}}}},
      {"ShadertoyInputs",
       {"playground::ShadertoyBlock",
        0u,
        playground::kUniformBinding,
        sizeof(ShadertoyBlock),
        false,
        {RTR_FIELD(ShadertoyBlock, "iResolution", resolution), RTR_FIELD(ShadertoyBlock, "iTime", time),
         RTR_FIELD(ShadertoyBlock, "iMouse", mouse), RTR_FIELD(ShadertoyBlock, "iDate", date),
         RTR_FIELD(ShadertoyBlock, "iTimeDelta", timeDelta), RTR_FIELD(ShadertoyBlock, "iFrame", frame),
         RTR_FIELD(ShadertoyBlock, "iFrameRate", frameRate),
         RTR_FIELD(ShadertoyBlock, "iSampleRate", sampleRate),
         RTR_FIELD(ShadertoyBlock, "iChannelTime", channelTime),
         RTR_FIELD(ShadertoyBlock, "iChannelResolution", channelResolution)}}},
  };
  return m;
}

// glslang names the first element of an array of structs "a[0].m" or "a.m" depending on how the shader
// indexes it (a constant index or a loop); the registry uses the second form.
std::string canonicalName(std::string name) {
  for (size_t at; (at = name.find("[0].")) != std::string::npos;) name.erase(at, 3);
  return name;
}

// The runtime arrays' element stride, which the reflection reports per member.
uint32_t runtimeStride(const shader::Block& b) {
  return b.members.size() == 1 ? b.members[0].arrayStride : 0u;
}

// Checks one reflected block against its mirror; `where` names the shader.
void checkBlock(const shader::Block& b, bool pushConstant, const std::string& where) {
  SCOPED_TRACE(where + ": block " + b.name);
  const auto it = mirrors().find(b.name);
  ASSERT_NE(it, mirrors().end()) << "no C++ mirror registered for this block (tests/interface)";
  const Mirror& m = it->second;
  EXPECT_EQ(pushConstant, !m.set.has_value()) << "push constant or not";
  if (!pushConstant) {
    EXPECT_EQ(b.set, *m.set) << m.cppName << ": set";
    EXPECT_EQ(b.binding, *m.binding) << m.cppName << ": binding";
  }
  if (m.runtimeArray)
    EXPECT_EQ(runtimeStride(b), m.size) << m.cppName << ": element stride";
  else
    EXPECT_EQ(b.size, m.size) << m.cppName << ": size (GLSL vs sizeof)";
  for (const shader::BlockMember& member : b.members) {
    const MirrorField* f = nullptr;
    for (const MirrorField& candidate : m.fields)
      if (candidate.name == canonicalName(member.name)) f = &candidate;
    if (!f) {
      ADD_FAILURE() << "member '" << member.name << "' (offset " << member.offset << ") has no field in "
                    << m.cppName;
      continue;
    }
    EXPECT_EQ(member.runtimeArray, m.runtimeArray) << member.name;
    EXPECT_EQ(member.offset, f->offset) << m.cppName << "::" << member.name << ": offset (GLSL vs offsetof)";
    if (!member.runtimeArray) {
      EXPECT_EQ(member.size, f->size) << m.cppName << "::" << member.name << ": size (GLSL vs sizeof)";
    }
  }
  for (const MirrorField& f : m.fields) {
    bool found = false;
    for (const shader::BlockMember& member : b.members) found |= canonicalName(member.name) == f.name;
    EXPECT_TRUE(found) << m.cppName << " field '" << f.name << "' is not in the GLSL block";
  }
}

// Every block of one compiled shader; returns how many there were.
int checkReflection(const shader::Reflection& r, const std::string& where) {
  int blocks = 0;
  for (const shader::Block& b : r.uniformBlocks) checkBlock(b, false, where), ++blocks;
  for (const shader::Block& b : r.storageBlocks) checkBlock(b, false, where), ++blocks;
  if (r.pushConstants) checkBlock(*r.pushConstants, true, where), ++blocks;
  return blocks;
}

std::vector<fs::path> glslFiles(const fs::path& dir) {
  std::vector<fs::path> out;
  if (!fs::exists(dir)) return out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file() && e.path().extension() == ".glsl") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

// Compiles a `name.stage.glsl` file with the shader library on the include path, as the build (built-ins)
// and the effect loader (assets) do; blocks seen are added to `seen`.
void checkShaderFile(const fs::path& file, std::map<std::string, int>& seen, int& blocks) {
  const std::string where = fs::relative(file, sourceDir()).string();
  shader::CompileOptions o;
  o.includeDirs = {sourceDir() / "shaders"};
  auto spirv = shader::compileGlslFile(file, o);
  ASSERT_TRUE(spirv.ok()) << where << ": " << spirv.error().message;
  blocks += checkReflection(spirv->reflection, where);
  for (const auto& b : spirv->reflection.uniformBlocks) ++seen[b.name];
  for (const auto& b : spirv->reflection.storageBlocks) ++seen[b.name];
  if (spirv->reflection.pushConstants) ++seen[spirv->reflection.pushConstants->name];
}

TEST(InterfaceMirrors, BuiltInAndEffectShaderBlocksMatchTheirCppMirrors) {
  std::map<std::string, int> seen;
  int blocks = 0, files = 0;
  for (const fs::path& f : glslFiles(sourceDir() / "shaders")) {
    if (f.parent_path().filename() == "lib") continue; // included by the stages, not stages themselves
    checkShaderFile(f, seen, blocks), ++files;
  }
  for (const fs::path& f : glslFiles(sourceDir() / "assets" / "effects"))
    checkShaderFile(f, seen, blocks), ++files;
  for (const fs::path& f : glslFiles(sourceDir() / "assets" / "playground" / "effects"))
    checkShaderFile(f, seen, blocks), ++files;
  EXPECT_GE(files, 3) << "lit.vert, lit.frag, lit_flat.geom at least";
  EXPECT_GT(blocks, files) << "the engine's shaders declare several blocks each";
  // Every registered engine block is declared somewhere (a stale mirror would pass vacuously).
  for (const auto& [name, mirror] : mirrors()) {
    if (name != "ShadertoyInputs") {
      EXPECT_GT(seen[name], 0) << name << " is declared by no shader";
    }
  }
}

TEST(InterfaceMirrors, ShadertoyPreambleBlockMatchesShadertoyBlock) {
  // A shader that reads every input, so that none is optimised out of the reflection.
  const std::string source = R"(void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  fragColor = vec4(iResolution.x + iTime + iMouse.x + iDate.x + iTimeDelta + float(iFrame) + iFrameRate +
                   iSampleRate + iChannelTime[3] + iChannelResolution[3].z, texture(iChannel0, fragCoord).rgb);
}
)";
  const playground::ShadertoyCompile c = playground::compileShadertoy(source, "mirror.glsl");
  ASSERT_TRUE(c.ok()) << (c.compilation.errors.empty() ? "" : c.compilation.errors.front().message);
  EXPECT_EQ(checkReflection(c.compilation.spirv.reflection, "the Shadertoy preamble"), 1)
      << "one block (ShadertoyInputs); a user-uniform block appears only with loose uniforms";
}

// Runs the check on `glsl` (a fragment shader) and returns the failures it reported, one per line.
std::string failuresOf(const char* glsl, int* count) {
  shader::CompileOptions o;
  o.stage = shader::Stage::Fragment;
  auto spirv = shader::compileGlsl(glsl, o);
  EXPECT_TRUE(spirv.ok()) << spirv.error().message;
  if (!spirv.ok()) return "";
  ::testing::TestPartResultArray results;
  {
    ::testing::ScopedFakeTestPartResultReporter reporter(
        ::testing::ScopedFakeTestPartResultReporter::INTERCEPT_ONLY_CURRENT_THREAD, &results);
    checkReflection(spirv->reflection, "test");
  }
  std::string all;
  for (int i = 0; i < results.size(); ++i) all += results.GetTestPartResult(i).message() + std::string("\n");
  *count = results.size();
  return all;
}

// The check itself can fail: a block laid out differently from its mirror is caught member by member, and
// a block nobody registered is refused.
TEST(InterfaceMirrors, ADriftedOrUnregisteredBlockIsCaught) {
  int count = 0;
  const std::string drifted = failuresOf(R"(#version 450
layout(set = 0, binding = 0, std140) uniform FrameBlock {
  mat4 view;
  mat4 proj;
  vec4 eye;      // viewProj dropped: eye moves up by 64 bytes
  vec4 ambient;
  uvec4 counts;
} frame;
layout(location = 0) out vec4 color;
void main() { color = frame.eye + frame.view[0] + frame.proj[0] + frame.ambient + vec4(frame.counts); }
)",
                                         &count);
  EXPECT_GE(count, 5) << drifted; // the size, three offsets, viewProj missing
  EXPECT_NE(drifted.find("size (GLSL vs sizeof)"), std::string::npos) << drifted;
  EXPECT_NE(drifted.find("eye: offset"), std::string::npos) << drifted;
  EXPECT_NE(drifted.find("'viewProj' is not in the GLSL block"), std::string::npos) << drifted;

  const std::string unknown = failuresOf(R"(#version 450
layout(set = 2, binding = 0, std140) uniform NewBlock { vec4 tint; } nb;
layout(location = 0) out vec4 color;
void main() { color = nb.tint; }
)",
                                         &count);
  EXPECT_EQ(count, 1) << unknown;
  EXPECT_NE(unknown.find("no C++ mirror registered"), std::string::npos) << unknown;
}

} // namespace
} // namespace rtr::test
