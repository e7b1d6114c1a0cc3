#pragma once
// Channel inputs on the CPU side: decoding the image and cube-map channels of a multipass description,
// and the sampler state each channel asks for.
// Vertical flip (Shadertoy's default "vflip" for image channels): the rows are reversed before upload, so
// texture(iChannel0, fragCoord / iResolution.xy) shows the image upright with fragCoord's bottom-left
// origin, and texelFetch(iChannel0, ivec2(0), 0) is the file's bottom-left texel.
// Colour: 8-bit files are uploaded as RGBA8_UNORM (the stored values, no sRGB decode), as Shadertoy uploads
// them as plain RGBA8: a shader showing a texture on the Image pass (written unencoded) reproduces the
// file's bytes. Float files (EXR, HDR) stay RGBA32F.
// Mipmaps (filter "mipmap"): the full chain, made on the CPU with the Box filter (on the stored values, as
// WebGL's generateMipmap on RGBA8 does).
#include "core/result.h"
#include "gfx/sampler_desc.h"
#include "playground/multipass_desc.h"

namespace rtr::playground {

// Fills ChannelSpec::texture of every Image and Cube channel. Errors are one line starting with the file.
Result<void> loadChannelTextures(MultipassDesc& desc, int maxDimension = 16384);

// The sampler of a channel: nearest / linear (no mips) / linear with linear mips; clamp-to-edge or
// repeat on every axis. `linearOk` false (a format without linear filtering) turns linear into nearest.
gfx::SamplerDesc channelSampler(const ChannelSpec& channel, bool linearOk = true);

// Rows of every level and layer reversed in place.
void flipRows(TextureImage& image);

} // namespace rtr::playground
