// Property tests of the basic transforms (note §4.1, §4.2.4) over kCases random inputs (fixed seed).
// Tolerances are absolute on entries of magnitude <= 1 unless stated: 2e-6 for single products,
// 1e-5 where a few products chain, scaled by the input magnitude where translations or scales enter.
#include "core/transform.h"
#include "math_test_support.h"

#include <glm/gtc/matrix_access.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/matrix.hpp>
#include <gtest/gtest.h>

using namespace mathtest;

namespace {

glm::mat3 upper(const glm::mat4& m) {
  return glm::mat3(m);
}

float trace3(const glm::mat4& m) {
  return m[0][0] + m[1][1] + m[2][2];
}

// Every property a rotation by phi must have: orthogonal, det 1, inverse = transpose, trace 1 + 2cos phi,
// translation-free.
void expectRotation(const glm::mat4& r, float phi, const char* what) {
  const glm::mat3 a = upper(r);
  EXPECT_LT(maxAbsDiff(glm::transpose(a) * a, glm::mat3(1.0f)), 2e-6f) << what << " orthogonal, phi " << phi;
  EXPECT_NEAR(glm::determinant(a), 1.0f, 2e-6f) << what << " det, phi " << phi;
  EXPECT_LT(maxAbsDiff(glm::inverse(r), glm::transpose(r)), 1e-5f) << what << " inverse, phi " << phi;
  EXPECT_NEAR(trace3(r), 1.0f + 2.0f * std::cos(phi), 1e-5f) << what << " trace, phi " << phi;
  EXPECT_EQ(r[3], glm::vec4(0, 0, 0, 1)) << what;
  EXPECT_EQ(glm::row(r, 3), glm::vec4(0, 0, 0, 1)) << what;
}

} // namespace

TEST(Transform, TranslationMovesPointsNotVectorsAndInvertsByNegation) {
  std::mt19937 rng(kSeed);
  for (int i = 0; i < kCases; ++i) {
    const glm::vec3 t = vector(rng, 100.0f), p = vector(rng, 100.0f);
    EXPECT_LT(maxAbsDiff(glm::vec3(rtr::translation(t) * glm::vec4(p, 1)), p + t), 1e-5f * 200);
    EXPECT_EQ(glm::vec3(rtr::translation(t) * glm::vec4(p, 0)), p); // a vector has w = 0
    EXPECT_LT(maxAbsDiff(rtr::translation(t) * rtr::translation(-t), glm::mat4(1.0f)), 1e-5f);
    EXPECT_EQ(rtr::translation(t), glm::translate(glm::mat4(1.0f), t));
  }
}

TEST(Transform, CoordinateRotationsAreRotationsAndMatchGlm) {
  std::mt19937 rng(kSeed);
  for (int i = 0; i < kCases; ++i) {
    const float phi = uniform(rng, -2 * kPi, 2 * kPi);
    expectRotation(rtr::rotationX(phi), phi, "Rx");
    expectRotation(rtr::rotationY(phi), phi, "Ry");
    expectRotation(rtr::rotationZ(phi), phi, "Rz");
    EXPECT_LT(maxAbsDiff(rtr::rotationX(phi), glm::rotate(glm::mat4(1), phi, glm::vec3(1, 0, 0))), 2e-6f);
    EXPECT_LT(maxAbsDiff(rtr::rotationY(phi), glm::rotate(glm::mat4(1), phi, glm::vec3(0, 1, 0))), 2e-6f);
    EXPECT_LT(maxAbsDiff(rtr::rotationZ(phi), glm::rotate(glm::mat4(1), phi, glm::vec3(0, 0, 1))), 2e-6f);
    // R_i(-phi) = R_i(phi)ᵀ (§4.1.2).
    EXPECT_LT(maxAbsDiff(rtr::rotationY(-phi), glm::transpose(rtr::rotationY(phi))), 2e-6f);
  }
  // Counter-clockwise, right-handed: a quarter turn about z takes x to y, about x takes y to z, about y z to
  // x.
  const float q = kPi / 2;
  EXPECT_LT(maxAbsDiff(glm::vec3(rtr::rotationZ(q) * glm::vec4(1, 0, 0, 0)), glm::vec3(0, 1, 0)), 1e-6f);
  EXPECT_LT(maxAbsDiff(glm::vec3(rtr::rotationX(q) * glm::vec4(0, 1, 0, 0)), glm::vec3(0, 0, 1)), 1e-6f);
  EXPECT_LT(maxAbsDiff(glm::vec3(rtr::rotationY(q) * glm::vec4(0, 0, 1, 0)), glm::vec3(1, 0, 0)), 1e-6f);
}

