// The reference pipeline's draw driver: validation, vertex shading once per unique vertex, primitive
// assembly, geometry stage, clipping, setup and binning, then tiles in parallel. See pipeline.h. Lines,
// points and polygon modes: lines_pipeline.cpp.
#include "reference/pipeline.h"

#include "reference/pipeline_impl.h"

#include <algorithm>
#include <atomic>
#include <string>
#include <unordered_map>

namespace rtr::ref {
namespace {

constexpr uint32_t kBatchVertices = 1u << 16;   // vertex store per batch of instances
constexpr uint32_t kChunkPrimitives = 1u << 15; // primitives set up and binned per round
constexpr uint32_t kVertexBlock = 256;

using Topology = gfx::PrimitiveTopology;

uint32_t primitiveCount(Topology t, uint32_t n) {
  switch (t) {
  case Topology::PointList:
    return n;
  case Topology::LineList:
    return n / 2;
  case Topology::LineStrip:
    return n >= 2 ? n - 1 : 0;
  case Topology::TriangleList:
    return n / 3;
  default:
    return n >= 3 ? n - 2 : 0;
  }
}

Result<void> fail(const std::string& what) {
  return Error{"reference pipeline: " + what};
}

Result<void> validate(const Framebuffer& fb, const DrawCall& call) {
  if (!call.desc || !call.vertex || !call.fragment)
    return fail("draw without state, vertex or fragment stage");
  const gfx::PipelineDesc& d = *call.desc;
  const Topology t = d.inputAssembly.topology;
  if (t >= Topology::Count) return fail("unknown topology");
  if (d.raster.polygon >= gfx::PolygonMode::Count) return fail("unknown polygon mode");
  if (call.geometry && !isTriangles(t))
    return fail(std::string("a geometry stage with topology ") + gfx::name(t) + " (triangles only)");
  if (!(d.raster.lineWidth > 0.0f && d.raster.lineWidth <= kMaxPointSize))
    return fail("line width " + std::to_string(d.raster.lineWidth) + " is outside (0, 255]");
  if (d.raster.depthClamp) return fail("depth clamp is not implemented");
  if (d.raster.depthBias) return fail("depth bias is not implemented");
  if (d.multisample.sampleShading) return fail("sample shading is not implemented");
  if (d.inputAssembly.primitiveRestart && call.indices) return fail("primitive restart is not implemented");
  if (call.varyings.count > kMaxVaryings)
    return fail("more than " + std::to_string(kMaxVaryings) + " varying floats");
  if (d.multisample.samples != fb.samples())
    return fail("pipeline has " + std::to_string(d.multisample.samples) + " samples, framebuffer " +
                std::to_string(fb.samples()));
  const FramebufferDesc& f = fb.desc();
  if (d.targets.colorCount != f.colorCount || d.targets.depth != f.depth)
    return fail("pipeline target formats do not match the framebuffer");
  for (int i = 0; i < f.colorCount; ++i)
    if (d.targets.color[i] != f.color[i]) return fail("pipeline target formats do not match the framebuffer");
  return {};
}

} // namespace

void Device::Impl::clearWorkers() {
  for (Worker& w : workers) {
    for (auto& b : w.bins) b.clear();
    w.tris.clear();
    w.lines.clear();
  }
}

void Device::Impl::buildSlots(const DrawCall& c) {
  slotAt.resize(c.count);
  indexOfSlot.clear();
  if (!c.indices) {
    indexOfSlot.resize(c.count);
    for (uint32_t i = 0; i < c.count; ++i) slotAt[i] = i, indexOfSlot[i] = c.firstVertex + i;
    return;
  }
  const auto [lo, hi] = std::minmax_element(c.indices, c.indices + c.count);
  const uint64_t range = uint64_t(*hi) - *lo + 1;
  if (range <= std::max<uint64_t>(16ull * c.count, 1u << 16)) {
    dense.assign(range, ~0u);
    for (uint32_t i = 0; i < c.count; ++i) {
      uint32_t& s = dense[c.indices[i] - *lo];
      if (s == ~0u) s = static_cast<uint32_t>(indexOfSlot.size()), indexOfSlot.push_back(c.indices[i]);
      slotAt[i] = s;
    }
  } else {
    sparse.clear();
    for (uint32_t i = 0; i < c.count; ++i) {
      const auto [it, added] = sparse.try_emplace(c.indices[i], static_cast<uint32_t>(indexOfSlot.size()));
      if (added) indexOfSlot.push_back(c.indices[i]);
      slotAt[i] = it->second;
    }
  }
}

void Device::Impl::shadeVertices(uint32_t instance0, uint32_t instances) {
  const uint32_t unique = static_cast<uint32_t>(indexOfSlot.size());
  const uint32_t total = unique * instances;
  store.resize(total);
  std::atomic<uint32_t> next{0};
  pool.run([&](unsigned) {
    for (;;) {
      const uint32_t b = next.fetch_add(kVertexBlock);
      if (b >= total) return;
      for (uint32_t v = b; v < std::min(total, b + kVertexBlock); ++v)
        call->vertex->run(indexOfSlot[v % unique], call->firstInstance + instance0 + v / unique, store[v]);
    }
  });
}

void Device::Impl::emit(Worker& w, const ClipPolygonVertex* const v[3]) {
  // Built in place at the end of the worker's list (no copy of the ~400-byte record), dropped again
  // when setup rejects the triangle.
  BinnedTriangle& t = w.tris.emplace_back();
  std::array<RasterVertex, 3> rv;
  for (int k = 0; k < 3; ++k) {
    const glm::vec4& p = v[k]->v.position;
    if (!(p.w > 0.0f)) { // never divide by w <= 0 (or NaN)
      w.tris.pop_back();
      return;
    }
    const WindowVertex wv = toWindow(p, fma && v[k]->original, halfW, halfH);
    rv[k] = wv.p;
    t.invW[k] = wv.invW;
    t.z[k] = wv.p.z;
  }
  if (setupTriangle(rv, target, face, t.setup).status != RasterStatus::Rasterized) {
    w.tris.pop_back();
    return;
  }
  const int n = call->varyings.count;
  for (int k = 0; k < 3; ++k) std::copy_n(v[k]->v.varyings.begin(), n, t.varyings[k].begin());
  setupPlanes(rv, t.invW, t.varyings, call->varyings, t.setup.order, target.samples > 1, fma, t.planes);
  const uint32_t id = static_cast<uint32_t>(w.tris.size() - 1);
  const TriangleSetup& s = t.setup;
  for (int32_t ty = (s.y0 & ~1) / kTileSize; ty <= s.y1 / kTileSize; ++ty)
    for (int32_t tx = (s.x0 & ~1) / kTileSize; tx <= s.x1 / kTileSize; ++tx)
      w.bins[ty * tilesX + tx].push_back(id);
}

void Device::Impl::processTriangle(Worker& w, const ClipVertex& a, const ClipVertex& b, const ClipVertex& c) {
  const uint32_t ca = clipCodes(a.position), cb = clipCodes(b.position), cc = clipCodes(c.position);
  if (ca & cb & cc) return;
  if ((ca | cb | cc) == 0) {
    // Not clipped: the vertices are referenced, not copied (ClipPolygonVertex wraps them by value only
    // in the clipped path).
    ClipPolygonVertex pa{a, true}, pb{b, true}, pc{c, true};
    const ClipPolygonVertex* v[3] = {&pa, &pb, &pc};
    emit(w, v);
    return;
  }
  ClipPolygon poly;
  const int n = clipTriangle(a, b, c, call->varyings, poly);
  for (int i = 2; i < n; ++i) {
    const ClipPolygonVertex* v[3] = {&poly.v[0], &poly.v[i - 1], &poly.v[i]};
    emit(w, v);
  }
}

void Device::Impl::setupRange(Worker& w, uint32_t instance0, uint32_t prim0, uint32_t prim1,
                              uint32_t perInstance) {
  const uint32_t unique = static_cast<uint32_t>(indexOfSlot.size());
  const Topology topo = call->desc->inputAssembly.topology;
  for (uint32_t g = prim0; g < prim1; ++g) {
    const uint32_t inst = g / perInstance - instance0, prim = g % perInstance;
    const ClipVertex* base = store.data() + size_t(inst) * unique;
    if (!isTriangles(topo) || call->desc->raster.polygon != gfx::PolygonMode::Fill) {
      processPrimitive(w, prim, base);
      continue;
    }
    const std::array<uint32_t, 3> pos = trianglePositions(topo, prim);
    const ClipVertex &a = base[slotAt[pos[0]]], &b = base[slotAt[pos[1]]], &c = base[slotAt[pos[2]]];
    if (!call->geometry) {
      processTriangle(w, a, b, c);
      continue;
    }
    w.gsOut.clear();
    call->geometry->run({a, b, c}, w.gsOut);
    for (const std::array<ClipVertex, 3>& t : w.gsOut) processTriangle(w, t[0], t[1], t[2]);
  }
}

void Device::Impl::rasterTiles(const FragmentContext& ctx) {
  const int32_t tiles = tilesX * tilesY;
  std::atomic<int32_t> next{0};
  pool.run([&](unsigned) {
    for (;;) {
      const int32_t t = next.fetch_add(1);
      if (t >= tiles) return;
      const int32_t tx = t % tilesX, ty = t / tilesX;
      const PixelRect rect{tx * kTileSize, ty * kTileSize, (tx + 1) * kTileSize, (ty + 1) * kTileSize};
      // Workers' setup ranges are consecutive primitive ranges, so this is primitive order.
      for (Worker& w : workers)
        for (uint32_t id : w.bins[t])
          linesKind ? shadeLinePoint(ctx, w.lines[id], rect) : shadeTriangle(ctx, w.tris[id], rect);
    }
  });
}

Device::Device(unsigned threads)
    : impl_(std::make_unique<Impl>(threads ? threads : std::max(1u, std::thread::hardware_concurrency()))) {}
Device::~Device() = default;

unsigned Device::threads() const {
  return impl_->pool.size();
}

Result<void> Device::draw(Framebuffer& fb, const DrawCall& call) {
  RTR_TRY(validate(fb, call));
  const gfx::PipelineDesc& desc = *call.desc;
  const uint32_t perInstance = primitiveCount(desc.inputAssembly.topology, call.count);
  if (perInstance == 0 || call.instanceCount == 0 || desc.raster.rasterizerDiscard) return {};

  Impl& m = *impl_;
  m.fb = &fb, m.call = &call;
  m.tilesX = static_cast<int32_t>((fb.width() + kTileSize - 1) / kTileSize);
  m.tilesY = static_cast<int32_t>((fb.height() + kTileSize - 1) / kTileSize);
  m.halfW = 0.5f * static_cast<float>(fb.width());
  m.halfH = 0.5f * static_cast<float>(fb.height());
  m.fma = viewportUsesFma();
  m.target = {fb.width(), fb.height(), fb.samples()};
  m.face = {desc.raster.cull, desc.raster.front};
  m.linesKind = !isTriangles(desc.inputAssembly.topology) || desc.raster.polygon != gfx::PolygonMode::Fill;
  m.workers.resize(m.pool.size());
  for (Impl::Worker& w : m.workers) w.bins.resize(size_t(m.tilesX) * m.tilesY);
  m.clearWorkers();

  FragmentContext ctx;
  ctx.fb = &fb, ctx.desc = &desc, ctx.fragment = call.fragment, ctx.layout = call.varyings;
  ctx.sampleMask = static_cast<uint8_t>(desc.multisample.sampleMask & ((1u << fb.samples()) - 1));
  ctx.lateTests = call.fragment->mayDiscard() || desc.multisample.alphaToCoverage;

  m.buildSlots(call);
  const uint32_t unique = static_cast<uint32_t>(m.indexOfSlot.size());
  const uint32_t batch = std::max(1u, kBatchVertices / std::max(1u, unique));
  for (uint32_t i0 = 0; i0 < call.instanceCount; i0 += batch) {
    const uint32_t n = std::min(batch, call.instanceCount - i0);
    m.shadeVertices(i0, n);
    const uint32_t first = i0 * perInstance, last = (i0 + n) * perInstance; // global primitive numbers
    for (uint32_t c0 = first; c0 < last; c0 += kChunkPrimitives) {
      const uint32_t c1 = std::min(last, c0 + kChunkPrimitives);
      const unsigned W = m.pool.size();
      m.pool.run([&](unsigned w) {
        const uint32_t a = c0 + uint32_t(uint64_t(c1 - c0) * w / W),
                       b = c0 + uint32_t(uint64_t(c1 - c0) * (w + 1) / W);
        m.setupRange(m.workers[w], i0, a, b, perInstance);
      });
      m.rasterTiles(ctx);
      m.clearWorkers();
    }
  }
  return {};
}

} // namespace rtr::ref
