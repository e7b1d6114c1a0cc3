#include "gfx/pipeline_desc.h"

namespace rtr::gfx {

uint64_t hashBytes(const void* data, size_t size, uint64_t seed) {
  const auto* p = static_cast<const unsigned char*>(data);
  uint64_t h = seed;
  for (size_t i = 0; i < size; ++i) h = (h ^ p[i]) * 1099511628211ull;
  return h;
}

BlendTargetState blendOver() {
  BlendTargetState b;
  b.enable = true;
  b.srcColor = BlendFactor::SrcAlpha;
  b.dstColor = BlendFactor::OneMinusSrcAlpha;
  b.srcAlpha = BlendFactor::One;
  b.dstAlpha = BlendFactor::OneMinusSrcAlpha;
  return b;
}

BlendTargetState blendPremultipliedOver() {
  BlendTargetState b = blendOver();
  b.srcColor = BlendFactor::One;
  return b;
}

BlendTargetState blendAdditive() {
  BlendTargetState b;
  b.enable = true;
  b.srcColor = BlendFactor::SrcAlpha;
  b.dstColor = BlendFactor::One;
  b.srcAlpha = BlendFactor::Zero;
  b.dstAlpha = BlendFactor::One;
  return b;
}

} // namespace rtr::gfx