TEST(Transform, AxisBasisIsOrthonormalRightHandedForEveryAxis) {
  std::mt19937 rng(kSeed);
  for (int i = 0; i < 3 * kCases; ++i) {
    glm::vec3 axis = unitVector(rng) * uniform(rng, 0.01f, 100.0f);
    // A third of the axes lie in or near a coordinate plane, where the case choice matters.
    if (i % 3 == 1) axis[i % 9 / 3] = 0.0f;
    if (i % 3 == 2) axis[(i / 3) % 3] *= 1e-4f;
    const rtr::AxisBasis b = rtr::axisBasis(axis);
    EXPECT_LT(maxAbsDiff(b.r, glm::normalize(axis)), 1e-6f);
    EXPECT_NEAR(glm::length(b.s), 1.0f, 1e-6f);
    EXPECT_NEAR(glm::length(b.t), 1.0f, 1e-6f);
    EXPECT_NEAR(glm::dot(b.r, b.s), 0.0f, 1e-6f) << "axis " << axis.x << " " << axis.y << " " << axis.z;
    EXPECT_NEAR(glm::dot(b.r, b.t), 0.0f, 1e-6f);
    EXPECT_NEAR(glm::dot(b.s, b.t), 0.0f, 1e-6f);
    EXPECT_NEAR(glm::dot(glm::cross(b.r, b.s), b.t), 1.0f, 1e-6f);
  }
  // The erratum: with |r_z| smallest, the printed third case (-r_y, 0, r_x) is not perpendicular to r;
  // the corrected (-r_y, r_x, 0) is, and is what axisBasis returns (normalised).
  const glm::vec3 r(0.6f, 0.8f, 0.0f);
  EXPECT_GT(std::abs(glm::dot(glm::vec3(-r.y, 0, r.x), r)), 0.4f);
  EXPECT_LT(maxAbsDiff(rtr::axisBasis(r).s, glm::vec3(-0.8f, 0.6f, 0.0f)), 1e-6f);
}

TEST(Transform, BothArbitraryAxisMethodsAgreeAndAreRotations) {
  std::mt19937 rng(kSeed);
  for (int i = 0; i < kCases; ++i) {
    glm::vec3 axis = unitVector(rng) * uniform(rng, 0.1f, 10.0f);
    if (i % 4 == 0) axis[i % 3] = 0.0f;
    const float phi = uniform(rng, -2 * kPi, 2 * kPi);
    const glm::mat4 basis = rtr::rotationAxisBasis(axis, phi), closed = rtr::rotationAxisClosed(axis, phi);
    EXPECT_LT(maxAbsDiff(basis, closed), 1e-5f) << "phi " << phi;
    EXPECT_LT(maxAbsDiff(closed, glm::rotate(glm::mat4(1.0f), phi, axis)), 2e-6f);
    expectRotation(basis, phi, "change of basis");
    expectRotation(closed, phi, "closed form");
    // The axis itself stays put; a perpendicular vector turns by phi.
    const glm::vec3 r = glm::normalize(axis);
    EXPECT_LT(maxAbsDiff(glm::vec3(basis * glm::vec4(r, 0)), r), 2e-6f);
    const glm::vec3 s = rtr::axisBasis(axis).s, turned(closed * glm::vec4(s, 0));
    EXPECT_NEAR(glm::dot(s, turned), std::cos(phi), 2e-6f);
    EXPECT_NEAR(glm::dot(glm::cross(s, turned), r), std::sin(phi), 2e-6f); // counter-clockwise about r
  }
}

