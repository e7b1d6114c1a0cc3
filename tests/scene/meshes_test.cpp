// Procedural meshes: the benchmark sphere's exact layout (bench/spheres.md), and for every generator the
// properties the renderers rely on: counter-clockwise from outside, unit normals that agree with the winding,
// no degenerate triangles, closed surfaces where the shape is closed, and correct bounds.
#include "scene/meshes.h"

#include <cmath>
#include <functional>
#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <map>
#include <tuple>

namespace rtr::scene {
namespace {

constexpr float kPi = 3.14159265358979323846f;

glm::vec3 pos(const Mesh& m, uint32_t i) {
  return m.vertices[i].position;
}

// Outward direction of the surface at point p, from the shape's own geometry (not from the mesh's normals).
using Outward = std::function<glm::vec3(glm::vec3)>;

// Checks every triangle: valid indices, area not degenerate, winding normal agreeing with each of its
// vertex normals (dot > 0) and with the shape's outward direction at the centroid (dot > 0).
void checkTriangles(const Mesh& m, const Outward& outward, float minArea) {
  ASSERT_EQ(m.indices.size() % 3, 0u);
  ASSERT_FALSE(m.indices.empty());
  for (uint32_t i : m.indices) ASSERT_LT(i, m.vertices.size());
  int bad = 0;
  for (size_t t = 0; t < m.indices.size() && bad < 5; t += 3) {
    const uint32_t a = m.indices[t], b = m.indices[t + 1], c = m.indices[t + 2];
    const glm::vec3 cr = glm::cross(pos(m, b) - pos(m, a), pos(m, c) - pos(m, a));
    const float area = 0.5f * glm::length(cr);
    if (!(area > minArea)) {
      ADD_FAILURE() << m.name << ": triangle " << t / 3 << " degenerate, area " << area;
      ++bad;
      continue;
    }
    const glm::vec3 n = glm::normalize(cr);
    for (uint32_t v : {a, b, c})
      if (!(glm::dot(n, m.vertices[v].normal) > 0.0f)) {
        ADD_FAILURE() << m.name << ": triangle " << t / 3 << " winding normal disagrees with vertex " << v;
        ++bad;
      }
    const glm::vec3 centroid = (pos(m, a) + pos(m, b) + pos(m, c)) / 3.0f;
    if (!(glm::dot(n, outward(centroid)) > 0.0f)) {
      ADD_FAILURE() << m.name << ": triangle " << t / 3 << " is clockwise seen from outside";
      ++bad;
    }
  }
}

void checkNormalsAndColour(const Mesh& m) {
  for (const gfx::Vertex& v : m.vertices) {
    ASSERT_NEAR(glm::length(v.normal), 1.0f, 1e-5f) << m.name;
    ASSERT_EQ(v.color, glm::vec4(1.0f)) << m.name;
    ASSERT_TRUE(v.uv0.x >= 0.0f && v.uv0.x <= 1.0f && v.uv0.y >= 0.0f && v.uv0.y <= 1.0f) << m.name;
  }
}

// A closed, consistently wound surface uses every edge (after merging vertices at equal positions,
// seams and poles are duplicated) exactly once in each direction.
void checkClosed(const Mesh& m) {
  std::map<std::tuple<long, long, long>, int> weld;
  std::vector<int> id(m.vertices.size());
  for (size_t i = 0; i < m.vertices.size(); ++i) {
    const glm::vec3 p = m.vertices[i].position * 1e5f;
    auto key = std::make_tuple(std::lround(p.x), std::lround(p.y), std::lround(p.z));
    id[i] = weld.emplace(key, int(weld.size())).first->second;
  }
  std::map<std::pair<int, int>, int> directed;
  for (size_t t = 0; t < m.indices.size(); t += 3)
    for (int e = 0; e < 3; ++e) ++directed[{id[m.indices[t + e]], id[m.indices[t + (e + 1) % 3]]}];
  int problems = 0;
  for (const auto& [edge, count] : directed) {
    auto reverse = directed.find({edge.second, edge.first});
    if (count != 1 || reverse == directed.end() || reverse->second != 1) ++problems;
  }
  EXPECT_EQ(problems, 0) << m.name << ": edges not shared by exactly two oppositely wound triangles";
}

void expectBounds(const Mesh& m, glm::vec3 lo, glm::vec3 hi) {
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(m.boundsMin[k], lo[k], 1e-5f) << m.name << " axis " << k;
    EXPECT_NEAR(m.boundsMax[k], hi[k], 1e-5f) << m.name << " axis " << k;
  }
}

glm::vec3 fromCentre(glm::vec3 p) {
  return p;
}

TEST(Meshes, BenchmarkSphereFollowsTheSpec) {
  const int S = 32, T = 16;
  const float r = 0.4f;
  Mesh m = makeUvSphere(r, S, T);
  ASSERT_EQ(m.vertices.size(), 561u);
  ASSERT_EQ(m.indices.size(), 2880u);
  // Vertex v(i,j) = i*(S+1)+j at phi = pi*i/T, theta = 2*pi*j/S, n = (sin phi cos theta, cos phi, -sin phi
  // sin theta).
  for (int i : {0, 1, 5, 8, 15, 16})
    for (int j : {0, 1, 7, 16, 31, 32}) {
      const float phi = kPi * i / T, theta = 2 * kPi * j / S;
      const glm::vec3 n(std::sin(phi) * std::cos(theta), std::cos(phi), -std::sin(phi) * std::sin(theta));
      const gfx::Vertex& v = m.vertices[size_t(i * (S + 1) + j)];
      EXPECT_NEAR(glm::distance(v.normal, n), 0.0f, 1e-6f) << i << "," << j;
      EXPECT_NEAR(glm::distance(v.position, r * n), 0.0f, 1e-6f) << i << "," << j;
    }
  // Index emission, derived by hand from the spec: stack 0 emits only (d,b,c); stack 1 starts with (a,b,d),
  // (d,b,c); the last stack emits only (a,b,d).
  const std::vector<uint32_t> first = {1, 33, 34, 2, 34, 35};
  EXPECT_EQ(std::vector<uint32_t>(m.indices.begin(), m.indices.begin() + 6), first);
  const std::vector<uint32_t> stack1 = {33, 66, 34, 34, 66, 67};
  EXPECT_EQ(std::vector<uint32_t>(m.indices.begin() + 96, m.indices.begin() + 102), stack1);
  const std::vector<uint32_t> last = {526, 559, 527};
  EXPECT_EQ(std::vector<uint32_t>(m.indices.end() - 3, m.indices.end()), last);
}

TEST(Meshes, SphereCountsFollowTheFormula) {
  // (T+1)(S+1) vertices and 2*S*(T-1) triangles for any S, T.
  for (auto [S, T] : {std::pair{3, 2}, {8, 5}, {64, 31}}) {
    Mesh m = makeUvSphere(1.0f, S, T);
    EXPECT_EQ(m.vertices.size(), size_t((T + 1) * (S + 1)));
    EXPECT_EQ(m.indices.size(), size_t(3 * 2 * S * (T - 1)));
  }
}

TEST(Meshes, SphereIsOutwardClosedAndBounded) {
  Mesh m = makeUvSphere(0.4f, 32, 16);
  checkNormalsAndColour(m);
  checkTriangles(m, fromCentre, 1e-6f);
  checkClosed(m);
  expectBounds(m, glm::vec3(-0.4f), glm::vec3(0.4f));
  Mesh coarse = makeUvSphere(2.0f, 3, 2); // the smallest sphere: two rings of fans
  checkTriangles(coarse, fromCentre, 1e-6f);
  checkClosed(coarse);
}

TEST(Meshes, Cube) {
  Mesh m = makeCube(2.0f);
  EXPECT_EQ(m.vertices.size(), 24u);
  EXPECT_EQ(m.indices.size(), 36u);
  checkNormalsAndColour(m);
  // Outward for a cube: the dominant axis of the centroid.
  checkTriangles(
      m,
      [](glm::vec3 p) {
        glm::vec3 a = glm::abs(p);
        int k = a.x >= a.y && a.x >= a.z ? 0 : a.y >= a.z ? 1 : 2;
        glm::vec3 n(0.0f);
        n[k] = p[k] > 0 ? 1.0f : -1.0f;
        return n;
      },
      1e-3f);
  checkClosed(m);
  expectBounds(m, glm::vec3(-1.0f), glm::vec3(1.0f));
  for (const gfx::Vertex& v : m.vertices) // flat faces: each vertex normal is its face's axis
    EXPECT_NEAR(std::abs(glm::dot(v.position, v.normal)), 1.0f, 1e-6f);
}

TEST(Meshes, PlaneFacesUp) {
  Mesh m = makePlane(4.0f, 2.0f, 3);
  EXPECT_EQ(m.vertices.size(), 16u);
  EXPECT_EQ(m.indices.size(), 3u * 2 * 9);
  checkNormalsAndColour(m);
  checkTriangles(
      m, [](glm::vec3) { return glm::vec3(0, 1, 0); }, 1e-3f);
  expectBounds(m, {-2.0f, 0.0f, -1.0f}, {2.0f, 0.0f, 1.0f});
  for (const gfx::Vertex& v : m.vertices) EXPECT_EQ(v.normal, glm::vec3(0, 1, 0));
}

TEST(Meshes, Torus) {
  const float R = 1.0f, r = 0.25f;
  Mesh m = makeTorus(R, r, 24, 12);
  EXPECT_EQ(m.vertices.size(), size_t(25 * 13));
  checkNormalsAndColour(m);
  // Outward: away from the nearest point of the tube's centre circle.
  checkTriangles(
      m,
      [R](glm::vec3 p) {
        glm::vec3 ring = glm::vec3(p.x, 0, p.z);
        return p - R * glm::normalize(ring);
      },
      1e-5f);
  checkClosed(m);
  expectBounds(m, {-(R + r), -r, -(R + r)}, {R + r, r, R + r});
}

TEST(Meshes, CylinderWithAndWithoutCaps) {
  Mesh m = makeCylinder(0.5f, 2.0f, 16, true);
  checkNormalsAndColour(m);
  checkTriangles(m, fromCentre, 1e-5f);
  checkClosed(m);
  expectBounds(m, {-0.5f, -1.0f, -0.5f}, {0.5f, 1.0f, 0.5f});
  Mesh open = makeCylinder(0.5f, 2.0f, 16, false);
  EXPECT_EQ(open.indices.size(), 16u * 6);
  checkTriangles(
      open, [](glm::vec3 p) { return glm::vec3(p.x, 0, p.z); }, 1e-5f);
}

TEST(Meshes, ConeWithCap) {
  Mesh m = makeCone(0.5f, 1.5f, 20, true);
  checkNormalsAndColour(m);
  // A centroid near the apex lies on the side; outward is away from the axis and up-ish, so the
  // direction from the centre works for the side and the base alike.
  checkTriangles(m, fromCentre, 1e-5f);
  checkClosed(m);
  expectBounds(m, {-0.5f, -0.75f, -0.5f}, {0.5f, 0.75f, 0.5f});
  // Side normals tilt up by atan(r/h): n.y = r / sqrt(r^2 + h^2).
  const float expectedY = 0.5f / std::sqrt(0.25f + 1.5f * 1.5f);
  EXPECT_NEAR(m.vertices[0].normal.y, expectedY, 1e-5f);
}

TEST(Meshes, ComputeBoundsOfGivenVertices) {
  Mesh m;
  m.vertices.resize(3);
  m.vertices[0].position = {1, -2, 3};
  m.vertices[1].position = {-4, 5, 0};
  m.vertices[2].position = {2, 0, -6};
  computeBounds(m);
  EXPECT_EQ(m.boundsMin, glm::vec3(-4, -2, -6));
  EXPECT_EQ(m.boundsMax, glm::vec3(2, 5, 3));
  Mesh empty;
  empty.boundsMin = glm::vec3(7.0f);
  computeBounds(empty);
  EXPECT_EQ(empty.boundsMin, glm::vec3(0.0f));
}

TEST(Meshes, BadArgumentsFallBackToValidMeshes) {
  // The parsers reject these; the generators still never produce invalid geometry.
  Mesh s = makeUvSphere(-1.0f, 1, 0);
  EXPECT_EQ(s.vertices.size(), size_t(3 * 4));
  checkTriangles(s, fromCentre, 1e-6f);
  Mesh p = makePlane(NAN, 0.0f, -5);
  EXPECT_EQ(p.indices.size(), 6u);
}

} // namespace
} // namespace rtr::scene
