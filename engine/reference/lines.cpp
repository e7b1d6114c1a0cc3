// Line and point setup and traversal as llvmpipe does them; the rules are stated in lines.h.
#include "reference/lines.h"

#include <algorithm>
#include <cmath>

namespace rtr::ref {
namespace {

using Edge = TriangleSetup::Edge;

struct Fixed {
  int64_t x, y;
};

// Same orientation and tie rule as the triangle rasterizer: E(p) = dy*(px-ax) - dx*(py-ay) > 0 inside;
// ties covered on left edges (dy > 0) and horizontal top edges (dx < 0) of the positive polygon.
Edge makeEdge(Fixed a, Fixed b) {
  Edge e{a.x, a.y, b.x - a.x, b.y - a.y, -1};
  if (e.dy > 0 || (e.dy == 0 && e.dx < 0)) e.bias = 0;
  return e;
}

int64_t eval(const Edge& e, int64_t px, int64_t py) {
  return e.dy * (px - e.ax) - e.dx * (py - e.ay);
}

bool usable(const RasterTarget& t) {
  return t.width > 0 && t.height > 0 && t.width <= kMaxTargetSize && t.height <= kMaxTargetSize &&
         (t.samples == 1 || t.samples == 4);
}

bool inGuard(const RasterVertex& v) {
  return std::fabs(v.x) <= kGuardPixels && std::fabs(v.y) <= kGuardPixels && std::isfinite(v.z);
}

// llvmpipe's subpixel_snap: util_iround(256 * v).
int64_t snap(float v) {
  return roundHalfAway(256.0f * v);
}

// Edges, samples and bounding box of the quadrilateral c[0..3] (llvmpipe space, positive orientation).
bool finish(const std::array<Fixed, 4>& c, const RasterTarget& target, bool lineBins, LinePointSetup& s) {
  int64_t area2 = 0;
  for (int i = 0; i < 4; ++i) area2 -= c[i].x * c[(i + 1) % 4].y - c[(i + 1) % 4].x * c[i].y;
  if (area2 <= 0) return false; // zero after snapping (or inverted): llvmpipe's planes cover nothing
  for (int i = 0; i < 4; ++i) s.edge[i] = makeEdge(c[i], c[(i + 1) % 4]);
  s.samples = target.samples;
  s.width = target.width, s.height = target.height;
  for (uint32_t i = 0; i < 4; ++i) s.sample[i] = target.samples == 1 ? SampleOffset{0, 0} : kSamples4x[i];
  s.sampleShift = target.samples == 1 ? 0.5 : 0.0;
  int64_t x0 = c[0].x, x1 = c[0].x, y0 = c[0].y, y1 = c[0].y;
  for (const Fixed& p : c)
    x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  // A pixel's samples lie in [px, px + 1) of llvmpipe space; >> floors negative values.
  s.x0 = static_cast<int32_t>(std::max<int64_t>(x0 >> kSubPixelBits, 0));
  s.y0 = static_cast<int32_t>(std::max<int64_t>(y0 >> kSubPixelBits, 0));
  s.x1p = static_cast<int32_t>(std::min<int64_t>(x1 >> kSubPixelBits, int64_t{target.width} - 1));
  s.y1p = static_cast<int32_t>(std::min<int64_t>(y1 >> kSubPixelBits, int64_t{target.height} - 1));
  if (lineBins && target.samples > 1) {
    // llvmpipe bins a line by the pixels whose ORIGIN is inside (first = ceil(min)), in 64-pixel tiles,
    // and drops a line whose such box misses the target. At 4 samples the pixel holding the leftmost
    // (topmost) corner has samples right of (below) it, lost when that pixel is in an earlier tile.
    const int64_t cx = (x0 + kSubPixelOne - 1) >> kSubPixelBits,
                  cy = (y0 + kSubPixelOne - 1) >> kSubPixelBits;
    if (cx > int64_t{target.width} - 1 || cy > int64_t{target.height} - 1) return false;
    constexpr int64_t kLlvmpipeTile = 64;
    s.x0 = static_cast<int32_t>(
        std::max<int64_t>(s.x0, std::max<int64_t>(cx, 0) / kLlvmpipeTile * kLlvmpipeTile));
    s.y0 = static_cast<int32_t>(
        std::max<int64_t>(s.y0, std::max<int64_t>(cy, 0) / kLlvmpipeTile * kLlvmpipeTile));
  }
  return s.x0 <= s.x1p && s.y0 <= s.y1p;
}

// Largest value of E over the box [x, x + size) x [y, y + size) (fixed point): at one of its corners.
int64_t boxMax(const Edge& e, int64_t x, int64_t y, int64_t size) {
  return eval(e, e.dy > 0 ? x + size : x, e.dx < 0 ? y + size : y);
}

double projection(const LinePointSetup& s, double px, double py) {
  return ((px - s.x1) * s.dx + (py - s.y1) * s.dy) * s.invLen2;
}

bool fillQuad(const LinePointSetup& s, int32_t qx, int32_t qy, RasterQuad& q) {
  uint8_t any = 0;
  for (int i = 0; i < 4; ++i) {
    const int32_t px = qx + (i & 1), py = qy + (i >> 1);
    uint8_t mask = 0;
    if (uint32_t(px) < s.width && uint32_t(py) < s.height) {
      for (uint32_t si = 0; si < s.samples; ++si) {
        const int64_t sx = int64_t{px} * kSubPixelOne + s.sample[si].x;
        const int64_t sy = int64_t{py} * kSubPixelOne + s.sample[si].y;
        bool in = true;
        for (const Edge& e : s.edge) in = in && eval(e, sx, sy) + e.bias >= 0;
        if (!in) continue;
        mask |= static_cast<uint8_t>(1u << si);
        const double t = projection(s, double(sx) / kSubPixelOne + s.sampleShift,
                                    double(sy) / kSubPixelOne + s.sampleShift);
        q.depth[i][si] = static_cast<float>(s.z1 + t * s.dz);
      }
    }
    q.mask[i] = mask;
    any |= mask;
    const double t = projection(s, px + 0.5, py + 0.5);
    q.bary[i] = {static_cast<float>(1.0 - t), static_cast<float>(t), 0.0f};
  }
  return any != 0;
}

} // namespace

int64_t roundHalfAway(float f) {
  return f >= 0.0f ? static_cast<int64_t>(f + 0.5f) : static_cast<int64_t>(f - 0.5f);
}

bool setupLine(const RasterVertex& a, const RasterVertex& b, float width, const RasterTarget& target,
               LinePointSetup& s) {
  if (!usable(target) || !inGuard(a) || !inGuard(b) || !(width > 0.0f) || width > kMaxPointSize) return false;
  const float off = target.samples == 1 ? 0.5f : 0.0f;
  const float dx = a.x - b.x, dy = a.y - b.y;
  const float area = dx * dx + dy * dy;
  if (area == 0.0f) return false;
  const float scale = (width * 0.5f) / std::sqrt(area);
  const int64_t tx = snap(-dy * scale), ty = snap(dx * scale);
  const Fixed s1{snap(a.x - off), snap(a.y - off)}, s2{snap(b.x - off), snap(b.y - off)};
  const std::array<Fixed, 4> c = {Fixed{s1.x - tx, s1.y - ty}, Fixed{s2.x - tx, s2.y - ty},
                                  Fixed{s2.x + tx, s2.y + ty}, Fixed{s1.x + tx, s1.y + ty}};
  s.x1 = a.x, s.y1 = a.y;
  s.dx = double(b.x) - a.x, s.dy = double(b.y) - a.y;
  s.invLen2 = 1.0 / (s.dx * s.dx + s.dy * s.dy);
  s.z1 = a.z, s.dz = double(b.z) - a.z;
  return finish(c, target, true, s);
}

bool setupPoint(const RasterVertex& p, float size, const RasterTarget& target, LinePointSetup& s) {
  if (!usable(target) || !inGuard(p)) return false;
  if (std::isnan(size)) size = 1.0f;
  size = std::min(size, kMaxPointSize);
  const float off = target.samples == 1 ? 0.5f : 0.0f;
  const int64_t w = std::max<int64_t>(kSubPixelOne, snap(size));
  const int64_t x0 = snap(p.x - off) - w / 2, y0 = snap(p.y - off) - w / 2;
  const std::array<Fixed, 4> c = {Fixed{x0, y0}, Fixed{x0, y0 + w}, Fixed{x0 + w, y0 + w}, Fixed{x0 + w, y0}};
  s.x1 = p.x, s.y1 = p.y, s.dx = s.dy = 0.0, s.invLen2 = 0.0;
  s.z1 = p.z, s.dz = 0.0;
  return finish(c, target, false, s);
}

uint32_t traverseLinePoint(const LinePointSetup& s, const PixelRect& rect, QuadSink sink, void* user) {
  const int32_t qx0 = std::max(s.x0 & ~1, rect.x0), qy0 = std::max(s.y0 & ~1, rect.y0);
  const int32_t qx1 = std::min(s.x1p, rect.x1 - 1), qy1 = std::min(s.y1p, rect.y1 - 1);
  uint32_t emitted = 0;
  RasterQuad q;
  for (int32_t qy = qy0; qy <= qy1; qy += 2)
    for (int32_t qx = qx0; qx <= qx1; qx += 2) {
      // Reject quads that one edge excludes entirely (most of a long diagonal line's bounding box).
      bool out = false;
      for (const Edge& e : s.edge)
        out =
            out ||
            boxMax(e, int64_t{qx} * kSubPixelOne, int64_t{qy} * kSubPixelOne, 2 * kSubPixelOne) + e.bias < 0;
      if (out || !fillQuad(s, qx, qy, q)) continue;
      q.x = qx, q.y = qy;
      sink(user, q);
      ++emitted;
    }
  return emitted;
}

} // namespace rtr::ref
