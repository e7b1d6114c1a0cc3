#include "expect.h"

#include <cmath>
#include <string>

namespace rtr::rules {
namespace {

// Framebuffer coordinate of an NDC value: Vulkan's viewport transform with x0 = 0, width = size.
double toFramebuffer(double ndc, uint32_t size) {
  return ndc * (double(size) / 2.0) + double(size) / 2.0;
}
float toFramebufferF(float ndc, uint32_t size) {
  return ndc * (float(size) / 2.0f) + float(size) / 2.0f;
}

int64_t snap(double fb) {
  return int64_t(std::nearbyint(fb * double(kSub)));
} // FE_TONEAREST: ties to even

// Edge function of edge a->b at p, for a triangle with doubleArea > 0.
int64_t edge(Fixed a, Fixed b, Fixed p) {
  return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
}

// With doubleArea > 0 (interior where every edge function is positive), the edge a->b is a left edge
// when it goes up (dy < 0: the interior lies at larger x) and a top edge when horizontal with dx > 0 (the
// interior lies at larger y, below it in the y-down framebuffer).
bool topLeft(Fixed a, Fixed b) {
  const int64_t dx = b.x - a.x, dy = b.y - a.y;
  return dy < 0 || (dy == 0 && dx > 0);
}

} // namespace

std::vector<Fixed> samplePositions(uint32_t samples) {
  if (samples == 4) return {{96, 32}, {224, 96}, {32, 160}, {160, 224}};
  return {{128, 128}};
}

Result<Fixed> snapVertex(const glm::vec4& c, uint32_t width, uint32_t height) {
  if (!(c.w > 0.0f) || std::abs(c.x) > c.w || std::abs(c.y) > c.w || c.z < 0.0f || c.z > c.w)
    return makeError("vertex outside the view volume: the integer expectation needs unclipped triangles");
  const double fx = toFramebuffer(double(c.x) / double(c.w), width);
  const double fy = toFramebuffer(double(c.y) / double(c.w), height);
  const float inv = 1.0f / c.w;
  const float gx = toFramebufferF(c.x * inv, width), gy = toFramebufferF(c.y * inv, height);
  const Fixed f{snap(fx), snap(fy)};
  if (snap(double(gx)) != f.x || snap(double(gy)) != f.y)
    return makeError("vertex framebuffer position differs between float32 and double; choose exact inputs");
  return f;
}

int64_t doubleArea(const FixedTriangle& t) {
  int64_t s = 0;
  for (int i = 0; i < 3; ++i) {
    const Fixed a = t[size_t(i)], b = t[size_t((i + 1) % 3)];
    s += a.x * b.y - b.x * a.y;
  }
  return s;
}

bool covers(const FixedTriangle& tri, Fixed p) {
  FixedTriangle t = tri;
  const int64_t area = doubleArea(t);
  if (area == 0) return false;
  if (area < 0) std::swap(t[1], t[2]);
  for (int i = 0; i < 3; ++i) {
    const Fixed a = t[size_t(i)], b = t[size_t((i + 1) % 3)];
    const int64_t e = edge(a, b, p);
    if (e < 0 || (e == 0 && !topLeft(a, b))) return false;
  }
  return true;
}

bool culled(const FixedTriangle& t, gfx::CullMode cull, gfx::FrontFace front) {
  const int64_t area2 = doubleArea(t);
  const bool ccw = -area2 > 0; // a = -area2 / 2
  const bool isFront = (front == gfx::FrontFace::CounterClockwise) == ccw;
  switch (cull) {
  case gfx::CullMode::None:
    return false;
  case gfx::CullMode::Front:
    return isFront;
  case gfx::CullMode::Back:
    return !isFront;
  default:
    return true;
  }
}

std::vector<std::array<uint32_t, 3>> assemble(gfx::PrimitiveTopology topology, uint32_t n) {
  std::vector<std::array<uint32_t, 3>> out;
  switch (topology) {
  case gfx::PrimitiveTopology::TriangleList:
    for (uint32_t i = 0; i + 2 < n; i += 3) out.push_back({i, i + 1, i + 2});
    break;
  case gfx::PrimitiveTopology::TriangleStrip:
    for (uint32_t i = 0; i + 2 < n; ++i)
      out.push_back(i % 2 == 0 ? std::array<uint32_t, 3>{i, i + 1, i + 2}
                               : std::array<uint32_t, 3>{i + 1, i, i + 2});
    break;
  case gfx::PrimitiveTopology::TriangleFan:
    for (uint32_t i = 0; i + 2 < n; ++i) out.push_back({i + 1, i + 2, 0});
    break;
  default:
    break;
  }
  return out;
}

Result<CoverageCounts> expectedCoverage(const DrawRequest& r) {
  CoverageCounts c;
  c.width = r.width;
  c.height = r.height;
  c.samples = r.desc.multisample.samples;
  c.count.assign(size_t(c.width) * c.height * c.samples, 0);
  const auto samples = samplePositions(c.samples);
  for (const auto& idx : assemble(r.desc.inputAssembly.topology, uint32_t(r.vertices.size()))) {
    FixedTriangle t;
    for (size_t k = 0; k < 3; ++k) {
      auto f = snapVertex(r.vertices[idx[k]].position, r.width, r.height);
      if (!f) return makeError("vertex " + std::to_string(idx[k]) + ": " + f.error().message);
      t[k] = *f;
    }
    if (doubleArea(t) == 0 || culled(t, r.desc.raster.cull, r.desc.raster.front)) continue;
    for (uint32_t y = 0; y < c.height; ++y)
      for (uint32_t x = 0; x < c.width; ++x)
        for (uint32_t s = 0; s < c.samples; ++s) {
          const Fixed p{int64_t(x) * kSub + samples[s].x, int64_t(y) * kSub + samples[s].y};
          if (covers(t, p)) ++c.count[(size_t(y) * c.width + x) * c.samples + s];
        }
  }
  return c;
}

namespace {

// 0/1 coverage of one point, or 0 when the triangle's plane contains the eye ray (edge-on).
int pointCoverage(const std::array<glm::dvec4, 3>& v, double xn, double yn) {
  // Rows: x - xn*w = 0, y - yn*w = 0, a + b + c = 1 (Cramer's rule).
  double m[3][3];
  for (int i = 0; i < 3; ++i) {
    m[0][i] = v[size_t(i)].x - xn * v[size_t(i)].w;
    m[1][i] = v[size_t(i)].y - yn * v[size_t(i)].w;
    m[2][i] = 1.0;
  }
  auto det3 = [](double a[3][3]) {
    return a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) -
           a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
           a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
  };
  const double d = det3(m);
  if (std::abs(d) < 1e-300) return 0;
  double bary[3];
  for (int col = 0; col < 3; ++col) {
    double mc[3][3];
    for (int r = 0; r < 3; ++r)
      for (int k = 0; k < 3; ++k) mc[r][k] = k == col ? (r == 2 ? 1.0 : 0.0) : m[r][k];
    bary[col] = det3(mc) / d;
  }
  if (bary[0] < 0 || bary[1] < 0 || bary[2] < 0) return 0;
  const glm::dvec4 p = bary[0] * v[0] + bary[1] * v[1] + bary[2] * v[2];
  // The view volume's side planes bound the region too (at the target's edges): -w <= x, y <= w.
  return p.w > 0 && p.z >= 0 && p.z <= p.w && std::abs(xn) <= 1.0 && std::abs(yn) <= 1.0 ? 1 : 0;
}

} // namespace

int geometricCoverage(const std::array<glm::vec4, 3>& clip, uint32_t width, uint32_t height, double fx,
                      double fy, double margin) {
  const std::array<glm::dvec4, 3> v = {glm::dvec4(clip[0]), glm::dvec4(clip[1]), glm::dvec4(clip[2])};
  auto at = [&](double x, double y) {
    return pointCoverage(v, 2.0 * x / double(width) - 1.0, 2.0 * y / double(height) - 1.0);
  };
  const int centre = at(fx, fy);
  // The region is convex: when the centre and the eight points around it at `margin` agree, no boundary
  // line passes within `margin` of the centre (a line that did would separate the centre from a corner).
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx)
      if (at(fx + dx * margin, fy + dy * margin) != centre) return -1;
  return centre;
}

} // namespace rtr::rules
