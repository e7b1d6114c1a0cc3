// glTF primitive -> scene::Mesh (see gltf_mesh.h).
#include "scene/gltf_mesh.h"

#include "scene/gltf_accessor.h"
#include "scene/gltf_blend.h"
#include "scene/gltf_normals.h"

#include <glm/common.hpp>

namespace rtr::scene::gltf {
namespace {

using gfx::PrimitiveTopology;
using N = NormalizedRule;

constexpr int kFloat = TINYGLTF_COMPONENT_TYPE_FLOAT;
constexpr int kByte = TINYGLTF_COMPONENT_TYPE_BYTE;
constexpr int kUByte = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
constexpr int kShort = TINYGLTF_COMPONENT_TYPE_SHORT;
constexpr int kUShort = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;

struct Topology {
  PrimitiveTopology topology;
  bool lineLoop = false;
};

Result<Topology> topologyOf(const Context& ctx, int mode, const std::string& where) {
  switch (mode) {
  case TINYGLTF_MODE_POINTS:
    return Topology{PrimitiveTopology::PointList};
  case TINYGLTF_MODE_LINE:
    return Topology{PrimitiveTopology::LineList};
  case TINYGLTF_MODE_LINE_LOOP:
    return Topology{PrimitiveTopology::LineStrip, true};
  case TINYGLTF_MODE_LINE_STRIP:
    return Topology{PrimitiveTopology::LineStrip};
  case TINYGLTF_MODE_TRIANGLES:
    return Topology{PrimitiveTopology::TriangleList};
  case TINYGLTF_MODE_TRIANGLE_STRIP:
    return Topology{PrimitiveTopology::TriangleStrip};
  case TINYGLTF_MODE_TRIANGLE_FAN:
    return Topology{PrimitiveTopology::TriangleFan};
  default:
    return ctx.error(where + ".mode", "unsupported primitive mode " + std::to_string(mode));
  }
}

bool isTriangles(PrimitiveTopology t) {
  return t == PrimitiveTopology::TriangleList || t == PrimitiveTopology::TriangleStrip ||
         t == PrimitiveTopology::TriangleFan;
}

// Reads an optional attribute after checking it has one element per vertex; empty when absent.
Result<FloatArray> readAttribute(Context& ctx, const tinygltf::Primitive& prim, const std::string& name,
                                 const std::string& where, size_t vertexCount,
                                 std::initializer_list<int> types,
                                 std::initializer_list<ComponentRule> rules) {
  const auto it = prim.attributes.find(name);
  if (it == prim.attributes.end()) return FloatArray{};
  const std::string at = where + ".attributes." + name;
  auto count = accessorCount(ctx, it->second, at);
  RTR_TRY(count);
  if (*count != vertexCount)
    return ctx.error(at, "accessor " + std::to_string(it->second) + " has " + std::to_string(*count) +
                             " elements but POSITION has " + std::to_string(vertexCount));
  return readFloats(ctx, it->second, at, types, rules);
}

void computeLocalBounds(Mesh& mesh) {
  if (mesh.vertices.empty()) return;
  mesh.boundsMin = mesh.boundsMax = mesh.vertices[0].position;
  for (const gfx::Vertex& v : mesh.vertices) {
    mesh.boundsMin = glm::min(mesh.boundsMin, v.position);
    mesh.boundsMax = glm::max(mesh.boundsMax, v.position);
  }
}

std::string meshName(const tinygltf::Mesh& m, size_t meshIndex, size_t primitiveIndex) {
  std::string name = m.name.empty() ? std::string("mesh") + std::to_string(meshIndex) : m.name;
  if (m.primitives.size() > 1) (name += '#') += std::to_string(primitiveIndex);
  return name;
}

// The accepted formats of TEXCOORD_n: float or (normalized) 8/16-bit integers (KHR_mesh_quantization).
Result<FloatArray> readTexcoord(Context& ctx, const tinygltf::Primitive& prim, int set,
                                const std::string& where, size_t vertexCount) {
  return readAttribute(ctx, prim, "TEXCOORD_" + std::to_string(set), where, vertexCount, {TINYGLTF_TYPE_VEC2},
                       {{kFloat, N::Forbidden},
                        {kUByte, N::Either},
                        {kUShort, N::Either},
                        {kByte, N::Either},
                        {kShort, N::Either}});
}

// Fills `mesh.vertices` from POSITION, NORMAL, COLOR_0 and TEXCOORD_0, and `mesh.uv1` from TEXCOORD_1;
// returns whether NORMAL was present.
Result<bool> readVertices(Context& ctx, const tinygltf::Primitive& prim, const std::string& where,
                          Mesh& mesh) {
  const auto pos = prim.attributes.find("POSITION");
  if (pos == prim.attributes.end()) return ctx.error(where + ".attributes", "POSITION is missing");
  const std::string posWhere = where + ".attributes.POSITION";
  auto count = accessorCount(ctx, pos->second, posWhere);
  RTR_TRY(count);
  RTR_TRY(ctx.chargeVertices(*count, posWhere));
  // KHR_mesh_quantization allows 8/16-bit positions, normals and texture coordinates.
  auto positions = readFloats(ctx, pos->second, posWhere, {TINYGLTF_TYPE_VEC3},
                              {{kFloat, N::Forbidden},
                               {kByte, N::Either},
                               {kUByte, N::Either},
                               {kShort, N::Either},
                               {kUShort, N::Either}});
  RTR_TRY(positions);
  auto normals = readAttribute(ctx, prim, "NORMAL", where, *count, {TINYGLTF_TYPE_VEC3},
                               {{kFloat, N::Forbidden}, {kByte, N::Required}, {kShort, N::Required}});
  RTR_TRY(normals);
  auto colors = readAttribute(ctx, prim, "COLOR_0", where, *count, {TINYGLTF_TYPE_VEC3, TINYGLTF_TYPE_VEC4},
                              {{kFloat, N::Forbidden}, {kUByte, N::Required}, {kUShort, N::Required}});
  RTR_TRY(colors);
  auto uvs = readTexcoord(ctx, prim, 0, where, *count);
  RTR_TRY(uvs);
  auto uvs1 = readTexcoord(ctx, prim, 1, where, *count);
  RTR_TRY(uvs1);
  mesh.uv1.resize(uvs1->count);
  for (size_t i = 0; i < uvs1->count; ++i) mesh.uv1[i] = {uvs1->values[i * 2], uvs1->values[i * 2 + 1]};
  mesh.vertices.resize(*count);
  for (size_t i = 0; i < *count; ++i) {
    gfx::Vertex& v = mesh.vertices[i];
    const float* p = &positions->values[i * 3];
    v.position = {p[0], p[1], p[2]};
    if (normals->count)
      v.normal = {normals->values[i * 3], normals->values[i * 3 + 1], normals->values[i * 3 + 2]};
    if (colors->count) {
      const float* c = &colors->values[i * size_t(colors->components)];
      v.color = {c[0], c[1], c[2], colors->components == 4 ? c[3] : 1.0f};
    }
    if (uvs->count) v.uv0 = {uvs->values[i * 2], uvs->values[i * 2 + 1]};
  }
  return normals->count != 0;
}

// LINE_LOOP -> LINE_STRIP: the strip returns to the first vertex.
Result<void> closeLineLoop(Context& ctx, Mesh& mesh, const std::string& where) {
  if (mesh.indices.empty()) {
    RTR_TRY(ctx.chargeIndices(mesh.vertices.size() + 1, where));
    mesh.indices.resize(mesh.vertices.size());
    for (size_t i = 0; i < mesh.indices.size(); ++i) mesh.indices[i] = uint32_t(i);
  } else {
    RTR_TRY(ctx.chargeIndices(1, where));
  }
  mesh.indices.push_back(mesh.indices.front());
  return {};
}

} // namespace

Result<Mesh> convertPrimitive(Context& ctx, size_t meshIndex, size_t primitiveIndex) {
  const tinygltf::Mesh& gm = ctx.model.meshes[meshIndex];
  const tinygltf::Primitive& prim = gm.primitives[primitiveIndex];
  const std::string where =
      jsonPath("meshes", meshIndex) + ".primitives[" + std::to_string(primitiveIndex) + "]";
  auto topology = topologyOf(ctx, prim.mode, where);
  RTR_TRY(topology);
  Mesh mesh;
  mesh.name = meshName(gm, meshIndex, primitiveIndex);
  mesh.topology = topology->topology;
  auto hasNormals = readVertices(ctx, prim, where, mesh);
  RTR_TRY(hasNormals);
  if (prim.indices >= 0) {
    auto count = accessorCount(ctx, prim.indices, where + ".indices");
    RTR_TRY(count);
    RTR_TRY(ctx.chargeIndices(*count, where + ".indices"));
    auto indices = readIndices(ctx, prim.indices, where + ".indices", mesh.vertices.size());
    RTR_TRY(indices);
    mesh.indices = std::move(*indices);
  }
  if (topology->lineLoop) RTR_TRY(closeLineLoop(ctx, mesh, where));
  RTR_TRY(readSkinAttributes(ctx, prim, where, mesh));
  RTR_TRY(readMorphTargets(ctx, meshIndex, primitiveIndex, mesh));
  if (!*hasNormals && isTriangles(mesh.topology)) {
    const size_t originalCount = mesh.vertices.size();
    std::vector<uint32_t> copiedFrom;
    RTR_TRY(makeFlatNormals(ctx, mesh, where, &copiedFrom));
    extendBlendData(mesh, originalCount, copiedFrom);
    if (mesh.uv1.size() == originalCount)
      for (uint32_t from : copiedFrom) mesh.uv1.push_back(mesh.uv1[from]);
  }
  computeLocalBounds(mesh);
  return mesh;
}

} // namespace rtr::scene::gltf
