// The interface between the engine and every effect's shaders (GLSL side). The C++ mirror with size checks
// is engine/render/gpu_layout.h; change both together.
#ifndef RTR_INTERFACE_GLSL
#define RTR_INTERFACE_GLSL

struct LightData {
  vec4 toLight;    // xyz: l, unit vector toward the light (note §5.2)
  vec4 irradiance; // rgb: E_L
};

struct ObjectData {
  mat4 model;        // model -> world (note §2.3.1)
  mat4 normalMatrix; // transpose of the inverse of the model's upper 3x3 (note §4.1.7), in a mat4
};

// Per draw: the material's constants. Push constants are uniform across the draw, so the pixel shader
// reads them like literals (no per-fragment memory traffic); one instanced draw shares one material.
layout(push_constant, std430) uniform MaterialBlock {
  vec4 baseColor; // c_diff and alpha (linear)
  vec4 specular;  // rgb: c_spec, w: shininess m
  vec4 emissive;  // rgb: emitted radiance, w: alpha cutoff (mask mode)
  uvec4 flags;    // x: RTR_FLAG_* bits
} material;

const uint RTR_FLAG_UNLIT = 1u; // L_o = base colour (KHR_materials_unlit)

layout(set = 0, binding = 0, std140) uniform FrameBlock {
  mat4 view;
  mat4 proj;
  mat4 viewProj;
  vec4 eye;     // world eye position (w = 1) or direction toward the viewer (w = 0, orthographic)
  vec4 ambient; // rgb: ambient term, L_o += ambient ⊗ c_diff
  uvec4 counts; // x: number of lights (equal to kLightCount)
} frame;

layout(set = 0, binding = 1, std430) readonly buffer LightBuffer { LightData lights[]; };
layout(set = 0, binding = 2, std430) readonly buffer ObjectBuffer { ObjectData objects[]; };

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

// Sum over all lights plus ambient and emission (note §5.5.1).
vec3 shadeAllLights(vec3 P, vec3 n, vec3 cdiff) {
  vec3 v = viewVector(frame.eye, P);
  vec3 Lo = material.emissive.rgb + frame.ambient.rgb * cdiff;
  for (int k = 0; k < kLightCount; ++k)
    Lo += blinnPhongDirectional(n, v, lights[k].toLight.xyz, lights[k].irradiance.rgb, cdiff, material.specular.rgb,
                                material.specular.w);
  return Lo;
}

#endif
