#include "scene/meshes.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>
#include <string>

// Conventions shared by every generator: the angle theta around +Y starts at +X and turns toward -Z,
// so (cos theta, ., -sin theta) is counter-clockwise seen from above (+Y); seams and poles are duplicated
// so that uv0 is continuous per triangle; every triangle is counter-clockwise seen from outside.
// Out-of-range arguments are clamped to the smallest valid mesh (the file parsers reject them earlier).

namespace rtr::scene {

namespace {

constexpr float kPi = 3.14159265358979323846f;

gfx::Vertex vertex(glm::vec3 p, glm::vec3 n, glm::vec2 uv) {
  gfx::Vertex v;
  v.position = p;
  v.normal = glm::normalize(n);
  v.color = glm::vec4(1.0f);
  v.uv0 = uv;
  return v;
}

uint32_t u32(int i) {
  return static_cast<uint32_t>(i);
}

std::string fmt(const char* format, double a, double b = 0, double c = 0, double d = 0) {
  char buf[128];
  std::snprintf(buf, sizeof buf, format, a, b, c, d);
  return buf;
}

float positiveOr(float v, float fallback) {
  return std::isfinite(v) && v > 0.0f ? v : fallback;
}

} // namespace

void computeBounds(Mesh& mesh) {
  if (mesh.vertices.empty()) {
    mesh.boundsMin = mesh.boundsMax = glm::vec3(0.0f);
    return;
  }
  mesh.boundsMin = mesh.boundsMax = mesh.vertices[0].position;
  for (const gfx::Vertex& v : mesh.vertices) {
    mesh.boundsMin = glm::min(mesh.boundsMin, v.position);
    mesh.boundsMax = glm::max(mesh.boundsMax, v.position);
  }
}

Mesh makeCube(float size) {
  size = positiveOr(size, 1.0f);
  Mesh m;
  m.name = fmt("cube(%g)", size);
  const float h = 0.5f * size;
  // Per face: outward normal n and in-face axes u, v with u x v = n, so corners listed (-u-v), (+u-v),
  // (+u+v), (-u+v) run counter-clockwise seen from outside.
  struct Face {
    glm::vec3 n, u, v;
  };
  const Face faces[6] = {
      {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}}, {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
      {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}}, {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
      {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},  {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}},
  };
  const float corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  for (const Face& f : faces) {
    const uint32_t base = u32(int(m.vertices.size()));
    for (const auto& c : corners) {
      glm::vec3 p = h * (f.n + c[0] * f.u + c[1] * f.v);
      // uv: u along +u, v down the face (image row 0 at the top, as glTF).
      m.vertices.push_back(vertex(p, f.n, {0.5f * (c[0] + 1.0f), 0.5f * (1.0f - c[1])}));
    }
    for (uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) m.indices.push_back(base + i);
  }
  computeBounds(m);
  return m;
}

// Follows /work/shared/bench/spheres.md exactly (vertex order, normal formula, index emission) so the
// benchmark scene and the engine draw the same triangles.
Mesh makeUvSphere(float radius, int slices, int stacks) {
  radius = positiveOr(radius, 0.5f);
  const int S = std::max(slices, 3), T = std::max(stacks, 2);
  Mesh m;
  m.name = fmt("sphere(r=%g,%gx%g)", radius, S, T);
  m.vertices.reserve(size_t(T + 1) * size_t(S + 1));
  for (int i = 0; i <= T; ++i) {
    const float phi = kPi * float(i) / float(T);
    for (int j = 0; j <= S; ++j) {
      const float theta = 2.0f * kPi * float(j) / float(S);
      glm::vec3 n(std::sin(phi) * std::cos(theta), std::cos(phi), -std::sin(phi) * std::sin(theta));
      m.vertices.push_back(vertex(radius * n, n, {float(j) / float(S), float(i) / float(T)}));
    }
  }
  auto v = [S](int i, int j) { return u32(i * (S + 1) + j); };
  for (int i = 0; i < T; ++i)
    for (int j = 0; j < S; ++j) {
      const uint32_t a = v(i, j), b = v(i + 1, j), c = v(i + 1, j + 1), d = v(i, j + 1);
      if (i != 0) m.indices.insert(m.indices.end(), {a, b, d});
      if (i != T - 1) m.indices.insert(m.indices.end(), {d, b, c});
    }
  computeBounds(m);
  return m;
}

