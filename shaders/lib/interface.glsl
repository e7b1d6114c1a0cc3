// The interface between the engine and every effect's shaders (GLSL side). The C++ mirror with size checks
// is engine/gfx/shader_interface.h; change both together.
#ifndef RTR_INTERFACE_GLSL
#define RTR_INTERFACE_GLSL

struct LightData {
  vec4 toLight;    // xyz: l, unit vector toward the light (note §5.2)
  vec4 irradiance; // rgb: E_L
};

// Per draw: the material's per-model constants (note §5.5.1), computed by the application with the same
// shading library (diffuseConstant, specularConstant). Push constants are uniform across the draw; one
// instanced draw shares one material. Vertex colours (when present) scale c_diff, hence K_d and K_a.
layout(push_constant, std430) uniform MaterialBlock {
  vec4 baseColor; // c_diff and alpha (linear): unlit colour, alpha
  vec4 Kd;        // rgb: K_d = c_diff / π; w: alpha cutoff (mask mode)
  vec4 Ks;        // rgb: K_s = (m+8)/(8π) c_spec; w: shininess m
  vec4 Ka;        // rgb: ambient ⊗ c_diff (per model and frame)
  vec4 emissive;  // rgb: emitted radiance
  // Vertex blending and morphing (the storage buffers of set 0 bindings 2..4, declared in
  // lib/vertex_inputs.glsl): x first vec4 of the draw's joint palette in `skinning` (a vec4 index, so one
  // offset serves both palette layouts), y first weight in `morphWeights`, z first vec4 of the mesh's
  // deltas in `morphDeltas`, w the mesh's vertex count. 96 bytes in all (Vulkan guarantees 128).
  uvec4 draw;
} material;

layout(set = 0, binding = 0, std140) uniform FrameBlock {
  mat4 view;
  mat4 proj;
  mat4 viewProj;
  vec4 eye;     // world eye position (w = 1) or direction toward the viewer (w = 0, orthographic)
  vec4 ambient; // rgb: ambient term, L_o += ambient ⊗ c_diff (folded into material.Ka per draw)
  uvec4 counts; // x: number of lights (equal to kLightCount)
} frame;


// Where the shading equation is evaluated (note §2.3.2): a specialization constant, so each frequency is
// static flow control (§3.2) compiled into its own pipeline. 0 = flat (per primitive, geometry shader),
// 1 = Gouraud (per vertex), 2 = Phong (per pixel).
layout(constant_id = 0) const int kShadingFrequency = 2;
// Whether the mesh carries vertex colours (COLOR_0). Off, the colour varying is never read, so a mesh
// without colours pays nothing for them.
layout(constant_id = 1) const bool kVertexColor = false;
// The number of directional lights: a constant, so the sum over lights (§5.5.1) is unrolled. A loop with
// a run-time bound costs lavapipe about 40 % of the spheres benchmark frame.
layout(constant_id = 2) const int kLightCount = 1;
// Alpha mode "mask" (cutout): only such pipelines contain the discard.
layout(constant_id = 3) const bool kAlphaMask = false;
// Double-sided materials flip the normal of back faces (single-sided ones cull them).
layout(constant_id = 4) const bool kDoubleSided = false;
// Unlit (KHR_materials_unlit): L_o = base colour.
layout(constant_id = 5) const bool kUnlit = false;
// Orthographic camera: the eye is at infinity, v is constant (frame.eye.xyz).
layout(constant_id = 6) const bool kOrthographic = false;
// Some instance of the draw has non-uniform scale or shear: normals need the normal matrix (§4.1.7).
layout(constant_id = 7) const bool kNormalMatrix = true;
// Alpha mode "blend": the pixel's alpha is its opacity for the merger's "over" (§5.7). Opaque and masked
// surfaces store alpha 1 (glTF 2.0 §3.9.4), so their alpha never leaks into the image.
layout(constant_id = 8) const bool kAlphaBlend = false;
// Vertex blending (note §4.4): 0 none, 1 linear blend skinning, 2 dual-quaternion skinning. Skinned
// vertices go to world space through the joint matrices; the per-instance model transform is not applied.
layout(constant_id = 9) const int kSkinning = 0;
// Morph targets (§4.5): 0 none, else the mesh's target count, so the sum over targets is unrolled.
layout(constant_id = 10) const int kMorphTargets = 0;
// Texturing (note §6, lib/textures.glsl): bit i set = texture slot i is sampled (0 base colour, 1 emissive,
// 2 occlusion, 3 normal, 4 detail); the base colour's projector function (0 the mesh's uv, 1 planar,
// 2 spherical, 3 cylindrical, 4 cube map) and filter (0 the sampler's, 1 bicubic, 2 distance field,
// 3 summed-area table); 2 UV sets when some slot reads TEXCOORD_1.
layout(constant_id = 11) const int kTextures = 0;
layout(constant_id = 12) const int kProjector = 0;
layout(constant_id = 13) const int kTextureFilter = 0;
layout(constant_id = 14) const int kUvSets = 1;

// The directional lights (note §5.2), a uniform block sized by the light count: uniform loads are the
// cheapest memory reads a pixel shader has (on lavapipe a storage buffer here costs ~10 % of the frame).
layout(set = 0, binding = 1, std140) uniform LightBlock { LightData lights[kLightCount]; };

// The sum over all lights plus ambient and emission (note §5.5.1):
//   L_o = emissive + o K_a ⊗ c_v + Σ_k (K_d ⊗ c_v + K_s cos^m θ_h) ⊗ E_Lk cos θ_ik
// where c_v scales c_diff (the vertex colour times the base colour texel, white without either) and o is
// the ambient occlusion (1 without an occlusion texture).
vec3 shadeAllLights(vec3 P, vec3 n, vec3 diffuseScale, float occlusion, vec3 emissive) {
  vec3 v = viewVector(vec4(frame.eye.xyz, kOrthographic ? 0.0 : 1.0), P); // folds away per variant
  vec3 Kd = material.Kd.rgb * diffuseScale;
  vec3 Lo = emissive + occlusion * material.Ka.rgb * diffuseScale;
  for (int k = 0; k < kLightCount; ++k)
    Lo += blinnPhongDirectional(n, v, lights[k].toLight.xyz, lights[k].irradiance.rgb, Kd, material.Ks.rgb,
                                material.Ks.w);
  return Lo;
}
vec3 shadeAllLights(vec3 P, vec3 n, vec3 diffuseScale) {
  return shadeAllLights(P, n, diffuseScale, 1.0, material.emissive.rgb);
}

#endif
