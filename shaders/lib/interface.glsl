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
  vec4 baseColor;    // c_diff and alpha (linear)
  vec4 specular;     // rgb: c_spec, w: shininess m
  vec4 emissive;     // rgb: emitted radiance, w: alpha cutoff (mask mode)
  uvec4 flags;       // x: RTR_FLAG_* bits
};

const uint RTR_FLAG_UNLIT = 1u;        // L_o = base colour
const uint RTR_FLAG_ALPHA_MASK = 2u;   // discard when alpha < cutoff
const uint RTR_FLAG_DOUBLE_SIDED = 4u; // back faces shade with the flipped normal

layout(set = 0, binding = 0, std140) uniform FrameBlock {
  mat4 view;
  mat4 proj;
  mat4 viewProj;
  vec4 eye;     // world eye position (w = 1) or direction toward the viewer (w = 0, orthographic)
  vec4 ambient; // rgb: ambient term, L_o += ambient ⊗ c_diff
  uvec4 counts; // x: number of lights
} frame;

layout(set = 0, binding = 1, std430) readonly buffer LightBuffer { LightData lights[]; };
layout(set = 0, binding = 2, std430) readonly buffer ObjectBuffer { ObjectData objects[]; };

// Where the shading equation is evaluated (note §2.3.2): a specialization constant, so each frequency is
// static flow control (§3.2) compiled into its own pipeline. 0 = flat (per primitive, geometry shader),
// 1 = Gouraud (per vertex), 2 = Phong (per pixel).
layout(constant_id = 0) const int kShadingFrequency = 2;

// Sum over all lights plus ambient and emission (note §5.5.1).
vec3 shadeAllLights(vec3 P, vec3 n, ObjectData o, vec3 cdiff) {
  vec3 v = viewVector(frame.eye, P);
  vec3 Lo = o.emissive.rgb + frame.ambient.rgb * cdiff;
  for (uint k = 0u; k < frame.counts.x; ++k)
    Lo += blinnPhongDirectional(n, v, lights[k].toLight.xyz, lights[k].irradiance.rgb, cdiff, o.specular.rgb,
                                o.specular.w);
  return Lo;
}

#endif
