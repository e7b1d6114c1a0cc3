#pragma once
// Shadertoy's Image pass alone on Vulkan (Shadertoy mode without channel inputs): a fullscreen triangle
// running the user's fragment shader into an offscreen colour target (no depth, one sample), with the
// uniform block, the four channel samplers and the user-uniform block of shadertoy_source.h in
// descriptor set 0. Every channel reads a 1x1 opaque black texture, which is what Shadertoy's unbound
// channels read (0, 0, 0, 1); iChannelResolution of such a channel is 0.
// It is a Multipass (multipass.h) with one pass and no channels, so both modes share one render path;
// use Multipass directly for channels, buffers or the keyboard.
// Frames are synchronous (record, submit, wait). Limits: one frame in flight; not thread-safe.
#include "core/image.h"
#include "core/result.h"
#include "gfx/pipeline_desc.h"
#include "playground/shadertoy_uniforms.h"
#include "vk/context.h"

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>

namespace rtr::playground {

class Multipass;

struct ImagePassInfo {
  uint32_t width = 0, height = 0;
  gfx::ColorFormat format = gfx::ColorFormat::RGBA8_UNORM; // Shadertoy stores the colour unencoded
  uint32_t userUniformBytes = 0; // the user block's size (UserUniforms::blockSize()); 0: none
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
  // Out of memory and a lost device are ErrorTier::Failed errors.
  Result<rtr::Image> render(const ShadertoyInputs& inputs, bool readback);
  // The same with the user-uniform block's bytes (UserUniforms::pack(); may be empty: zeros).
  Result<rtr::Image> render(const ShadertoyInputs& inputs, std::span<const std::byte> userUniforms,
                            bool readback);

private:
  ImagePass() = default;
  std::unique_ptr<Multipass> multipass_;
};

} // namespace rtr::playground
