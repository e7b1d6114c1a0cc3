#pragma once
// Reads a gfx::SamplerDesc (note §6.2: filters, mipmapping, anisotropy; §6.1: address modes) from a JSON
// object of a scene file (docs/scene-format.md, "Samplers"):
//   {"mag": "nearest"|"linear", "min": ..., "mipmap": "nearest"|"linear"|"none",
//    "wrap": mode | [u, v] | [u, v, w], "border":
//    "transparent-black"|"opaque-black"|"opaque-white"|[r,g,b,a], "lod_bias": b, "min_lod": a, "max_lod": z,
//    "anisotropy": 1..16, "compare": op, "unnormalized_coordinates": bool}
// Keys absent keep the defaults (SamplerDesc's: linear, trilinear, repeat, the glTF defaults). "mipmap":
// "none" is the Vulkan idiom for a sampler without mipmapping: mipmapMode nearest and maxLod 0.25, so λ is
// clamped to 0.25 and the nearest level, 0, is always chosen (then "max_lod" may not be given).
// "wrap" with two modes leaves w at repeat. "border" names map to the float border colours; an array is a
// custom float border colour (VK_EXT_custom_border_color, used where the device offers it). "anisotropy" 1
// turns anisotropic filtering off, > 1 on with that maximum. "compare" (a depth compare op, for shadow
// lookups) enables comparison. The Vulkan rules for unnormalized coordinates (mag = min, mipmap nearest,
// min_lod = max_lod = 0, clamp-to-edge or clamp-to-border on u and v, no anisotropy or compare) are
// checked, so a file cannot produce a sampler the validation layers reject.
// Limits: lod_bias is limited to [-16, 16] (lavapipe's maxSamplerLodBias; devices with a smaller limit
// clamp it).
#include "gfx/sampler_desc.h"
#include "scene/json_reader.h"

namespace rtr::scene::detail {

// Returns false after recording the first error (with its JSON path) in the value's Document.
bool readSampler(const json::Value& v, gfx::SamplerDesc& out);

} // namespace rtr::scene::detail
