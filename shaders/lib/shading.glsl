// The shading equations, written once in the common subset of GLSL 4.50 and C++20 with GLM, so the
// Vulkan backend (as GLSL) and the CPU reference (as C++, inside a namespace with `using namespace glm`)
// evaluate the very same formulas. Rules for this file: no GLSL-only qualifiers (in/out/inout), float
// literals with an `f` suffix, only functions both languages have.
#ifndef RTR_SHADING_GLSL
#define RTR_SHADING_GLSL

const float RTR_PI = 3.14159265358979f;

// Per-model constants (note §5.5.1): evaluated once per model in the application, not per pixel.
//   K_d = c_diff / π              K_s = (m + 8) / (8π) · c_spec
vec3 diffuseConstant(vec3 cdiff) { return cdiff / RTR_PI; }
vec3 specularConstant(vec3 cspec, float m) { return ((m + 8.0f) / (8.0f * RTR_PI)) * cspec; }

// Outgoing radiance from one directional light (note §5.5), with the note's erratum fixed: the light term
// is E_L cos θ_i and the exponent m belongs to cos θ_h only:
//   L_o = (K_d + K_s cos^m θ_h) ⊗ E_L cos θ_i
// n, v, l are unit vectors: surface normal, toward the viewer, toward the light.
vec3 blinnPhongDirectional(vec3 n, vec3 v, vec3 l, vec3 irradiance, vec3 Kd, vec3 Ks, float m) {
  float cosThetaI = max(dot(n, l), 0.0f);
  vec3 h = normalize(l + v);
  float cosThetaH = max(dot(n, h), 0.0f);
  return (Kd + Ks * pow(cosThetaH, m)) * irradiance * cosThetaI;
}

// normalize(v), or the zero vector when v is zero. A normal that a singular model matrix (a zero scale)
// collapses has no direction, and normalize(0) is NaN (0 · inversesqrt(0)); a zero normal shades as if
// facing no light (n·l = n·h = 0: ambient and emission only). Other vectors come out as normalize's.
vec3 normalizeOrZero(vec3 v) { return dot(v, v) > 0.0f ? normalize(v) : vec3(0.0f); }

// The view vector v: toward the eye for a perspective camera (eye.w = 1); for an orthographic camera the
// eye is at infinity and eye.xyz is already the unit direction toward the viewer (eye.w = 0).
vec3 viewVector(vec4 eye, vec3 worldPosition) {
  return eye.w > 0.5f ? normalize(vec3(eye) - worldPosition) : normalize(vec3(eye));
}

#endif
