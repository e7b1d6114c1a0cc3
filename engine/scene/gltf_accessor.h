#pragma once
// Internal to the glTF importer: reads accessors (glTF's typed views into buffers) after checking every
// byte they touch lies inside their buffer view and buffer. Handles byteStride, normalized integers and
// sparse accessors. Little-endian host assumed (static_assert in the .cpp), as glTF data is little-endian.
#include "scene/gltf_context.h"

#include <cstdint>
#include <initializer_list>
#include <string>
#include <vector>

namespace rtr::scene::gltf {

// Which component types an attribute accepts (glTF 2.0 §3.7.2.1 plus KHR_mesh_quantization's).
enum class NormalizedRule : uint8_t { Forbidden, Required, Either };
struct ComponentRule {
  int componentType; // TINYGLTF_COMPONENT_TYPE_*
  NormalizedRule normalized;
};

struct FloatArray {
  int components = 0; // per element: 1 (SCALAR) .. 4 (VEC4), 16 (MAT4, column-major)
  size_t count = 0;
  std::vector<float> values; // count * components, element-major
};

// Checks every accessor of the file, used or not: a known component type, count >= 1, and all bytes of its
// elements (stride x (count - 1) + element size from its offset) and of its sparse arrays inside their
// buffer views, which lie inside their buffers. Reading checks the format for the use on top of this.
Result<void> checkAllAccessors(const Context& ctx);

// Reads accessor `index` as floats: FLOAT as is, normalized integers mapped to [0, 1] / [-1, 1] by the
// spec's formulas, other integers as their value. `where` names the referencing property for messages,
// e.g. "$.meshes[0].primitives[0].attributes.NORMAL". The caller charges the budget for `count` first.
Result<FloatArray> readFloats(Context& ctx, int index, const std::string& where,
                              std::initializer_list<int> types, std::initializer_list<ComponentRule> rules);

// Reads an index accessor (SCALAR, UNSIGNED_BYTE/SHORT/INT) and checks every value is < vertexCount.
Result<std::vector<uint32_t>> readIndices(Context& ctx, int index, const std::string& where,
                                          size_t vertexCount);

// The accessor's element count after checking `index` is in range (for budget checks before reading).
Result<size_t> accessorCount(const Context& ctx, int index, const std::string& where);

} // namespace rtr::scene::gltf
