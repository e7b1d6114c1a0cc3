// Homogeneous clipping as Mesa's draw module does it; the rules are stated in clip.h.
#include "reference/clip.h"

#include <algorithm>
#include <cmath>

namespace rtr::ref {
namespace {

// Signed distance to plane p (Mesa's plane vectors dotted with the position; the zero terms vanish).
float distance(const glm::vec4& v, int p) {
  switch (p) {
  case 0:
    return v.w - v.x;
  case 1:
    return v.x + v.w;
  case 2:
    return v.w - v.y;
  case 3:
    return v.y + v.w;
  case 4:
    return v.z;
  default:
    return v.w - v.z;
  }
}

float lerp(float t, float base, float other) {
  return base + t * (other - base);
}

// New vertex at parameter t from `base` towards `other` (Mesa's interp(): LINTERP(t, out, in)).
void interpolate(const VaryingLayout& layout, float t, const ClipPolygonVertex& base,
                 const ClipPolygonVertex& other, ClipPolygonVertex& dst) {
  const glm::vec4 &b = base.v.position, &o = other.v.position;
  glm::vec4& p = dst.v.position;
  for (int c = 0; c < 4; ++c) p[c] = lerp(t, b[c], o[c]);
  dst.v.pointSize = lerp(t, base.v.pointSize, other.v.pointSize); // an output like the others (psize)
  dst.original = false;

  // noperspective: t re-measured in screen space along x/w, or y/w when x is the same at both ends.
  float tLinear = t;
  for (int k = 0; k < 2; ++k) {
    if (b[k] != o[k]) {
      const float bc = b[k] / b.w, oc = o[k] / o.w, dc = p[k] / p.w;
      tLinear = (dc - bc) / (oc - bc);
      break;
    }
  }
  for (int j = 0; j < layout.count; ++j) {
    switch (layout.mode[j]) {
    case Interpolation::Perspective:
      dst.v.varyings[j] = lerp(t, base.v.varyings[j], other.v.varyings[j]);
      break;
    case Interpolation::NoPerspective:
      dst.v.varyings[j] = lerp(tLinear, base.v.varyings[j], other.v.varyings[j]);
      break;
    case Interpolation::Flat:
      dst.v.varyings[j] = base.v.varyings[j]; // unused: only vertex 0's flat values are read
      break;
    }
  }
}

bool finite(float d) {
  return std::isfinite(d);
}

} // namespace

uint32_t clipCodes(const glm::vec4& p) {
  uint32_t m = 0;
  m |= p.x > p.w ? 1u : 0u;
  m |= 0.0f > p.x + p.w ? 2u : 0u;
  m |= p.y > p.w ? 4u : 0u;
  m |= 0.0f > p.y + p.w ? 8u : 0u;
  m |= 0.0f > p.z ? 16u : 0u;
  m |= p.z > p.w ? 32u : 0u;
  return m;
}

int clipTriangle(const ClipVertex& a, const ClipVertex& b, const ClipVertex& c, const VaryingLayout& layout,
                 ClipPolygon& out, uint32_t planes) {
  out.count = 0;
  const uint32_t ca = clipCodes(a.position) & planes, cb = clipCodes(b.position) & planes,
                 cc = clipCodes(c.position) & planes;
  if (ca & cb & cc) return 0; // all outside one plane
  uint32_t mask = ca | cb | cc;

  // Two buffers, swapped per plane; one spare slot for the closing vertex (Mesa's inlist[n] = inlist[0]).
  std::array<ClipPolygonVertex, kMaxClipVertices + 1> bufA, bufB;
  std::array<bool, kMaxClipVertices + 1> edgeA{}, edgeB{};
  auto* in = &bufA;
  auto* outList = &bufB;
  auto* inEdge = &edgeA;
  auto* outEdge = &edgeB;
  (*in)[0] = {a, true, true}, (*in)[1] = {b, true, true}, (*in)[2] = {c, true, true};
  (*inEdge)[0] = (*inEdge)[1] = (*inEdge)[2] = true;
  int n = 3;
  while (mask && n >= 3) {
    const int plane = __builtin_ctz(mask);
    mask &= mask - 1;
    float dPrev = distance((*in)[0].v.position, plane);
    if (!finite(dPrev)) return 0;
    (*in)[n] = (*in)[0];
    (*inEdge)[n] = (*inEdge)[0];
    int m = 0;
    for (int i = 1; i <= n; ++i) {
      const ClipPolygonVertex& prev = (*in)[i - 1];
      const ClipPolygonVertex& cur = (*in)[i];
      const float d = distance(cur.v.position, plane);
      if (!finite(d)) return 0;
      bool crosses;
      const bool edgePrev = (*inEdge)[i - 1];
      if (dPrev >= 0.0f) {
        (*outEdge)[m] = edgePrev;
        (*outList)[m++] = prev;
        crosses = d < 0.0f;
      } else {
        crosses = !(d < 0.0f);
      }
      if (crosses) {
        if (m >= kMaxClipVertices) return 0; // cannot happen for a convex input; Mesa drops it too
        (*outEdge)[m] = edgePrev;
        ClipPolygonVertex& nv = (*outList)[m++];
        const float rcp = 1.0f / (d - dPrev);
        if (d < 0.0f) { // going out: prev inside, cur outside
          const float t = d * rcp;
          if (t < 0.5f)
            interpolate(layout, t, cur, prev, nv);
          else
            interpolate(layout, -dPrev * rcp, prev, cur, nv);
          nv.edgeflag = false; // the edge from here runs along the plane
        } else {               // coming back in
          const float t = -dPrev * rcp;
          if (t < 0.5f)
            interpolate(layout, t, prev, cur, nv);
          else
            interpolate(layout, d * rcp, cur, prev, nv);
          nv.edgeflag = prev.edgeflag;
        }
      }
      dPrev = d;
    }
    std::swap(in, outList);
    std::swap(inEdge, outEdge);
    n = m;
  }
  if (n < 3) return 0;
  // The provoking vertex's flat values go to the polygon's vertex 0 (Mesa's copy_flat).
  for (int j = 0; j < layout.count; ++j)
    if (layout.mode[j] == Interpolation::Flat) (*in)[0].v.varyings[j] = a.varyings[j];
  for (int i = 0; i < n; ++i) out.v[i] = (*in)[i], out.edge[i] = (*inEdge)[i];
  out.count = n;
  return n;
}

bool clipLine(const ClipVertex& a, const ClipVertex& b, const VaryingLayout& layout, ClipPolygonVertex& outA,
              ClipPolygonVertex& outB) {
  const uint32_t ca = clipCodes(a.position), cb = clipCodes(b.position);
  outA = {a, true, true}, outB = {b, true, true};
  if ((ca | cb) == 0) return true;
  if (ca & cb) return false;
  float t0 = 0.0f, t1 = 0.0f;
  for (uint32_t mask = ca | cb; mask; mask &= mask - 1) {
    const int plane = __builtin_ctz(mask);
    const float d0 = distance(a.position, plane), d1 = distance(b.position, plane);
    if (!finite(d0) || !finite(d1)) return false;
    if (d1 < 0.0f) t1 = std::max(t1, d1 / (d1 - d0));
    if (d0 < 0.0f) t0 = std::max(t0, d0 / (d0 - d1));
    if (t0 + t1 >= 1.0f) return false;
  }
  const ClipPolygonVertex pa{a, true, true}, pb{b, true, true};
  if (ca) interpolate(layout, t0, pa, pb, outA);
  if (cb) interpolate(layout, t1, pb, pa, outB);
  // The provoking (first) vertex's flat values on both ends (Mesa's copy_flat).
  for (int j = 0; j < layout.count; ++j)
    if (layout.mode[j] == Interpolation::Flat) outA.v.varyings[j] = outB.v.varyings[j] = a.varyings[j];
  return true;
}

WindowVertex toWindow(const glm::vec4& clip, bool fused, float halfWidth, float halfHeight) {
  WindowVertex r;
  const float oow = 1.0f / clip.w;
  const float x = clip.x * oow, y = clip.y * oow;
  if (fused) {
    r.p.x = std::fma(x, halfWidth, halfWidth);
    r.p.y = std::fma(y, halfHeight, halfHeight);
  } else {
    r.p.x = x * halfWidth + halfWidth;
    r.p.y = y * halfHeight + halfHeight;
  }
  r.p.z = clip.z * oow;
  r.invW = oow;
  return r;
}

bool viewportUsesFma() {
  static const bool fma = __builtin_cpu_supports("fma");
  return fma;
}

} // namespace rtr::ref
