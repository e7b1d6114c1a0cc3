// Flat normals for glTF primitives without NORMAL (see gltf_normals.h).
#include "scene/gltf_normals.h"

#include <cmath>
#include <glm/geometric.hpp>

namespace rtr::scene::gltf {
namespace {

using gfx::PrimitiveTopology;

// Copies of one vertex searched before another copy is made: bounds the work for a vertex shared by very
// many differently-facing triangles (a pole), at the cost of a few redundant copies there.
constexpr int kMaxCopiesSearched = 8;
// Two face normals are "the same" when they differ by less than ~0.25 degrees.
constexpr float kSameNormalCos = 0.99999f;

// The triangles of a list/strip/fan as an index list, in Vulkan's vertex order (strip triangle i is
// {i, i+1+i%2, i+2-i%2}, fan triangle i is {i+1, i+2, 0}), so the winding, and thus the face normal, is
// the one the rasterizer sees.
std::vector<uint32_t> triangleCorners(const Mesh& mesh) {
  const size_t n = mesh.indices.empty() ? mesh.vertices.size() : mesh.indices.size();
  auto at = [&](size_t k) { return mesh.indices.empty() ? uint32_t(k) : mesh.indices[k]; };
  std::vector<uint32_t> out;
  if (mesh.topology == PrimitiveTopology::TriangleList) {
    for (size_t k = 0; k < n / 3 * 3; ++k) out.push_back(at(k)); // a trailing partial triangle is dropped
  } else {
    for (size_t i = 0; i + 2 < n; ++i) {
      if (mesh.topology == PrimitiveTopology::TriangleStrip) {
        out.insert(out.end(), {at(i), at(i + 1 + i % 2), at(i + 2 - i % 2)});
      } else {
        out.insert(out.end(), {at(i + 1), at(i + 2), at(0)});
      }
    }
  }
  return out;
}

bool faceNormal(const glm::vec3& p0, const glm::vec3& p1, const glm::vec3& p2, glm::vec3& n) {
  const glm::vec3 c = glm::cross(p1 - p0, p2 - p0);
  const float len = glm::length(c);
  if (!(len > 0.0f) || !std::isfinite(len)) return false; // degenerate or non-finite
  n = c / len;
  return true;
}

} // namespace

Result<void> makeFlatNormals(Context& ctx, Mesh& mesh, const std::string& where,
                             std::vector<uint32_t>* copiedFrom) {
  auto& v = mesh.vertices;
  if (mesh.topology == PrimitiveTopology::TriangleList && mesh.indices.empty()) {
    for (size_t k = 0; k + 3 <= v.size(); k += 3) {
      glm::vec3 n;
      if (faceNormal(v[k].position, v[k + 1].position, v[k + 2].position, n))
        v[k].normal = v[k + 1].normal = v[k + 2].normal = n;
    }
    return {};
  }
  if (mesh.topology != PrimitiveTopology::TriangleList) {
    const size_t n = mesh.indices.empty() ? v.size() : mesh.indices.size();
    RTR_TRY(ctx.chargeIndices(n > 2 ? 3 * (n - 2) : 0, where));
  }
  std::vector<uint32_t> corners = triangleCorners(mesh);
  // nextCopy[u]: the next copy of the same original vertex (a singly linked chain), or -1.
  std::vector<int64_t> nextCopy(v.size(), -1);
  std::vector<bool> assigned(v.size(), false);
  for (size_t t = 0; t + 3 <= corners.size(); t += 3) {
    glm::vec3 n;
    if (!faceNormal(v[corners[t]].position, v[corners[t + 1]].position, v[corners[t + 2]].position, n))
      continue;
    for (size_t c = t; c < t + 3; ++c) {
      const uint32_t original = corners[c];
      if (!assigned[original]) {
        v[original].normal = n;
        assigned[original] = true;
        continue;
      }
      int64_t u = original;
      int searched = 0;
      for (; u >= 0 && searched < kMaxCopiesSearched; u = nextCopy[size_t(u)], ++searched)
        if (glm::dot(v[size_t(u)].normal, n) > kSameNormalCos) break;
      if (u >= 0 && searched < kMaxCopiesSearched) {
        corners[c] = uint32_t(u);
        continue;
      }
      RTR_TRY(ctx.chargeVertices(1, where));
      gfx::Vertex copy = v[original];
      copy.normal = n;
      v.push_back(copy);
      if (copiedFrom) copiedFrom->push_back(original);
      nextCopy.push_back(nextCopy[original]);
      assigned.push_back(true);
      nextCopy[original] = int64_t(v.size() - 1);
      corners[c] = uint32_t(v.size() - 1);
    }
  }
  mesh.indices = std::move(corners);
  mesh.topology = PrimitiveTopology::TriangleList;
  return {};
}

} // namespace rtr::scene::gltf
