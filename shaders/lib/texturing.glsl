// The texturing functions of the built-in lit effect (note §6), written once in the common subset of GLSL
// 4.50 and C++20 with GLM like shading.glsl (same rules: no GLSL-only qualifiers, `f` literals, functions
// both languages have). The Vulkan backend runs them as GLSL, the CPU reference as C++ (gfx/texturing.h).
// Sampling itself is not here: GLSL's texture() takes its derivatives from the 2x2 quad implicitly, the
// C++ twin passes the quad's coordinates to the reference sampler; both call these functions around it.
// Include after shading.glsl (RTR_PI).
#ifndef RTR_TEXTURING_GLSL
#define RTR_TEXTURING_GLSL

// The corresponder function's affine part (note §6.1): texture-space (u', v') = M · (u, v, 1) with M the
// slot's texture matrix, given as its top two rows (glTF's KHR_texture_transform is one such M).
vec2 rtrTextureTransform(vec4 row0, vec4 row1, vec2 uv) {
  vec3 h = vec3(uv.x, uv.y, 1.0f);
  return vec2(dot(vec3(row0), h), dot(vec3(row1), h));
}

// Projector functions (note §6.1): a position p in projector space (the material's projector matrix
// applied to the world position) to parameter space (u, v). The projector's axis is its +y (scene files:
// "projector": {"axis": ...}): the direction a planar projector throws along, the pole of the spherical and
// the cylindrical ones. v grows downward, as image rows do (Vulkan's t = 0 is the image's first row).
// Planar: orthographic projection along y, the square x, z in [-1, 1] onto [0, 1]^2 (u along +x, v along
// +z: seen from +y looking down, the image lies as on a table with its top at -z).
vec2 rtrPlanarProjector(vec3 p) {
  return vec2(0.5f + 0.5f * p.x, 0.5f + 0.5f * p.z);
}
// Spherical: longitude and latitude of the direction p from the projector's centre. u = 0.5 looks down +z;
// the seam (u = 0 = 1) is at -z.
vec2 rtrSphericalProjector(vec3 p) {
  vec3 d = normalize(p);
  return vec2(0.5f + atan(d.x, d.z) / (2.0f * RTR_PI), 0.5f - asin(clamp(d.y, -1.0f, 1.0f)) / RTR_PI);
}
// Cylindrical: longitude around the y axis, height y in [-1, 1] onto v in [1, 0].
vec2 rtrCylindricalProjector(vec3 p) {
  return vec2(0.5f + atan(p.x, p.z) / (2.0f * RTR_PI), 0.5f - 0.5f * p.y);
}

// Bicubic magnification (note §6.2.1): the four Catmull-Rom weights (cubic convolution, a = -1/2) of the
// texels at offsets -1, 0, 1, 2 from floor(u - 0.5), for the fraction t of the sample between texels 0 and
// 1. They sum to 1 and interpolate (t = 0 gives texel 0 exactly); unlike bilinear, the first derivative is
// continuous across texels, so a magnified texture shows no diamond-shaped creases.
vec4 rtrCatmullRomWeights(float t) {
  float t2 = t * t;
  float t3 = t2 * t;
  return vec4(-0.5f * t3 + t2 - 0.5f * t, 1.5f * t3 - 2.5f * t2 + 1.0f, -1.5f * t3 + 2.0f * t2 + 0.5f * t,
              0.5f * t3 - 0.5f * t2);
}

// Signed distance field magnification (note §6.2.1): the texel stores 0.5 + distance / (2 spread), so the
// shape's edge is the 0.5 contour of the bilinearly interpolated field. `width` is the change of the
// field across one pixel (fwidth); the coverage ramps over that one pixel, so the edge stays a crisp,
// antialiased line at any magnification.
float rtrDistanceCoverage(float d, float width) {
  return clamp((d - 0.5f) / max(width, 1e-6f) + 0.5f, 0.0f, 1.0f);
}

// Summed-area table filtering (note §6.2.2): the mean over the axis-aligned box whose corners' table
// values are s11 (max u, max v), s01 (min u, max v), s10 (max u, min v), s00 (min u, min v), and whose
// area is `area` texels.
vec4 rtrSummedAreaMean(vec4 s11, vec4 s01, vec4 s10, vec4 s00, float area) {
  return (s11 - s01 - s10 + s00) / area;
}

// Detail texture (note §6.2.1): modulate ×2, so a detail texel of 0.5 grey leaves the base colour as is.
vec3 rtrApplyDetail(vec3 base, vec3 detail) {
  return base * (2.0f * detail);
}

// Normal mapping without a tangent attribute: the tangent frame (T, B, N) comes from the screen-space
// derivatives of the position and the texture coordinates (the cotangent frame), t is the normal texel
// remapped to [-1, 1] with x, y scaled by the material's normal scale. Flat across each 2x2 quad on
// lavapipe (coarse derivatives), like any derivative-based frame.
vec3 rtrPerturbNormal(vec3 n, vec3 dpdx, vec3 dpdy, vec2 duvdx, vec2 duvdy, vec3 t) {
  vec3 dp2perp = cross(dpdy, n);
  vec3 dp1perp = cross(n, dpdx);
  vec3 T = dp2perp * duvdx.x + dp1perp * duvdy.x;
  vec3 B = dp2perp * duvdx.y + dp1perp * duvdy.y;
  float scale = inversesqrt(max(max(dot(T, T), dot(B, B)), 1e-30f));
  // glTF's normal textures are +y up while v grows downward: B points along -v.
  return normalizeOrZero(T * (t.x * scale) - B * (t.y * scale) + n * t.z); // n = 0: zero, not NaN
}

#endif
