#pragma once
// Projections (note §2.3.3, §4.6) built directly for Vulkan's clip space: right-handed view space
// looking down -Z, clip x right, y DOWN, depth z_ndc in [0, 1] (near -> 0, far -> 1).
// GLM supplies the matrix types; its *_ZO functions assume y up, so these are written out here and
// tested against the formulas (tests/core/projection_test.cpp).
#include <glm/mat4x4.hpp>

namespace rtr {

// Perspective frustum by vertical field of view (radians) and aspect = width/height; 0 < n < f.
glm::mat4 perspectiveVk(float yfov, float aspect, float n, float f);

// Orthographic view volume [l,r] x [b,t] x [-n,-f] in view space (y up in view space, down in clip).
glm::mat4 orthographicVk(float l, float r, float b, float t, float n, float f);

// World->view for an eye at `eye` looking at `center` (right-handed, -Z forward).
glm::mat4 lookAt(const glm::vec3& eye, const glm::vec3& center, const glm::vec3& up);

} // namespace rtr
