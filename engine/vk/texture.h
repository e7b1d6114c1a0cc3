#pragma once
// Sampled textures on the GPU (note §6: the image that texturing reads, with its mip chain §6.2.2).
//
// uploadTexture copies a core TextureImage (every level and layer, bytes as they are) into a device-local
// optimal-tiling image through a staging buffer, in one command buffer waited on with a fence
// (synchronous). With TextureUploadOptions::gpuMips only level 0 is uploaded (any other levels of the
// TextureImage are ignored) and the full Vulkan chain (floor halving down to 1x1, mipLevelCount) is made
// with vkCmdBlitImage, level by level, each from the one above, with VK_FILTER_LINEAR — which requires the
// format's optimal-tiling features BLIT_SRC, BLIT_DST and SAMPLED_IMAGE_FILTER_LINEAR (checked; a one-line
// error naming the format when absent). The blit filters sRGB formats in linear light (decode, filter,
// encode) as the spec requires, and does not premultiply alpha. For an even size it is the exact 2x2
// average; for an odd size it is a bilinear sample at the destination texel centre (a footprint of 2
// source texels where the exact area average covers ~2+1/n), so it differs from generateMipsCpu(Box) by
// up to half the weight difference times the local value range — see tests/vk/texture_test.cpp.
//
// Image kinds: TextureImage::cube (6 layers, square) -> CUBE_COMPATIBLE image with a CUBE view;
// layers > 1 -> 2D_ARRAY view; else a 2D view. Final layout SHADER_READ_ONLY_OPTIMAL for every
// subresource, made visible to the vertex, fragment and compute shader stages (synchronization2).
// Checked before anything is created (one line "texture 'name': ..."): sizes against
// maxImageDimension2D / maxImageDimensionCube / maxImageArrayLayers and vkGetPhysicalDeviceImageFormat-
// Properties, the level list against the Vulkan sizes (mipSize) and byte counts, a cube's 6 square faces.
// Running out of memory (the image, the staging buffer, the upload's command buffer) or a lost device is
// an ErrorTier::Failed error naming the texture and its size (vk/resources.h), never an abort.
// Limits: one VkDeviceMemory per texture (no sub-allocator); uploads wait for the queue each time;
// not thread-safe (one queue, used by the caller's thread).
#include "core/result.h"
#include "core/texture_image.h"
#include "vk/resources.h"

#include <string>
#include <utility>

namespace rtr::vk {

// RGBA8_SRGB -> VK_FORMAT_R8G8B8A8_SRGB, RGBA8_UNORM -> _UNORM, RGBA16_SFLOAT -> R16G16B16A16_SFLOAT,
// RGBA32_SFLOAT -> R32G32B32A32_SFLOAT.
VkFormat vkFormat(TexelFormat format);

struct TextureUploadOptions {
  bool gpuMips = false; // level 0 only, then the blit chain (see above)
  std::string name;     // debug name and the error-message prefix; "texture" when empty
};

// RAII owner of the VkImage, its memory and its view. Move-only.
class Texture {
public:
  Texture() = default;
  // A moved-from Texture is empty (levels() == 0, null handles).
  Texture(Texture&& o) noexcept { *this = std::move(o); }
  Texture& operator=(Texture&& o) noexcept {
    if (this != &o) {
      image_ = std::move(o.image_);
      texelFormat_ = o.texelFormat_;
      levels_ = std::exchange(o.levels_, 0u);
      layers_ = std::exchange(o.layers_, 0u);
      cube_ = std::exchange(o.cube_, false);
      linearFilterable_ = std::exchange(o.linearFilterable_, false);
      name_ = std::move(o.name_);
    }
    return *this;
  }
  VkImage image() const { return image_->image; }
  VkImageView view() const { return image_->view; }
  VkFormat format() const { return image_->format; }
  TexelFormat texelFormat() const { return texelFormat_; }
  uint32_t levels() const { return levels_; }
  uint32_t layers() const { return layers_; }
  bool cube() const { return cube_; }
  uint32_t width() const { return image_->extent.width; }
  uint32_t height() const { return image_->extent.height; }
  // The format supports VK_FILTER_LINEAR sampling (optimal tiling): a linear sampler on a texture
  // without it is invalid, so the renderer must fall back to nearest.
  bool linearFilterable() const { return linearFilterable_; }
  const std::string& name() const { return name_; }

private:
  friend Result<Texture> uploadTexture(const Context&, const TextureImage&, const TextureUploadOptions&);
  UniqueImage image_;
  TexelFormat texelFormat_ = TexelFormat::RGBA8_UNORM;
  uint32_t levels_ = 0, layers_ = 0;
  bool cube_ = false, linearFilterable_ = false;
  std::string name_;
};

Result<Texture> uploadTexture(const Context& ctx, const TextureImage& image,
                              const TextureUploadOptions& options = {});

// Every level and layer of `texture` back into a TextureImage (same format, layers, cube flag; level
// bytes layer-major as in TextureImage). Synchronous; the texture is back in SHADER_READ_ONLY_OPTIMAL
// afterwards. For tests (the blit chain against generateMipsCpu) and debugging.
Result<TextureImage> readbackTexture(const Context& ctx, const Texture& texture);

} // namespace rtr::vk
