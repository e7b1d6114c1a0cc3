// Homogeneous clipping as Mesa's draw module does it; the rules are stated in clip.h.
#include "reference/clip.h"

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
                 ClipPolygon& out) {
  out.count = 0;
  const uint32_t ca = clipCodes(a.position), cb = clipCodes(b.position), cc = clipCodes(c.position);
  if (ca & cb & cc) return 0; // all outside one plane
  uint32_t mask = ca | cb | cc;

  // Two buffers, swapped per plane; one spare slot for the closing vertex (Mesa's inlist[n] = inlist[0]).
  std::array<ClipPolygonVertex, kMaxClipVertices + 1> bufA, bufB;
  auto* in = &bufA;
  auto* outList = &bufB;
  (*in)[0] = {a, true}, (*in)[1] = {b, true}, (*in)[2] = {c, true};
  int n = 3;
  while (mask && n >= 3) {
    const int plane = __builtin_ctz(mask);
    mask &= mask - 1;
    float dPrev = distance((*in)[0].v.position, plane);
    if (!finite(dPrev)) return 0;
    (*in)[n] = (*in)[0];
    int m = 0;
    for (int i = 1; i <= n; ++i) {
      const ClipPolygonVertex& prev = (*in)[i - 1];
      const ClipPolygonVertex& cur = (*in)[i];
      const float d = distance(cur.v.position, plane);
      if (!finite(d)) return 0;
      bool crosses;
      if (dPrev >= 0.0f) {
        (*outList)[m++] = prev;
        crosses = d < 0.0f;
      } else {
        crosses = !(d < 0.0f);
      }
      if (crosses) {
        if (m >= kMaxClipVertices) return 0; // cannot happen for a convex input; Mesa drops it too
        ClipPolygonVertex& nv = (*outList)[m++];
        const float rcp = 1.0f / (d - dPrev);
        if (d < 0.0f) { // going out: prev inside, cur outside
          const float t = d * rcp;
          if (t < 0.5f)
            interpolate(layout, t, cur, prev, nv);
          else
            interpolate(layout, -dPrev * rcp, prev, cur, nv);
        } else { // coming back in
          const float t = -dPrev * rcp;
          if (t < 0.5f)
            interpolate(layout, t, prev, cur, nv);
          else
            interpolate(layout, d * rcp, cur, prev, nv);
        }
      }
      dPrev = d;
    }
    std::swap(in, outList);
    n = m;
  }
  if (n < 3) return 0;
  // The provoking vertex's flat values go to the polygon's vertex 0 (Mesa's copy_flat).
  for (int j = 0; j < layout.count; ++j)
    if (layout.mode[j] == Interpolation::Flat) (*in)[0].v.varyings[j] = a.varyings[j];
  for (int i = 0; i < n; ++i) out.v[i] = (*in)[i];
  out.count = n;
  return n;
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