TEST(Transform, ScalingFormsAndTheirInverses) {
  std::mt19937 rng(kSeed);
  for (int i = 0; i < kCases; ++i) {
    const glm::vec3 s(uniform(rng, 0.1f, 10), uniform(rng, 0.1f, 10), uniform(rng, 0.1f, 10));
    const glm::vec3 p = vector(rng, 10.0f);
    EXPECT_LT(maxAbsDiff(glm::vec3(rtr::scaling(s) * glm::vec4(p, 1)), s * p), 1e-5f * 100);
    EXPECT_LT(maxAbsDiff(rtr::scaling(s) * rtr::scaling(1.0f / s), glm::mat4(1.0f)), 1e-6f);
    EXPECT_EQ(rtr::scaling(s), glm::scale(glm::mat4(1.0f), s));
    // The two uniform forms agree on points after the homogeneous divide, not on vectors.
    const float k = s.x;
    const glm::vec4 a = rtr::scalingUniform(k) * glm::vec4(p, 1),
                    b = rtr::scalingUniformW(k) * glm::vec4(p, 1);
    EXPECT_LT(maxAbsDiff(glm::vec3(a) / a.w, glm::vec3(b) / b.w), 1e-5f * 100);
    EXPECT_EQ(glm::vec3(rtr::scalingUniformW(k) * glm::vec4(p, 0)), p);
    // Scaling along a rotated frame: each frame axis f_i is scaled by s_i, the volume by s_x s_y s_z.
    const glm::mat3 f = upper(rtr::rotationAxisClosed(unitVector(rng), uniform(rng, -kPi, kPi)));
    const glm::vec3 fx = glm::row(f, 0), fy = glm::row(f, 1), fz = glm::row(f, 2);
    const glm::mat4 m = rtr::scalingAlong(fx, fy, fz, s);
    EXPECT_LT(maxAbsDiff(glm::vec3(m * glm::vec4(fx, 0)), s.x * fx), 1e-5f * 10);
    EXPECT_LT(maxAbsDiff(glm::vec3(m * glm::vec4(fz, 0)), s.z * fz), 1e-5f * 10);
    EXPECT_NEAR(glm::determinant(m), s.x * s.y * s.z, 1e-5f * s.x * s.y * s.z);
  }
}

TEST(Transform, ReflectionIsANegativeDeterminantAndFlipsWinding) {
  std::mt19937 rng(kSeed);
  int reflections = 0;
  for (int i = 0; i < kCases; ++i) {
    glm::vec3 s(uniform(rng, 0.1f, 10), uniform(rng, 0.1f, 10), uniform(rng, 0.1f, 10));
    int negatives = 0;
    for (int k = 0; k < 3; ++k)
      if ((i >> k) & 1) s[k] = -s[k], ++negatives;
    const glm::mat4 m = rtr::concat(
        rtr::translation(vector(rng, 10)), rtr::rotationAxisClosed(unitVector(rng), uniform(rng, -kPi, kPi)),
        rtr::shear(rtr::Axis::X, rtr::Axis::Y, uniform(rng, -1, 1)), rtr::scaling(s));
    const bool odd = negatives % 2 == 1;
    EXPECT_EQ(rtr::isReflection(m), odd) << negatives << " negative scale factors";
    reflections += odd;
    // A counter-clockwise triangle (seen from its normal n) stays counter-clockwise about the transformed
    // normal exactly when the transform is not a mirror.
    const glm::vec3 a = vector(rng, 5), b = vector(rng, 5), c = vector(rng, 5);
    const glm::vec3 n = glm::cross(b - a, c - a);
    if (glm::length(n) < 1e-2f) continue;
    const glm::vec3 ma(m * glm::vec4(a, 1)), mb(m * glm::vec4(b, 1)), mc(m * glm::vec4(c, 1));
    const glm::vec3 mn = glm::transpose(glm::inverse(upper(m))) * n; // the outward normal, transformed
    EXPECT_EQ(glm::dot(glm::cross(mb - ma, mc - ma), mn) < 0.0f, rtr::flipsWinding(m));
  }
  EXPECT_EQ(reflections, kCases / 2);
  // Two negative factors are a half turn, not a mirror (§4.1.3).
  EXPECT_LT(maxAbsDiff(rtr::scaling(glm::vec3(-1, -1, 1)), rtr::rotationZ(kPi)), 1e-6f);
}

