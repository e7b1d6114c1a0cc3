#pragma once
// Projections (note §2.3.3, §4.6). The engine renders with the Vulkan ones: right-handed view space
// looking down -Z, clip x right, y DOWN, depth z_ndc in [0, 1] (near -> 0, far -> 1). GLM supplies the
// matrix types; its *_ZO functions assume y up, so the Vulkan matrices are written out here and tested
// against the formulas (tests/core/projection_test.cpp, projection_conventions_test.cpp).
//
// The other conventions, for comparison and for matrices that come from elsewhere:
//   OpenGL   right-handed view looking down -Z, y up, canonical volume (-1,-1,-1)..(1,1,1): near -> -1.
//            The note's §4.6.2 matrix as corrected in DESIGN.md; these are GLM's *RH_NO functions.
//   DirectX  left-handed view looking down +Z (view z in [n, f]), y up, volume (-1,-1,0)..(1,1,1) (§4.6.1,
//            corrected): GLM's *LH_ZO functions, except frustumDX (see below). (Direct3D multiplies row
//            vectors, v·M; the matrices here are for column vectors M·v, i.e. the transpose of the D3DX
//            arrays, same mapping.)
//   Vulkan   right-handed view, y down, [0, 1] depth: ours.
// Infinite far and reversed Z (GLM 0.9.9 has only [-1, 1] infinite projections, and no reversed Z): ours.
//
// Depth precision — when the variants help:
//   * A perspective z_ndc = f/(f-n)·(1 - n/d) for view distance d is hyperbolic: half of [0, 1] is used
//     up by d in [n, 2n], and the far scene crowds near 1, where a float has its coarsest spacing (6e-8).
//   * Reversed Z (near -> 1, far -> 0) puts the crowded far values near 0, where float spacing is finest;
//     the float exponent cancels the 1/d, so the relative depth error is nearly constant over the range.
//     It helps only with a floating-point depth buffer (D32_SFLOAT) and a [0, 1] range; a 24-bit UNORM
//     buffer is fixed point and gains little. In OpenGL's [-1, 1] range the fine values land mid-range
//     (window depth 0.5·z + 0.5 loses them), so GL needs glClipControl(GL_ZERO_TO_ONE) and then a
//     DirectX/Vulkan-style [0, 1] matrix; no reversed [-1, 1] matrix is offered. Reversed Z needs the
//     depth test GREATER (or GEQUAL) and the depth buffer cleared to 0.
//   * Infinite far (f -> inf) removes far-plane clipping (sky, huge scenes) and costs almost nothing in
//     precision: z_ndc = 1 - n/d versus f/(f-n)·(1 - n/d). With standard Z, everything beyond about 2e7·n
//     rounds to 1; reversed infinite z_ndc = n/d keeps distinct values out to float's range, which is why
//     reversed-infinite is the usual choice for large worlds.
// Limits: no argument checks (callers reject n <= 0, n >= f, l == r, b == t, yfov outside (0, pi),
// aspect <= 0).
#include <glm/mat4x4.hpp>

namespace rtr {

// Perspective frustum by vertical field of view (radians) and aspect = width/height; 0 < n < f.
glm::mat4 perspectiveVk(float yfov, float aspect, float n, float f);

// Orthographic view volume [l,r] x [b,t] x [-n,-f] in view space (y up in view space, down in clip).
glm::mat4 orthographicVk(float l, float r, float b, float t, float n, float f);

// Vulkan frustum by its near-plane rectangle [l, r] x [b, t] at view z = -n (y up in view space), far f.
glm::mat4 frustumVk(float l, float r, float b, float t, float n, float f);
// Vulkan, reversed Z: near -> 1, far -> 0 (depth test GREATER, clear to 0).
glm::mat4 perspectiveReversedVk(float yfov, float aspect, float n, float f);
// Vulkan, infinite far: z_ndc = 1 - n/d (d = -z_view), so d -> inf gives 1.
glm::mat4 perspectiveInfiniteVk(float yfov, float aspect, float n);
// Vulkan, reversed and infinite: z_ndc = n/d; near -> 1, infinity -> 0.
glm::mat4 perspectiveInfiniteReversedVk(float yfov, float aspect, float n);

// OpenGL: [-1, 1] depth, y up, right-handed (GLM's perspectiveRH_NO, frustumRH_NO, orthoRH_NO,
// infinitePerspectiveRH; named here so the convention is explicit at the call site).
glm::mat4 perspectiveGL(float yfov, float aspect, float n, float f);
glm::mat4 frustumGL(float l, float r, float b, float t, float n, float f);
glm::mat4 orthographicGL(float l, float r, float b, float t, float n, float f);
glm::mat4 perspectiveInfiniteGL(float yfov, float aspect, float n); // z_ndc = 1 - 2n/d

// DirectX: [0, 1] depth, y up, left-handed view (z in [n, f] in front of the eye). GLM's perspectiveLH_ZO
// and orthoLH_ZO; frustumDX is ours (GLM 0.9.9.8's frustumLH_ZO has the off-centre signs wrong,
// g-truc/glm#982), and so are the infinite and reversed ones.
glm::mat4 perspectiveDX(float yfov, float aspect, float n, float f);
glm::mat4 frustumDX(float l, float r, float b, float t, float n, float f);
glm::mat4 orthographicDX(float l, float r, float b, float t, float n, float f);
glm::mat4 perspectiveReversedDX(float yfov, float aspect, float n, float f);
glm::mat4 perspectiveInfiniteDX(float yfov, float aspect, float n);
glm::mat4 perspectiveInfiniteReversedDX(float yfov, float aspect, float n);

// World->view for an eye at `eye` looking at `center` (right-handed, -Z forward).
glm::mat4 lookAt(const glm::vec3& eye, const glm::vec3& center, const glm::vec3& up);

} // namespace rtr
