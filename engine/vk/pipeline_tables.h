#pragma once
// gfx enums -> Vulkan enums. One constexpr table per enum, in enum order, its size checked against
// the enum's Count so that adding an enumerator without a translation fails to compile.
#include "gfx/pipeline_desc.h"
#include "gfx/vertex.h"

#include <iterator>
#include <vulkan/vulkan.h>

namespace rtr::vk {

inline constexpr VkPrimitiveTopology kTopology[] = {
    VK_PRIMITIVE_TOPOLOGY_POINT_LIST,     VK_PRIMITIVE_TOPOLOGY_LINE_LIST,
    VK_PRIMITIVE_TOPOLOGY_LINE_STRIP,     VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST,
    VK_PRIMITIVE_TOPOLOGY_TRIANGLE_STRIP, VK_PRIMITIVE_TOPOLOGY_TRIANGLE_FAN};
static_assert(std::size(kTopology) == size_t(gfx::PrimitiveTopology::Count));

inline constexpr VkPolygonMode kPolygonMode[] = {VK_POLYGON_MODE_FILL, VK_POLYGON_MODE_LINE,
                                                 VK_POLYGON_MODE_POINT};
static_assert(std::size(kPolygonMode) == size_t(gfx::PolygonMode::Count));

inline constexpr VkCullModeFlags kCullMode[] = {VK_CULL_MODE_NONE, VK_CULL_MODE_FRONT_BIT,
                                                VK_CULL_MODE_BACK_BIT, VK_CULL_MODE_FRONT_AND_BACK};
static_assert(std::size(kCullMode) == size_t(gfx::CullMode::Count));

inline constexpr VkFrontFace kFrontFace[] = {VK_FRONT_FACE_COUNTER_CLOCKWISE, VK_FRONT_FACE_CLOCKWISE};
static_assert(std::size(kFrontFace) == size_t(gfx::FrontFace::Count));

inline constexpr VkCompareOp kCompareOp[] = {VK_COMPARE_OP_NEVER,
                                             VK_COMPARE_OP_LESS,
                                             VK_COMPARE_OP_EQUAL,
                                             VK_COMPARE_OP_LESS_OR_EQUAL,
                                             VK_COMPARE_OP_GREATER,
                                             VK_COMPARE_OP_NOT_EQUAL,
                                             VK_COMPARE_OP_GREATER_OR_EQUAL,
                                             VK_COMPARE_OP_ALWAYS};
static_assert(std::size(kCompareOp) == size_t(gfx::CompareOp::Count));

inline constexpr VkStencilOp kStencilOp[] = {VK_STENCIL_OP_KEEP,
                                             VK_STENCIL_OP_ZERO,
                                             VK_STENCIL_OP_REPLACE,
                                             VK_STENCIL_OP_INCREMENT_AND_CLAMP,
                                             VK_STENCIL_OP_DECREMENT_AND_CLAMP,
                                             VK_STENCIL_OP_INVERT,
                                             VK_STENCIL_OP_INCREMENT_AND_WRAP,
                                             VK_STENCIL_OP_DECREMENT_AND_WRAP};
static_assert(std::size(kStencilOp) == size_t(gfx::StencilOp::Count));

inline constexpr VkBlendFactor kBlendFactor[] = {
    VK_BLEND_FACTOR_ZERO,
    VK_BLEND_FACTOR_ONE,
    VK_BLEND_FACTOR_SRC_COLOR,
    VK_BLEND_FACTOR_ONE_MINUS_SRC_COLOR,
    VK_BLEND_FACTOR_DST_COLOR,
    VK_BLEND_FACTOR_ONE_MINUS_DST_COLOR,
    VK_BLEND_FACTOR_SRC_ALPHA,
    VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA,
    VK_BLEND_FACTOR_DST_ALPHA,
    VK_BLEND_FACTOR_ONE_MINUS_DST_ALPHA,
    VK_BLEND_FACTOR_CONSTANT_COLOR,
    VK_BLEND_FACTOR_ONE_MINUS_CONSTANT_COLOR,
    VK_BLEND_FACTOR_CONSTANT_ALPHA,
    VK_BLEND_FACTOR_ONE_MINUS_CONSTANT_ALPHA,
    VK_BLEND_FACTOR_SRC_ALPHA_SATURATE,
    VK_BLEND_FACTOR_SRC1_COLOR,
    VK_BLEND_FACTOR_ONE_MINUS_SRC1_COLOR,
    VK_BLEND_FACTOR_SRC1_ALPHA,
    VK_BLEND_FACTOR_ONE_MINUS_SRC1_ALPHA,
};
static_assert(std::size(kBlendFactor) == size_t(gfx::BlendFactor::Count));

inline constexpr VkBlendOp kBlendOp[] = {VK_BLEND_OP_ADD, VK_BLEND_OP_SUBTRACT, VK_BLEND_OP_REVERSE_SUBTRACT,
                                         VK_BLEND_OP_MIN, VK_BLEND_OP_MAX};
static_assert(std::size(kBlendOp) == size_t(gfx::BlendOp::Count));

inline constexpr VkFormat kColorFormat[] = {VK_FORMAT_R8G8B8A8_SRGB, VK_FORMAT_R8G8B8A8_UNORM,
                                            VK_FORMAT_R16G16B16A16_SFLOAT};
static_assert(std::size(kColorFormat) == size_t(gfx::ColorFormat::Count));

inline constexpr VkFormat kDepthFormat[] = {VK_FORMAT_UNDEFINED, VK_FORMAT_D32_SFLOAT,
                                            VK_FORMAT_D32_SFLOAT_S8_UINT};
static_assert(std::size(kDepthFormat) == size_t(gfx::DepthFormat::Count));

inline constexpr VkFormat kVertexFormat[] = {VK_FORMAT_R32G32_SFLOAT, VK_FORMAT_R32G32B32_SFLOAT,
                                             VK_FORMAT_R32G32B32A32_SFLOAT, VK_FORMAT_R16G16B16A16_UINT};
static_assert(std::size(kVertexFormat) == size_t(gfx::VertexFormat::Count));

template <class Table, class E>
constexpr auto toVk(const Table& table, E e) {
  return table[size_t(e)];
}

} // namespace rtr::vk
