#include "playground/channel_textures.h"

#include "core/cube_map.h"

#include <algorithm>
#include <map>
#include <tuple>

namespace rtr::playground {

void flipRows(TextureImage& image) {
  const size_t texel = size_t(texelBytes(image.format));
  for (MipLevel& level : image.levels) {
    const size_t row = size_t(level.width) * texel;
    for (int layer = 0; layer < image.layers; ++layer) {
      uint8_t* base = level.bytes.data() + size_t(layer) * row * size_t(level.height);
      for (int y = 0; y < level.height / 2; ++y)
        std::swap_ranges(base + size_t(y) * row, base + size_t(y + 1) * row,
                         base + size_t(level.height - 1 - y) * row);
    }
  }
}

Result<void> loadChannelTextures(MultipassDesc& desc, int maxDimension) {
  // Key: (file or first face, vflip, mipmap); the cube's other faces follow from its first.
  std::map<std::tuple<std::string, bool, bool>, std::shared_ptr<const TextureImage>> loaded;
  for (PassDesc& pass : desc.passes)
    for (ChannelSpec& ch : pass.channels) {
      if (ch.type != ChannelType::Image && ch.type != ChannelType::Cube) continue;
      const bool mips = ch.filter == ChannelFilter::Mipmap;
      const bool flip = ch.type == ChannelType::Image && ch.vflip;
      const auto key = std::make_tuple((ch.type == ChannelType::Image ? ch.image : ch.cubeFaces[0]).string() +
                                           (ch.type == ChannelType::Cube ? "#cube" : ""),
                                       flip, mips);
      if (auto it = loaded.find(key); it != loaded.end()) {
        ch.texture = it->second;
        continue;
      }
      Result<TextureImage> image = ch.type == ChannelType::Image
                                       ? loadTexture(ch.image, ColorSpace::Linear, maxDimension)
                                       : loadCubeMap(ch.cubeFaces, ColorSpace::Linear, maxDimension);
      if (!image) return image.error();
      if (flip) flipRows(*image);
      if (mips) RTR_TRY(generateMipsCpu(*image, MipFilter::Box));
      ch.texture = std::make_shared<const TextureImage>(std::move(*image));
      loaded[key] = ch.texture;
    }
  return {};
}

gfx::SamplerDesc channelSampler(const ChannelSpec& channel, bool linearOk) {
  gfx::SamplerDesc s;
  const bool linear = linearOk && channel.filter != ChannelFilter::Nearest;
  s.magFilter = s.minFilter = linear ? gfx::Filter::Linear : gfx::Filter::Nearest;
  const bool mips = linear && channel.filter == ChannelFilter::Mipmap && channel.texture &&
                    channel.texture->levels.size() > 1;
  s.mipmapMode = mips ? gfx::MipmapMode::Linear : gfx::MipmapMode::Nearest;
  s.maxLod = mips ? gfx::kLodClampNone : 0.0f;
  const gfx::AddressMode a =
      channel.wrap == ChannelWrap::Repeat ? gfx::AddressMode::Repeat : gfx::AddressMode::ClampToEdge;
  s.addressU = s.addressV = s.addressW = a;
  return s;
}

} // namespace rtr::playground
