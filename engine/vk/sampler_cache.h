#pragma once
// SamplerCache: one VkSampler per distinct sampler state (note §6.2: filters, mipmapping, anisotropy;
// §6.1: the corresponder function's address modes), created on first use and destroyed with the cache.
// The key is the *effective* gfx::SamplerDesc (after the adjustments below) compared bytewise
// (hash(desc) + operator==), so descs that Vulkan would treat identically share one sampler.
//
// What is adjusted rather than refused (each keeps validation silent on any device):
// - maxAnisotropy is clamped to [1, VkPhysicalDeviceLimits::maxSamplerAnisotropy] (16 on lavapipe), and
//   anisotropy is forced off when the device feature samplerAnisotropy is not enabled;
// - mipLodBias is clamped to [-maxSamplerLodBias, +maxSamplerLodBias] (15 on lavapipe);
// - fields Vulkan ignores are zeroed in the key: maxAnisotropy without anisotropy, compareOp without
//   compare, customBorderColor unless borderColor == FloatCustom.
// What is refused with one line ("sampler: ..."):
// - borderColor FloatCustom without VK_EXT_custom_border_color (+ customBorderColors and
//   customBorderColorWithoutFormat), or beyond maxCustomBorderColorSamplers;
// - addressMode MirrorClampToEdge without the Vulkan 1.2 feature samplerMirrorClampToEdge;
// - maxLod < minLod (or either not a number), minLod < 0;
// - unnormalizedCoordinates with any state the spec forbids alongside it (VUID-VkSamplerCreateInfo-
//   unnormalizedCoordinates-01072..01077: min != mag filter, linear mipmap mode, LOD range other than
//   [0, 0], U/V address modes other than clamp-to-edge/-border, anisotropy or compare on).
// Limits: the cache only grows (a scene has a handful of samplers); not thread-safe.
#include "core/result.h"
#include "gfx/sampler_desc.h"
#include "vk/context.h"

#include <cstddef>
#include <unordered_map>
#include <vulkan/vulkan.h>

namespace rtr::vk {

class SamplerCache {
public:
  explicit SamplerCache(const Context& ctx);
  ~SamplerCache();
  SamplerCache(const SamplerCache&) = delete;
  SamplerCache& operator=(const SamplerCache&) = delete;

  // The sampler for `desc` (created on first request; the same handle for every equal effective desc).
  Result<VkSampler> get(const gfx::SamplerDesc& desc);
  // The desc the sampler for `desc` is created from (clamped and normalized as above); for tests and
  // for the CPU reference, which should sample with what the GPU actually got.
  gfx::SamplerDesc effective(const gfx::SamplerDesc& desc) const;
  size_t size() const { return samplers_.size(); }

private:
  struct Hash {
    size_t operator()(const gfx::SamplerDesc& d) const { return size_t(gfx::hash(d)); }
  };
  Result<void> check(const gfx::SamplerDesc& d) const;

  const Context* ctx_;
  uint32_t maxCustomBorderSamplers_ = 0;
  uint32_t customBorderSamplers_ = 0;
  std::unordered_map<gfx::SamplerDesc, VkSampler, Hash> samplers_;
};

} // namespace rtr::vk