Mesh makePlane(float sizeX, float sizeZ, int divisions) {
  sizeX = positiveOr(sizeX, 1.0f);
  sizeZ = positiveOr(sizeZ, 1.0f);
  const int D = std::max(divisions, 1);
  Mesh m;
  m.name = fmt("plane(%gx%g,%g)", sizeX, sizeZ, D);
  for (int iz = 0; iz <= D; ++iz)
    for (int ix = 0; ix <= D; ++ix) {
      const float s = float(ix) / float(D), t = float(iz) / float(D);
      // uv row 0 at -Z: the far edge is the top of the image when seen from above with -Z ahead.
      m.vertices.push_back(vertex({(s - 0.5f) * sizeX, 0.0f, (t - 0.5f) * sizeZ}, {0, 1, 0}, {s, t}));
    }
  auto v = [D](int ix, int iz) { return u32(iz * (D + 1) + ix); };
  for (int iz = 0; iz < D; ++iz)
    for (int ix = 0; ix < D; ++ix) {
      // (x,z) -> (x,z+1) -> (x+1,z) is counter-clockwise seen from +Y.
      const uint32_t p00 = v(ix, iz), p10 = v(ix + 1, iz), p01 = v(ix, iz + 1), p11 = v(ix + 1, iz + 1);
      m.indices.insert(m.indices.end(), {p00, p01, p10, p10, p01, p11});
    }
  computeBounds(m);
  return m;
}

Mesh makeTorus(float majorRadius, float minorRadius, int majorSegments, int minorSegments) {
  majorRadius = positiveOr(majorRadius, 0.5f);
  minorRadius = positiveOr(minorRadius, 0.2f);
  const int M = std::max(majorSegments, 3), N = std::max(minorSegments, 3);
  Mesh m;
  m.name = fmt("torus(%g,%g,%gx%g)", majorRadius, minorRadius, M, N);
  for (int i = 0; i <= M; ++i) {
    const float theta = 2.0f * kPi * float(i) / float(M);
    const glm::vec3 radial(std::cos(theta), 0.0f, -std::sin(theta));
    for (int j = 0; j <= N; ++j) {
      const float phi = 2.0f * kPi * float(j) / float(N); // around the tube, starting outward, then up
      const glm::vec3 n = std::cos(phi) * radial + glm::vec3(0.0f, std::sin(phi), 0.0f);
      m.vertices.push_back(
          vertex(majorRadius * radial + minorRadius * n, n, {float(i) / float(M), float(j) / float(N)}));
    }
  }
  auto v = [N](int i, int j) { return u32(i * (N + 1) + j); };
  for (int i = 0; i < M; ++i)
    for (int j = 0; j < N; ++j) {
      // Seen from outside, i grows to the right and j grows upward: a -> b -> c -> d is counter-clockwise.
      const uint32_t a = v(i, j), b = v(i + 1, j), c = v(i + 1, j + 1), d = v(i, j + 1);
      m.indices.insert(m.indices.end(), {a, b, c, a, c, d});
    }
  computeBounds(m);
  return m;
}

