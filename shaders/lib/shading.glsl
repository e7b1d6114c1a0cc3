// The shading equations, written once in the common subset of GLSL 4.50 and C++20 with GLM, so the
// Vulkan backend (as GLSL) and the CPU reference (as C++, inside a namespace with `using namespace glm`)
// evaluate the very same formulas. Rules for this file: no GLSL-only qualifiers (in/out/inout), float
// literals with an `f` suffix, only functions both languages have.
#ifndef RTR_SHADING_GLSL
#define RTR_SHADING_GLSL

const float RTR_PI = 3.14159265358979f;

// Outgoing radiance from one directional light (note §5.5), with the note's erratum fixed: the light term
// is E_L cos θ_i and the exponent m belongs to cos θ_h only:
//   L_o = (c_diff/π + (m+8)/(8π) cos^m θ_h c_spec) ⊗ E_L cos θ_i
// n, v, l are unit vectors: surface normal, toward the viewer, toward the light.
vec3 blinnPhongDirectional(vec3 n, vec3 v, vec3 l, vec3 irradiance, vec3 cdiff, vec3 cspec, float m) {
  float cosThetaI = max(dot(n, l), 0.0f);
  vec3 h = normalize(l + v);
  float cosThetaH = max(dot(n, h), 0.0f);
  vec3 brdf = cdiff / RTR_PI + ((m + 8.0f) / (8.0f * RTR_PI)) * pow(cosThetaH, m) * cspec;
  return brdf * irradiance * cosThetaI;
}

// The view vector v: toward the eye for a perspective camera (eye.w = 1); for an orthographic camera the
// eye is at infinity and eye.xyz is already the unit direction toward the viewer (eye.w = 0).
vec3 viewVector(vec4 eye, vec3 worldPosition) {
  return eye.w > 0.5f ? normalize(vec3(eye) - worldPosition) : normalize(vec3(eye));
}

#endif
