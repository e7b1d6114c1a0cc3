// Fixed-point triangle setup and 2x2-quad traversal; the rules are stated in raster.h.
#include "reference/raster.h"

#include <algorithm>
#include <cmath>

namespace rtr::ref {
namespace {

// One edge in the positively oriented triangle: E(p) = dy*(px-ax) - dx*(py-ay) is > 0 inside, and is the
// doubled area of (a, b, p), so E / area2 is the barycentric weight of the vertex opposite the edge.
struct Edge {
  int64_t ax, ay, dx, dy;
  int64_t bias; // 0 for a top or left edge (ties covered), -1 otherwise (ties not covered)

  int64_t eval(int64_t px, int64_t py) const { return dy * (px - ax) - dx * (py - ay); }
};

Edge makeEdge(int64_t ax, int64_t ay, int64_t bx, int64_t by) {
  Edge e{ax, ay, bx - ax, by - ay, -1};
  // With positive Vulkan area (counter-clockwise on a y-down screen) the interior lies to the right of a
  // downward-going edge (a left edge), and below a horizontal edge going towards -x (a top edge).
  const bool left = e.dy > 0;
  const bool top = e.dy == 0 && e.dx < 0;
  if (left || top) e.bias = 0;
  return e;
}

bool faceCulled(gfx::CullMode cull, bool frontFacing) {
  switch (cull) {
  case gfx::CullMode::None:
    return false;
  case gfx::CullMode::Front:
    return frontFacing;
  case gfx::CullMode::Back:
    return !frontFacing;
  case gfx::CullMode::FrontAndBack:
  case gfx::CullMode::Count:
    break;
  }
  return true;
}

bool inGuard(const RasterVertex& v) {
  // Written so that NaN fails the test.
  return std::fabs(v.x) <= kGuardPixels && std::fabs(v.y) <= kGuardPixels && std::isfinite(v.z);
}

struct Setup {
  std::array<Edge, 3> edge; // edge[k] is opposite vertex order[k]
  std::array<int, 3> order; // original vertex index of each oriented vertex
  std::array<double, 3> z;  // z of order[k]
  double area2 = 0.0;       // doubled area, > 0
};

void shadePixel(const Setup& s, const RasterTarget& t, int64_t px, int64_t py, RasterQuad& q, int i) {
  // Barycentrics at the centre even for helpers: derivatives need them there.
  const int64_t cx = px * kSubPixelOne + kSubPixelOne / 2, cy = py * kSubPixelOne + kSubPixelOne / 2;
  for (int k = 0; k < 3; ++k)
    q.bary[i][s.order[k]] = static_cast<float>(static_cast<double>(s.edge[k].eval(cx, cy)) / s.area2);
  if (px >= t.width || py >= t.height) return; // outside the target: helper only

  const uint32_t n = t.samples;
  uint8_t mask = 0;
  for (uint32_t si = 0; si < n; ++si) {
    const SampleOffset o = n == 1 ? kSample1x : kSamples4x[si];
    const int64_t sx = px * kSubPixelOne + o.x, sy = py * kSubPixelOne + o.y;
    std::array<int64_t, 3> e;
    bool inside = true;
    for (int k = 0; k < 3; ++k) {
      e[k] = s.edge[k].eval(sx, sy);
      inside = inside && e[k] + s.edge[k].bias >= 0;
    }
    if (!inside) continue;
    mask |= static_cast<uint8_t>(1u << si);
    double z = 0.0;
    for (int k = 0; k < 3; ++k) z += static_cast<double>(e[k]) * s.z[k];
    q.depth[i][si] = static_cast<float>(z / s.area2);
  }
  q.mask[i] = mask;
}

} // namespace

int64_t snapToSubPixel(float v) {
  // x * 256 is exact in double; nearbyint rounds to nearest, ties to even (the default rounding mode).
  return static_cast<int64_t>(std::nearbyint(static_cast<double>(v) * static_cast<double>(kSubPixelOne)));
}

RasterResult rasterizeTriangle(const std::array<RasterVertex, 3>& v, const RasterTarget& target,
                               const RasterFaceState& face, std::vector<RasterQuad>& out) {
  if (target.width == 0 || target.height == 0 || target.width > kMaxTargetSize ||
      target.height > kMaxTargetSize || (target.samples != 1 && target.samples != 4))
    return {RasterStatus::BadTarget, false};
  for (const RasterVertex& p : v)
    if (!inGuard(p)) return {RasterStatus::OutsideGuard, false};

  std::array<int64_t, 3> x, y;
  for (int i = 0; i < 3; ++i) x[i] = snapToSubPixel(v[i].x), y[i] = snapToSubPixel(v[i].y);

  // Vulkan: a = -1/2 * sum(x_i*y_{i+1} - x_{i+1}*y_i) in framebuffer coordinates; a > 0 is CCW.
  int64_t area2 = 0;
  for (int i = 0; i < 3; ++i) area2 -= x[i] * y[(i + 1) % 3] - x[(i + 1) % 3] * y[i];
  if (area2 == 0) return {RasterStatus::Degenerate, false};
  const bool ccw = area2 > 0;
  const bool frontFacing = face.front == gfx::FrontFace::CounterClockwise ? ccw : !ccw;
  if (faceCulled(face.cull, frontFacing)) return {RasterStatus::Culled, frontFacing};

  Setup s;
  s.order = ccw ? std::array<int, 3>{0, 1, 2} : std::array<int, 3>{0, 2, 1};
  s.area2 = static_cast<double>(ccw ? area2 : -area2);
  for (int k = 0; k < 3; ++k) {
    const int a = s.order[(k + 1) % 3], b = s.order[(k + 2) % 3];
    s.edge[k] = makeEdge(x[a], y[a], x[b], y[b]);
    s.z[k] = static_cast<double>(v[s.order[k]].z);
  }

  // Pixels whose sample area [px, px+1) can meet the snapped bounding box; >> floors negative values.
  const int64_t w = target.width, h = target.height;
  const int64_t px0 = std::max<int64_t>(*std::min_element(x.begin(), x.end()) >> kSubPixelBits, 0);
  const int64_t py0 = std::max<int64_t>(*std::min_element(y.begin(), y.end()) >> kSubPixelBits, 0);
  const int64_t px1 = std::min<int64_t>(*std::max_element(x.begin(), x.end()) >> kSubPixelBits, w - 1);
  const int64_t py1 = std::min<int64_t>(*std::max_element(y.begin(), y.end()) >> kSubPixelBits, h - 1);
  for (int64_t qy = py0 & ~int64_t{1}; qy <= py1; qy += 2) {
    for (int64_t qx = px0 & ~int64_t{1}; qx <= px1; qx += 2) {
      RasterQuad q;
      q.x = static_cast<int32_t>(qx), q.y = static_cast<int32_t>(qy);
      for (int i = 0; i < 4; ++i) shadePixel(s, target, qx + (i & 1), qy + (i >> 1), q, i);
      if (q.mask[0] | q.mask[1] | q.mask[2] | q.mask[3]) out.push_back(q);
    }
  }
  return {RasterStatus::Rasterized, frontFacing};
}

} // namespace rtr::ref
