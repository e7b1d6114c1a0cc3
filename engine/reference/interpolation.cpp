// llvmpipe's plane-equation interpolation of triangle attributes; the arithmetic is stated in
// interpolation.h. Every expression below is written in llvmpipe's operation order, one rounding per
// operation (the target is built with -ffp-contract=off, so the compiler does not fuse them either).
#include "reference/interpolation.h"

#include <cmath>

namespace rtr::ref {
namespace {

struct Gradients {
  float dx20o, dy20o, dx01o, dy01o; // edge vectors times 1 / (2 area)
  float x0c, y0c;                   // the first setup vertex minus the pixel-centre offset
};

struct Plane {
  float a0, dadx, dady;
};

// lp_state_setup.c calc_coef4 for one channel.
Plane plane(const Gradients& g, float a0v, float a1v, float a2v) {
  const float da01 = a0v - a1v;
  const float da20 = a2v - a0v;
  Plane p;
  p.dadx = da01 * g.dy20o - da20 * g.dy01o;
  p.dady = da20 * g.dx01o - da01 * g.dx20o;
  const float dadxX0 = p.dadx * g.x0c;
  const float dadyY0 = p.dady * g.y0c;
  p.a0 = a0v - (dadxX0 + dadyY0);
  return p;
}

// lp_build_fmuladd twice: a0 + dadx x, then + dady y.
float evaluate(bool fused, float a0, float dadx, float dady, float x, float y) {
  if (fused) return std::fma(dady, y, std::fma(dadx, x, a0));
  const float ax = dadx * x + a0; // separate roundings (-ffp-contract=off)
  return dady * y + ax;
}

} // namespace

void setupPlanes(const std::array<RasterVertex, 3>& pos, const std::array<float, 3>& invW,
                 const std::array<std::array<float, kMaxVaryings>, 3>& varyings, const VaryingLayout& layout,
                 const std::array<int, 3>& order, bool multisampled, bool fused, AttributePlanes& out) {
  const RasterVertex &p0 = pos[order[0]], &p1 = pos[order[1]], &p2 = pos[order[2]];
  const float dx01 = p0.x - p1.x, dy01 = p0.y - p1.y;
  const float dx20 = p2.x - p0.x, dy20 = p2.y - p0.y;
  const float e = dx01 * dy20, f = dy01 * dx20;
  const float ooa = 1.0f / (e - f);
  out.valid = std::isfinite(ooa);
  if (!out.valid) return;
  out.fused = fused;
  const float centre = multisampled ? 0.0f : 0.5f; // lp_state_setup.c pixel_center
  out.centre = multisampled ? 0.5f : 0.0f;         // lp_bld_interp.c adds it per pixel instead
  const Gradients g{dx20 * ooa, dy20 * ooa, dx01 * ooa, dy01 * ooa, p0.x - centre, p0.y - centre};

  const float w0 = invW[order[0]], w1 = invW[order[1]], w2 = invW[order[2]];
  const Plane w = plane(g, w0, w1, w2);
  out.w0 = w.a0, out.dwdx = w.dadx, out.dwdy = w.dady;
  const Plane z = plane(g, p0.z, p1.z, p2.z);
  out.z0 = z.a0, out.dzdx = z.dadx, out.dzdy = z.dady;

  const auto& v0 = varyings[order[0]];
  const auto& v1 = varyings[order[1]];
  const auto& v2 = varyings[order[2]];
  for (int j = 0; j < layout.count; ++j) {
    Plane p{v0[j], 0.0f, 0.0f}; // flat: the provoking vertex (setup vertex 0 is always the first)
    if (layout.mode[j] == Interpolation::Perspective)
      p = plane(g, v0[j] * w0, v1[j] * w1, v2[j] * w2); // apply_perspective_corr: premultiply by 1/w
    else if (layout.mode[j] == Interpolation::NoPerspective)
      p = plane(g, v0[j], v1[j], v2[j]);
    out.a0[j] = p.a0, out.dadx[j] = p.dadx, out.dady[j] = p.dady;
  }
}

float evaluateDepth(const AttributePlanes& p, int32_t x, int32_t y, float sx, float sy) {
  const float px = p.centre == 0.0f ? float(x) : float(x) + sx;
  const float py = p.centre == 0.0f ? float(y) : float(y) + sy;
  return evaluate(p.fused, p.z0, p.dzdx, p.dzdy, px, py);
}

void evaluatePlanes(const AttributePlanes& p, const VaryingLayout& layout, int32_t x, int32_t y,
                    std::array<float, kMaxVaryings>& out) {
  const float px = float(x) + p.centre, py = float(y) + p.centre;
  bool haveOow = false;
  float oow = 0.0f;
  for (int j = 0; j < layout.count; ++j) {
    switch (layout.mode[j]) {
    case Interpolation::Flat:
      out[j] = p.a0[j];
      break;
    case Interpolation::NoPerspective:
      out[j] = evaluate(p.fused, p.a0[j], p.dadx[j], p.dady[j], px, py);
      break;
    case Interpolation::Perspective:
      if (!haveOow) {
        oow = 1.0f / evaluate(p.fused, p.w0, p.dwdx, p.dwdy, px, py); // lp_build_rcp is a division
        haveOow = true;
      }
      out[j] = evaluate(p.fused, p.a0[j], p.dadx[j], p.dady[j], px, py) * oow;
      break;
    }
  }
}

} // namespace rtr::ref
