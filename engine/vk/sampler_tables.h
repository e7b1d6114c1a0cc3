#pragma once
// gfx sampler enums -> Vulkan enums (the SamplerDesc counterpart of pipeline_tables.h): one constexpr
// table per enum, in enum order, its length checked against the enum's Count so that a new enumerator
// without a translation fails to compile. The compare op reuses pipeline_tables.h's kCompareOp.
#include "gfx/sampler_desc.h"
#include "vk/pipeline_tables.h"

#include <iterator>
#include <vulkan/vulkan.h>

namespace rtr::vk {

inline constexpr VkFilter kFilter[] = {VK_FILTER_NEAREST, VK_FILTER_LINEAR};
static_assert(std::size(kFilter) == size_t(gfx::Filter::Count));

inline constexpr VkSamplerMipmapMode kMipmapMode[] = {VK_SAMPLER_MIPMAP_MODE_NEAREST,
                                                      VK_SAMPLER_MIPMAP_MODE_LINEAR};
static_assert(std::size(kMipmapMode) == size_t(gfx::MipmapMode::Count));

inline constexpr VkSamplerAddressMode kAddressMode[] = {
    VK_SAMPLER_ADDRESS_MODE_REPEAT, VK_SAMPLER_ADDRESS_MODE_MIRRORED_REPEAT,
    VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_BORDER,
    VK_SAMPLER_ADDRESS_MODE_MIRROR_CLAMP_TO_EDGE};
static_assert(std::size(kAddressMode) == size_t(gfx::AddressMode::Count));

inline constexpr VkBorderColor kBorderColor[] = {
    VK_BORDER_COLOR_FLOAT_TRANSPARENT_BLACK, VK_BORDER_COLOR_INT_TRANSPARENT_BLACK,
    VK_BORDER_COLOR_FLOAT_OPAQUE_BLACK,      VK_BORDER_COLOR_INT_OPAQUE_BLACK,
    VK_BORDER_COLOR_FLOAT_OPAQUE_WHITE,      VK_BORDER_COLOR_INT_OPAQUE_WHITE,
    VK_BORDER_COLOR_FLOAT_CUSTOM_EXT};
static_assert(std::size(kBorderColor) == size_t(gfx::BorderColor::Count));

} // namespace rtr::vk
