#pragma once
// Internal to the glTF importer: the per-vertex data of vertex blending and morphing (note §4.4, §4.5).
//
// Skinning attributes (glTF 2.0 §3.7.3.3): JOINTS_0 (VEC4 UNSIGNED_BYTE or UNSIGNED_SHORT) and WEIGHTS_0
// (VEC4 FLOAT, or normalized UNSIGNED_BYTE / UNSIGNED_SHORT), both or neither. Weights must be finite and
// >= 0 with a positive sum; they are divided by their sum so each vertex's weights add up to 1 exactly (in
// float) - quantized weights only approximately do. JOINTS_1 / WEIGHTS_1 (more than four joints per
// vertex) are ignored with a warning, and the four kept weights renormalised. Whether joint indices fit
// the skin is checked where a node binds the mesh to a skin (checkJointIndices).
//
// Morph targets (§3.7.2.2): POSITION and NORMAL deltas per target (VEC3 FLOAT, or KHR_mesh_quantization's
// BYTE / SHORT, normalized or not for POSITION, normalized for NORMAL); TANGENT and any other attribute
// of a target is ignored with a warning. Every primitive of a mesh must have the same number of targets.
// defaultWeights = mesh.weights (one per target, finite), zeros when absent.
#include "scene/gltf_context.h"
#include "scene/scene.h"

namespace rtr::scene::gltf {

// Fills mesh.joints and mesh.weights (left empty when the primitive has no JOINTS_0).
Result<void> readSkinAttributes(Context& ctx, const tinygltf::Primitive& prim, const std::string& where,
                                Mesh& mesh);

// Fills mesh.morphTargets and mesh.defaultWeights for primitive `primitiveIndex` of mesh `meshIndex`.
Result<void> readMorphTargets(Context& ctx, size_t meshIndex, size_t primitiveIndex, Mesh& mesh);

// After vertices were appended as copies (copiedFrom[i]: the original of vertex originalCount + i), gives
// the copies the joints, weights and morph deltas of their originals.
void extendBlendData(Mesh& mesh, size_t originalCount, const std::vector<uint32_t>& copiedFrom);

// Joint indices used with weight > 0 must be < jointCount (an error naming JOINTS_0 and the node);
// indices with weight 0 are set to 0, so a renderer may index the joint palette with every one of them.
Result<void> checkJointIndices(Context& ctx, Mesh& mesh, size_t jointCount, const std::string& meshWhere,
                               const std::string& nodeWhere);

} // namespace rtr::scene::gltf
