// Per-instance inputs of the engine's vertex shaders (GLSL, vertex stage only). The model transform and
// the normal matrix arrive as an instance-rate vertex stream (gfx/vertex.h): the input assembler performs
// the instancing (note §3.4). Vertex attributes (locations 0..3) are declared by each shader itself, so
// it fetches only what it reads.
//
// Vertex blending (§4.4) and morphing (§4.5): the JOINTS_0 / WEIGHTS_0 streams (locations 11, 12) and the
// storage buffers of set 0 bindings 2..4 (layouts in gfx/shader_interface.h), used only by the variants that
// ask for them (kSkinning, kMorphTargets; the branches fold away elsewhere). rtrMorph then rtrSkin is the
// engine's order: morph targets are offsets in the mesh's rest space, skinning takes that shape to world.
#ifndef RTR_VERTEX_INPUTS_GLSL
#define RTR_VERTEX_INPUTS_GLSL

#include "skinning.glsl" // next to this file (on disk, and among the embedded lib/ files)

layout(location = 4) in mat4 inModel;        // model -> world (note §2.3.1), locations 4..7
layout(location = 8) in mat3 inNormalMatrix; // core's normalMatrix (note §4.1.7, ∝ M⁻ᵀ), locations 8..10
layout(location = 11) in uvec4 inJoints;     // JOINTS_0: up to four joints (indices into the skin's palette)
layout(location = 12) in vec4 inWeights;     // WEIGHTS_0: their weights, summing to 1

layout(set = 0, binding = 2, std430) readonly buffer SkinningBlock { vec4 skinning[]; };
layout(set = 0, binding = 3, std430) readonly buffer MorphDeltaBlock { vec4 morphDeltas[]; };
layout(set = 0, binding = 4, std430) readonly buffer MorphWeightBlock { float morphWeights[]; };

// Morph targets (note §4.5): p = p_0 + Σ_k w_k Δp_k and n = normalize(n_0 + Σ_k w_k Δn_k), in model space,
// any weights (negative ones move away from the target). Without targets: (p, n) unchanged.
DeformedVertex rtrMorph(vec3 p, vec3 n) {
  if (kMorphTargets == 0) return DeformedVertex(p, n);
  uint v = uint(gl_VertexIndex);
  for (int k = 0; k < kMorphTargets; ++k) {
    float w = morphWeights[material.draw.y + uint(k)];
    uint d = material.draw.z + 2u * (uint(k) * material.draw.w + v);
    p += w * morphDeltas[d].xyz;
    n += w * morphDeltas[d + 1u].xyz;
  }
  return DeformedVertex(p, normalize(n));
}

// Vertex blending (note §4.4) of the vertex's four joints: to world space. Without skinning: unchanged.
DeformedVertex rtrSkin(DeformedVertex v) {
  uint palette = material.draw.x;
  if (kSkinning == 1) {
    vec4 row0 = vec4(0.0), row1 = vec4(0.0), row2 = vec4(0.0);
    for (int i = 0; i < 4; ++i) {
      uint j = palette + 3u * inJoints[i];
      row0 += inWeights[i] * skinning[j];
      row1 += inWeights[i] * skinning[j + 1u];
      row2 += inWeights[i] * skinning[j + 2u];
    }
    return linearBlendSkin(row0, row1, row2, v.position, v.normal);
  }
  if (kSkinning == 2) {
    vec4 first = skinning[palette + 2u * inJoints[0]];
    vec4 real = vec4(0.0), dual = vec4(0.0);
    for (int i = 0; i < 4; ++i) {
      uint j = palette + 2u * inJoints[i];
      float w = dualQuaternionBlendWeight(first, skinning[j], inWeights[i]);
      real += w * skinning[j];
      dual += w * skinning[j + 1u];
    }
    return dualQuaternionSkin(real, dual, v.position, v.normal);
  }
  return v;
}

// World position of a (morphed, skinned) model-space point: skinned vertices are already in world space
// (the skin's joint matrices are; glTF ignores the skinned mesh node's own transform).
vec4 rtrWorldPosition(vec3 p) { return kSkinning != 0 ? vec4(p, 1.0) : inModel * vec4(p, 1.0); }

// The world-space normal direction (not normalized). When every instance of the draw has a rotation with
// uniform scale, the normal matrix is the upper 3x3 itself up to scale (the cheap case of §4.1.7), and
// the pixel shader normalizes anyway. Skinned normals are already in world space.
vec3 rtrWorldNormal(vec3 n) {
  if (kSkinning != 0) return n;
  return kNormalMatrix ? inNormalMatrix * n : mat3(inModel) * n;
}

#endif
