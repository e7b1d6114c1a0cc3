// Accessor reading with bounds checks on every byte touched (see gltf_accessor.h). Arithmetic on
// file-supplied offsets, strides and counts is done in 128 bits so that no sum can wrap around.
#include "scene/gltf_accessor.h"

#include <algorithm>
#include <bit>
#include <cstring>

namespace rtr::scene::gltf {
namespace {

static_assert(std::endian::native == std::endian::little, "glTF buffers are little-endian");

using u128 = unsigned __int128;

std::string num(u128 v) {
  return std::to_string(static_cast<unsigned long long>(v));
}

int componentSize(int componentType) {
  switch (componentType) {
  case TINYGLTF_COMPONENT_TYPE_BYTE:
  case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
    return 1;
  case TINYGLTF_COMPONENT_TYPE_SHORT:
  case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
    return 2;
  case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
  case TINYGLTF_COMPONENT_TYPE_FLOAT:
    return 4;
  default:
    return 0; // INT and DOUBLE are tinygltf extras, not glTF 2.0
  }
}

std::string componentName(int componentType) {
  switch (componentType) {
  case TINYGLTF_COMPONENT_TYPE_BYTE:
    return "BYTE";
  case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
    return "UNSIGNED_BYTE";
  case TINYGLTF_COMPONENT_TYPE_SHORT:
    return "SHORT";
  case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
    return "UNSIGNED_SHORT";
  case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    return "UNSIGNED_INT";
  case TINYGLTF_COMPONENT_TYPE_FLOAT:
    return "FLOAT";
  default:
    return std::to_string(componentType);
  }
}

std::string typeName(int type) {
  switch (type) {
  case TINYGLTF_TYPE_SCALAR:
    return "SCALAR";
  case TINYGLTF_TYPE_VEC2:
    return "VEC2";
  case TINYGLTF_TYPE_VEC3:
    return "VEC3";
  case TINYGLTF_TYPE_VEC4:
    return "VEC4";
  case TINYGLTF_TYPE_MAT2:
    return "MAT2";
  case TINYGLTF_TYPE_MAT3:
    return "MAT3";
  case TINYGLTF_TYPE_MAT4:
    return "MAT4";
  default:
    return "type " + std::to_string(type);
  }
}

int typeComponents(int type) {
  switch (type) {
  case TINYGLTF_TYPE_SCALAR:
    return 1;
  case TINYGLTF_TYPE_VEC2:
    return 2;
  case TINYGLTF_TYPE_VEC3:
    return 3;
  case TINYGLTF_TYPE_VEC4:
    return 4;
  default:
    return 0; // matrices are not vertex data here
  }
}

// Floats per element as readFloats returns them: MAT4 is 16 (column-major); its columns are never padded
// (4 components of 1, 2 or 4 bytes), so it reads like a 16-component vector. MAT2/MAT3: 0 (not read).
int readComponents(int type) {
  return type == TINYGLTF_TYPE_MAT4 ? 16 : typeComponents(type);
}

// Bytes per element; matrix columns of 1- and 2-byte components are padded to 4 bytes (§3.6.2.4).
// 0 for an unknown type or component type.
size_t elementSize(int type, int componentType) {
  const size_t c = size_t(componentSize(componentType));
  if (typeComponents(type)) return size_t(typeComponents(type)) * c;
  const size_t n = type == TINYGLTF_TYPE_MAT2   ? 2
                   : type == TINYGLTF_TYPE_MAT3 ? 3
                   : type == TINYGLTF_TYPE_MAT4 ? 4
                                                : 0;
  return n * ((n * c + 3) / 4 * 4);
}

// Elements [0, count) of elemSize bytes, `stride` apart from `offset`, all inside `size` bytes.
bool fits(size_t size, size_t offset, size_t stride, size_t count, size_t elemSize) {
  return u128(offset) + u128(stride) * (count - 1) + elemSize <= size;
}

struct Bytes {
  const uint8_t* data = nullptr;
  size_t size = 0;
  size_t stride = 0; // bufferView.byteStride (0 = tightly packed)
};

// A buffer view's bytes after checking the view and its buffer exist and the view lies inside the buffer.
Result<Bytes> viewBytes(const Context& ctx, int view, const std::string& where) {
  const auto& m = ctx.model;
  if (view < 0 || size_t(view) >= m.bufferViews.size())
    return ctx.error(where, "bufferView " + std::to_string(view) + " does not exist (the file has " +
                                std::to_string(m.bufferViews.size()) + ")");
  const tinygltf::BufferView& v = m.bufferViews[size_t(view)];
  const std::string self = jsonPath("bufferViews", size_t(view));
  if (v.buffer < 0 || size_t(v.buffer) >= m.buffers.size())
    return ctx.error(self, "buffer " + std::to_string(v.buffer) + " does not exist (the file has " +
                               std::to_string(m.buffers.size()) + ")");
  const size_t bufferSize = m.buffers[size_t(v.buffer)].data.size();
  if (v.byteLength == 0 || u128(v.byteOffset) + v.byteLength > bufferSize)
    return ctx.error(self, "byteOffset " + num(v.byteOffset) + " + byteLength " + num(v.byteLength) +
                               " does not fit in buffer " + std::to_string(v.buffer) + " (" +
                               num(bufferSize) + " bytes)");
  return Bytes{m.buffers[size_t(v.buffer)].data.data() + v.byteOffset, v.byteLength, v.byteStride};
}

float readComponent(const uint8_t* p, int componentType, bool normalized) {
  switch (componentType) {
  case TINYGLTF_COMPONENT_TYPE_BYTE: {
    int8_t v;
    std::memcpy(&v, p, 1);
    return normalized ? std::max(float(v) / 127.0f, -1.0f) : float(v);
  }
  case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
    return normalized ? float(*p) / 255.0f : float(*p);
  case TINYGLTF_COMPONENT_TYPE_SHORT: {
    int16_t v;
    std::memcpy(&v, p, 2);
    return normalized ? std::max(float(v) / 32767.0f, -1.0f) : float(v);
  }
  case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
    uint16_t v;
    std::memcpy(&v, p, 2);
    return normalized ? float(v) / 65535.0f : float(v);
  }
  case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
    uint32_t v;
    std::memcpy(&v, p, 4);
    return normalized ? float(double(v) / 4294967295.0) : float(v);
  }
  default: {
    float v;
    std::memcpy(&v, p, 4);
    return v;
  }
  }
}