TEST(Transform, ShearsPreserveVolumeAndInvertByNegation) {
  std::mt19937 rng(kSeed);
  const rtr::Axis axes[] = {rtr::Axis::X, rtr::Axis::Y, rtr::Axis::Z};
  for (int n = 0; n < kCases; ++n) {
    const rtr::Axis i = axes[n % 3], j = axes[(n % 3 + 1 + (n / 3) % 2) % 3]; // all six pairs i != j
    const float s = uniform(rng, -5, 5), t = uniform(rng, -5, 5);
    const glm::mat4 h = rtr::shear(i, j, s);
    EXPECT_NEAR(glm::determinant(h), 1.0f, 1e-6f);
    EXPECT_LT(maxAbsDiff(h * rtr::shear(i, j, -s), glm::mat4(1.0f)), 1e-6f);
    const glm::vec3 p = vector(rng, 10);
    glm::vec3 want = p;
    want[int(i)] += s * p[int(j)]; // coordinate i changes by s times coordinate j
    EXPECT_LT(maxAbsDiff(glm::vec3(h * glm::vec4(p, 1)), want), 1e-5f * 50);
    EXPECT_LT(maxAbsDiff(rtr::shearXY(s, t), rtr::shear(rtr::Axis::X, rtr::Axis::Z, s) *
                                                 rtr::shear(rtr::Axis::Y, rtr::Axis::Z, t)),
              1e-6f);
  }
}

TEST(Transform, ConcatenationAppliesRightToLeft) {
  std::mt19937 rng(kSeed);
  for (int i = 0; i < kCases; ++i) {
    const glm::vec3 t = vector(rng, 10),
                    s(uniform(rng, 0.1f, 3), uniform(rng, 0.1f, 3), uniform(rng, 0.1f, 3));
    const glm::quat q = unitQuat(rng);
    const glm::vec3 p = vector(rng, 10);
    const glm::mat4 m = rtr::trs(t, q, s);
    EXPECT_LT(maxAbsDiff(glm::vec3(m * glm::vec4(p, 1)), t + q * (s * p)), 1e-4f);
    EXPECT_LT(maxAbsDiff(m, rtr::concat(rtr::translation(t), glm::mat4_cast(q), rtr::scaling(s))), 1e-6f);
    // Associative (§4.1.5): (T R) S = T (R S).
    EXPECT_LT(maxAbsDiff((rtr::translation(t) * glm::mat4_cast(q)) * rtr::scaling(s),
                         rtr::translation(t) * (glm::mat4_cast(q) * rtr::scaling(s))),
              1e-5f);
  }
}

TEST(Transform, RigidInverseEqualsTheGeneralInverse) {
  std::mt19937 rng(kSeed);
  for (int i = 0; i < kCases; ++i) {
    const glm::mat4 x = rtr::translation(vector(rng, 100)) * glm::mat4_cast(unitQuat(rng));
    ASSERT_TRUE(rtr::isRigid(x));
    const glm::mat4 fast = rtr::rigidInverse(x);
    // Translations up to ~170 in length: 1e-5 relative.
    EXPECT_LT(maxAbsDiff(fast, glm::inverse(x)), 2e-3f);
    EXPECT_LT(maxAbsDiff(fast * x, glm::mat4(1.0f)), 2e-5f);
    EXPECT_LT(maxAbsDiff(x * fast, glm::mat4(1.0f)), 1e-4f);
  }
  // Not rigid: scaled by 1 %, sheared, mirrored, projective.
  const glm::mat4 r = rtr::rotationX(0.3f);
  EXPECT_FALSE(rtr::isRigid(r * rtr::scalingUniform(1.01f)));
  EXPECT_FALSE(rtr::isRigid(r * rtr::shear(rtr::Axis::X, rtr::Axis::Y, 0.01f)));
  EXPECT_FALSE(rtr::isRigid(r * rtr::scaling(glm::vec3(1, 1, -1))));
  EXPECT_FALSE(rtr::isRigid(rtr::scalingUniformW(2.0f)));
}

