// vk/pipeline_tables.h against a mapping written out here by name: every gfx enumerator maps to the Vulkan
// enumerator of the same meaning, each is listed exactly once, and no two map to the same Vulkan value.
// (The tables' static_asserts only check their length.)
#include "vk/pipeline_tables.h"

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

TEST(PipelineTables, Topology) {
  using T = gfx::PrimitiveTopology;
  expectTable<T, VkPrimitiveTopology>("topology", kTopology,
                                      {{T::PointList, VK_PRIMITIVE_TOPOLOGY_POINT_LIST},
                                       {T::LineList, VK_PRIMITIVE_TOPOLOGY_LINE_LIST},
                                       {T::LineStrip, VK_PRIMITIVE_TOPOLOGY_LINE_STRIP},
                                       {T::TriangleList, VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST},
                                       {T::TriangleStrip, VK_PRIMITIVE_TOPOLOGY_TRIANGLE_STRIP},
                                       {T::TriangleFan, VK_PRIMITIVE_TOPOLOGY_TRIANGLE_FAN}});
}

TEST(PipelineTables, PolygonMode) {
  using P = gfx::PolygonMode;
  expectTable<P, VkPolygonMode>(
      "polygon mode", kPolygonMode,
      {{P::Fill, VK_POLYGON_MODE_FILL}, {P::Line, VK_POLYGON_MODE_LINE}, {P::Point, VK_POLYGON_MODE_POINT}});
}

TEST(PipelineTables, CullMode) {
  using C = gfx::CullMode;
  expectTable<C, VkCullModeFlags>("cull mode", kCullMode,
                                  {{C::None, VK_CULL_MODE_NONE},
                                   {C::Front, VK_CULL_MODE_FRONT_BIT},
                                   {C::Back, VK_CULL_MODE_BACK_BIT},
                                   {C::FrontAndBack, VK_CULL_MODE_FRONT_AND_BACK}});
  // FrontAndBack is literally both bits.
  EXPECT_EQ(toVk(kCullMode, C::FrontAndBack),
            VkCullModeFlags(VK_CULL_MODE_FRONT_BIT | VK_CULL_MODE_BACK_BIT));
}

TEST(PipelineTables, FrontFace) {
  using F = gfx::FrontFace;
  expectTable<F, VkFrontFace>(
      "front face", kFrontFace,
      {{F::CounterClockwise, VK_FRONT_FACE_COUNTER_CLOCKWISE}, {F::Clockwise, VK_FRONT_FACE_CLOCKWISE}});
}

TEST(PipelineTables, CompareOp) {
  using C = gfx::CompareOp;
  expectTable<C, VkCompareOp>("compare op", kCompareOp,
                              {{C::Never, VK_COMPARE_OP_NEVER},
                               {C::Less, VK_COMPARE_OP_LESS},
                               {C::Equal, VK_COMPARE_OP_EQUAL},
                               {C::LessOrEqual, VK_COMPARE_OP_LESS_OR_EQUAL},
                               {C::Greater, VK_COMPARE_OP_GREATER},
                               {C::NotEqual, VK_COMPARE_OP_NOT_EQUAL},
                               {C::GreaterOrEqual, VK_COMPARE_OP_GREATER_OR_EQUAL},
                               {C::Always, VK_COMPARE_OP_ALWAYS}});
}

TEST(PipelineTables, StencilOp) {
  using S = gfx::StencilOp;
  expectTable<S, VkStencilOp>("stencil op", kStencilOp,
                              {{S::Keep, VK_STENCIL_OP_KEEP},
                               {S::Zero, VK_STENCIL_OP_ZERO},
                               {S::Replace, VK_STENCIL_OP_REPLACE},
                               {S::IncrementAndClamp, VK_STENCIL_OP_INCREMENT_AND_CLAMP},
                               {S::DecrementAndClamp, VK_STENCIL_OP_DECREMENT_AND_CLAMP},
                               {S::Invert, VK_STENCIL_OP_INVERT},
                               {S::IncrementAndWrap, VK_STENCIL_OP_INCREMENT_AND_WRAP},
                               {S::DecrementAndWrap, VK_STENCIL_OP_DECREMENT_AND_WRAP}});
}

