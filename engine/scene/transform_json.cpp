// Transforms in scene files (note §4.1-4.3). Matrices are built with GLM's column-vector convention
// (p' = M p), so a product applies its rightmost factor first.
#include "core/euler.h"
#include "core/quaternion.h"
#include "scene/scene_json_parts.h"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

namespace rtr::scene::detail {

using json::ObjectReader;
using json::Value;

glm::mat4 hprMatrix(float hDeg, float pDeg, float rDeg) {
  // The note's E(h,p,r) = Rz(r)·Rx(p)·Ry(h) (§4.2.1, with the DESIGN.md erratum): head about Y first,
  // then pitch about X, then roll about Z, all about the fixed parent axes.
  return eulerToMatrix({glm::radians(hDeg), glm::radians(pDeg), glm::radians(rDeg)});
}

glm::quat hprQuat(float hDeg, float pDeg, float rDeg) {
  // The same product of unit quaternions (q_z(r) q_x(p) q_y(h)), so keys need no matrix round trip.
  return glm::angleAxis(glm::radians(rDeg), glm::vec3(0, 0, 1)) *
         glm::angleAxis(glm::radians(pDeg), glm::vec3(1, 0, 0)) *
         glm::angleAxis(glm::radians(hDeg), glm::vec3(0, 1, 0));
}

bool readRotation(const Value& v, glm::mat4& out) {
  if (v.isArray()) { // rotations applied in the listed order: R = R_n ... R_2 R_1
    if (v.size() == 0) return v.fail("must list at least one rotation");
    out = glm::mat4(1.0f);
    for (size_t i = 0; i < v.size(); ++i) {
      glm::mat4 r;
      if (!v.at(i).isObject()) return v.at(i).expected("a rotation object"); // no nesting: bounded recursion
      if (!readRotation(v.at(i), r)) return false;
      out = r * out;
    }
    return true;
  }
  if (!v.isObject()) return v.expected("a rotation object or an array of them");
  auto o = ObjectReader::open(v, {"euler_deg", "hpr_deg", "axis", "angle_deg", "quaternion"});
  if (!o) return false;
  const int forms = int(o->has("euler_deg")) + int(o->has("hpr_deg")) +
                    int(o->has("axis") || o->has("angle_deg")) + int(o->has("quaternion"));
  if (forms != 1)
    return o->fail(
        "give exactly one of \"euler_deg\", \"hpr_deg\", \"axis\" + \"angle_deg\", or \"quaternion\"");
  if (auto e = o->get("euler_deg")) {
    float deg[3];
    if (!e->readFloats(deg, 3)) return false;
    const glm::mat4 I(1.0f);
    // About X first, then Y, then Z, all about the fixed (parent) axes.
    out = glm::rotate(I, glm::radians(deg[2]), {0, 0, 1}) * glm::rotate(I, glm::radians(deg[1]), {0, 1, 0}) *
          glm::rotate(I, glm::radians(deg[0]), {1, 0, 0});
    return true;
  }
  if (auto e = o->get("hpr_deg")) {
    float deg[3];
    if (!e->readFloats(deg, 3)) return false;
    out = hprMatrix(deg[0], deg[1], deg[2]);
    return true;
  }
  if (auto q = o->get("quaternion")) {
    float c[4];
    if (!q->readFloats(c, 4)) return false;
    const float len = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2] + c[3] * c[3]);
    if (!(len > 1e-6f)) return q->fail("quaternion must not be zero");
    out = glm::mat4_cast(
        glm::quat(c[3] / len, c[0] / len, c[1] / len, c[2] / len)); // glm::quat is (w, x, y, z)
    return true;
  }
  auto axisV = o->require("axis");
  auto angleV = o->require("angle_deg");
  if (!axisV || !angleV) return false;
  float a[3], angle = 0.0f;
  if (!axisV->readFloats(a, 3) || !angleV->read(angle)) return false;
  glm::vec3 axis(a[0], a[1], a[2]);
  if (!(glm::length(axis) > 1e-6f)) return axisV->fail("axis must not be zero");
  out = glm::rotate(glm::mat4(1.0f), glm::radians(angle), glm::normalize(axis));
  return true;
}

bool readRotation(const Value& v, glm::quat& out) {
  glm::mat4 m;
  if (!readRotation(v, m)) return false;
  out = quatFromMatrix(glm::mat3(m)); // the largest-diagonal extraction: robust near 180°
  return true;
}

namespace {

// {"matrix": [16 numbers]}: column-major as glTF. Only affine matrices with a positive determinant: a
// negative one is a reflection (the triangle winding flips, which the renderers do not compensate), zero
// flattens the mesh and has no normal matrix.
bool readMatrix(const Value& v, glm::mat4& out) {
  float a[16];
  if (!v.readFloats(a, 16)) return false;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) out[c][r] = a[c * 4 + r];
  if (a[3] != 0.0f || a[7] != 0.0f || a[11] != 0.0f || a[15] != 1.0f)
    return v.fail("the bottom row (elements 3, 7, 11, 15) must be 0, 0, 0, 1: an affine transform");
  const float det = glm::determinant(glm::mat3(out));
  if (!(det > 1e-12f))
    return v.fail(det < 0.0f ? "the determinant must be > 0 (reflections are not supported)"
                             : "the matrix is singular (determinant 0)");
  return true;
}

} // namespace

glm::mat4 NodeTransform::toMatrix() const {
  if (matrix) return *matrix;
  return glm::translate(glm::mat4(1.0f), translation) * rotationMatrix * glm::scale(glm::mat4(1.0f), scale);
}

bool readTransform(const Value& v, NodeTransform& out, bool allowScale) {
  auto o = allowScale ? ObjectReader::open(v, {"translate", "rotate", "scale", "matrix"})
                      : ObjectReader::open(v, {"translate", "rotate"});
  if (!o) return false;
  if (auto m = o->get("matrix")) {
    if (o->has("translate") || o->has("rotate") || o->has("scale"))
      return o->fail("give either \"matrix\" or \"translate\"/\"rotate\"/\"scale\", not both");
    glm::mat4 matrix(1.0f);
    if (!readMatrix(*m, matrix)) return false;
    out.matrix = matrix;
    return true;
  }
  float t[3] = {0, 0, 0}, s[3] = {1, 1, 1};
  glm::mat4 r(1.0f);
  if (!o->optFloats("translate", t, 3)) return false;
  if (auto rv = o->get("rotate"); rv && !readRotation(*rv, r)) return false;
  // Reflections (negative scale) flip the triangle winding, which the renderers do not compensate yet.
  if (!o->optFloatsOrScalar("scale", s, 3, json::positive())) return false;
  out.translation = {t[0], t[1], t[2]};
  out.rotationMatrix = r;
  out.rotation = quatFromMatrix(glm::mat3(r));
  out.scale = {s[0], s[1], s[2]};
  return true;
}

bool readTransform(const Value& v, glm::mat4& out, bool allowScale) {
  NodeTransform parts;
  if (!readTransform(v, parts, allowScale)) return false;
  out = parts.toMatrix();
  return true;
}

} // namespace rtr::scene::detail
