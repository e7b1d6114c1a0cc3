#pragma once
// A Shadertoy program on Vulkan: Buffers A-D and the Image pass, run in that order every frame, as on
// Shadertoy. Buffers are R32G32B32A32_SFLOAT at the output size and ping-ponged: in frame f a buffer
// renders into its image f % 2 while its other image holds frame f - 1's content, so
//   - a pass reading a buffer that ran EARLIER in this frame (A read by B..D or Image) sees this frame's,
//   - a pass reading itself or a LATER buffer (A read by A, B read by A) sees last frame's content,
// and every buffer reads 0 everywhere before its first frame (both images cleared at creation/restart).
// Channels: buffers, images and cubes (channel_textures.h), the keyboard texture (keyboard_texture.h,
// refreshed on the GPU only when it changed), or nothing (a 1x1 opaque black texture). iChannelResolution
// is filled per pass from what each channel holds (0 for an unbound one); iChannelTime stays 0 (no media).
// The Image pass renders into a vk::OffscreenTarget of the format asked for (UNORM: Shadertoy's values as
// written) and is read back on request.
// Each frame is one command buffer, submitted and waited for (synchronous); barriers order each buffer's
// writes before later passes' reads and its reads before next frame's overwrite.
// Limits: buffers are not resized (recreate for a new size); no mip chains on buffers; not thread-safe.
#include "core/image.h"
#include "core/result.h"
#include "gfx/pipeline_desc.h"
#include "playground/keyboard_texture.h"
#include "playground/multipass_desc.h"
#include "playground/multipass_pass.h"
#include "playground/shadertoy_uniforms.h"
#include "vk/offscreen.h"
#include "vk/sampler_cache.h"
#include "vk/texture.h"

#include <array>
#include <cstddef>
#include <map>
#include <memory>
#include <span>
#include <vector>

namespace rtr::playground {

// A description whose passes are compiled (multipass_compile.h): SPIR-V and user-uniform block size of
// every present pass; channel textures loaded (loadChannelTextures).
struct MultipassProgram {
  MultipassDesc desc;
  std::array<std::vector<uint32_t>, kPassCount> spirv;
  std::array<uint32_t, kPassCount> userUniformBytes{};
};

struct MultipassInfo {
  uint32_t width = 0, height = 0;
  gfx::ColorFormat format = gfx::ColorFormat::RGBA8_UNORM; // the Image pass's target
};

class Multipass {
public:
  static Result<std::unique_ptr<Multipass>> create(const vk::Context& ctx, const MultipassProgram& program,
                                                   const MultipassInfo& info);
  ~Multipass();
  Multipass(const Multipass&) = delete;
  Multipass& operator=(const Multipass&) = delete;

  // Runs every pass once with `inputs` (iChannelResolution is set per pass) and the user-uniform bytes of
  // each pass (index kImagePass for the Image pass; missing or short spans leave zeros). With `readback`
  // the Image pass's frame is returned, else an empty Image. Out of memory and a lost device while
  // submitting or waiting are ErrorTier::Failed errors.
  Result<rtr::Image> render(const ShadertoyInputs& inputs, bool readback,
                            std::span<const std::span<const std::byte>> userUniforms = {});
  // Buffers back to 0 and the keyboard released (Shadertoy's restart). Fails as render() does.
  Result<void> restart();
  // The keyboard texture every keyboard channel reads; update it before render().
  KeyboardTexture& keyboard() { return keyboard_; }
  const MultipassInfo& info() const { return info_; }

private:
  explicit Multipass(const vk::Context& ctx) : ctx_(ctx), samplers_(ctx) {}
  Result<void> createResources(const MultipassProgram& program);
  Result<void> bindChannels(const MultipassProgram& program);
  void recordBuffer(VkCommandBuffer cmd, int buffer, int parity) const;
  void recordKeyboardUpload(VkCommandBuffer cmd);

  const vk::Context& ctx_;
  MultipassInfo info_;
  vk::SamplerCache samplers_;
  vk::OffscreenTarget target_;
  vk::Texture black_;
  std::vector<vk::Texture> textures_;                  // image and cube channels
  std::map<const TextureImage*, size_t> textureIndex_; // channel texture -> textures_ index
  std::array<bool, kPassCount> present_{};
  std::array<std::array<glm::vec3, kChannelCount>, kPassCount> channelSizes_{};
  std::array<std::array<vk::UniqueImage, 2>, kBufferCount> buffers_;
  std::array<std::unique_ptr<MultipassPass>, kPassCount> passes_;
  KeyboardTexture keyboard_;
  bool usesKeyboard_ = false;
  vk::UniqueImage keyboardImage_;
  vk::UniqueBuffer keyboardStaging_;
  uint64_t keyboardUploaded_ = ~uint64_t(0);
  uint64_t frame_ = 0; // frames rendered since creation/restart (the ping-pong parity)
  bool cleared_ = false;
};

} // namespace rtr::playground