uint32_t readUnsigned(const uint8_t* p, int size) {
  uint32_t v = 0;
  std::memcpy(&v, p, size_t(size)); // little-endian: the low bytes
  return v;
}

Result<void> checkFormat(const Context& ctx, const tinygltf::Accessor& a, int index, const std::string& where,
                         std::initializer_list<int> types, std::initializer_list<ComponentRule> rules) {
  const std::string name = "accessor " + std::to_string(index);
  if (std::find(types.begin(), types.end(), a.type) == types.end()) {
    std::string expected;
    for (int t : types) expected += (expected.empty() ? "" : " or ") + typeName(t);
    return ctx.error(where, name + " has type " + typeName(a.type) + ", expected " + expected);
  }
  const auto rule = std::find_if(rules.begin(), rules.end(),
                                 [&](const ComponentRule& r) { return r.componentType == a.componentType; });
  if (rule == rules.end())
    return ctx.error(where, name + " has unsupported component type " + componentName(a.componentType) +
                                " for this attribute");
  if (rule->normalized == NormalizedRule::Required && !a.normalized)
    return ctx.error(where, name + " (" + componentName(a.componentType) + ") must be normalized");
  if (rule->normalized == NormalizedRule::Forbidden && a.normalized)
    return ctx.error(where, name + " (" + componentName(a.componentType) + ") must not be normalized");
  return {};
}

