#pragma once
// Private to the reference pipeline: the state of Device (pipeline.cpp: vertices, triangles, tiles;
// lines_pipeline.cpp: lines and points). Not an interface.
#include "reference/clip.h"
#include "reference/fragments.h"
#include "reference/pipeline.h"
#include "reference/thread_pool.h"

#include <array>
#include <unordered_map>
#include <vector>

namespace rtr::ref {

inline constexpr int32_t kTileSize = 64; // even, so tiles partition the 2x2 quads

inline bool isTriangles(gfx::PrimitiveTopology t) {
  return t == gfx::PrimitiveTopology::TriangleList || t == gfx::PrimitiveTopology::TriangleStrip ||
         t == gfx::PrimitiveTopology::TriangleFan;
}

// Positions in the vertex/index stream of triangle i, in Vulkan's order for the first-vertex provoking
// mode (the default): strips (i, i+1+i%2, i+2-i%2), fans (i+1, i+2, 0); vertex 0 provokes.
inline std::array<uint32_t, 3> trianglePositions(gfx::PrimitiveTopology t, uint32_t i) {
  switch (t) {
  case gfx::PrimitiveTopology::TriangleStrip:
    return {i, i + 1 + (i & 1), i + 2 - (i & 1)};
  case gfx::PrimitiveTopology::TriangleFan:
    return {i + 1, i + 2, 0};
  default:
    return {3 * i, 3 * i + 1, 3 * i + 2};
  }
}

struct Device::Impl {
  explicit Impl(unsigned threads) : pool(threads) {}

  struct Worker {
    std::vector<BinnedTriangle> tris;
    std::vector<BinnedLine> lines;           // lines and points (one kind per draw, see linesKind)
    std::vector<std::vector<uint32_t>> bins; // per tile: indices into tris or lines, primitive order
    std::vector<std::array<ClipVertex, 3>> gsOut;
  };

  ThreadPool pool;
  std::vector<Worker> workers;
  std::vector<uint32_t> slotAt;      // per stream position: slot of its vertex
  std::vector<uint32_t> indexOfSlot; // gl_VertexIndex of each slot
  std::vector<ClipVertex> store;     // [instance in batch][slot]
  std::unordered_map<uint32_t, uint32_t> sparse;
  std::vector<uint32_t> dense;

  // Per draw.
  Framebuffer* fb = nullptr;
  const DrawCall* call = nullptr;
  int32_t tilesX = 0, tilesY = 0;
  float halfW = 0, halfH = 0;
  bool fma = false;
  RasterTarget target;
  RasterFaceState face;
  bool linesKind = false; // the draw rasterizes lines or points (topology or polygon mode)

  void buildSlots(const DrawCall& c);
  void shadeVertices(uint32_t instance0, uint32_t instances);
  void setupRange(Worker& w, uint32_t instance0, uint32_t prim0, uint32_t prim1, uint32_t perInstance);
  void processTriangle(Worker& w, const ClipVertex& a, const ClipVertex& b, const ClipVertex& c);
  void emit(Worker& w, const ClipPolygonVertex* const v[3]);
  void rasterTiles(const FragmentContext& ctx);
  // lines_pipeline.cpp
  void processPrimitive(Worker& w, uint32_t prim, const ClipVertex* base);
  void processPoint(Worker& w, const ClipVertex& v);
  void processLine(Worker& w, const ClipVertex& a, const ClipVertex& b);
  void processPolygonMode(Worker& w, const ClipVertex& a, const ClipVertex& b, const ClipVertex& c);
  void emitLinePoint(Worker& w, const ClipPolygonVertex* const* v, int n, const ClipVertex& flatSource,
                     bool frontFacing);
  void clearWorkers();
};

} // namespace rtr::ref
