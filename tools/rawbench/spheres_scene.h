#pragma once
// The data of benchmark scene `spheres-N`, written straight from /work/shared/bench/spheres.md so that this
// program and the engine do the same work. No Vulkan here.
#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

namespace rtr::rawbench {

inline constexpr float kSphereRadius = 0.4f;
inline constexpr int kSphereSlices = 32;                                                  // S
inline constexpr int kSphereStacks = 16;                                                  // T
inline constexpr uint32_t kSphereVertexCount = (kSphereStacks + 1) * (kSphereSlices + 1); // 561
inline constexpr uint32_t kSphereIndexCount = 2880; // 960 triangles, no degenerate pole triangles

struct SphereVertex {
  glm::vec3 position;
  glm::vec3 normal;
};
static_assert(sizeof(SphereVertex) == 24, "interleaved float3 position, float3 normal");

struct SphereMesh {
  std::vector<SphereVertex> vertices; // v(i,j) = i*(S+1) + j
  std::vector<uint16_t> indices;      // triangle list, counter-clockwise seen from outside
};

SphereMesh buildSphereMesh();

// o_k = (ix - (n-1)/2, iy - (n-1)/2, 0) for k = iy*n + ix, in draw order.
std::vector<glm::vec3> gridOffsets(int n);

// d = ((n-1)/2) / tan(22.5 deg) + r / sin(22.5 deg): the top and bottom rows touch the frustum.
float cameraDistance(int n);

struct SpheresCamera {
  glm::mat4 viewProj; // P * V with P[1][1] negated (world +Y up in the Y-down framebuffer)
  glm::vec4 eye;      // (0, 0, d, 1)
};

SpheresCamera spheresCamera(int n, int width, int height);

} // namespace rtr::rawbench
