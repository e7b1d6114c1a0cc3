// The reference pipeline's line and point paths, in the order Mesa's draw module runs them for lavapipe
// 22.3.6 (draw_pipe_validate.c: clip -> cull -> flatshade -> unfilled -> llvmpipe setup):
//
// - PointList: every vertex a point. Clipped against z only (draw's guard_band_points_xy: a point whose
//   centre is off-screen still draws its on-screen part), dropped for w <= 0 or a non-finite x, y.
// - LineList (2i, 2i+1), LineStrip (i, i+1): clipped like triangles against all six planes (clip.h).
// - Polygon mode Line / Point (triangle topologies, also geometry-stage output): each triangle is clipped
//   (Line: all planes; Point: z only), and every fan triangle of the result is then culled by the sign of
//   det = (v0 - v2) x (v1 - v2) of its float framebuffer coordinates (draw_pipe_cull.c: det < 0 is
//   counter-clockwise; det = 0 counts as back-facing and is drawn unless back faces are culled), then
//   drawn as its edges (v2, v0), (v0, v1), (v1, v2) or its points v0, v1, v2 (draw_pipe_unfilled.c), each
//   where the edge flag and the start vertex's flag are set (clipping's new edges along a frustum plane
//   are not drawn; the fan's inner edges are not drawn). So an edge shared by two triangles is drawn
//   twice and a shared vertex twice. gl_FrontFacing is the triangle's facing (det < 0 with a CCW front),
//   flat varyings are the triangle's provoking vertex's (draw's flatshade stage).
// - Lines and points of the topologies are front-facing; flat = the first vertex.
#include "reference/pipeline_impl.h"

#include <cmath>

