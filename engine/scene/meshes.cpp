#include "scene/meshes.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>
#include <map>
#include <string>
#include <tuple>
#include <vector>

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

Mesh makeCylinder(float radius, float height, int slices, bool caps, int stacks) {
  radius = positiveOr(radius, 0.5f);
  height = positiveOr(height, 1.0f);
  const int S = std::max(slices, 3), R = std::max(stacks, 1);
  Mesh m;
  m.name = R == 1 ? fmt("cylinder(r=%g,h=%g,%g,%g)", radius, height, S, caps ? 1 : 0)
                  : fmt("cylinder(r=%g,h=%g,%g,%g", radius, height, S, caps ? 1 : 0) + fmt(",%g)", R);
  const float y0 = -0.5f * height, y1 = 0.5f * height;
  // Vertex (slice j, ring i) = j * (R + 1) + i, ring 0 at the bottom: with one stack this is the layout
  // of the original two-ring cylinder (2j bottom, 2j + 1 top), so existing scenes draw the same triangles.
  for (int j = 0; j <= S; ++j) {
    const float theta = 2.0f * kPi * float(j) / float(S);
    const glm::vec3 n(std::cos(theta), 0.0f, -std::sin(theta));
    const float u = float(j) / float(S);
    for (int i = 0; i <= R; ++i) {
      const float t = float(i) / float(R);
      const float y = i == R ? y1 : y0 + t * height;
      m.vertices.push_back(vertex(radius * n + glm::vec3(0, y, 0), n, {u, 1.0f - t}));
    }
  }
  auto v = [R](int j, int i) { return u32(j * (R + 1) + i); };
  for (int j = 0; j < S; ++j)
    for (int i = 0; i < R; ++i) {
      const uint32_t b0 = v(j, i), t0 = v(j, i + 1), b1 = v(j + 1, i), t1 = v(j + 1, i + 1);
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

void addAxisBones(Mesh& mesh, int bones) {
  const int N = std::max(bones, 1);
  const float y0 = mesh.boundsMin.y, length = (mesh.boundsMax.y - mesh.boundsMin.y) / float(N);
  mesh.joints.assign(mesh.vertices.size(), glm::u16vec4(0));
  mesh.weights.assign(mesh.vertices.size(), glm::vec4(1.0f, 0.0f, 0.0f, 0.0f));
  if (!(length > 0.0f)) return;
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    // Position in bone lengths above the first bone's centre: bone k's centre is at s = k.
    const float s = (mesh.vertices[i].position.y - y0) / length - 0.5f;
    if (s <= 0.0f || N == 1) continue; // bone 0 alone
    if (s >= float(N - 1)) {
      mesh.joints[i] = glm::u16vec4(uint16_t(N - 1), 0, 0, 0);
      continue;
    }
    const int k = std::min(int(std::floor(s)), N - 2);
    const float w = s - float(k);
    mesh.joints[i] = glm::u16vec4(uint16_t(k), uint16_t(k + 1), 0, 0);
    mesh.weights[i] = glm::vec4(1.0f - w, w, 0.0f, 0.0f);
  }
}

namespace {

// Vertex normals of `mesh`'s triangles at `positions`: the area-weighted mean of the faces around each
// point, with vertices at the same point (seams, poles) welded so the surface shades without a crease.
std::vector<glm::vec3> weldedNormals(const Mesh& mesh, const std::vector<glm::vec3>& positions) {
  std::map<std::tuple<long long, long long, long long>, size_t> cellOf;
  std::vector<size_t> group(positions.size());
  auto q = [](float v) { return std::llround(double(v) * 1e5); }; // 10 µm cells for unit-sized meshes
  for (size_t i = 0; i < positions.size(); ++i) {
    const glm::vec3& p = mesh.vertices[i].position;
    group[i] = cellOf.emplace(std::make_tuple(q(p.x), q(p.y), q(p.z)), cellOf.size()).first->second;
  }
  std::vector<glm::vec3> sum(cellOf.size(), glm::vec3(0.0f));
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const uint32_t a = mesh.indices[t], b = mesh.indices[t + 1], c = mesh.indices[t + 2];
    const glm::vec3 n = glm::cross(positions[b] - positions[a], positions[c] - positions[a]); // 2 x area
    for (uint32_t v : {a, b, c}) sum[group[v]] += n;
  }
  std::vector<glm::vec3> out(positions.size());
  for (size_t i = 0; i < positions.size(); ++i) {
    const glm::vec3 n = sum[group[i]];
    out[i] = glm::length(n) > 0.0f ? glm::normalize(n) : mesh.vertices[i].normal;
  }
  return out;
}

} // namespace

void addProjectedMorphTarget(Mesh& mesh, MorphShape shape, float size) {
  MorphTarget target;
  target.position.resize(mesh.vertices.size());
  target.normal.resize(mesh.vertices.size());
  std::vector<glm::vec3> moved(mesh.vertices.size());
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    const glm::vec3 p = mesh.vertices[i].position;
    if (shape == MorphShape::Sphere) {
      const float len = glm::length(p);
      moved[i] = len > 0.0f ? p * (size / len) : p;
    } else {
      const glm::vec3 a = glm::abs(p);
      const float m = std::max({a.x, a.y, a.z}); // the face the ray through p leaves the cube by
      moved[i] = m > 0.0f ? p * (0.5f * size / m) : p;
    }
  }
  // A sphere's normal is known exactly; the cube's comes from the moved triangles, because a mesh whose
  // triangles cut across the cube's edges (a UV sphere's do) shades with bands if its vertices take the
  // faces' normals: the triangles astride an edge would interpolate two unrelated normals.
  const std::vector<glm::vec3> normals =
      shape == MorphShape::Cube ? weldedNormals(mesh, moved) : std::vector<glm::vec3>();
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    const gfx::Vertex& v = mesh.vertices[i];
    const float len = glm::length(moved[i]);
    const glm::vec3 n = shape == MorphShape::Cube ? normals[i] : (len > 0.0f ? moved[i] / len : v.normal);
    target.position[i] = moved[i] - v.position;
    target.normal[i] = n - v.normal;
  }
  mesh.morphTargets.push_back(std::move(target));
  mesh.defaultWeights.push_back(0.0f);
}

} // namespace rtr::scene
