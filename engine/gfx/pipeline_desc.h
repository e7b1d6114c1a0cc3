#pragma once
// PipelineDesc: the fixed-function state of one pipeline, as plain values, one struct per stage of the
// note's GPU pipeline (§3.1): input assembler -> rasterizer (clipping, screen mapping, triangle setup)
// -> multisampling -> merger (depth/stencil, blend). Each field names the Vulkan state it maps to.
//
// Defaults are the neutral "off" state (depth test off, blend off, cull none, 1 sample, RGBA written).
// The struct is trivially copyable, has no implicit padding (explicit `pad` members, all zero), and is
// hashed bytewise: it is the pipeline-cache key. The Vulkan backend translates the enums through tables
// (vk/pipeline_tables.h); the CPU reference backend interprets the same enums directly.
#include <cstddef>
#include <cstdint>
#include <iterator>
#include <string_view>
#include <type_traits>

namespace rtr::gfx {

inline constexpr int kMaxColorTargets = 4;

enum class PrimitiveTopology : uint8_t {
  PointList,
  LineList,
  LineStrip,
  TriangleList,
  TriangleStrip,
  TriangleFan,
  Count
};
enum class PolygonMode : uint8_t { Fill, Line, Point, Count };
enum class CullMode : uint8_t { None, Front, Back, FrontAndBack, Count };
enum class FrontFace : uint8_t { CounterClockwise, Clockwise, Count };
enum class CompareOp : uint8_t {
  Never,
  Less,
  Equal,
  LessOrEqual,
  Greater,
  NotEqual,
  GreaterOrEqual,
  Always,
  Count
};
enum class StencilOp : uint8_t {
  Keep,
  Zero,
  Replace,
  IncrementAndClamp,
  DecrementAndClamp,
  Invert,
  IncrementAndWrap,
  DecrementAndWrap,
  Count
};
// Every VkBlendFactor. Src1* are dual-source blending factors (note §5.7 "dual-color blending").
enum class BlendFactor : uint8_t {
  Zero,
  One,
  SrcColor,
  OneMinusSrcColor,
  DstColor,
  OneMinusDstColor,
  SrcAlpha,
  OneMinusSrcAlpha,
  DstAlpha,
  OneMinusDstAlpha,
  ConstantColor,
  OneMinusConstantColor,
  ConstantAlpha,
  OneMinusConstantAlpha,
  SrcAlphaSaturate,
  Src1Color,
  OneMinusSrc1Color,
  Src1Alpha,
  OneMinusSrc1Alpha,
  Count
};
// The core VkBlendOps (advanced blend ops are not offered by lavapipe).
enum class BlendOp : uint8_t { Add, Subtract, ReverseSubtract, Min, Max, Count };
enum class ColorFormat : uint8_t {
  RGBA8_SRGB,    // VK_FORMAT_R8G8B8A8_SRGB: encode on store, decode before blending (note §5.8)
  RGBA8_UNORM,   // VK_FORMAT_R8G8B8A8_UNORM: values stored as written (non-linear blending when fed sRGB)
  RGBA16_SFLOAT, // VK_FORMAT_R16G16B16A16_SFLOAT
  Count
};
enum class DepthFormat : uint8_t {
  None,
  D32_SFLOAT,         // VK_FORMAT_D32_SFLOAT
  D32_SFLOAT_S8_UINT, // VK_FORMAT_D32_SFLOAT_S8_UINT, used when the stencil test is on
  Count
};

namespace ColorWrite {
inline constexpr uint8_t R = 1, G = 2, B = 4, A = 8, All = 15;
}

// VkPipelineInputAssemblyStateCreateInfo
struct InputAssemblyState {
  PrimitiveTopology topology = PrimitiveTopology::TriangleList; // .topology
  bool primitiveRestart = false;                                // .primitiveRestartEnable
  uint8_t pad[2] = {};
  bool operator==(const InputAssemblyState&) const = default;
};

// VkPipelineRasterizationStateCreateInfo
struct RasterState {
  PolygonMode polygon = PolygonMode::Fill;       // .polygonMode
  CullMode cull = CullMode::None;                // .cullMode
  FrontFace front = FrontFace::CounterClockwise; // .frontFace (judged in framebuffer space, y down)
  bool depthClamp = false;                       // .depthClampEnable
  bool rasterizerDiscard = false;                // .rasterizerDiscardEnable (stream output only, §3.5.1)
  bool depthBias = false;                        // .depthBiasEnable
  uint8_t pad[2] = {};
  float depthBiasConstant = 0.0f; // .depthBiasConstantFactor
  float depthBiasClamp = 0.0f;    // .depthBiasClamp
  float depthBiasSlope = 0.0f;    // .depthBiasSlopeFactor
  float lineWidth = 1.0f;         // .lineWidth
  bool operator==(const RasterState&) const = default;
};

// VkPipelineMultisampleStateCreateInfo
struct MultisampleState {
  uint8_t samples = 1;           // .rasterizationSamples (lavapipe: 1 or 4)
  bool sampleShading = false;    // .sampleShadingEnable (supersampling per sample, §5.6)
  bool alphaToCoverage = false;  // .alphaToCoverageEnable (§5.7)
  bool alphaToOne = false;       // .alphaToOneEnable
  float minSampleShading = 1.0f; // .minSampleShading
  uint32_t sampleMask = ~0u;     // .pSampleMask[0]
  bool operator==(const MultisampleState&) const = default;
};

// VkStencilOpState
struct StencilFaceState {
  StencilOp fail = StencilOp::Keep;      // .failOp
  StencilOp pass = StencilOp::Keep;      // .passOp
  StencilOp depthFail = StencilOp::Keep; // .depthFailOp
  CompareOp compare = CompareOp::Always; // .compareOp
  uint8_t compareMask = 0xff;            // .compareMask
  uint8_t writeMask = 0xff;              // .writeMask
  uint8_t reference = 0;                 // .reference (static, not dynamic state)
  uint8_t pad = 0;
  bool operator==(const StencilFaceState&) const = default;
};

// VkPipelineDepthStencilStateCreateInfo
struct DepthStencilState {
  bool depthTest = false;                   // .depthTestEnable
  bool depthWrite = false;                  // .depthWriteEnable
  CompareOp depthCompare = CompareOp::Less; // .depthCompareOp (z-buffer keeps the smallest z, §2.4.4)
  bool stencilTest = false;                 // .stencilTestEnable
  bool depthBoundsTest = false;             // .depthBoundsTestEnable
  uint8_t pad[3] = {};
  StencilFaceState front;      // .front
  StencilFaceState back;       // .back
  float minDepthBounds = 0.0f; // .minDepthBounds
  float maxDepthBounds = 1.0f; // .maxDepthBounds
  bool operator==(const DepthStencilState&) const = default;
};

// VkPipelineColorBlendAttachmentState. Result = srcFactor*src (op) dstFactor*dst, per channel group.
struct BlendTargetState {
  bool enable = false;                      // .blendEnable
  BlendFactor srcColor = BlendFactor::One;  // .srcColorBlendFactor
  BlendFactor dstColor = BlendFactor::Zero; // .dstColorBlendFactor
  BlendOp colorOp = BlendOp::Add;           // .colorBlendOp
  BlendFactor srcAlpha = BlendFactor::One;  // .srcAlphaBlendFactor
  BlendFactor dstAlpha = BlendFactor::Zero; // .dstAlphaBlendFactor
  BlendOp alphaOp = BlendOp::Add;           // .alphaBlendOp
  uint8_t writeMask = ColorWrite::All;      // .colorWriteMask
  bool operator==(const BlendTargetState&) const = default;
};

// VkPipelineColorBlendStateCreateInfo
struct BlendState {
  float constants[4] = {0.0f, 0.0f, 0.0f, 0.0f}; // .blendConstants
  BlendTargetState targets[kMaxColorTargets];    // .pAttachments[i], first `TargetFormats::colorCount` used
  bool operator==(const BlendState&) const = default;
};

// VkPipelineRenderingCreateInfo (dynamic rendering: formats instead of a render pass)
struct TargetFormats {
  ColorFormat color[kMaxColorTargets] = {ColorFormat::RGBA8_SRGB, ColorFormat::RGBA8_SRGB,
                                         ColorFormat::RGBA8_SRGB,
                                         ColorFormat::RGBA8_SRGB}; // .pColorAttachmentFormats
  uint8_t colorCount = 1;                                          // .colorAttachmentCount (MRT, §3.6)
  DepthFormat depth = DepthFormat::None; // .depthAttachmentFormat/.stencilAttachmentFormat
  uint8_t pad[2] = {};
  bool operator==(const TargetFormats&) const = default;
};

struct PipelineDesc {
  InputAssemblyState inputAssembly;
  RasterState raster;
  MultisampleState multisample;
  DepthStencilState depthStencil;
  BlendState blend;
  TargetFormats targets;
  bool operator==(const PipelineDesc&) const = default;
};

static_assert(std::is_trivially_copyable_v<PipelineDesc>);
static_assert(sizeof(InputAssemblyState) == 4);
static_assert(sizeof(RasterState) == 24);
static_assert(sizeof(MultisampleState) == 12);
static_assert(sizeof(StencilFaceState) == 8);
static_assert(sizeof(DepthStencilState) == 32);
static_assert(sizeof(BlendTargetState) == 8);
static_assert(sizeof(BlendState) == 48);
static_assert(sizeof(TargetFormats) == 8);
static_assert(sizeof(PipelineDesc) == 128, "no implicit padding: the struct is hashed bytewise");

// FNV-1a over the bytes (there is no implicit padding, see above).
uint64_t hashBytes(const void* data, size_t size, uint64_t seed = 14695981039346656037ull);
inline uint64_t hash(const PipelineDesc& d) {
  return hashBytes(&d, sizeof d);
}

// Common presets, named as the note names them (§5.7).
BlendTargetState blendOver();              // c_o = a_s c_s + (1 - a_s) c_d  (un-premultiplied "over")
BlendTargetState blendPremultipliedOver(); // c_o = c'_s + (1 - a_s) c_d
BlendTargetState blendAdditive();          // c_o = a_s c_s + c_d

// Names used by effect files, scene files and messages ("less", "src-alpha", ...), one table per enum
// beside the enum so that every user of the vocabulary agrees. Sizes are checked against Count.
template <class E>
struct EnumNames;
#define RTR_ENUM_NAMES(E, ...)                                                                               \
  template <>                                                                                                \
  struct EnumNames<E> {                                                                                      \
    static constexpr const char* values[] = {__VA_ARGS__};                                                   \
    static_assert(std::size(values) == size_t(E::Count), #E " name table out of date");                      \
  };
RTR_ENUM_NAMES(PrimitiveTopology, "point-list", "line-list", "line-strip", "triangle-list", "triangle-strip",
               "triangle-fan")
RTR_ENUM_NAMES(PolygonMode, "fill", "line", "point")
RTR_ENUM_NAMES(CullMode, "none", "front", "back", "front-and-back")
RTR_ENUM_NAMES(FrontFace, "ccw", "cw")
RTR_ENUM_NAMES(CompareOp, "never", "less", "equal", "less-or-equal", "greater", "not-equal",
               "greater-or-equal", "always")
RTR_ENUM_NAMES(StencilOp, "keep", "zero", "replace", "increment-and-clamp", "decrement-and-clamp", "invert",
               "increment-and-wrap", "decrement-and-wrap")
RTR_ENUM_NAMES(BlendFactor, "zero", "one", "src-color", "one-minus-src-color", "dst-color",
               "one-minus-dst-color", "src-alpha", "one-minus-src-alpha", "dst-alpha", "one-minus-dst-alpha",
               "constant-color", "one-minus-constant-color", "constant-alpha", "one-minus-constant-alpha",
               "src-alpha-saturate", "src1-color", "one-minus-src1-color", "src1-alpha",
               "one-minus-src1-alpha")
RTR_ENUM_NAMES(BlendOp, "add", "subtract", "reverse-subtract", "min", "max")
RTR_ENUM_NAMES(ColorFormat, "srgb", "unorm", "float")
RTR_ENUM_NAMES(DepthFormat, "none", "d32", "d32s8")
#undef RTR_ENUM_NAMES

template <class E>
constexpr const char* name(E v) {
  return EnumNames<E>::values[size_t(v)];
}
// False for an unknown name (out is left unchanged).
template <class E>
bool parse(std::string_view s, E& out) {
  for (size_t i = 0; i < std::size(EnumNames<E>::values); ++i)
    if (s == EnumNames<E>::values[i]) {
      out = E(i);
      return true;
    }
  return false;
}

} // namespace rtr::gfx
