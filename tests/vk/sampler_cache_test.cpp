// vk/sampler_tables.h against a mapping written out here by name, and vk::SamplerCache on lavapipe: one
// VkSampler per distinct effective desc, the clamps its header states (anisotropy, LOD bias), the
// feature-gated states (custom border colour, mirror-clamp-to-edge) and the refused combinations, each a
// one-line error. Zero validation messages (fixture), which is what proves the clamps sufficient.
#include "vk/sampler_cache.h"
#include "vk/sampler_tables.h"
#include "support/vk_fixture.h"

#include <gtest/gtest.h>
#include <set>
#include <utility>
#include <vector>

namespace rtr::vk {
namespace {

template <class E, class V, class Table>
void expectTable(const char* what, const Table& table, const std::vector<std::pair<E, V>>& expected) {
  SCOPED_TRACE(what);
  ASSERT_EQ(std::size(table), size_t(E::Count));
  ASSERT_EQ(expected.size(), size_t(E::Count)) << "the expected mapping must list every enumerator";
  std::set<size_t> listed;
  for (const auto& [e, v] : expected) {
    EXPECT_TRUE(listed.insert(size_t(e)).second) << "enumerator " << size_t(e) << " listed twice";
    EXPECT_EQ(toVk(table, e), v) << "gfx '" << gfx::name(e) << "'";
  }
  std::set<int64_t> values;
  for (const auto& v : table)
    EXPECT_TRUE(values.insert(int64_t(v)).second) << "Vulkan value " << int64_t(v) << " twice";
}

TEST(SamplerTables, EveryEnumeratorMaps) {
  using F = gfx::Filter;
  expectTable<F, VkFilter>("filter", kFilter,
                           {{F::Nearest, VK_FILTER_NEAREST}, {F::Linear, VK_FILTER_LINEAR}});
  using M = gfx::MipmapMode;
  expectTable<M, VkSamplerMipmapMode>(
      "mipmap mode", kMipmapMode,
      {{M::Nearest, VK_SAMPLER_MIPMAP_MODE_NEAREST}, {M::Linear, VK_SAMPLER_MIPMAP_MODE_LINEAR}});
  using A = gfx::AddressMode;
  expectTable<A, VkSamplerAddressMode>(
      "address mode", kAddressMode,
      {{A::Repeat, VK_SAMPLER_ADDRESS_MODE_REPEAT},
       {A::MirroredRepeat, VK_SAMPLER_ADDRESS_MODE_MIRRORED_REPEAT},
       {A::ClampToEdge, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE},
       {A::ClampToBorder, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_BORDER},
       {A::MirrorClampToEdge, VK_SAMPLER_ADDRESS_MODE_MIRROR_CLAMP_TO_EDGE}});
  using B = gfx::BorderColor;
  expectTable<B, VkBorderColor>("border colour", kBorderColor,
                                {{B::FloatTransparentBlack, VK_BORDER_COLOR_FLOAT_TRANSPARENT_BLACK},
                                 {B::IntTransparentBlack, VK_BORDER_COLOR_INT_TRANSPARENT_BLACK},
                                 {B::FloatOpaqueBlack, VK_BORDER_COLOR_FLOAT_OPAQUE_BLACK},
                                 {B::IntOpaqueBlack, VK_BORDER_COLOR_INT_OPAQUE_BLACK},
                                 {B::FloatOpaqueWhite, VK_BORDER_COLOR_FLOAT_OPAQUE_WHITE},
                                 {B::IntOpaqueWhite, VK_BORDER_COLOR_INT_OPAQUE_WHITE},
                                 {B::FloatCustom, VK_BORDER_COLOR_FLOAT_CUSTOM_EXT}});
}

using SamplerCache_ = test::VkTest;

VkSampler must(SamplerCache& cache, const gfx::SamplerDesc& d) {
  auto s = cache.get(d);
  EXPECT_TRUE(s.ok()) << (s.ok() ? "" : s.error().message);
  return s.ok() ? *s : VK_NULL_HANDLE;
}

std::string errorOf(SamplerCache& cache, const gfx::SamplerDesc& d) {
  auto s = cache.get(d);
  return s.ok() ? std::string() : s.error().message;
}

void expectOneLine(const std::string& message, const std::string& part) {
  EXPECT_EQ(message.rfind("sampler: ", 0), 0u) << "'" << message << "'";
  EXPECT_NE(message.find(part), std::string::npos) << "'" << message << "' lacks '" << part << "'";
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
}

TEST_F(SamplerCache_, EqualDescsShareOneSamplerAndDifferentDescsDoNot) {
  SamplerCache cache(ctx());
  const gfx::SamplerDesc base;
  VkSampler a = must(cache, base);
  ASSERT_NE(a, VK_NULL_HANDLE);
  EXPECT_EQ(must(cache, base), a);
  EXPECT_EQ(cache.size(), 1u);

  // Each field on its own gives a different sampler.
  std::vector<gfx::SamplerDesc> variants(9, base);
  variants[0].magFilter = gfx::Filter::Nearest;
  variants[1].minFilter = gfx::Filter::Nearest;
  variants[2].mipmapMode = gfx::MipmapMode::Nearest;
  variants[3].addressU = gfx::AddressMode::ClampToEdge;
  variants[4].addressV = gfx::AddressMode::MirroredRepeat;
  variants[5].addressW = gfx::AddressMode::ClampToBorder;
  variants[6].mipLodBias = 0.5f;
  variants[7].maxLod = 0.25f;
  variants[8].compare = true;
  std::set<VkSampler> seen = {a};
  for (size_t i = 0; i < variants.size(); ++i) {
    VkSampler s = must(cache, variants[i]);
    EXPECT_TRUE(seen.insert(s).second) << "variant " << i << " reused a sampler";
    EXPECT_EQ(must(cache, variants[i]), s) << "variant " << i << " asked twice";
  }
  EXPECT_EQ(cache.size(), 1 + variants.size());
}

TEST_F(SamplerCache_, FieldsVulkanIgnoresDoNotMakeANewSampler) {
  SamplerCache cache(ctx());
  gfx::SamplerDesc base;
  VkSampler a = must(cache, base);
  gfx::SamplerDesc d = base;
  d.maxAnisotropy = 8.0f;                // anisotropy off
  d.compareOp = gfx::CompareOp::Greater; // compare off
  d.customBorderColor[0] = 1.0f;         // border colour not custom
  EXPECT_EQ(must(cache, d), a);
  EXPECT_EQ(cache.size(), 1u);
}

TEST_F(SamplerCache_, AnisotropyIsClampedToTheDeviceLimit) {
  SamplerCache cache(ctx());
  const float limit = ctx().properties().limits.maxSamplerAnisotropy;
  gfx::SamplerDesc d;
  d.anisotropy = true;
  d.maxAnisotropy = 64.0f;
  const gfx::SamplerDesc e = cache.effective(d);
  if (ctx().features().samplerAnisotropy) {
    EXPECT_TRUE(e.anisotropy);
    EXPECT_EQ(e.maxAnisotropy, limit);
    EXPECT_EQ(limit, 16.0f) << "lavapipe reports 16";
  } else {
    EXPECT_FALSE(e.anisotropy) << "anisotropy must be forced off without the feature";
  }
  VkSampler s64 = must(cache, d); // no validation message: that is the fixture's check
  d.maxAnisotropy = limit;
  EXPECT_EQ(must(cache, d), s64) << "64 and the limit are the same effective state";
  d.maxAnisotropy = 0.25f; // below 1: clamped up
  EXPECT_EQ(cache.effective(d).maxAnisotropy, 1.0f);
  must(cache, d);
  // LOD bias beyond maxSamplerLodBias is clamped too.
  gfx::SamplerDesc b;
  b.mipLodBias = 1000.0f;
  EXPECT_EQ(cache.effective(b).mipLodBias, ctx().properties().limits.maxSamplerLodBias);
  must(cache, b);
}

TEST_F(SamplerCache_, CustomBorderColourWhereOffered) {
  SamplerCache cache(ctx());
  gfx::SamplerDesc d;
  d.addressU = d.addressV = gfx::AddressMode::ClampToBorder;
  d.borderColor = gfx::BorderColor::FloatCustom;
  d.customBorderColor[0] = 1.0f, d.customBorderColor[1] = 0.5f, d.customBorderColor[3] = 1.0f;
  if (!ctx().features().customBorderColor) {
    expectOneLine(errorOf(cache, d), "VK_EXT_custom_border_color");
    return;
  }
  VkSampler a = must(cache, d);
  ASSERT_NE(a, VK_NULL_HANDLE);
  gfx::SamplerDesc other = d;
  other.customBorderColor[1] = 0.25f;
  VkSampler b = must(cache, other);
  EXPECT_NE(a, b) << "a different custom colour is a different sampler";
  EXPECT_EQ(must(cache, d), a);
  gfx::SamplerDesc white = d;
  white.borderColor = gfx::BorderColor::FloatOpaqueWhite;
  EXPECT_NE(must(cache, white), a);
}

TEST_F(SamplerCache_, EveryAddressModeAndBorderColourCreates) {
  SamplerCache cache(ctx());
  for (int a = 0; a < int(gfx::AddressMode::Count); ++a) {
    gfx::SamplerDesc d;
    d.addressU = d.addressV = d.addressW = gfx::AddressMode(a);
    if (d.addressU == gfx::AddressMode::MirrorClampToEdge && !ctx().features().samplerMirrorClampToEdge) {
      expectOneLine(errorOf(cache, d), "samplerMirrorClampToEdge");
      continue;
    }
    must(cache, d);
  }
  for (int b = 0; b < int(gfx::BorderColor::Count); ++b) {
    gfx::SamplerDesc d;
    d.addressU = gfx::AddressMode::ClampToBorder;
    d.borderColor = gfx::BorderColor(b);
    if (d.borderColor == gfx::BorderColor::FloatCustom && !ctx().features().customBorderColor) continue;
    must(cache, d);
  }
  EXPECT_TRUE(ctx().features().samplerMirrorClampToEdge) << "lavapipe 22.3 offers it";
  EXPECT_TRUE(ctx().features().customBorderColor) << "lavapipe 22.3 offers it";
}

TEST_F(SamplerCache_, RefusedStatesAreOneLine) {
  SamplerCache cache(ctx());
  gfx::SamplerDesc d;
  d.minLod = 2.0f;
  d.maxLod = 1.0f;
  expectOneLine(errorOf(cache, d), "minLod <= maxLod");
  d.minLod = -1.0f;
  expectOneLine(errorOf(cache, d), "0 <= minLod");

  gfx::SamplerDesc u; // unnormalized coordinates: valid only with the restricted state
  u.unnormalizedCoordinates = true;
  u.minFilter = u.magFilter = gfx::Filter::Nearest;
  u.mipmapMode = gfx::MipmapMode::Nearest;
  u.minLod = u.maxLod = 0.0f;
  u.addressU = gfx::AddressMode::ClampToEdge;
  u.addressV = gfx::AddressMode::ClampToBorder;
  must(cache, u);
  gfx::SamplerDesc bad = u;
  bad.mipmapMode = gfx::MipmapMode::Linear;
  expectOneLine(errorOf(cache, bad), "mipmapMode must be nearest");
  bad = u;
  bad.magFilter = gfx::Filter::Linear;
  expectOneLine(errorOf(cache, bad), "minFilter must equal magFilter");
  bad = u;
  bad.maxLod = 1.0f;
  expectOneLine(errorOf(cache, bad), "minLod and maxLod must be 0");
  bad = u;
  bad.addressU = gfx::AddressMode::Repeat;
  expectOneLine(errorOf(cache, bad), "clamp-to-edge or clamp-to-border");
  bad = u;
  bad.compare = true;
  expectOneLine(errorOf(cache, bad), "compare must be off");
  EXPECT_EQ(cache.size(), 1u) << "refused descs create nothing";
}

} // namespace
} // namespace rtr::vk