namespace rtr::ref {
namespace {

using Topology = gfx::PrimitiveTopology;

bool culledByCull(gfx::CullMode cull, bool back) {
  switch (cull) {
  case gfx::CullMode::None:
    return false;
  case gfx::CullMode::Front:
    return !back;
  case gfx::CullMode::Back:
    return back;
  default:
    return true;
  }
}

} // namespace

void Device::Impl::processPrimitive(Worker& w, uint32_t prim, const ClipVertex* base) {
  const Topology topo = call->desc->inputAssembly.topology;
  switch (topo) {
  case Topology::PointList:
    processPoint(w, base[slotAt[prim]]);
    return;
  case Topology::LineList:
    processLine(w, base[slotAt[2 * prim]], base[slotAt[2 * prim + 1]]);
    return;
  case Topology::LineStrip:
    processLine(w, base[slotAt[prim]], base[slotAt[prim + 1]]);
    return;
  default:
    break;
  }
  const std::array<uint32_t, 3> pos = trianglePositions(topo, prim);
  const ClipVertex &a = base[slotAt[pos[0]]], &b = base[slotAt[pos[1]]], &c = base[slotAt[pos[2]]];
  if (!call->geometry) {
    processPolygonMode(w, a, b, c);
    return;
  }
  w.gsOut.clear();
  call->geometry->run({a, b, c}, w.gsOut);
  for (const std::array<ClipVertex, 3>& t : w.gsOut) processPolygonMode(w, t[0], t[1], t[2]);
}

void Device::Impl::processPoint(Worker& w, const ClipVertex& v) {
  const glm::vec4& p = v.position;
  if (clipCodes(p) & kDepthClipPlanes) return;
  if (!(p.w > 0.0f) || !std::isfinite(p.x) || !std::isfinite(p.y)) return;
  const ClipPolygonVertex pv{v, true, true};
  const ClipPolygonVertex* list[1] = {&pv};
  emitLinePoint(w, list, 1, v, true);
}

void Device::Impl::processLine(Worker& w, const ClipVertex& a, const ClipVertex& b) {
  ClipPolygonVertex ca, cb;
  if (!clipLine(a, b, call->varyings, ca, cb)) return;
  const ClipPolygonVertex* list[2] = {&ca, &cb};
  emitLinePoint(w, list, 2, ca.v, true);
}

void Device::Impl::processPolygonMode(Worker& w, const ClipVertex& a, const ClipVertex& b,
                                      const ClipVertex& c) {
  const bool points = call->desc->raster.polygon == gfx::PolygonMode::Point;
  const uint32_t planes = points ? kDepthClipPlanes : kAllClipPlanes;
  const uint32_t ca = clipCodes(a.position) & planes, cb = clipCodes(b.position) & planes,
                 cc = clipCodes(c.position) & planes;
  if (ca & cb & cc) return;
  ClipPolygon poly;
  if ((ca | cb | cc) == 0) {
    poly.v[0] = {a, true, true}, poly.v[1] = {b, true, true}, poly.v[2] = {c, true, true};
    poly.edge[0] = poly.edge[1] = poly.edge[2] = true;
    poly.count = 3;
  } else if (clipTriangle(a, b, c, call->varyings, poly, planes) == 0) {
    return;
  }
  const int n = poly.count;
  const bool frontCcw = call->desc->raster.front == gfx::FrontFace::CounterClockwise;
  for (int i = 2; i < n; ++i) {
    const ClipPolygonVertex* v[3] = {&poly.v[0], &poly.v[i - 1], &poly.v[i]};
    // Facing from the float framebuffer coordinates, as the cull stage computes it.
    std::array<RasterVertex, 3> wv;
    bool divisible = true;
    for (int k = 0; k < 3; ++k) {
      const glm::vec4& p = v[k]->v.position;
      divisible = divisible && p.w > 0.0f;
      if (divisible) wv[k] = toWindow(p, fma && v[k]->original, halfW, halfH).p;
    }
    if (!divisible) continue; // w <= 0 never reaches the divide (only a z-only clip can leave w = 0)
    const float ex = wv[0].x - wv[2].x, ey = wv[0].y - wv[2].y;
    const float fx = wv[1].x - wv[2].x, fy = wv[1].y - wv[2].y;
    const float det = ex * fy - ey * fx;
    const bool front = frontCcw ? det < 0.0f : det > 0.0f;
    if (culledByCull(call->desc->raster.cull, !front)) continue;
    // Mesa's emit_poly edge flags: edge 0 (v0 -> v1) on the first fan triangle, edge 1 (v1 -> v2) on
    // every one, edge 2 (v2 -> v0) on the last.
    const bool e0 = i == 2 && poly.edge[0], e1 = poly.edge[i - 1], e2 = i == n - 1 && poly.edge[n - 1];
    if (points) {
      const bool draw[3] = {e0, e1, e2};
      for (int k = 0; k < 3; ++k)
        if (draw[k] && v[k]->edgeflag) emitLinePoint(w, &v[k], 1, poly.v[0].v, front);
      continue;
    }
    const ClipPolygonVertex* l20[2] = {v[2], v[0]};
    const ClipPolygonVertex* l01[2] = {v[0], v[1]};
    const ClipPolygonVertex* l12[2] = {v[1], v[2]};
    if (e2 && v[2]->edgeflag) emitLinePoint(w, l20, 2, poly.v[0].v, front);
    if (e0 && v[0]->edgeflag) emitLinePoint(w, l01, 2, poly.v[0].v, front);
    if (e1 && v[1]->edgeflag) emitLinePoint(w, l12, 2, poly.v[0].v, front);
  }
}

void Device::Impl::emitLinePoint(Worker& w, const ClipPolygonVertex* const* v, int n,
                                 const ClipVertex& flatSource, bool frontFacing) {
  BinnedLine& l = w.lines.emplace_back();
  std::array<RasterVertex, 2> rv;
  for (int k = 0; k < n; ++k) {
    const glm::vec4& p = v[k]->v.position;
    if (!(p.w > 0.0f)) { // never divide by w <= 0 (or NaN)
      w.lines.pop_back();
      return;
    }
    const WindowVertex wv = toWindow(p, fma && v[k]->original, halfW, halfH);
    rv[k] = wv.p;
    l.invW[k] = wv.invW;
    l.z[k] = wv.p.z;
  }
  const bool ok = n == 2 ? setupLine(rv[0], rv[1], call->desc->raster.lineWidth, target, l.setup)
                         : setupPoint(rv[0], v[0]->v.pointSize, target, l.setup);
  if (!ok) {
    w.lines.pop_back();
    return;
  }
  l.frontFacing = frontFacing;
  const int count = call->varyings.count;
  for (int k = 0; k < n; ++k) std::copy_n(v[k]->v.varyings.begin(), count, l.varyings[k].begin());
  for (int j = 0; j < count; ++j)
    if (call->varyings.mode[j] == Interpolation::Flat) l.varyings[0][j] = flatSource.varyings[j];
  const uint32_t id = static_cast<uint32_t>(w.lines.size() - 1);
  const LinePointSetup& s = l.setup;
  for (int32_t ty = (s.y0 & ~1) / kTileSize; ty <= s.y1p / kTileSize; ++ty)
    for (int32_t tx = (s.x0 & ~1) / kTileSize; tx <= s.x1p / kTileSize; ++tx)
      w.bins[ty * tilesX + tx].push_back(id);
}

} // namespace rtr::ref
