// Fixed-point triangle setup and 2x2-quad traversal; the rules are stated in raster.h.
#include "reference/raster.h"

#include <algorithm>
#include <cmath>

namespace rtr::ref {
namespace {

using Edge = TriangleSetup::Edge;

// One edge in the positively oriented triangle: E(p) = dy*(px-ax) - dx*(py-ay) is > 0 inside, and is the
// doubled area of (a, b, p), so E / area2 is the barycentric weight of the vertex opposite the edge.
Edge makeEdge(int64_t ax, int64_t ay, int64_t bx, int64_t by) {
  Edge e{ax, ay, bx - ax, by - ay, -1};
  // With positive Vulkan area (counter-clockwise on a y-down screen) the interior lies to the right of a
  // downward-going edge (a left edge), and below a horizontal edge going towards -x (a top edge).
  const bool left = e.dy > 0;
  const bool top = e.dy == 0 && e.dx < 0;
  if (left || top) e.bias = 0;
  return e;
}

int64_t eval(const Edge& e, int64_t px, int64_t py) {
  return e.dy * (px - e.ax) - e.dx * (py - e.ay);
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

bool badTarget(const RasterTarget& t) {
  return t.width == 0 || t.height == 0 || t.width > kMaxTargetSize || t.height > kMaxTargetSize ||
         (t.samples != 1 && t.samples != 4);
}

// Edge values at one pixel centre, stepped incrementally; sample s of that pixel adds sampleOff[k][s].
struct Stepper {
  std::array<int64_t, 3> stepX;                    // per pixel
  std::array<std::array<int64_t, 4>, 3> sampleOff; // sample position minus centre, per edge
  std::array<int64_t, 3> bias;
  uint32_t samples;
  SampleOffset off[4];

  explicit Stepper(const TriangleSetup& s) : samples(s.samples) {
    for (int si = 0; si < 4; ++si) off[si] = s.samples == 1 ? kSample1x : kSamples4x[si];
    for (int k = 0; k < 3; ++k) {
      const Edge& e = s.edge[k];
      stepX[k] = e.dy * kSubPixelOne;
      bias[k] = e.bias;
      for (uint32_t si = 0; si < samples; ++si)
        sampleOff[k][si] = e.dy * (off[si].x - kSubPixelOne / 2) - e.dx * (off[si].y - kSubPixelOne / 2);
    }
  }

  uint8_t coverage(const std::array<int64_t, 3>& c) const {
    uint8_t mask = 0;
    for (uint32_t si = 0; si < samples; ++si) {
      const bool in = c[0] + sampleOff[0][si] + bias[0] >= 0 && c[1] + sampleOff[1][si] + bias[1] >= 0 &&
                      c[2] + sampleOff[2][si] + bias[2] >= 0;
      mask |= static_cast<uint8_t>(in ? 1u << si : 0u);
    }
    return mask;
  }
};

void finishPixel(const TriangleSetup& s, const Stepper& st, const std::array<int64_t, 3>& c, RasterQuad& q,
                 int i) {
  for (int k = 0; k < 3; ++k)
    q.bary[i][s.order[k]] = static_cast<float>(static_cast<double>(c[k]) * s.invArea2);
  const uint8_t mask = q.mask[i];
  for (uint32_t si = 0; si < st.samples; ++si) {
    if (!(mask & (1u << si))) continue;
    double z = 0.0;
    for (int k = 0; k < 3; ++k) z += static_cast<double>(c[k] + st.sampleOff[k][si]) * s.z[k];
    q.depth[i][si] = static_cast<float>(z / s.area2);
  }
}

} // namespace

int64_t snapToSubPixel(float v) {
  // x * 256 is exact in double; nearbyint rounds to nearest, ties to even (the default rounding mode).
  return static_cast<int64_t>(std::nearbyint(static_cast<double>(v) * static_cast<double>(kSubPixelOne)));
}

RasterResult setupTriangle(const std::array<RasterVertex, 3>& v, const RasterTarget& target,
                           const RasterFaceState& face, TriangleSetup& s) {
  if (badTarget(target)) return {RasterStatus::BadTarget, false};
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

  s.order = ccw ? std::array<int, 3>{0, 1, 2} : std::array<int, 3>{0, 2, 1};
  s.area2 = static_cast<double>(ccw ? area2 : -area2);
  s.invArea2 = 1.0 / s.area2;
  for (int k = 0; k < 3; ++k) {
    const int a = s.order[(k + 1) % 3], b = s.order[(k + 2) % 3];
    s.edge[k] = makeEdge(x[a], y[a], x[b], y[b]);
    s.z[k] = static_cast<double>(v[s.order[k]].z);
  }
  s.width = target.width, s.height = target.height, s.samples = target.samples;
  s.frontFacing = frontFacing;

  // Pixels whose sample area [px, px+1) can meet the snapped bounding box; >> floors negative values.
  const int64_t w = target.width, h = target.height;
  s.x0 = static_cast<int32_t>(std::max<int64_t>(*std::min_element(x.begin(), x.end()) >> kSubPixelBits, 0));
  s.y0 = static_cast<int32_t>(std::max<int64_t>(*std::min_element(y.begin(), y.end()) >> kSubPixelBits, 0));
  s.x1 =
      static_cast<int32_t>(std::min<int64_t>(*std::max_element(x.begin(), x.end()) >> kSubPixelBits, w - 1));
  s.y1 =
      static_cast<int32_t>(std::min<int64_t>(*std::max_element(y.begin(), y.end()) >> kSubPixelBits, h - 1));
  return {RasterStatus::Rasterized, frontFacing};
}

uint32_t traverseTriangle(const TriangleSetup& s, const PixelRect& rect, QuadSink sink, void* user) {
  // Quads whose top-left pixel is in rect and whose pixels meet the bounding box.
  const int32_t qx0 = std::max(s.x0 & ~1, rect.x0), qy0 = std::max(s.y0 & ~1, rect.y0);
  const int32_t qx1 = std::min(s.x1, rect.x1 - 1), qy1 = std::min(s.y1, rect.y1 - 1);
  if (qx0 > qx1 || qy0 > qy1) return 0;
  const Stepper st(s);
  const int64_t half = kSubPixelOne / 2;
  uint32_t emitted = 0;
  RasterQuad q;
  for (int32_t qy = qy0; qy <= qy1; qy += 2) {
    // Centre edge values of the quad's two pixel rows at its left column.
    std::array<std::array<int64_t, 3>, 2> row;
    for (int r = 0; r < 2; ++r)
      for (int k = 0; k < 3; ++k)
        row[r][k] =
            eval(s.edge[k], int64_t{qx0} * kSubPixelOne + half, int64_t{qy + r} * kSubPixelOne + half);
    for (int32_t qx = qx0; qx <= qx1; qx += 2) {
      std::array<std::array<int64_t, 3>, 4> c;
      for (int i = 0; i < 4; ++i)
        for (int k = 0; k < 3; ++k) c[i][k] = row[i >> 1][k] + (i & 1) * st.stepX[k];
      uint8_t any = 0;
      for (int i = 0; i < 4; ++i) {
        const int32_t px = qx + (i & 1), py = qy + (i >> 1);
        // Outside the target: helper only.
        q.mask[i] = (uint32_t(px) < s.width && uint32_t(py) < s.height) ? st.coverage(c[i]) : 0;
        any |= q.mask[i];
      }
      for (int r = 0; r < 2; ++r)
        for (int k = 0; k < 3; ++k) row[r][k] += 2 * st.stepX[k];
      if (!any) continue;
      q.x = qx, q.y = qy;
      for (int i = 0; i < 4; ++i) finishPixel(s, st, c[i], q, i);
      sink(user, q);
      ++emitted;
    }
  }
  return emitted;
}

RasterResult rasterizeTriangle(const std::array<RasterVertex, 3>& v, const RasterTarget& target,
                               const RasterFaceState& face, std::vector<RasterQuad>& out) {
  TriangleSetup s;
  const RasterResult r = setupTriangle(v, target, face, s);
  if (r.status != RasterStatus::Rasterized) return r;
  const PixelRect all{0, 0, static_cast<int32_t>(target.width), static_cast<int32_t>(target.height)};
  traverseTriangle(
      s, all, [](void* u, const RasterQuad& q) { static_cast<std::vector<RasterQuad>*>(u)->push_back(q); },
      &out);
  return r;
}

} // namespace rtr::ref
