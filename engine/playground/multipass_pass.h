#pragma once
// One pass of a Shadertoy program on Vulkan (internal to multipass.cpp): the fullscreen-triangle pipeline
// for the pass's fragment shader and target format, its set-0 layout (uniform block at binding 0, four
// combined image samplers at 1..4, the user-uniform block at kUserUniformBinding), its own uniform
// buffers (so every pass of a frame has its own iChannelResolution and user values) and two descriptor
// sets, one per frame parity (buffers are ping-ponged, so what a channel reads alternates).
// Limits: synchronous use only (the buffers are rewritten between frames, not per frame in flight).
#include "core/result.h"
#include "playground/shadertoy_uniforms.h"
#include "vk/resources.h"

#include <cstddef>
#include <memory>
#include <span>
#include <string>

namespace rtr::playground {

class MultipassPass {
public:
  static Result<std::unique_ptr<MultipassPass>> create(const vk::Context& ctx, VkFormat target,
                                                       std::span<const uint32_t> fragmentSpirv,
                                                       uint32_t userUniformBytes, const std::string& name);
  // Channel `channel` of the set for `parity` samples `view` with `sampler`.
  void bindChannel(int parity, int channel, VkImageView view, VkSampler sampler);
  // The block and the user bytes (truncated or zero-padded to the size given at creation).
  void setUniforms(const ShadertoyBlock& block, std::span<const std::byte> user);
  // Inside a rendering: pipeline, the parity's set, one triangle.
  void record(VkCommandBuffer cmd, int parity) const;

private:
  explicit MultipassPass(const vk::Context& ctx) : ctx_(ctx) {}
  const vk::Context& ctx_;
  uint32_t userBytes_ = 0;
  vk::UniqueBuffer uniforms_, user_;
  vk::UniqueDescriptorSetLayout setLayout_;
  vk::UniquePipelineLayout layout_;
  vk::UniqueDescriptorPool pool_;
  VkDescriptorSet sets_[2] = {VK_NULL_HANDLE, VK_NULL_HANDLE}; // freed with the pool
  vk::UniquePipeline pipeline_;
};

} // namespace rtr::playground