// The first byte and stride of accessor `a`'s elements after checking they all lie in its buffer view.
Result<Bytes> locate(const Context& ctx, const tinygltf::Accessor& a, int index, size_t elemSize) {
  const std::string self = jsonPath("accessors", size_t(index));
  auto view = viewBytes(ctx, a.bufferView, self);
  RTR_TRY(view);
  const size_t stride = view->stride ? view->stride : elemSize;
  if (stride < elemSize)
    return ctx.error(jsonPath("bufferViews", size_t(a.bufferView)),
                     "byteStride " + num(stride) + " is smaller than accessor " + std::to_string(index) +
                         "'s element size " + num(elemSize));
  if (!fits(view->size, a.byteOffset, stride, a.count, elemSize))
    return ctx.error(self, "byteOffset " + num(a.byteOffset) + " + byteStride " + num(stride) + " x (count " +
                               num(a.count) + " - 1) + element size " + num(elemSize) +
                               " exceeds bufferView " + std::to_string(a.bufferView) + "'s byteLength " +
                               num(view->size));
  return Bytes{view->data + a.byteOffset, view->size - a.byteOffset, stride};
}

// A sparse accessor's index and value arrays (glTF 2.0 §3.6.2.3), checked to lie in their buffer views.
struct Sparse {
  const uint8_t* indices = nullptr;
  int indexSize = 0;
  const uint8_t* values = nullptr;
  size_t count = 0;
};

Result<Sparse> sparseLayout(const Context& ctx, const tinygltf::Accessor& a, int index, size_t elemSize) {
  const std::string where = jsonPath("accessors", size_t(index)) + ".sparse";
  const auto& s = a.sparse;
  if (s.count < 1 || size_t(s.count) > a.count)
    return ctx.error(where, "count " + std::to_string(s.count) +
                                " must be between 1 and the accessor's count " + num(a.count));
  const int type = s.indices.componentType;
  if (type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
      type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
    return ctx.error(where + ".indices",
                     "componentType must be UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT");
  if (s.indices.byteOffset < 0 || s.values.byteOffset < 0)
    return ctx.error(where, "byteOffset must not be negative");
  auto indices = viewBytes(ctx, s.indices.bufferView, where + ".indices");
  RTR_TRY(indices);
  auto values = viewBytes(ctx, s.values.bufferView, where + ".values");
  RTR_TRY(values);
  Sparse out{indices->data + s.indices.byteOffset, componentSize(type), values->data + s.values.byteOffset,
             size_t(s.count)};
  if (!fits(indices->size, size_t(s.indices.byteOffset), size_t(out.indexSize), out.count,
            size_t(out.indexSize)))
    return ctx.error(where + ".indices",
                     std::to_string(out.count) + " indices do not fit in their bufferView");
  if (!fits(values->size, size_t(s.values.byteOffset), elemSize, out.count, elemSize))
    return ctx.error(where + ".values", std::to_string(out.count) + " values do not fit in their bufferView");
  return out;
}

// Sparse substitution: `count` (index, value) pairs replace elements of the base.
Result<void> applySparse(const Context& ctx, const tinygltf::Accessor& a, int index, FloatArray& out) {
  const size_t compSize = size_t(componentSize(a.componentType));
  const size_t elemSize = size_t(out.components) * compSize;
  auto sparse = sparseLayout(ctx, a, index, elemSize);
  RTR_TRY(sparse);
  const std::string where = jsonPath("accessors", size_t(index)) + ".sparse.indices";
  int64_t previous = -1;
  for (size_t k = 0; k < sparse->count; ++k) {
    const uint32_t target = readUnsigned(sparse->indices + k * size_t(sparse->indexSize), sparse->indexSize);
    if (target >= out.count)
      return ctx.error(where,
                       "index " + std::to_string(target) + " is out of range (count " + num(out.count) + ")");
    if (int64_t(target) <= previous)
      return ctx.error(where, "indices must strictly increase (index " + std::to_string(k) + ")");
    previous = target;
    const uint8_t* src = sparse->values + k * elemSize;
    for (int c = 0; c < out.components; ++c)
      out.values[size_t(target) * size_t(out.components) + size_t(c)] =
          readComponent(src + size_t(c) * compSize, a.componentType, a.normalized);
  }
  return {};
}

} // namespace

Result<size_t> accessorCount(const Context& ctx, int index, const std::string& where) {
  if (index < 0 || size_t(index) >= ctx.model.accessors.size())
    return ctx.error(where, "accessor " + std::to_string(index) + " does not exist (the file has " +
                                std::to_string(ctx.model.accessors.size()) + ")");
  const tinygltf::Accessor& a = ctx.model.accessors[size_t(index)];
  if (a.count == 0) return ctx.error(jsonPath("accessors", size_t(index)), "count must be at least 1");
  return a.count;
}

