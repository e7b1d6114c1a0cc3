// glTF cameras and directional lights (see gltf_cameras_lights.h).
#include "scene/gltf_cameras_lights.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>

namespace rtr::scene::gltf {
namespace {

bool finite(double v) {
  return std::isfinite(v);
}

// The rotation and translation of `world`: Gram-Schmidt on its x and y axes, z = x × y (right-handed).
bool rigidPart(const glm::mat4& world, glm::mat4& out) {
  const glm::vec3 xAxis(world[0]), yAxis(world[1]);
  if (!(glm::length(xAxis) > 1e-12f)) return false;
  const glm::vec3 x = glm::normalize(xAxis);
  const glm::vec3 yOrtho = yAxis - glm::dot(yAxis, x) * x;
  if (!(glm::length(yOrtho) > 1e-12f)) return false;
  const glm::vec3 y = glm::normalize(yOrtho);
  out = glm::mat4(glm::vec4(x, 0.0f), glm::vec4(y, 0.0f), glm::vec4(glm::cross(x, y), 0.0f), world[3]);
  return true;
}

Result<void> perspective(const Context& ctx, const tinygltf::PerspectiveCamera& p, const std::string& where,
                         Camera& c) {
  if (!finite(p.yfov) || !(p.yfov > 0.0) || !(p.yfov < std::numbers::pi))
    return ctx.error(where + ".yfov", "must be between 0 and pi radians, got " + std::to_string(p.yfov));
  if (!finite(p.znear) || !(p.znear > 0.0))
    return ctx.error(where + ".znear", "must be > 0, got " + std::to_string(p.znear));
  if (!finite(p.zfar) || p.zfar < 0.0 || (p.zfar > 0.0 && !(p.zfar > p.znear)))
    return ctx.error(where + ".zfar", "must be greater than znear, got " + std::to_string(p.zfar));
  if (!finite(p.aspectRatio) || p.aspectRatio < 0.0)
    return ctx.error(where + ".aspectRatio", "must be > 0, got " + std::to_string(p.aspectRatio));
  c.projection = ProjectionType::Perspective;
  c.yfov = float(p.yfov);
  c.znear = float(p.znear);
  c.zfar = p.zfar > 0.0 ? float(p.zfar) : c.znear * kInfiniteFarRatio; // tinygltf: 0 = absent
  if (p.aspectRatio > 0.0) c.aspect = float(p.aspectRatio);            // tinygltf: 0 = absent
  return {};
}

Result<void> orthographic(const Context& ctx, const tinygltf::OrthographicCamera& o, const std::string& where,
                          Camera& c) {
  if (!finite(o.xmag) || o.xmag == 0.0) return ctx.error(where + ".xmag", "must be a non-zero number");
  if (!finite(o.ymag) || o.ymag == 0.0) return ctx.error(where + ".ymag", "must be a non-zero number");
  if (!finite(o.znear) || o.znear < 0.0)
    return ctx.error(where + ".znear", "must be >= 0, got " + std::to_string(o.znear));
  if (!finite(o.zfar) || !(o.zfar > o.znear))
    return ctx.error(where + ".zfar", "must be greater than znear, got " + std::to_string(o.zfar));
  c.projection = ProjectionType::Orthographic;
  c.left = -float(o.xmag);
  c.right = float(o.xmag);
  c.bottom = -float(o.ymag);
  c.top = float(o.ymag);
  c.znear = float(o.znear);
  c.zfar = float(o.zfar);
  return {};
}

} // namespace

Result<Camera> convertCamera(Context& ctx, const PlacedNode& placed) {
  const tinygltf::Node& node = ctx.model.nodes[size_t(placed.node)];
  const std::string nodeWhere = jsonPath("nodes", size_t(placed.node));
  if (size_t(node.camera) >= ctx.model.cameras.size())
    return ctx.error(nodeWhere + ".camera", "camera " + std::to_string(node.camera) +
                                                " does not exist (the file has " +
                                                std::to_string(ctx.model.cameras.size()) + ")");
  const tinygltf::Camera& g = ctx.model.cameras[size_t(node.camera)];
  const std::string where = jsonPath("cameras", size_t(node.camera));
  Camera c;
  c.name = !g.name.empty()      ? g.name
           : !node.name.empty() ? node.name
                                : std::string("camera") + std::to_string(node.camera);
  if (g.type == "perspective") {
    RTR_TRY(perspective(ctx, g.perspective, where + ".perspective", c));
  } else {
    RTR_TRY(orthographic(ctx, g.orthographic, where + ".orthographic", c)); // tinygltf allows only these two
  }
  if (!rigidPart(placed.world, c.cameraToWorld))
    return ctx.error(nodeWhere, "the camera's world transform is singular (zero scale)");
  return c;
}

Result<void> convertLight(Context& ctx, const PlacedNode& placed, std::vector<DirectionalLight>& lights) {
  const tinygltf::Node& node = ctx.model.nodes[size_t(placed.node)];
  const auto ext = node.extensions.find("KHR_lights_punctual");
  if (ext == node.extensions.end()) return {};
  const std::string where = jsonPath("nodes", size_t(placed.node)) + ".extensions.KHR_lights_punctual.light";
  const tinygltf::Value& ref = ext->second.IsObject() ? ext->second.Get("light") : tinygltf::Value();
  if (!ref.IsInt()) return ctx.error(where, "must be a light index");
  const int index = ref.GetNumberAsInt();
  if (index < 0 || size_t(index) >= ctx.model.lights.size())
    return ctx.error(where, "light " + std::to_string(index) + " does not exist (the file has " +
                                std::to_string(ctx.model.lights.size()) + ")");
  const tinygltf::Light& g = ctx.model.lights[size_t(index)];
  const std::string name = g.name.empty() ? std::string("light") + std::to_string(index) : g.name;
  if (g.type != "directional") {
    ctx.warn("light '" + name + "': " + g.type + " lights are not supported yet, ignored");
    return {};
  }
  glm::vec3 color(1.0f);
  if (g.color.size() == 3)
    for (int k = 0; k < 3; ++k) color[k] = float(std::max(g.color[size_t(k)], 0.0));
  const glm::vec3 z(placed.world[2]);
  if (!(glm::length(z) > 1e-12f) || !std::isfinite(g.intensity)) {
    ctx.warn("light '" + name + "': degenerate node transform or intensity, ignored");
    return {};
  }
  DirectionalLight light;
  light.name = name;
  light.toLight = glm::normalize(z);
  light.irradiance = color * float(std::max(g.intensity, 0.0));
  lights.push_back(light);
  return {};
}

} // namespace rtr::scene::gltf
