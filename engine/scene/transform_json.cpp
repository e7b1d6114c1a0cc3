// Transforms in scene files (note §4.1-4.3). Matrices are built with GLM's column-vector convention
// (p' = M p), so a product applies its rightmost factor first.
#include "scene/scene_json_parts.h"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

namespace rtr::scene::detail {

using json::ObjectReader;
using json::Value;

bool readRotation(const Value& v, glm::mat4& out) {
  auto o = ObjectReader::open(v, {"euler_deg", "axis", "angle_deg", "quaternion"});
  if (!o) return false;
  const int forms =
      int(o->has("euler_deg")) + int(o->has("axis") || o->has("angle_deg")) + int(o->has("quaternion"));
  if (forms != 1)
    return o->fail("give exactly one of \"euler_deg\", \"axis\" + \"angle_deg\", or \"quaternion\"");
  if (auto e = o->get("euler_deg")) {
    float deg[3];
    if (!e->readFloats(deg, 3)) return false;
    const glm::mat4 I(1.0f);
    // About X first, then Y, then Z, all about the fixed (parent) axes.
    out = glm::rotate(I, glm::radians(deg[2]), {0, 0, 1}) * glm::rotate(I, glm::radians(deg[1]), {0, 1, 0}) *
          glm::rotate(I, glm::radians(deg[0]), {1, 0, 0});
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

bool readTransform(const Value& v, glm::mat4& out, bool allowScale) {
  auto o = allowScale ? ObjectReader::open(v, {"translate", "rotate", "scale"})
                      : ObjectReader::open(v, {"translate", "rotate"});
  if (!o) return false;
  float t[3] = {0, 0, 0}, s[3] = {1, 1, 1};
  glm::mat4 r(1.0f);
  if (!o->optFloats("translate", t, 3)) return false;
  if (auto rv = o->get("rotate"); rv && !readRotation(*rv, r)) return false;
  // Reflections (negative scale) flip the triangle winding, which the renderers do not compensate yet.
  if (!o->optFloatsOrScalar("scale", s, 3, json::positive())) return false;
  out = glm::translate(glm::mat4(1.0f), {t[0], t[1], t[2]}) * r *
        glm::scale(glm::mat4(1.0f), {s[0], s[1], s[2]});
  return true;
}

} // namespace rtr::scene::detail
