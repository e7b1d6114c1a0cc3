#include "vk/sampler_cache.h"

#include "vk/allocation.h"
#include "vk/check.h"
#include "vk/sampler_tables.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>
#include <string>

namespace rtr::vk {
namespace {

std::string num(float v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

template <class E>
bool inRange(E e) {
  return size_t(e) < size_t(E::Count);
}

// Debug name: the state that differs between samplers of one scene.
std::string samplerName(const gfx::SamplerDesc& d) {
  std::string n = std::string("sampler ") + gfx::name(d.magFilter) + "/" + gfx::name(d.minFilter) + "/mip-" +
                  gfx::name(d.mipmapMode) + " " + gfx::name(d.addressU) + "," + gfx::name(d.addressV) + "," +
                  gfx::name(d.addressW);
  if (d.anisotropy) n += " aniso " + num(d.maxAnisotropy);
  if (d.compare) n += std::string(" compare ") + gfx::name(d.compareOp);
  return n;
}

} // namespace

SamplerCache::SamplerCache(const Context& ctx) : ctx_(&ctx) {
  if (ctx.features().customBorderColor) {
    VkPhysicalDeviceCustomBorderColorPropertiesEXT border = {
        VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_CUSTOM_BORDER_COLOR_PROPERTIES_EXT};
    VkPhysicalDeviceProperties2 props = {VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2};
    props.pNext = &border;
    vkGetPhysicalDeviceProperties2(ctx.physicalDevice(), &props);
    maxCustomBorderSamplers_ = border.maxCustomBorderColorSamplers;
  }
}

SamplerCache::~SamplerCache() {
  for (auto& [desc, sampler] : samplers_) vkDestroySampler(ctx_->device(), sampler, nullptr);
}

gfx::SamplerDesc SamplerCache::effective(const gfx::SamplerDesc& desc) const {
  const VkPhysicalDeviceLimits& limits = ctx_->properties().limits;
  gfx::SamplerDesc d = desc;
  d.pad = 0;
  d.anisotropy = d.anisotropy && ctx_->features().samplerAnisotropy;
  if (d.anisotropy)
    d.maxAnisotropy =
        std::isnan(d.maxAnisotropy) ? 1.0f : std::clamp(d.maxAnisotropy, 1.0f, limits.maxSamplerAnisotropy);
  else
    d.maxAnisotropy = 1.0f;
  if (!d.compare) d.compareOp = gfx::CompareOp::Never;
  if (d.borderColor != gfx::BorderColor::FloatCustom)
    std::fill(std::begin(d.customBorderColor), std::end(d.customBorderColor), 0.0f);
  d.mipLodBias = std::isnan(d.mipLodBias)
                     ? 0.0f
                     : std::clamp(d.mipLodBias, -limits.maxSamplerLodBias, limits.maxSamplerLodBias);
  return d;
}

Result<void> SamplerCache::check(const gfx::SamplerDesc& d) const {
  const std::string device = ctx_->properties().deviceName;
  if (!inRange(d.magFilter) || !inRange(d.minFilter) || !inRange(d.mipmapMode) || !inRange(d.addressU) ||
      !inRange(d.addressV) || !inRange(d.addressW) || !inRange(d.borderColor) || !inRange(d.compareOp))
    return makeError("sampler: an enum field holds a value outside its enumeration");
  for (gfx::AddressMode m : {d.addressU, d.addressV, d.addressW})
    if (m == gfx::AddressMode::MirrorClampToEdge && !ctx_->features().samplerMirrorClampToEdge)
      return makeError("sampler: address mode mirror-clamp-to-edge needs the Vulkan 1.2 feature "
                       "samplerMirrorClampToEdge, which '" +
                       device + "' does not offer");
  if (d.borderColor == gfx::BorderColor::FloatCustom) {
    if (!ctx_->features().customBorderColor)
      return makeError("sampler: border colour float-custom needs VK_EXT_custom_border_color "
                       "(customBorderColors, customBorderColorWithoutFormat), which '" +
                       device + "' does not offer");
    if (customBorderSamplers_ >= maxCustomBorderSamplers_)
      return makeError("sampler: more than maxCustomBorderColorSamplers (" +
                       std::to_string(maxCustomBorderSamplers_) + ") samplers with a custom border colour");
  }
  if (!(d.minLod >= 0.0f) || !(d.maxLod >= d.minLod))
    return makeError("sampler: the LOD range needs 0 <= minLod <= maxLod (minLod " + num(d.minLod) +
                     ", maxLod " + num(d.maxLod) + ")");
  if (d.unnormalizedCoordinates) {
    auto clampMode = [](gfx::AddressMode m) {
      return m == gfx::AddressMode::ClampToEdge || m == gfx::AddressMode::ClampToBorder;
    };
    const char* why = d.minFilter != d.magFilter                 ? "minFilter must equal magFilter"
                      : d.mipmapMode != gfx::MipmapMode::Nearest ? "mipmapMode must be nearest"
                      : d.minLod != 0.0f || d.maxLod != 0.0f     ? "minLod and maxLod must be 0"
                      : !clampMode(d.addressU) || !clampMode(d.addressV)
                          ? "addressU and addressV must be clamp-to-edge or clamp-to-border"
                      : d.anisotropy ? "anisotropy must be off"
                      : d.compare    ? "compare must be off"
                                     : nullptr;
    if (why) return makeError(std::string("sampler: with unnormalized coordinates, ") + why);
  }
  return {};
}

Result<VkSampler> SamplerCache::get(const gfx::SamplerDesc& desc) {
  const gfx::SamplerDesc d = effective(desc);
  if (auto it = samplers_.find(d); it != samplers_.end()) return it->second;
  RTR_TRY(check(d));

  VkSamplerCreateInfo ci = {VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
  ci.magFilter = toVk(kFilter, d.magFilter);
  ci.minFilter = toVk(kFilter, d.minFilter);
  ci.mipmapMode = toVk(kMipmapMode, d.mipmapMode);
  ci.addressModeU = toVk(kAddressMode, d.addressU);
  ci.addressModeV = toVk(kAddressMode, d.addressV);
  ci.addressModeW = toVk(kAddressMode, d.addressW);
  ci.mipLodBias = d.mipLodBias;
  ci.anisotropyEnable = d.anisotropy ? VK_TRUE : VK_FALSE;
  ci.maxAnisotropy = d.maxAnisotropy;
  ci.compareEnable = d.compare ? VK_TRUE : VK_FALSE;
  ci.compareOp = toVk(kCompareOp, d.compareOp);
  ci.minLod = d.minLod;
  ci.maxLod = d.maxLod;
  ci.borderColor = toVk(kBorderColor, d.borderColor);
  ci.unnormalizedCoordinates = d.unnormalizedCoordinates ? VK_TRUE : VK_FALSE;
  VkSamplerCustomBorderColorCreateInfoEXT border = {
      VK_STRUCTURE_TYPE_SAMPLER_CUSTOM_BORDER_COLOR_CREATE_INFO_EXT};
  if (d.borderColor == gfx::BorderColor::FloatCustom) {
    std::memcpy(border.customBorderColor.float32, d.customBorderColor, sizeof d.customBorderColor);
    border.format = VK_FORMAT_UNDEFINED; // customBorderColorWithoutFormat
    ci.pNext = &border;
  }
  VkSampler sampler = VK_NULL_HANDLE;
  RTR_TRY(vkAlloc("vkCreateSampler", "sampler " + samplerName(d),
                  [&] { return vkCreateSampler(ctx_->device(), &ci, nullptr, &sampler); }));
  ctx_->name(VK_OBJECT_TYPE_SAMPLER, sampler, samplerName(d));
  if (d.borderColor == gfx::BorderColor::FloatCustom) ++customBorderSamplers_;
  samplers_.emplace(d, sampler);
  return sampler;
}

} // namespace rtr::vk
