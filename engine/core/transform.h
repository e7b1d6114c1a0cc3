#pragma once
// Basic transforms of note §4.1 and the arbitrary-axis rotation of §4.2.4, as 4x4 matrices acting on
// column vectors (points (x, y, z, 1), vectors (x, y, z, 0)); concatenation reads right to left, so
// T·R·S·p scales first (§4.1.5).
//
// GLM vs ours: the matrices are glm::mat4 (column-major, m[column][row]); glm::translate / glm::scale /
// glm::rotate build the same translation, scaling and closed-form axis rotation, and glm::inverse is the
// general inverse. The functions here exist to have each of the note's forms by name (both §4.2.4
// methods, the two uniform scalings, shears, reflections), plus what GLM has no function for: the rigid
// inverse fast path, the normal matrix as the transpose of the adjoint with its cheap cases recognised, and
// the winding test for mirrored instances. tests/core/transform_test.cpp checks them against GLM and the
// note's properties.
#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace rtr {

enum class Axis { X = 0, Y = 1, Z = 2 };

// §4.1.1: T(t); its inverse is T(-t).
glm::mat4 translation(const glm::vec3& t);

// §4.1.2: rotations by phi radians about the coordinate axes (counter-clockwise looking down the axis
// towards the origin, right-handed). Orthogonal, determinant 1, trace 1 + 2 cos phi.
glm::mat4 rotationX(float phi);
glm::mat4 rotationY(float phi);
glm::mat4 rotationZ(float phi);

// §4.2.4, method 1: the orthonormal basis (r, s, t) built from axis r with the s̄ construction: zero the
// smallest-magnitude component of r, swap the other two and negate one:
//   s̄ = (0, -r_z, r_y) if |r_x| is smallest, (-r_z, 0, r_x) if |r_y| is, (-r_y, r_x, 0) if |r_z| is
// (the third case as corrected in DESIGN.md). r is normalised here; it must not be zero.
struct AxisBasis {
  glm::vec3 r, s, t; // t = r x s; (r, s, t) is right-handed
};
AxisBasis axisBasis(const glm::vec3& axis);

// §4.2.4, method 1: X = Mᵀ Rx(phi) M with M's rows r, s, t — change of basis so that r becomes the x axis,
// rotate about x, change back.
glm::mat4 rotationAxisBasis(const glm::vec3& axis, float phi);

// §4.2.4, method 2: the closed form (Rodrigues); the same matrix glm::rotate builds. axis normalised here.
glm::mat4 rotationAxisClosed(const glm::vec3& axis, float phi);

// §4.1.3: S(s); non-uniform when the components differ. A negative component on one or three axes is a
// reflection (see isReflection); two negative components are a rotation by pi.
glm::mat4 scaling(const glm::vec3& s);
// The two uniform forms of §4.1.3: s on the diagonal, or 1/s in the w entry. They are the same transform
// of points only after the homogeneous divide (x/w); S' scales vectors (w = 0) not at all, so use the first
// form unless the divide is known to happen.
glm::mat4 scalingUniform(float s);
glm::mat4 scalingUniformW(float s);
// §4.1.3: scale by s along an orthonormal right-handed frame f_x, f_y, f_z: Fᵀ S(s) F, F's rows the f's.
glm::mat4 scalingAlong(const glm::vec3& fx, const glm::vec3& fy, const glm::vec3& fz, const glm::vec3& s);

// §4.1.4: H_ij(s): coordinate i changes by s times coordinate j (i != j), e.g. H_xz(s) adds s·z to x.
// Determinant 1 (volume preserving); H_ij(s)⁻¹ = H_ij(-s).
glm::mat4 shear(Axis i, Axis j, float s);
// §4.1.4: H'_xy(s, t) = H_xz(s)·H_yz(t): x and y both sheared by z.
glm::mat4 shearXY(float s, float t);

// §4.1.5: a·b·c... (right to left: the last one is applied first). Associative, not commutative.
inline glm::mat4 concat(const glm::mat4& a) {
  return a;
}
template <class... Rest>
glm::mat4 concat(const glm::mat4& a, const glm::mat4& b, const Rest&... rest) {
  return concat(a * b, rest...);
}
// T(t)·R(q)·S(s), glTF's node transform order (scale, then rotate, then translate).
glm::mat4 trs(const glm::vec3& t, const glm::quat& q, const glm::vec3& s);

// §4.1.3: a transform mirrors (changes handedness) exactly when its upper 3x3 has a negative determinant.
bool isReflection(const glm::mat4& m);
// Whether triangles drawn through `model` must have their front-face winding swapped so that culling and
// gl_FrontFacing still see the outside: true exactly for reflections (a mirror turns a counter-clockwise
// triangle clockwise). The renderer flips FrontFace (or the index order) for such instances.
inline bool flipsWinding(const glm::mat4& model) {
  return isReflection(model);
}

// §4.1.6: inverse of a rigid-body transform X = T(t)·R: (Rᵀ, -Rᵀt). Correct only for rigid input (no
// scale or shear; see isRigid); the result for other matrices is not an inverse.
glm::mat4 rigidInverse(const glm::mat4& x);
// Whether the upper 3x3 is orthonormal with determinant +1 (|RᵀR - I| <= tol per entry) and the bottom
// row is (0, 0, 0, 1).
bool isRigid(const glm::mat4& m, float tol = 1e-5f);

// §4.1.7: the transpose of the adjoint of a 3x3 (its cofactor matrix): cof(M) = det(M) · M⁻ᵀ. Needs no
// inverse and exists for singular M too. Columns: (b x c, c x a, a x b) for M's columns a, b, c.
glm::mat3 adjointTranspose(const glm::mat3& m);

// §4.1.7: which matrix transforms normals of an affine model matrix, and how cheap it was.
enum class NormalCase {
  Orthonormal,  // upper 3x3 orthonormal (rotations, maybe a mirror): the 3x3 itself; keeps unit length
  UniformScale, // k·(orthonormal): the 3x3 itself, correct up to the positive factor k²; renormalise
  General,      // non-uniform scale or shear: sign(det)·adjointTranspose; renormalise
};
struct NormalMatrix {
  glm::mat3 matrix{1.0f};
  NormalCase kind = NormalCase::Orthonormal;
  bool needsNormalize() const { return kind != NormalCase::Orthonormal; }
};
// Translation never affects normals (w = 0), so only the upper 3x3 of `model` matters. In the general
// case the cofactor matrix is multiplied by sign(det) so that a mirrored model keeps outward normals
// outward (cof(M) = det·M⁻ᵀ points them inward when det < 0). `tol` is the relative tolerance on MᵀM
// being a multiple of the identity. Limits: a singular 3x3 (a zero scale) has no normal transform; the
// cofactor matrix is returned as is (it maps the remaining normals correctly, collapsed ones to zero).
NormalMatrix normalMatrix(const glm::mat4& model, float tol = 1e-5f);

} // namespace rtr