namespace {

// A flat disc at height y facing up (+Y) or down (-Y): a centre vertex and a ring of `slices` + 1.
void addCap(Mesh& m, float radius, float y, int slices, bool up) {
  const glm::vec3 n(0.0f, up ? 1.0f : -1.0f, 0.0f);
  const uint32_t centre = u32(int(m.vertices.size()));
  m.vertices.push_back(vertex({0.0f, y, 0.0f}, n, {0.5f, 0.5f}));
  for (int j = 0; j <= slices; ++j) {
    const float theta = 2.0f * kPi * float(j) / float(slices);
    const float c = std::cos(theta), s = std::sin(theta);
    // Planar uv seen from outside the cap (u right, v down).
    m.vertices.push_back(
        vertex({radius * c, y, -radius * s}, n, {0.5f + 0.5f * c, up ? 0.5f - 0.5f * s : 0.5f + 0.5f * s}));
  }
  for (int j = 0; j < slices; ++j) {
    const uint32_t r0 = centre + 1 + u32(j), r1 = r0 + 1;
    // theta grows counter-clockwise seen from +Y, so the top cap is (centre, r0, r1), the bottom reversed.
    if (up)
      m.indices.insert(m.indices.end(), {centre, r0, r1});
    else
      m.indices.insert(m.indices.end(), {centre, r1, r0});
  }
}

} // namespace

Mesh makeCylinder(float radius, float height, int slices, bool caps) {
  radius = positiveOr(radius, 0.5f);
  height = positiveOr(height, 1.0f);
  const int S = std::max(slices, 3);
  Mesh m;
  m.name = fmt("cylinder(r=%g,h=%g,%g,%g)", radius, height, S, caps ? 1 : 0);
  const float y0 = -0.5f * height, y1 = 0.5f * height;
  for (int j = 0; j <= S; ++j) {
    const float theta = 2.0f * kPi * float(j) / float(S);
    const glm::vec3 n(std::cos(theta), 0.0f, -std::sin(theta));
    const float u = float(j) / float(S);
    m.vertices.push_back(vertex(radius * n + glm::vec3(0, y0, 0), n, {u, 1.0f})); // 2j: bottom
    m.vertices.push_back(vertex(radius * n + glm::vec3(0, y1, 0), n, {u, 0.0f})); // 2j+1: top
  }
  for (int j = 0; j < S; ++j) {
    const uint32_t b0 = u32(2 * j), t0 = b0 + 1, b1 = b0 + 2, t1 = b0 + 3;
    m.indices.insert(m.indices.end(), {b0, b1, t1, b0, t1, t0});
  }
  if (caps) {
    addCap(m, radius, y1, S, true);
    addCap(m, radius, y0, S, false);
  }
  computeBounds(m);
  return m;
}

Mesh makeCone(float radius, float height, int slices, bool cap) {
  radius = positiveOr(radius, 0.5f);
  height = positiveOr(height, 1.0f);
  const int S = std::max(slices, 3);
  Mesh m;
  m.name = fmt("cone(r=%g,h=%g,%g,%g)", radius, height, S, cap ? 1 : 0);
  const float y0 = -0.5f * height, y1 = 0.5f * height;
  // Smooth side normal at angle theta: perpendicular to the slant, (h cos, r, -h sin) before normalising.
  auto sideNormal = [&](float theta) {
    return glm::vec3(height * std::cos(theta), radius, -height * std::sin(theta));
  };
  for (int j = 0; j <= S; ++j) {
    const float theta = 2.0f * kPi * float(j) / float(S);
    m.vertices.push_back(vertex({radius * std::cos(theta), y0, -radius * std::sin(theta)}, sideNormal(theta),
                                {float(j) / float(S), 1.0f}));
  }
  // One apex vertex per slice, with the normal of the slice's middle: a single apex normal would be +Y,
  // which shades the tip as if it were flat.
  const uint32_t apexBase = u32(int(m.vertices.size()));
  for (int j = 0; j < S; ++j) {
    const float theta = 2.0f * kPi * (float(j) + 0.5f) / float(S);
    m.vertices.push_back(vertex({0.0f, y1, 0.0f}, sideNormal(theta), {(float(j) + 0.5f) / float(S), 0.0f}));
  }
  for (int j = 0; j < S; ++j) m.indices.insert(m.indices.end(), {u32(j), u32(j + 1), apexBase + u32(j)});
  if (cap) addCap(m, radius, y0, S, false);
  computeBounds(m);
  return m;
}

} // namespace rtr::scene
