#pragma once
// What a compiled shader stage declares, read from glslang's reflection of the linked program:
// uniform and storage blocks with their members' byte layout, push constants, opaque resources
// (samplers, images) with set/binding, stage inputs/outputs with locations, compute local size.
// Used to derive descriptor layouts instead of restating them, for effect parameters, and for the
// playground's sliders. Plain values with our own enums: no glslang or Vulkan types.
//
// Limits: members of arrays of structs are listed as glslang's reflection names them (e.g.
// "lights[0].color"); inactive block members are listed too (all declared members), inactive opaque
// uniforms are not. Specialization constants are not reflected: the caller supplies their values
// through VkSpecializationInfo when building the pipeline.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rtr::shader {

enum class ScalarType : uint8_t { Float, Double, Float16, Int, UInt, Int64, UInt64, Bool, Other };

struct ValueType {
  ScalarType scalar = ScalarType::Other; // Other for structs and opaque types
  uint8_t components = 1;                // vector size, or the rows of a matrix
  uint8_t columns = 1;                   // matrix columns; 1 for scalars and vectors
  std::string glsl;                      // GLSL spelling: "float", "vec3", "mat3x4", "sampler2D", ...
};

struct BlockMember {
  std::string name;         // path inside the block: "tint", "light.dir", "lights[0].color"
  uint32_t offset = 0;      // bytes from the start of the block
  uint32_t size = 0;        // bytes, including array padding (stride * count); 0 for a runtime array
  uint32_t arraySize = 0;   // element count; 0 when not an array (and for a runtime-sized array)
  uint32_t arrayStride = 0; // bytes between elements; 0 when not an array
  bool runtimeArray = false;
  bool rowMajor = false;
  ValueType type; // the element type for arrays
};

struct Block {
  std::string name;     // the block's type name ("Params" in `uniform Params {...} p;`)
  uint32_t set = 0;     // descriptor set (Vulkan default 0); unused for push constants
  uint32_t binding = 0; // binding (default 0); unused for push constants
  uint32_t size = 0;    // bytes
  std::vector<BlockMember> members;
};

enum class ResourceKind : uint8_t {
  CombinedImageSampler, // sampler2D
  SampledImage,         // texture2D
  Sampler,              // sampler
  StorageImage,         // image2D
  UniformTexelBuffer,   // samplerBuffer / textureBuffer
  StorageTexelBuffer,   // imageBuffer
  InputAttachment,      // subpassInput
  AccelerationStructure,
  Other,
};

struct Resource {
  std::string name;
  uint32_t set = 0;
  uint32_t binding = 0;
  uint32_t arraySize = 0; // 0 when not an array
  ResourceKind kind = ResourceKind::Other;
  ValueType type;
};

struct StageVariable {
  std::string name;
  int location = -1; // -1 when none was given
  uint32_t arraySize = 0;
  ValueType type;
};

struct Reflection {
  std::vector<Block> uniformBlocks; // sorted by (set, binding)
  std::vector<Block> storageBlocks; // sorted by (set, binding)
  std::optional<Block> pushConstants;
  std::vector<Resource> resources;     // sorted by (set, binding)
  std::vector<StageVariable> inputs;   // for a vertex shader, its vertex attributes; by location
  std::vector<StageVariable> outputs;  // for a fragment shader, its colour targets; by location
  std::array<uint32_t, 3> localSize{}; // compute only; zeros otherwise

  const Block* findUniformBlock(std::string_view name) const;
  const Resource* findResource(std::string_view name) const;
};

const BlockMember* findMember(const Block& block, std::string_view name);
std::string_view resourceKindName(ResourceKind kind);

} // namespace rtr::shader
