// Interpolation, fragment stage and merger for the quads of one triangle in one tile; see fragments.h.
#include "reference/fragments.h"

namespace rtr::ref {
namespace {

template <class Prim>
struct QuadJob {
  const FragmentContext* ctx;
  const Prim* prim;
};

bool facing(const BinnedTriangle& t) {
  return t.setup.frontFacing;
}
bool facing(const BinnedLine& l) {
  return l.frontFacing;
}

const AttributePlanes* planesOf(const BinnedTriangle& t) {
  return t.planes.valid ? &t.planes : nullptr;
}
const AttributePlanes* planesOf(const BinnedLine&) {
  return nullptr;
}

// Triangles: llvmpipe's plane equations (interpolation.h). Otherwise weights from the quad (triangle
// barycentrics, or (1 - t, t, 0) along a line), perspective-corrected with the vertices' 1/w.
template <class Prim>
void interpolate(const FragmentContext& ctx, const Prim& t, const RasterQuad& q, FragmentQuad& f) {
  const int n = ctx.layout.count;
  const AttributePlanes* planes = planesOf(t);
  for (int i = 0; i < 4; ++i) {
    const std::array<float, 3>& b = q.bary[i];
    // Perspective-correct weights: b_k / w_k renormalised (screen-space b, clip-space 1/w).
    std::array<float, 3> p = {b[0] * t.invW[0], b[1] * t.invW[1], b[2] * t.invW[2]};
    const float invW = p[0] + p[1] + p[2];
    if (invW != 0.0f)
      for (float& w : p) w /= invW;
    std::array<float, kMaxVaryings>& out = f.varyings[i];
    if (planes) evaluatePlanes(*planes, ctx.layout, q.x + (i & 1), q.y + (i >> 1), out);
    for (int j = 0; j < n && !planes; ++j) {
      const float v0 = t.varyings[0][j], v1 = t.varyings[1][j], v2 = t.varyings[2][j];
      switch (ctx.layout.mode[j]) {
      case Interpolation::Perspective:
        out[j] = p[0] * v0 + p[1] * v1 + p[2] * v2;
        break;
      case Interpolation::NoPerspective:
        out[j] = b[0] * v0 + b[1] * v1 + b[2] * v2;
        break;
      case Interpolation::Flat:
        out[j] = v0;
        break;
      }
    }
    const float z = b[0] * t.z[0] + b[1] * t.z[1] + b[2] * t.z[2];
    f.fragCoord[i] = glm::vec4(float(q.x + (i & 1)) + 0.5f, float(q.y + (i >> 1)) + 0.5f, z, invW);
  }
}

template <class Prim>
void shadeQuad(void* user, const RasterQuad& q) {
  const QuadJob<Prim>& job = *static_cast<const QuadJob<Prim>*>(user);
  const FragmentContext& ctx = *job.ctx;
  const gfx::PipelineDesc& desc = *ctx.desc;
  const bool front = facing(*job.prim);
  Framebuffer& fb = *ctx.fb;

  std::array<std::array<float, 4>, 4> depth = q.depth;
  if (const AttributePlanes* planes = planesOf(*job.prim))
    for (int i = 0; i < 4; ++i)
      for (uint32_t s = 0; s < fb.samples(); ++s) {
        const SampleOffset o = fb.samples() == 1 ? kSample1x : kSamples4x[s];
        depth[i][s] = evaluateDepth(*planes, q.x + (i & 1), q.y + (i >> 1), float(o.x) / float(kSubPixelOne),
                                    float(o.y) / float(kSubPixelOne));
      }
  std::array<uint8_t, 4> mask;
  uint8_t live = 0;
  for (int i = 0; i < 4; ++i) {
    mask[i] = q.mask[i] & ctx.sampleMask;
    if (mask[i] && !ctx.lateTests)
      mask[i] = depthStencil(fb, desc.depthStencil, q.x + (i & 1), q.y + (i >> 1), mask[i], depth[i], front);
    live |= static_cast<uint8_t>(mask[i] ? 1u << i : 0u);
  }
  if (!live) return;

  FragmentQuad f;
  f.x = q.x, f.y = q.y;
  f.liveMask = live;
  f.frontFacing = front;
  interpolate(ctx, *job.prim, q, f);
  FragmentQuadOutput out;
  ctx.fragment->run(f, out);

  const uint32_t samples = fb.samples();
  for (int i = 0; i < 4; ++i) {
    if (!mask[i]) continue;
    if (out.discardMask & (1u << i)) continue;
    FragmentColors& c = out.pixel[i];
    const uint32_t x = q.x + (i & 1), y = q.y + (i >> 1);
    uint8_t m = mask[i];
    if (ctx.lateTests) {
      if (desc.multisample.alphaToCoverage) m &= alphaToCoverageMask(c.color[0].a, samples);
      if (!m) continue;
      m = depthStencil(fb, desc.depthStencil, x, y, m, depth[i], front);
      if (!m) continue;
    }
    if (desc.multisample.alphaToOne)
      for (glm::vec4& col : c.color) col.a = 1.0f;
    blendAndWrite(fb, desc.blend, desc.targets, x, y, m, c);
  }
}

} // namespace

void shadeTriangle(const FragmentContext& ctx, const BinnedTriangle& tri, const PixelRect& tile) {
  QuadJob<BinnedTriangle> job{&ctx, &tri};
  traverseTriangle(tri.setup, tile, shadeQuad<BinnedTriangle>, &job);
}

void shadeLinePoint(const FragmentContext& ctx, const BinnedLine& line, const PixelRect& tile) {
  QuadJob<BinnedLine> job{&ctx, &line};
  traverseLinePoint(line.setup, tile, shadeQuad<BinnedLine>, &job);
}

} // namespace rtr::ref
