// Cameras (note §2.3.3, §4.6) and directional lights (§5.2) of a scene file.
#include "scene/scene_json_parts.h"

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

namespace rtr::scene::detail {

using json::ObjectReader;
using json::Value;

namespace {

glm::vec3 vec3(const float* f) {
  return {f[0], f[1], f[2]};
}

// {"eye", "target", "up"} -> camera-to-world: the camera looks down its -Z toward the target, +Y as close to
// `up` as possible (right-handed).
bool readLookAt(const Value& v, glm::mat4& cameraToWorld) {
  auto o = ObjectReader::open(v, {"eye", "target", "up"});
  if (!o) return false;
  auto eyeV = o->require("eye");
  auto targetV = o->require("target");
  if (!eyeV || !targetV) return false;
  float e[3], t[3], u[3] = {0, 1, 0};
  if (!eyeV->readFloats(e, 3) || !targetV->readFloats(t, 3) || !o->optFloats("up", u, 3)) return false;
  const glm::vec3 eye = vec3(e), forwardRaw = vec3(t) - eye, up = vec3(u);
  if (!(glm::length(forwardRaw) > 1e-6f)) return o->fail("eye and target must differ");
  const glm::vec3 forward = glm::normalize(forwardRaw);
  if (!(glm::length(up) > 1e-6f)) return o->fail("up must not be zero");
  const glm::vec3 sideRaw = glm::cross(forward, up);
  if (!(glm::length(sideRaw) > 1e-4f * glm::length(up)))
    return o->fail("up must not be parallel to target - eye");
  const glm::vec3 right = glm::normalize(sideRaw), trueUp = glm::cross(right, forward);
  cameraToWorld =
      glm::mat4(glm::vec4(right, 0), glm::vec4(trueUp, 0), glm::vec4(-forward, 0), glm::vec4(eye, 1));
  return true;
}

bool readPlacement(const ObjectReader& o, Camera& cam) {
  if (o.has("look_at") && o.has("transform"))
    return o.fail("give either \"look_at\" or \"transform\", not both");
  if (auto l = o.get("look_at")) return readLookAt(*l, cam.cameraToWorld);
  if (auto t = o.get("transform")) return readTransform(*t, cam.cameraToWorld, /*allowScale=*/false);
  return true;
}

bool readPerspective(const Value& v, Camera& cam) {
  auto o =
      ObjectReader::open(v, {"type", "name", "yfov_deg", "aspect", "near", "far", "look_at", "transform"});
  if (!o) return false;
  float yfovDeg = glm::degrees(cam.yfov), aspect = 1.0f;
  if (!o->opt("name", cam.name) || !o->opt("yfov_deg", yfovDeg, json::open(0.0, 180.0)) ||
      !o->opt("near", cam.znear, json::positive()) || !o->opt("far", cam.zfar, json::positive()))
    return false;
  if (o->has("aspect")) {
    if (!o->opt("aspect", aspect, json::positive())) return false;
    cam.aspect = aspect;
  }
  if (!(cam.zfar > cam.znear))
    return o->get("far") ? o->get("far")->fail("must be > near") : o->fail("far must be > near");
  cam.projection = ProjectionType::Perspective;
  cam.yfov = glm::radians(yfovDeg);
  return readPlacement(*o, cam);
}

bool readOrthographic(const Value& v, Camera& cam) {
  auto o = ObjectReader::open(v, {"type", "name", "left", "right", "bottom", "top", "xmag", "ymag", "near",
                                  "far", "look_at", "transform"});
  if (!o) return false;
  cam.projection = ProjectionType::Orthographic;
  if (!o->opt("name", cam.name) || !o->opt("near", cam.znear, json::nonNegative()) ||
      !o->opt("far", cam.zfar))
    return false;
  if (!(cam.zfar > cam.znear))
    return o->get("far") ? o->get("far")->fail("must be > near") : o->fail("far must be > near");
  const bool box = o->has("left") || o->has("right") || o->has("bottom") || o->has("top");
  const bool mag = o->has("xmag") || o->has("ymag");
  if (box && mag)
    return o->fail("give either \"left\"/\"right\"/\"bottom\"/\"top\" or \"xmag\"/\"ymag\", not both");
  if (box) {
    for (const char* key : {"left", "right", "bottom", "top"})
      if (!o->require(key)) return false;
    if (!o->opt("left", cam.left) || !o->opt("right", cam.right) || !o->opt("bottom", cam.bottom) ||
        !o->opt("top", cam.top))
      return false;
    if (!(cam.right > cam.left)) return o->get("right")->fail("must be > left");
    if (!(cam.top > cam.bottom)) return o->get("top")->fail("must be > bottom");
  } else if (mag) {
    float xmag = 1.0f, ymag = 1.0f;
    if (!o->require("xmag") || !o->require("ymag")) return false;
    if (!o->opt("xmag", xmag, json::positive()) || !o->opt("ymag", ymag, json::positive())) return false;
    cam.left = -xmag, cam.right = xmag, cam.bottom = -ymag, cam.top = ymag;
  }
  return readPlacement(*o, cam);
}

bool readCamera(const Value& v, Camera& cam) {
  if (!v.isObject()) return v.expected("an object");
  size_t type = 0;
  static const char* const kTypes[] = {"perspective", "orthographic"};
  if (auto it = v.json().find("type"); it != v.json().end())
    if (!Value(v.doc(), *it, json::memberPath(v.path(), "type")).readName(kTypes, 2, type)) return false;
  return type == 0 ? readPerspective(v, cam) : readOrthographic(v, cam);
}

} // namespace

bool readCameras(const ObjectReader& root, Scene& scene) {
  if (root.has("camera") && root.has("cameras"))
    return root.fail("give either \"camera\" or \"cameras\", not both");
  if (auto c = root.get("camera")) {
    Camera cam;
    cam.name = "camera0";
    if (!readCamera(*c, cam)) return false;
    scene.cameras.push_back(cam);
    return true;
  }
  auto list = root.get("cameras");
  if (!list) return true;
  if (!list->isArray()) return list->expected("an array of cameras");
  for (size_t i = 0; i < list->size(); ++i) {
    Camera cam;
    cam.name = "camera" + std::to_string(i);
    if (!readCamera(list->at(i), cam)) return false;
    scene.cameras.push_back(cam);
  }
  return true;
}

bool readLights(const Value& v, Scene& scene) {
  if (!v.isArray()) return v.expected("an array of lights");
  for (size_t i = 0; i < v.size(); ++i) {
    auto o = ObjectReader::open(v.at(i), {"type", "name", "direction", "irradiance"});
    if (!o) return false;
    DirectionalLight light;
    light.name = "light" + std::to_string(i);
    size_t type = 0;
    static const char* const kTypes[] = {"directional"};
    if (auto t = o->get("type"); t && !t->readName(kTypes, 1, type)) return false;
    auto dirV = o->require("direction");
    float d[3], e[3] = {1, 1, 1};
    if (!dirV || !o->opt("name", light.name) || !dirV->readFloats(d, 3) ||
        !o->optFloatsOrScalar("irradiance", e, 3, json::nonNegative()))
      return false;
    // The file gives the direction the light travels; shading wants l, the unit vector toward the light.
    const glm::vec3 travel = vec3(d);
    if (!(glm::length(travel) > 1e-6f)) return dirV->fail("direction must not be zero");
    light.toLight = -glm::normalize(travel);
    light.irradiance = vec3(e);
    scene.lights.push_back(light);
  }
  return true;
}

} // namespace rtr::scene::detail
