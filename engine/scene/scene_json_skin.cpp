// "skin" in scene files: a chain of joints along a procedural cylinder with "bones" (note §4.4), twisted
// about the axis and bent about a perpendicular, skinned with linear blending or dual quaternions.
//
// The chain: N joint nodes, joint 0 at the bottom of the mesh (a child of the object's node), joint k at
// the base of bone k, each a child of the one below. Joints 1..N-1 each turn by the same share of the
// total: R = Rz(bend / (N-1)) · Ry(twist / (N-1)) (twist about the bone's own +Y first, then bend about
// +Z), so the top bone ends twisted by `twist` and bent by `bend`. The bind pose is the straight chain:
// inverseBind_k = T(0, -y_k, 0), so at twist = bend = 0 every joint matrix is the object's world matrix.
#include "scene/scene_json_parts.h"

#include <glm/gtc/matrix_transform.hpp>

namespace rtr::scene::detail {

using json::ObjectReader;
using json::Value;

namespace {

const char* const kMethodNames[] = {"linear", "dual-quaternion"};
static_assert(std::size(kMethodNames) == size_t(SkinningMethod::Count));

glm::quat jointTurn(float twistDeg, float bendDeg, int bones) {
  const float share = 1.0f / float(bones - 1);
  return glm::angleAxis(glm::radians(bendDeg * share), glm::vec3(0, 0, 1)) *
         glm::angleAxis(glm::radians(twistDeg * share), glm::vec3(0, 1, 0));
}

// "animation": {"times", "interpolation", "twist", "bend"}: one rotation sampler shared by joints 1..N-1.
bool readSkinAnimation(const Value& v, SceneBuild& build, const std::string& name, int firstJoint, int bones,
                       float twist, float bend) {
  auto o = ObjectReader::open(v, {"times", "interpolation", "twist", "bend"});
  if (!o) return false;
  std::vector<float> times;
  Interpolation interp = Interpolation::Linear;
  auto timesV = o->require("times");
  if (!timesV || !readKeyTimes(*timesV, times)) return false;
  if (auto i = o->get("interpolation"); i && !readInterpolation(*i, interp)) return false;
  if (!o->has("twist") && !o->has("bend")) return o->fail("give \"twist\" or \"bend\" keys (or both)");
  const size_t n = times.size();
  std::vector<float> tw(n, twist), be(n, bend);
  if (auto t = o->get("twist"); t && !readKeyNumbers(*t, n, tw)) return false;
  if (auto b = o->get("bend"); b && !readKeyNumbers(*b, n, be)) return false;
  std::vector<float> angles(2 * n);
  for (size_t k = 0; k < n; ++k) angles[2 * k] = tw[k], angles[2 * k + 1] = be[k];
  Animation anim;
  anim.name = name;
  anim.samplers.emplace_back();
  auto turn = [bones](const float* a) { return jointTurn(a[0], a[1], bones); };
  if (!sampleAngles(*o->get(o->has("twist") ? "twist" : "bend"), times, angles, 2, interp, turn,
                    anim.samplers[0]))
    return false;
  const glm::quat first = jointTurn(tw[0], be[0], bones);
  for (int k = 1; k < bones; ++k) {
    anim.channels.push_back({0, firstJoint + k, AnimatedProperty::Rotation});
    build.scene.nodes[size_t(firstJoint + k)].rotation = first;
  }
  anim.start = times.front();
  anim.end = times.back();
  build.scene.animations.push_back(std::move(anim));
  return true;
}

} // namespace

bool readSkin(const Value& v, SceneBuild& build, SceneBuild::Entry& entry) {
  Scene& scene = build.scene;
  Object& obj = scene.objects[size_t(entry.objects.at(0))];
  auto bonesIt = build.meshBones.find(obj.mesh);
  if (bonesIt == build.meshBones.end())
    return v.fail(
        "\"skin\" needs a mesh with \"bones\" (a cylinder: {\"type\": \"cylinder\", \"bones\": 4})");
  auto o = ObjectReader::open(v, {"twist", "bend", "method", "animation"});
  if (!o) return false;
  float twist = 0.0f, bend = 0.0f;
  size_t method = 0;
  if (!o->opt("twist", twist) || !o->opt("bend", bend)) return false;
  if (auto m = o->get("method"); m && !m->readName(kMethodNames, std::size(kMethodNames), method))
    return false;
  // Dual quaternions hold rotation and translation only (Kavan et al.): a scaled skeleton is not rigid.
  if (method == size_t(SkinningMethod::DualQuaternion) &&
      (entry.local.matrix || entry.local.scale != glm::vec3(1.0f)))
    return o->get("method")->fail("dual-quaternion skinning needs rigid joints: give the object no \"scale\" "
                                  "or \"matrix\"");

  const int bones = bonesIt->second;
  const Mesh& mesh = scene.meshes[size_t(obj.mesh)];
  const float y0 = mesh.boundsMin.y, length = (mesh.boundsMax.y - mesh.boundsMin.y) / float(bones);
  const int firstJoint = int(scene.nodes.size());
  Skin skin;
  skin.name = entry.name;
  for (int k = 0; k < bones; ++k) {
    Node joint;
    joint.name = entry.name + "/bone" + std::to_string(k);
    joint.parent = k == 0 ? entry.node : firstJoint + k - 1;
    joint.translation = glm::vec3(0.0f, k == 0 ? y0 : length, 0.0f);
    if (k > 0) joint.rotation = jointTurn(twist, bend, bones);
    skin.joints.push_back(int(scene.nodes.size()));
    skin.inverseBind.push_back(
        glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, -(y0 + float(k) * length), 0.0f)));
    scene.nodes.push_back(std::move(joint));
  }
  skin.jointMatrices.assign(size_t(bones), glm::mat4(1.0f));
  obj.skin = int(scene.skins.size());
  obj.skinning = SkinningMethod(method);
  scene.skins.push_back(std::move(skin));
  if (auto a = o->get("animation"))
    return readSkinAnimation(*a, build, entry.name + "/skin", firstJoint, bones, twist, bend);
  return true;
}

} // namespace rtr::scene::detail
