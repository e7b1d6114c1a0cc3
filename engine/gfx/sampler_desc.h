#pragma once
// SamplerDesc: the state of one sampler (note §6.2: magnification and minification filters, mipmapping,
// anisotropy; §6.1: the corresponder function's wrap/address modes) as plain values, like PipelineDesc.
// Each field names the VkSamplerCreateInfo member it maps to.
//
// Defaults are what a texturing user expects when nothing is said (and glTF's defaults when a sampler is
// absent): linear magnification and minification, linear between mip levels (trilinear), repeat on every
// axis, no LOD bias, LOD clamp [0, kLodClampNone], anisotropy off, compare off, normalized coordinates.
// The struct is trivially copyable, has no implicit padding (explicit `pad` members, all zero), and is
// hashed bytewise: it is the sampler-cache key. The Vulkan backend translates the enums through tables;
// the CPU reference backend interprets the same enums directly.
// Limits: the integer border colours are for integer formats only (no texture format here is integer);
// a custom border colour is a float RGBA (VK_EXT_custom_border_color, FloatCustom), used only when
// borderColor == FloatCustom and only where the device offers the extension.
#include "gfx/pipeline_desc.h"

#include <cstdint>
#include <type_traits>

namespace rtr::gfx {

inline constexpr float kLodClampNone = 1000.0f;     // VK_LOD_CLAMP_NONE
inline constexpr float kMaxAnisotropyLimit = 16.0f; // the most any device offers; lavapipe reports 16

enum class Filter : uint8_t { Nearest, Linear, Count };     // VkFilter
enum class MipmapMode : uint8_t { Nearest, Linear, Count }; // VkSamplerMipmapMode
enum class AddressMode : uint8_t {                          // VkSamplerAddressMode
  Repeat,
  MirroredRepeat,
  ClampToEdge,
  ClampToBorder,
  MirrorClampToEdge, // core since Vulkan 1.2 (samplerMirrorClampToEdge feature)
  Count
};
enum class BorderColor : uint8_t { // VkBorderColor, same order
  FloatTransparentBlack,
  IntTransparentBlack,
  FloatOpaqueBlack,
  IntOpaqueBlack,
  FloatOpaqueWhite,
  IntOpaqueWhite,
  FloatCustom, // VK_BORDER_COLOR_FLOAT_CUSTOM_EXT: SamplerDesc::customBorderColor
  Count
};

// VkSamplerCreateInfo (+ VkSamplerCustomBorderColorCreateInfoEXT for customBorderColor)
struct SamplerDesc {
  Filter magFilter = Filter::Linear;                            // .magFilter (§6.2.1)
  Filter minFilter = Filter::Linear;                            // .minFilter (§6.2.2)
  MipmapMode mipmapMode = MipmapMode::Linear;                   // .mipmapMode
  AddressMode addressU = AddressMode::Repeat;                   // .addressModeU
  AddressMode addressV = AddressMode::Repeat;                   // .addressModeV
  AddressMode addressW = AddressMode::Repeat;                   // .addressModeW
  BorderColor borderColor = BorderColor::FloatTransparentBlack; // .borderColor
  bool anisotropy = false;                                      // .anisotropyEnable
  bool compare = false;                                         // .compareEnable (depth comparison, shadows)
  CompareOp compareOp = CompareOp::LessOrEqual;                 // .compareOp (used only when compare is on)
  bool unnormalizedCoordinates = false;                         // .unnormalizedCoordinates
  uint8_t pad = 0;
  float mipLodBias = 0.0f;                               // .mipLodBias
  float minLod = 0.0f;                                   // .minLod
  float maxLod = kLodClampNone;                          // .maxLod
  float maxAnisotropy = 1.0f;                            // .maxAnisotropy, 1..16, used when anisotropy is on
  float customBorderColor[4] = {0.0f, 0.0f, 0.0f, 0.0f}; // VkSamplerCustomBorderColorCreateInfoEXT
                                                         // .customBorderColor.float32 (FloatCustom only)
  bool operator==(const SamplerDesc&) const = default;
};

static_assert(std::is_trivially_copyable_v<SamplerDesc>);
static_assert(sizeof(SamplerDesc) == 44, "no implicit padding: the struct is hashed bytewise");

inline uint64_t hash(const SamplerDesc& d) {
  return hashBytes(&d, sizeof d);
}

// Names used by effect files, scene files and messages, beside the enums (see pipeline_desc.h).
#define RTR_ENUM_NAMES(E, ...)                                                                               \
  template <>                                                                                                \
  struct EnumNames<E> {                                                                                      \
    static constexpr const char* values[] = {__VA_ARGS__};                                                   \
    static_assert(std::size(values) == size_t(E::Count), #E " name table out of date");                      \
  };
RTR_ENUM_NAMES(Filter, "nearest", "linear")
RTR_ENUM_NAMES(MipmapMode, "nearest", "linear")
RTR_ENUM_NAMES(AddressMode, "repeat", "mirrored-repeat", "clamp-to-edge", "clamp-to-border",
               "mirror-clamp-to-edge")
RTR_ENUM_NAMES(BorderColor, "float-transparent-black", "int-transparent-black", "float-opaque-black",
               "int-opaque-black", "float-opaque-white", "int-opaque-white", "float-custom")
#undef RTR_ENUM_NAMES

} // namespace rtr::gfx
