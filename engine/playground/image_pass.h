#pragma once
// Shadertoy's Image pass on Vulkan: a fullscreen triangle running the user's fragment shader into an
// offscreen colour target (no depth, one sample), with the uniform block and the four channel samplers
// of shadertoy_source.h in descriptor set 0. Every channel is bound to a 1x1 opaque black texture, which
// is what Shadertoy's unbound channels read (0, 0, 0, 1); iChannelResolution of such a channel is 0.
// Frames are synchronous (record, submit, wait), which is all headless mode needs.
// Limits: single pass, no channel inputs yet, one frame in flight; not thread-safe.
#include "core/image.h"
#include "core/result.h"
#include "gfx/pipeline_desc.h"
#include "playground/shadertoy_uniforms.h"
#include "vk/offscreen.h"
#include "vk/sampler_cache.h"
#include "vk/texture.h"

#include <cstdint>
#include <memory>
#include <span>

namespace rtr::playground {

struct ImagePassInfo {
  uint32_t width = 0, height = 0;
  gfx::ColorFormat format = gfx::ColorFormat::RGBA8_UNORM; // Shadertoy stores the colour unencoded
};

class ImagePass {
public:
  // `fragmentSpirv`: a compileShadertoy result. Errors (size, format) are one line.
  static Result<std::unique_ptr<ImagePass>> create(const vk::Context& ctx, const ImagePassInfo& info,
                                                   std::span<const uint32_t> fragmentSpirv);
  ~ImagePass();
  ImagePass(const ImagePass&) = delete;
  ImagePass& operator=(const ImagePass&) = delete;

  // Renders one frame with `inputs` (iChannelResolution is overwritten with the bound channels' sizes)
  // and waits for it; with `readback` the frame is copied out and returned, else the Image is empty.
  rtr::Image render(const ShadertoyInputs& inputs, bool readback);

private:
  explicit ImagePass(const vk::Context& ctx) : ctx_(ctx), samplers_(ctx) {}

  const vk::Context& ctx_;
  ImagePassInfo info_;
  vk::OffscreenTarget target_;
  vk::SamplerCache samplers_;
  vk::Texture black_;
  vk::UniqueBuffer uniforms_;
  vk::UniqueDescriptorSetLayout setLayout_;
  vk::UniquePipelineLayout layout_;
  vk::UniqueDescriptorPool pool_;
  VkDescriptorSet set_ = VK_NULL_HANDLE; // freed with the pool
  vk::UniquePipeline pipeline_;
};

} // namespace rtr::playground