TEST(Transform, AdjointTransposeIsDeterminantTimesInverseTranspose) {
  std::mt19937 rng(kSeed);
  for (int i = 0; i < kCases; ++i) {
    glm::mat3 a;
    for (int c = 0; c < 3; ++c) a[c] = vector(rng, 2.0f);
    const float det = glm::determinant(a);
    if (std::abs(det) < 0.05f) continue; // the comparison divides by det
    const glm::mat3 want = det * glm::transpose(glm::inverse(a));
    EXPECT_LT(maxAbsDiff(rtr::adjointTranspose(a), want), 1e-4f);
  }
  // Singular: still defined (a collapsed axis), no inverse needed.
  const glm::mat3 flat = glm::mat3(rtr::scaling(glm::vec3(2, 3, 0)));
  EXPECT_EQ(rtr::adjointTranspose(flat), glm::mat3(glm::vec3(0), glm::vec3(0), glm::vec3(0, 0, 6)));
}

TEST(Transform, NormalMatrixKeepsNormalsPerpendicularUnderScaleAndShear) {
  std::mt19937 rng(kSeed);
  int naiveWrong = 0;
  for (int i = 0; i < kCases; ++i) {
    glm::vec3 s(uniform(rng, 0.2f, 5), uniform(rng, 0.2f, 5), uniform(rng, 0.2f, 5));
    if (i % 4 == 3) s.y = -s.y; // mirrors too
    const glm::mat4 m = rtr::concat(rtr::translation(vector(rng, 10)),
                                    rtr::rotationAxisClosed(unitVector(rng), uniform(rng, -kPi, kPi)),
                                    rtr::shearXY(uniform(rng, -1, 1), uniform(rng, -1, 1)), rtr::scaling(s));
    const rtr::NormalMatrix nm = rtr::normalMatrix(m);
    EXPECT_EQ(nm.kind, rtr::NormalCase::General);
    // A surface point's tangent plane: n ⟂ t1, t2.
    const glm::vec3 n = unitVector(rng);
    const glm::vec3 t1 = glm::normalize(glm::cross(n, unitVector(rng))), t2 = glm::cross(n, t1);
    const glm::vec3 mt1 = glm::normalize(upper(m) * t1), mt2 = glm::normalize(upper(m) * t2);
    const glm::vec3 mn = glm::normalize(nm.matrix * n);
    EXPECT_NEAR(glm::dot(mn, mt1), 0.0f, 1e-5f);
    EXPECT_NEAR(glm::dot(mn, mt2), 0.0f, 1e-5f);
    // Outward stays outward, mirrors included: the same direction as M⁻ᵀ n.
    const glm::vec3 want = glm::normalize(glm::transpose(glm::inverse(upper(m))) * n);
    EXPECT_LT(maxAbsDiff(mn, want), 1e-4f);
    // The plain matrix gets normals wrong under non-uniform scale and shear.
    naiveWrong += std::abs(glm::dot(glm::normalize(upper(m) * n), mt1)) > 1e-3f;
  }
  EXPECT_GT(naiveWrong, kCases * 9 / 10) << "M·n is expected to leave the normal off perpendicular";
}

TEST(Transform, NormalMatrixRecognisesTheCheapCases) {
  std::mt19937 rng(kSeed);
  for (int i = 0; i < kCases; ++i) {
    const glm::mat4 rigid = rtr::translation(vector(rng, 10)) * glm::mat4_cast(unitQuat(rng));
    const rtr::NormalMatrix a = rtr::normalMatrix(rigid);
    EXPECT_EQ(a.kind, rtr::NormalCase::Orthonormal);
    EXPECT_FALSE(a.needsNormalize());
    EXPECT_EQ(a.matrix, upper(rigid)); // the matrix itself
    const float k = uniform(rng, 0.1f, 10.0f) * (i % 2 ? -1.0f : 1.0f);
    const glm::mat4 uniformScaled = rigid * rtr::scalingUniform(k);
    const rtr::NormalMatrix b = rtr::normalMatrix(uniformScaled);
    EXPECT_EQ(b.kind, rtr::NormalCase::UniformScale) << "k " << k;
    EXPECT_TRUE(b.needsNormalize());
    EXPECT_EQ(b.matrix, upper(uniformScaled));
    // "Up to scale" means a positive multiple of M⁻ᵀ (so normals keep their side), also for k < 0.
    const glm::vec3 n = unitVector(rng);
    const glm::vec3 got = glm::normalize(b.matrix * n);
    EXPECT_LT(maxAbsDiff(got, glm::normalize(glm::transpose(glm::inverse(upper(uniformScaled))) * n)), 1e-5f);
    const glm::mat4 mirrored = rigid * rtr::scaling(glm::vec3(1, -1, 1));
    EXPECT_EQ(rtr::normalMatrix(mirrored).kind, rtr::NormalCase::Orthonormal);
    const glm::mat4 stretched = rigid * rtr::scaling(glm::vec3(1, 1.01f, 1));
    EXPECT_EQ(rtr::normalMatrix(stretched).kind, rtr::NormalCase::General);
  }
}