TEST(PipelineTables, BlendFactor) {
  using B = gfx::BlendFactor;
  expectTable<B, VkBlendFactor>("blend factor", kBlendFactor,
                                {{B::Zero, VK_BLEND_FACTOR_ZERO},
                                 {B::One, VK_BLEND_FACTOR_ONE},
                                 {B::SrcColor, VK_BLEND_FACTOR_SRC_COLOR},
                                 {B::OneMinusSrcColor, VK_BLEND_FACTOR_ONE_MINUS_SRC_COLOR},
                                 {B::DstColor, VK_BLEND_FACTOR_DST_COLOR},
                                 {B::OneMinusDstColor, VK_BLEND_FACTOR_ONE_MINUS_DST_COLOR},
                                 {B::SrcAlpha, VK_BLEND_FACTOR_SRC_ALPHA},
                                 {B::OneMinusSrcAlpha, VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA},
                                 {B::DstAlpha, VK_BLEND_FACTOR_DST_ALPHA},
                                 {B::OneMinusDstAlpha, VK_BLEND_FACTOR_ONE_MINUS_DST_ALPHA},
                                 {B::ConstantColor, VK_BLEND_FACTOR_CONSTANT_COLOR},
                                 {B::OneMinusConstantColor, VK_BLEND_FACTOR_ONE_MINUS_CONSTANT_COLOR},
                                 {B::ConstantAlpha, VK_BLEND_FACTOR_CONSTANT_ALPHA},
                                 {B::OneMinusConstantAlpha, VK_BLEND_FACTOR_ONE_MINUS_CONSTANT_ALPHA},
                                 {B::SrcAlphaSaturate, VK_BLEND_FACTOR_SRC_ALPHA_SATURATE},
                                 {B::Src1Color, VK_BLEND_FACTOR_SRC1_COLOR},
                                 {B::OneMinusSrc1Color, VK_BLEND_FACTOR_ONE_MINUS_SRC1_COLOR},
                                 {B::Src1Alpha, VK_BLEND_FACTOR_SRC1_ALPHA},
                                 {B::OneMinusSrc1Alpha, VK_BLEND_FACTOR_ONE_MINUS_SRC1_ALPHA}});
}

TEST(PipelineTables, BlendOp) {
  using B = gfx::BlendOp;
  expectTable<B, VkBlendOp>("blend op", kBlendOp,
                            {{B::Add, VK_BLEND_OP_ADD},
                             {B::Subtract, VK_BLEND_OP_SUBTRACT},
                             {B::ReverseSubtract, VK_BLEND_OP_REVERSE_SUBTRACT},
                             {B::Min, VK_BLEND_OP_MIN},
                             {B::Max, VK_BLEND_OP_MAX}});
}

TEST(PipelineTables, ColorFormat) {
  using C = gfx::ColorFormat;
  expectTable<C, VkFormat>("colour format", kColorFormat,
                           {{C::RGBA8_SRGB, VK_FORMAT_R8G8B8A8_SRGB},
                            {C::RGBA8_UNORM, VK_FORMAT_R8G8B8A8_UNORM},
                            {C::RGBA16_SFLOAT, VK_FORMAT_R16G16B16A16_SFLOAT}});
}

TEST(PipelineTables, DepthFormat) {
  using D = gfx::DepthFormat;
  expectTable<D, VkFormat>("depth format", kDepthFormat,
                           {{D::None, VK_FORMAT_UNDEFINED},
                            {D::D32_SFLOAT, VK_FORMAT_D32_SFLOAT},
                            {D::D32_SFLOAT_S8_UINT, VK_FORMAT_D32_SFLOAT_S8_UINT}});
}

} // namespace
} // namespace rtr::vk
