#pragma once
// Internal to the glTF importer: one glTF mesh primitive -> one scene::Mesh.
//
// Attributes used: POSITION (required), NORMAL (absent: flat normals, gltf_normals.h), COLOR_0 (VEC3/VEC4,
// float or normalized UNSIGNED_BYTE/SHORT; VEC3 gets alpha 1; white when absent), TEXCOORD_0 -> uv0,
// JOINTS_0 / WEIGHTS_0 and the morph targets (gltf_blend.h). Other attributes (TANGENT, TEXCOORD_1, ...)
// are ignored. With computed flat normals a vertex may be split in copies, which keep its joints,
// weights and morph deltas; the normals are those of the base shape (morph NORMAL deltas still apply). Modes:
// POINTS, LINES, LINE_STRIP, TRIANGLES, TRIANGLE_STRIP, TRIANGLE_FAN map to the topology of the same name;
// LINE_LOOP becomes an indexed LINE_STRIP that repeats its first vertex.
#include "scene/gltf_context.h"
#include "scene/scene.h"

namespace rtr::scene::gltf {

Result<Mesh> convertPrimitive(Context& ctx, size_t meshIndex, size_t primitiveIndex);

} // namespace rtr::scene::gltf