// A singular model matrix (a zero scale: a glTF node animated to scale 0, a shape flattened into a decal)
// has no inverse, and the inverse transpose is inf/NaN; the normal matrix the renderer uses (the adjoint's
// transpose) stays finite and maps a normal n = t1 × t2 to (M t1) × (M t2), the flattened surface's normal
// oriented by its transformed winding. Normals the matrix collapses (perpendicular to the zero axis)
// become zero; a fully zero matrix gives the zero matrix.
TEST(Transform, NormalMatrixOfASingularModelIsFiniteAndFollowsTheFlattenedSurface) {
  std::mt19937 rng(kSeed);
  auto finite = [](const glm::mat3& m) {
    for (int c = 0; c < 3; ++c)
      for (int r = 0; r < 3; ++r)
        if (!std::isfinite(m[c][r])) return false;
    return true;
  };
  int inverseNotFinite = 0;
  for (int i = 0; i < kCases; ++i) {
    glm::vec3 s(uniform(rng, 0.2f, 5), uniform(rng, 0.2f, 5), uniform(rng, 0.2f, 5));
    if (i % 4 == 3) s.x = -s.x; // mirrored too
    s[i % 3] = 0.0f;            // the collapsed axis
    const glm::mat4 m = rtr::concat(
        rtr::translation(vector(rng, 10)), rtr::rotationAxisClosed(unitVector(rng), uniform(rng, -kPi, kPi)),
        i % 2 ? rtr::shearXY(uniform(rng, -1, 1), uniform(rng, -1, 1)) : glm::mat4(1.0f), rtr::scaling(s));
    const rtr::NormalMatrix nm = rtr::normalMatrix(m);
    ASSERT_TRUE(finite(nm.matrix)) << "case " << i;
    EXPECT_EQ(nm.kind, rtr::NormalCase::General);
    inverseNotFinite += !finite(glm::transpose(glm::inverse(upper(m))));
    const glm::vec3 n = unitVector(rng);
    const glm::vec3 t1 = glm::normalize(glm::cross(n, unitVector(rng))), t2 = glm::cross(n, t1);
    const glm::vec3 mt1 = upper(m) * t1, mt2 = upper(m) * t2;
    // A zero column makes det exactly 0, so no sign flip (and flipsWinding flips no winding).
    EXPECT_EQ(glm::determinant(upper(m)), 0.0f) << "case " << i;
    EXPECT_LT(maxAbsDiff(nm.matrix * n, glm::cross(mt1, mt2)),
              2e-5f * (1.0f + glm::length(mt1) * glm::length(mt2)))
        << "case " << i;
    // A model-space normal perpendicular to the collapsed axis (the flattened rim's) becomes exactly zero.
    glm::vec3 rim(0.0f);
    rim[(i % 3 + 1) % 3] = 1.0f;
    EXPECT_EQ(nm.matrix * rim, glm::vec3(0.0f)) << "case " << i;
  }
  EXPECT_GT(inverseNotFinite, 0) << "glm::inverse of a singular matrix is expected to be inf/NaN";
  const rtr::NormalMatrix zero = rtr::normalMatrix(rtr::scaling(glm::vec3(0.0f)));
  EXPECT_EQ(zero.matrix, glm::mat3(0.0f));
}
