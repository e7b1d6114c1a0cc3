#pragma once
// The engine's vertex data, shared by every built-in effect and by the CPU reference.
//
// On the CPU a mesh stores interleaved gfx::Vertex records. On the GPU each attribute is its own stream
// (structure of arrays), and the per-instance model transform is an instance-rate stream: the input
// assembler (note §3.4) weaves the streams into vertices and performs instancing. A pipeline fetches only
// the streams its vertex shader declares (vk/spirv_inputs.h), so a shader that ignores colours or texture
// coordinates costs no fetch for them. Shader side: shaders/lib/vertex_inputs.glsl.
//
// Vertex blending (note §4.4) adds two streams, JOINTS_0 and WEIGHTS_0 (scene::Mesh::joints / weights), read
// only by skinned variants (ShaderVariant::skinning != 0). A shader that declares them is also used for
// meshes without joints, and Vulkan requires every declared vertex input to have an attribute, so for those
// draws the pipeline reads the two streams with stride 0 from a small zeroed buffer (vk::meshVertexInput):
// a constant the unskinned variant never reads, costing no per-vertex fetch.
//
// A second UV set, TEXCOORD_1 (scene::Mesh::uv1), is its own stream too (location 13, binding 7), read only
// by variants with ShaderVariant::uvSets == 2 (a material slot with texCoord 1). The lit vertex shader
// declares it in every variant, so every draw binds something there: the mesh's uv1 array when it has one,
// else its uv0 array (same format and stride, so the pipeline does not depend on the mesh, and no copy).
#include <cstddef>
#include <cstdint>
#include <glm/gtc/type_precision.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace rtr::gfx {

struct Vertex {
  glm::vec3 position{0.0f};           // location 0
  glm::vec3 normal{0.0f, 0.0f, 1.0f}; // location 1
  glm::vec4 color{1.0f};              // location 2: COLOR_0 (linear RGBA), white when the mesh has none
  glm::vec2 uv0{0.0f};                // location 3: TEXCOORD_0
};
static_assert(sizeof(Vertex) == 48 && offsetof(Vertex, normal) == 12 && offsetof(Vertex, color) == 24 &&
              offsetof(Vertex, uv0) == 40);

// One record per instance: the model transform (note §2.3.1) and the normal matrix of the model's upper
// 3x3, core's normalMatrix (note §4.1.7: a positive multiple of M⁻ᵀ, sign(det)·cof(M) in general, finite
// for a singular M), stored as three vec4 columns (w unused).
struct InstanceData {
  glm::mat4 model{1.0f};    // locations 4..7 (columns)
  glm::vec4 normal[3] = {}; // locations 8..10 (columns, read as vec3)
};
static_assert(sizeof(InstanceData) == 112);

enum class VertexFormat : uint8_t {
  Float2,
  Float3,
  Float4,
  UShort4, // four unsigned 16-bit integers read as uvec4 (JOINTS_0; glTF's UNSIGNED_BYTE is widened)
  Count
};

struct VertexStream {
  uint32_t location;
  uint32_t binding;
  VertexFormat format;
  uint32_t offset; // within the binding's element
  uint32_t stride; // of the binding's elements
  bool perInstance;
};

inline constexpr uint32_t kInstanceBinding = 4;
inline constexpr uint32_t kJointsBinding = 5, kWeightsBinding = 6; // skinned meshes only
inline constexpr uint32_t kJointsLocation = 11, kWeightsLocation = 12;
inline constexpr uint32_t kUv1Binding = 7, kUv1Location = 13; // TEXCOORD_1, or uv0's array when none
// location -> stream. Bindings 0..3 are the mesh's attribute arrays, binding 4 the instance records,
// bindings 5 and 6 the skinning streams (joint indices into the skin's palette, and their weights), binding 7
// the second UV set.
inline constexpr VertexStream kVertexStreams[] = {
    {0, 0, VertexFormat::Float3, 0, 12, false},                              // position
    {1, 1, VertexFormat::Float3, 0, 12, false},                              // normal
    {2, 2, VertexFormat::Float4, 0, 16, false},                              // colour
    {3, 3, VertexFormat::Float2, 0, 8, false},                               // uv0
    {4, 4, VertexFormat::Float4, 0, 112, true},                              // model, column 0
    {5, 4, VertexFormat::Float4, 16, 112, true},                             // model, column 1
    {6, 4, VertexFormat::Float4, 32, 112, true},                             // model, column 2
    {7, 4, VertexFormat::Float4, 48, 112, true},                             // model, column 3
    {8, 4, VertexFormat::Float3, 64, 112, true},                             // normal matrix, column 0
    {9, 4, VertexFormat::Float3, 80, 112, true},                             // normal matrix, column 1
    {10, 4, VertexFormat::Float3, 96, 112, true},                            // normal matrix, column 2
    {kJointsLocation, kJointsBinding, VertexFormat::UShort4, 0, 8, false},   // JOINTS_0 (glm::u16vec4)
    {kWeightsLocation, kWeightsBinding, VertexFormat::Float4, 0, 16, false}, // WEIGHTS_0
    {kUv1Location, kUv1Binding, VertexFormat::Float2, 0, 8, false},          // TEXCOORD_1
};

} // namespace rtr::gfx