Result<void> checkAllAccessors(const Context& ctx) {
  for (size_t i = 0; i < ctx.model.accessors.size(); ++i) {
    const tinygltf::Accessor& a = ctx.model.accessors[i];
    const std::string self = jsonPath("accessors", i);
    if (a.count == 0) return ctx.error(self, "count must be at least 1");
    const size_t elemSize = elementSize(a.type, a.componentType);
    if (elemSize == 0)
      return ctx.error(self, "unsupported component type " + componentName(a.componentType) + " or type " +
                                 typeName(a.type));
    if (a.bufferView >= 0) RTR_TRY(locate(ctx, a, int(i), elemSize));
    if (a.sparse.isSparse) RTR_TRY(sparseLayout(ctx, a, int(i), elemSize));
  }
  return {};
}

Result<FloatArray> readFloats(Context& ctx, int index, const std::string& where,
                              std::initializer_list<int> types, std::initializer_list<ComponentRule> rules) {
  auto count = accessorCount(ctx, index, where);
  RTR_TRY(count);
  const tinygltf::Accessor& a = ctx.model.accessors[size_t(index)];
  RTR_TRY(checkFormat(ctx, a, index, where, types, rules));
  const std::string self = jsonPath("accessors", size_t(index));
  // Safety net: callers charge the budget first, but no single accessor may exceed it either.
  if (*count > kMaxTotalVertices)
    return ctx.error(self, "count " + num(*count) + " exceeds this importer's limit of " +
                               num(kMaxTotalVertices) + " elements");
  FloatArray out;
  out.components = readComponents(a.type);
  out.count = *count;
  const size_t compSize = size_t(componentSize(a.componentType));
  const size_t elemSize = size_t(out.components) * compSize;
  if (a.bufferView >= 0) {
    auto bytes = locate(ctx, a, index, elemSize);
    RTR_TRY(bytes);
    out.values.resize(out.count * size_t(out.components));
    for (size_t i = 0; i < out.count; ++i) {
      const uint8_t* src = bytes->data + i * bytes->stride;
      for (int c = 0; c < out.components; ++c)
        out.values[i * size_t(out.components) + size_t(c)] =
            readComponent(src + size_t(c) * compSize, a.componentType, a.normalized);
    }
  } else {
    out.values.assign(out.count * size_t(out.components), 0.0f); // no bufferView: zeros (§3.6.2.3)
  }
  if (a.sparse.isSparse) RTR_TRY(applySparse(ctx, a, index, out));
  return out;
}

Result<std::vector<uint32_t>> readIndices(Context& ctx, int index, const std::string& where,
                                          size_t vertexCount) {
  auto count = accessorCount(ctx, index, where);
  RTR_TRY(count);
  const tinygltf::Accessor& a = ctx.model.accessors[size_t(index)];
  RTR_TRY(checkFormat(ctx, a, index, where, {TINYGLTF_TYPE_SCALAR},
                      {{TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, NormalizedRule::Forbidden},
                       {TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, NormalizedRule::Forbidden},
                       {TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, NormalizedRule::Forbidden}}));
  const std::string self = jsonPath("accessors", size_t(index));
  if (a.sparse.isSparse) return ctx.error(where, "sparse index accessors are not supported");
  if (*count > kMaxTotalIndices)
    return ctx.error(self, "count " + num(*count) + " exceeds this importer's limit of " +
                               num(kMaxTotalIndices) + " indices");
  if (a.bufferView < 0) return ctx.error(self, "an index accessor needs a bufferView");
  const size_t size = size_t(componentSize(a.componentType));
  auto bytes = locate(ctx, a, index, size);
  RTR_TRY(bytes);
  std::vector<uint32_t> out(*count);
  for (size_t i = 0; i < out.size(); ++i) {
    out[i] = readUnsigned(bytes->data + i * bytes->stride, int(size));
    if (out[i] >= vertexCount)
      return ctx.error(where, "index " + std::to_string(out[i]) + " at position " + std::to_string(i) +
                                  " is out of range (the primitive has " + num(vertexCount) + " vertices)");
  }
  return out;
}

} // namespace rtr::scene::gltf
