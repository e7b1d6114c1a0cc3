// gfx::SamplerDesc as a value: the defaults written out field by field, the name vocabulary, and the
// bytewise hash (the sampler-cache key) reacting to every field. Expectations are written out here.
#include "gfx/sampler_desc.h"

#include <cstring>
#include <functional>
#include <gtest/gtest.h>
#include <string>
#include <vector>

namespace rtr::gfx {
namespace {

TEST(SamplerDescDefaults, TrilinearRepeatNoBiasNoAnisotropyNoCompare) {
  const SamplerDesc d;
  EXPECT_EQ(d.magFilter, Filter::Linear);
  EXPECT_EQ(d.minFilter, Filter::Linear);
  EXPECT_EQ(d.mipmapMode, MipmapMode::Linear);
  EXPECT_EQ(d.addressU, AddressMode::Repeat);
  EXPECT_EQ(d.addressV, AddressMode::Repeat);
  EXPECT_EQ(d.addressW, AddressMode::Repeat);
  EXPECT_EQ(d.borderColor, BorderColor::FloatTransparentBlack);
  EXPECT_FALSE(d.anisotropy);
  EXPECT_EQ(d.maxAnisotropy, 1.0f);
  EXPECT_FALSE(d.compare);
  EXPECT_EQ(d.compareOp, CompareOp::LessOrEqual);
  EXPECT_FALSE(d.unnormalizedCoordinates);
  EXPECT_EQ(d.mipLodBias, 0.0f);
  EXPECT_EQ(d.minLod, 0.0f);
  EXPECT_EQ(d.maxLod, 1000.0f); // VK_LOD_CLAMP_NONE; a zeroed Vk struct would clamp to level 0
  for (float c : d.customBorderColor) EXPECT_EQ(c, 0.0f);
  EXPECT_EQ(d.pad, 0);
}

TEST(SamplerDescDefaults, EnumOrderMatchesVulkanValues) {
  // VkFilter, VkSamplerMipmapMode, VkSamplerAddressMode and VkBorderColor values, written out.
  EXPECT_EQ(int(Filter::Nearest), 0);
  EXPECT_EQ(int(Filter::Linear), 1);
  EXPECT_EQ(int(MipmapMode::Linear), 1);
  EXPECT_EQ(int(AddressMode::Repeat), 0);
  EXPECT_EQ(int(AddressMode::MirroredRepeat), 1);
  EXPECT_EQ(int(AddressMode::ClampToEdge), 2);
  EXPECT_EQ(int(AddressMode::ClampToBorder), 3);
  EXPECT_EQ(int(AddressMode::MirrorClampToEdge), 4);
  EXPECT_EQ(int(BorderColor::FloatOpaqueWhite), 4);
  EXPECT_EQ(int(BorderColor::IntOpaqueWhite), 5);
}

template <class E>
void expectNamesRoundTrip(const std::vector<std::string>& expected) {
  ASSERT_EQ(expected.size(), size_t(E::Count));
  for (size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(std::string(name(E(i))), expected[i]);
    E parsed = E::Count;
    EXPECT_TRUE(parse(expected[i], parsed)) << expected[i];
    EXPECT_EQ(parsed, E(i)) << expected[i];
  }
  E unchanged = E(0);
  EXPECT_FALSE(parse("no-such-name", unchanged));
  EXPECT_EQ(unchanged, E(0));
}

TEST(SamplerDescNames, RoundTrip) {
  expectNamesRoundTrip<Filter>({"nearest", "linear"});
  expectNamesRoundTrip<MipmapMode>({"nearest", "linear"});
  expectNamesRoundTrip<AddressMode>(
      {"repeat", "mirrored-repeat", "clamp-to-edge", "clamp-to-border", "mirror-clamp-to-edge"});
  expectNamesRoundTrip<BorderColor>({"float-transparent-black", "int-transparent-black", "float-opaque-black",
                                     "int-opaque-black", "float-opaque-white", "int-opaque-white",
                                     "float-custom"});
}

TEST(SamplerDescHash, EqualDescsHashEqual) {
  SamplerDesc a, b;
  EXPECT_EQ(hash(a), hash(b));
  a.maxLod = 4.0f;
  b.maxLod = 4.0f;
  EXPECT_EQ(a, b);
  EXPECT_EQ(hash(a), hash(b));
}

TEST(SamplerDescHash, DiffersOnEachField) {
  const SamplerDesc base;
  const std::vector<std::pair<const char*, std::function<void(SamplerDesc&)>>> changes = {
      {"magFilter", [](SamplerDesc& d) { d.magFilter = Filter::Nearest; }},
      {"minFilter", [](SamplerDesc& d) { d.minFilter = Filter::Nearest; }},
      {"mipmapMode", [](SamplerDesc& d) { d.mipmapMode = MipmapMode::Nearest; }},
      {"addressU", [](SamplerDesc& d) { d.addressU = AddressMode::ClampToEdge; }},
      {"addressV", [](SamplerDesc& d) { d.addressV = AddressMode::MirroredRepeat; }},
      {"addressW", [](SamplerDesc& d) { d.addressW = AddressMode::ClampToBorder; }},
      {"borderColor", [](SamplerDesc& d) { d.borderColor = BorderColor::FloatOpaqueWhite; }},
      {"anisotropy", [](SamplerDesc& d) { d.anisotropy = true; }},
      {"compare", [](SamplerDesc& d) { d.compare = true; }},
      {"compareOp", [](SamplerDesc& d) { d.compareOp = CompareOp::Greater; }},
      {"unnormalizedCoordinates", [](SamplerDesc& d) { d.unnormalizedCoordinates = true; }},
      {"mipLodBias", [](SamplerDesc& d) { d.mipLodBias = 0.5f; }},
      {"minLod", [](SamplerDesc& d) { d.minLod = 1.0f; }},
      {"maxLod", [](SamplerDesc& d) { d.maxLod = 3.0f; }},
      {"maxAnisotropy", [](SamplerDesc& d) { d.maxAnisotropy = 16.0f; }},
      {"customBorderColor[0]", [](SamplerDesc& d) { d.customBorderColor[0] = 1.0f; }},
      {"customBorderColor[3]", [](SamplerDesc& d) { d.customBorderColor[3] = 1.0f; }},
  };
  for (const auto& [field, change] : changes) {
    SamplerDesc d = base;
    change(d);
    EXPECT_NE(d, base) << field;
    EXPECT_NE(hash(d), hash(base)) << field;
  }
}

TEST(SamplerDescHash, CoversEveryByte) {
  // Flipping any single byte changes the hash: no byte of the key is ignored.
  const SamplerDesc base;
  for (size_t i = 0; i < sizeof(SamplerDesc); ++i) {
    SamplerDesc d = base;
    auto* bytes = reinterpret_cast<unsigned char*>(&d);
    bytes[i] ^= 0x01;
    EXPECT_NE(hashBytes(&d, sizeof d), hash(base)) << "byte " << i;
  }
}

} // namespace
} // namespace rtr::gfx
