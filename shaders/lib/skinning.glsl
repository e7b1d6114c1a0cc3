// Vertex blending (note §4.4): the per-vertex formulas of linear blend skinning and dual-quaternion skinning,
// written once in the common subset of GLSL 4.50 and C++20 with GLM (like shading.glsl; as C++ it is
// gfx/skinning.h), so the vertex shader (lib/vertex_inputs.glsl) and the CPU reference's twin
// (reference/lit_shaders.cpp) blend with the same text. Fetching the joints' records from the buffers is
// the caller's (the layout is in lib/interface.glsl); these functions take the blended records.
// Rules for this file: no in/out/inout, float literals with an `f` suffix, only functions both languages have.
#ifndef RTR_SKINNING_GLSL
#define RTR_SKINNING_GLSL

// A vertex after morphing or skinning: position and normal (the normal is not normalized).
struct DeformedVertex {
  vec3 position;
  vec3 normal;
};

// Built member by member rather than as DeformedVertex(p, n): C++ accepts that aggregate form only from
// GCC 10 / clang 16 on, and the fuzz build (tools/fuzz.sh) compiles this file with clang 14.
DeformedVertex deformedVertex(vec3 position, vec3 normal) {
  DeformedVertex v;
  v.position = position;
  v.normal = normal;
  return v;
}

// Linear blend skinning, u = Σ_i w_i B_i M_i^-1 p (note §4.4), with the blended matrix A = Σ_i w_i (B_i M_i^-1)
// given by the three rows of its 3x4 affine part (the weighted sum of the joints' rows).
//
// Normals transform by the transpose of the adjoint of A's upper 3x3 (note §4.1.7: cof(A) = det(A) (A^-1)^T,
// no inverse needed), whose columns are cross products of A's columns: exact for any invertible blend, which
// matters because a blend of rigid joints is not rigid (the candy-wrapper shrink scales the cross-section).
// The sign of det(A) is divided out so a mirroring blend keeps the normal on the side (A^-1)^T puts it.
// Limits: where the blend collapses (det A = 0, e.g. two joints rotated ±90° with weights 1/2) the normal is
// zero: LBS has no surface orientation there.
DeformedVertex linearBlendSkin(vec4 row0, vec4 row1, vec4 row2, vec3 p, vec3 n) {
  vec4 h = vec4(p, 1.0f);
  vec3 position = vec3(dot(row0, h), dot(row1, h), dot(row2, h));
  vec3 c0 = vec3(row0.x, row1.x, row2.x);
  vec3 c1 = vec3(row0.y, row1.y, row2.y);
  vec3 c2 = vec3(row0.z, row1.z, row2.z);
  vec3 c12 = cross(c1, c2);
  vec3 normal = n.x * c12 + n.y * cross(c2, c0) + n.z * cross(c0, c1);
  return deformedVertex(position, dot(c0, c12) < 0.0f ? -normal : normal);
}

// The weight of a joint's dual quaternion in the blend, sign-aligned with the first joint's (Kavan et al.):
// q and -q are the same rotation; blending across the two halves of the 4D sphere would take the long way.
float dualQuaternionBlendWeight(vec4 firstReal, vec4 real, float w) { return dot(firstReal, real) < 0.0f ? -w : w; }

// Dual-quaternion skinning (Kavan, Collins, Žára, O'Sullivan 2007, DLB): the blend b = Σ_i ŝ_i w_i q̂_i of the
// joints' unit dual quaternions (real, dual), normalised by |b_real|, applied to the point (rotation, then
// translation t = 2 (q_d q_r*)_v) and to the normal (rotation only):
//   p' = p + 2 r_v × (r_v × p + r_w p) + 2 (r_w d_v - d_w r_v + r_v × d_v)
// Only the vector part of q_d q_r* enters t, so the scalar part that a plain division leaves in q_r·q_d
// changes nothing (core/dual_quaternion.h's full normalisation gives the same point).
// Limits: rigid joints only; the palette holds each joint matrix's rotation and translation (scale and shear
// are dropped when it is built). Weights cancelling to b_real = 0 give NaN (glTF weights are positive).
DeformedVertex dualQuaternionSkin(vec4 real, vec4 dual, vec3 p, vec3 n) {
  float len = length(real);
  vec4 r = real / len;
  vec4 d = dual / len;
  vec3 rv = vec3(r.x, r.y, r.z);
  vec3 dv = vec3(d.x, d.y, d.z);
  vec3 position = p + 2.0f * cross(rv, cross(rv, p) + r.w * p) + 2.0f * (r.w * dv - d.w * rv + cross(rv, dv));
  vec3 normal = n + 2.0f * cross(rv, cross(rv, n) + r.w * n);
  return deformedVertex(position, normal);
}

#endif
