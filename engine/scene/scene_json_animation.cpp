// "animation" in scene files: key frames (note §4.3.2 slerp, §4.5 morphing) turned into glTF-style samplers
// and channels on the object's node (scene/animation.h), which poseAt() evaluates.
//
// Decisions (docs/scene-format.md, "Animation"):
// - Rotation keys become unit quaternions, each flipped into the hemisphere of the one before (q and -q
//   are the same rotation), so "linear" slerps along the shorter arc between neighbouring keys; a turn of
//   180° or more between two keys needs more keys, or angle keys.
// - Angle keys ("hpr_deg" with "rotation_space": "euler", or "axis" + "angle_deg") interpolate the angles
//   themselves, as a gimbal does: the angle curve is sampled at kSamplesPerInterval points per interval,
//   or more so that no sample changes the angles by over kMaxDegreesPerSample in sum, into LINEAR
//   quaternion keys, so any renderer that slerps sees the Euler path.
// - "cubic" builds glTF CUBICSPLINE data with Catmull-Rom tangents ((v[k+1] - v[k-1]) / (t[k+1] - t[k-1]))
//   inside and zero tangents at the first and last key (the motion eases in and out). Two keys: ease only.
// - Times are >= 0, so the pose at t = 0 is every track's first key; it is written into the node too.
#include "scene/scene_json_parts.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <glm/gtc/quaternion.hpp>

namespace rtr::scene::detail {

using json::ObjectReader;
using json::Value;

namespace {

constexpr int kSamplesPerInterval = 32;
// Summed change of the angles per sample: keeps neighbouring samples far from 180° apart, and the chord
// (slerp) between samples within ~0.05° of the angle path (tests check the gimbal-lock demo's keys).
constexpr double kMaxDegreesPerSample = 5.0;
constexpr size_t kMaxSampledKeys = 100000;

const char* const kInterpolationNames[] = {"step", "linear", "cubic"};
static_assert(std::size(kInterpolationNames) == size_t(Interpolation::Count));

// Catmull-Rom tangent (per second) of component c at key k, zero at the ends.
float tangent(const std::vector<float>& t, const std::vector<float>& v, int comps, size_t k, int c) {
  if (k == 0 || k + 1 >= t.size()) return 0.0f;
  return (v[(k + 1) * comps + c] - v[(k - 1) * comps + c]) / (t[k + 1] - t[k - 1]);
}

AnimationSampler makeSampler(const std::vector<float>& times, const std::vector<float>& values, int comps,
                             Interpolation interp) {
  AnimationSampler s;
  s.input = times;
  s.components = comps;
  s.interpolation = interp;
  if (interp != Interpolation::CubicSpline) {
    s.output = values;
    return s;
  }
  for (size_t k = 0; k < times.size(); ++k) {
    for (int c = 0; c < comps; ++c) s.output.push_back(tangent(times, values, comps, k, c)); // in-tangent
    for (int c = 0; c < comps; ++c) s.output.push_back(values[k * comps + c]);
    for (int c = 0; c < comps; ++c) s.output.push_back(tangent(times, values, comps, k, c)); // out-tangent
  }
  return s;
}

// Component c of the curve at fraction u of interval k (glTF's Hermite form for cubic).
float evalCurve(const std::vector<float>& t, const std::vector<float>& v, int comps, Interpolation interp,
                size_t k, double u, int c) {
  const double p0 = v[k * comps + c], p1 = v[(k + 1) * comps + c];
  if (interp == Interpolation::Linear) return float(p0 + u * (p1 - p0));
  const double dt = double(t[k + 1]) - double(t[k]);
  const double m0 = dt * tangent(t, v, comps, k, c), m1 = dt * tangent(t, v, comps, k + 1, c);
  const double u2 = u * u, u3 = u2 * u;
  return float((2 * u3 - 3 * u2 + 1) * p0 + (u3 - 2 * u2 + u) * m0 + (-2 * u3 + 3 * u2) * p1 +
               (u3 - u2) * m1);
}

std::string number(float v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", double(v));
  return buf;
}

void pushQuat(std::vector<float>& out, glm::quat q) {
  // Into the hemisphere of the previous key: slerp and cubic then take the shorter way.
  if (out.size() >= 4) {
    const glm::quat prev(out[out.size() - 1], out[out.size() - 4], out[out.size() - 3], out[out.size() - 2]);
    if (glm::dot(prev, q) < 0.0f) q = -q;
  }
  out.insert(out.end(), {q.x, q.y, q.z, q.w}); // glTF order: x, y, z, w
}

} // namespace

bool readKeyTimes(const Value& v, std::vector<float>& out) {
  if (!v.isArray()) return v.expected("an array of key times in seconds");
  if (v.size() == 0) return v.fail("must list at least one key time");
  out.resize(v.size());
  for (size_t i = 0; i < v.size(); ++i) {
    if (!v.at(i).read(out[i], json::nonNegative())) return false;
    if (i > 0 && !(out[i] > out[i - 1]))
      return v.at(i).fail("key times must increase (got " + number(out[i]) + " after " + number(out[i - 1]) +
                          ")");
  }
  return true;
}

bool readInterpolation(const Value& v, Interpolation& out) {
  size_t i = 0;
  if (!v.readName(kInterpolationNames, std::size(kInterpolationNames), i)) return false;
  out = Interpolation(i);
  return true;
}

// `v` must be an array with one entry per key.
bool checkKeyCount(const Value& v, size_t keys) {
  if (!v.isArray()) return v.expected("an array with one value per key time");
  if (v.size() != keys)
    return v.fail("expected " + std::to_string(keys) + " values (one per key time), got " +
                  std::to_string(v.size()));
  return true;
}

bool readKeyNumbers(const Value& v, size_t keys, std::vector<float>& out) {
  if (!checkKeyCount(v, keys)) return false;
  out.resize(keys);
  for (size_t k = 0; k < keys; ++k)
    if (!v.at(k).read(out[k])) return false;
  return true;
}

bool sampleAngles(const Value& where, const std::vector<float>& times, const std::vector<float>& values,
                  int comps, Interpolation interp, const std::function<glm::quat(const float*)>& toQuat,
                  AnimationSampler& out) {
  out = AnimationSampler{};
  out.components = 4;
  if (interp == Interpolation::Step || times.size() == 1) {
    out.interpolation = interp == Interpolation::Step ? Interpolation::Step : Interpolation::Linear;
    out.input = times;
    for (size_t k = 0; k < times.size(); ++k) pushQuat(out.output, toQuat(&values[k * comps]));
    return true;
  }
  out.interpolation = Interpolation::Linear;
  std::vector<float> angles(static_cast<size_t>(comps));
  for (size_t k = 0; k + 1 < times.size(); ++k) {
    double sweep = 0.0; // an upper bound of the rotation between the two keys, in degrees
    for (int c = 0; c < comps; ++c)
      sweep += std::fabs(double(values[(k + 1) * comps + c]) - values[k * comps + c]);
    if (interp == Interpolation::CubicSpline) sweep *= 2.0; // Catmull-Rom segments may overshoot
    const double n = std::max<double>(kSamplesPerInterval, std::ceil(sweep / kMaxDegreesPerSample));
    if (double(out.input.size()) + n > double(kMaxSampledKeys))
      return where.fail("the angles change too much to sample (more than " + std::to_string(kMaxSampledKeys) +
                        " keys); use smaller steps");
    for (int j = 0; j < int(n); ++j) {
      const double u = double(j) / n;
      const float t = float(double(times[k]) + u * (double(times[k + 1]) - double(times[k])));
      if (!out.input.empty() && !(t > out.input.back())) continue; // times too close for float steps
      for (int c = 0; c < comps; ++c) angles[size_t(c)] = evalCurve(times, values, comps, interp, k, u, c);
      out.input.push_back(t);
      pushQuat(out.output, toQuat(angles.data()));
    }
  }
  out.input.push_back(times.back());
  pushQuat(out.output, toQuat(&values[(times.size() - 1) * comps]));
  return true;
}

namespace {

struct Track {
  const ObjectReader& o;
  std::vector<float> times;
  Interpolation interp = Interpolation::Linear;
};

// Rotation keys of a track as a sampler (nullopt-like false on error). `node` receives the first key.
bool readRotationKeys(const Track& tr, AnimationSampler& s, glm::quat& first) {
  const ObjectReader& o = tr.o;
  const size_t n = tr.times.size();
  std::vector<float> quats; // x, y, z, w per key
  if (auto r = o.get("rotate")) {
    if (!checkKeyCount(*r, n)) return false;
    for (size_t k = 0; k < n; ++k) {
      glm::quat q;
      if (!readRotation(r->at(k), q)) return false;
      pushQuat(quats, q);
    }
  } else if (auto h = o.get("hpr_deg")) {
    if (!checkKeyCount(*h, n)) return false;
    std::vector<float> angles(3 * n);
    for (size_t k = 0; k < n; ++k)
      if (!h->at(k).readFloats(&angles[3 * k], 3)) return false;
    size_t space = 0;
    static const char* const kSpaces[] = {"quaternion", "euler"};
    if (auto sp = o.get("rotation_space"); sp && !sp->readName(kSpaces, 2, space)) return false;
    if (space == 1) {
      auto hpr = [](const float* a) { return hprQuat(a[0], a[1], a[2]); };
      if (!sampleAngles(*h, tr.times, angles, 3, tr.interp, hpr, s)) return false;
      first = glm::quat(s.output[3], s.output[0], s.output[1], s.output[2]);
      return true;
    }
    for (size_t k = 0; k < n; ++k)
      pushQuat(quats, hprQuat(angles[3 * k], angles[3 * k + 1], angles[3 * k + 2]));
  } else {
    auto axisV = o.require("axis");
    auto angleV = o.require("angle_deg");
    float a[3];
    std::vector<float> angles;
    if (!axisV || !angleV || !axisV->readFloats(a, 3) || !readKeyNumbers(*angleV, n, angles)) return false;
    const glm::vec3 axis(a[0], a[1], a[2]);
    if (!(glm::length(axis) > 1e-6f)) return axisV->fail("axis must not be zero");
    const glm::vec3 u = glm::normalize(axis);
    auto about = [u](const float* deg) { return glm::angleAxis(glm::radians(deg[0]), u); };
    if (!sampleAngles(*angleV, tr.times, angles, 1, tr.interp, about, s)) return false;
    first = glm::quat(s.output[3], s.output[0], s.output[1], s.output[2]);
    return true;
  }
  s = makeSampler(tr.times, quats, 4, tr.interp);
  first = glm::quat(quats[3], quats[0], quats[1], quats[2]);
  return true;
}

// Vector keys ("translate", "scale"): [x, y, z] per key (scale: or one number).
bool readVectorKeys(const Value& v, size_t n, bool isScale, std::vector<float>& out) {
  if (!checkKeyCount(v, n)) return false;
  out.resize(3 * n);
  for (size_t k = 0; k < n; ++k) {
    const bool ok = isScale ? v.at(k).readFloatsOrScalar(&out[3 * k], 3, json::positive())
                            : v.at(k).readFloats(&out[3 * k], 3);
    if (!ok) return false;
  }
  return true;
}

bool readWeightKeys(const Value& v, size_t n, int targets, std::vector<float>& out) {
  if (targets == 0) return v.fail("the object's mesh has no morph targets (give the mesh a \"morph\" shape)");
  if (!checkKeyCount(v, n)) return false;
  out.resize(n * size_t(targets));
  for (size_t k = 0; k < n; ++k) {
    const Value key = v.at(k);
    if (key.isNumber() && targets != 1)
      return key.fail("expected an array of " + std::to_string(targets) + " numbers (one per morph target)");
    if (!key.readFloatsOrScalar(&out[k * size_t(targets)], size_t(targets))) return false;
  }
  return true;
}

class AnimationReader {
public:
  AnimationReader(SceneBuild& build, int node, int targets, Animation& anim)
      : build_(build), node_(node), targets_(targets), anim_(anim) {}

  bool track(const Value& v) {
    auto o = ObjectReader::open(v, {"times", "interpolation", "translate", "rotate", "hpr_deg", "axis",
                                    "angle_deg", "rotation_space", "scale", "weights"});
    if (!o) return false;
    Track tr{*o, {}, Interpolation::Linear};
    auto timesV = o->require("times");
    if (!timesV || !readKeyTimes(*timesV, tr.times)) return false;
    if (auto i = o->get("interpolation"); i && !readInterpolation(*i, tr.interp)) return false;
    const int rotations =
        int(o->has("rotate")) + int(o->has("hpr_deg")) + int(o->has("axis") || o->has("angle_deg"));
    if (rotations > 1)
      return o->fail("give at most one of \"rotate\", \"hpr_deg\", or \"axis\" + \"angle_deg\"");
    if (o->has("rotation_space") && !o->has("hpr_deg"))
      return o->get("rotation_space")->fail("\"rotation_space\" applies to \"hpr_deg\" keys");
    if (rotations == 0 && !o->has("translate") && !o->has("scale") && !o->has("weights"))
      return o->fail("give at least one of \"translate\", \"rotate\", \"hpr_deg\", \"axis\" + \"angle_deg\", "
                     "\"scale\", \"weights\"");
    Node& node = build_.scene.nodes[size_t(node_)];
    const size_t n = tr.times.size();
    std::vector<float> values;
    if (auto t = o->get("translate")) {
      if (!claim(*t, AnimatedProperty::Translation) || !readVectorKeys(*t, n, false, values)) return false;
      add(makeSampler(tr.times, values, 3, tr.interp), AnimatedProperty::Translation);
      node.translation = {values[0], values[1], values[2]};
    }
    if (rotations == 1) {
      const Value where = *o->get(o->has("rotate")      ? "rotate"
                                  : o->has("hpr_deg")   ? "hpr_deg"
                                  : o->has("angle_deg") ? "angle_deg"
                                                        : "axis");
      AnimationSampler s;
      glm::quat first;
      if (!claim(where, AnimatedProperty::Rotation) || !readRotationKeys(tr, s, first)) return false;
      add(std::move(s), AnimatedProperty::Rotation);
      node.rotation = first;
    }
    if (auto s = o->get("scale")) {
      if (!claim(*s, AnimatedProperty::Scale) || !readVectorKeys(*s, n, true, values)) return false;
      add(makeSampler(tr.times, values, 3, tr.interp), AnimatedProperty::Scale);
      node.scale = {values[0], values[1], values[2]};
    }
    if (auto w = o->get("weights")) {
      if (!claim(*w, AnimatedProperty::Weights) || !readWeightKeys(*w, n, targets_, values)) return false;
      add(makeSampler(tr.times, values, targets_, tr.interp), AnimatedProperty::Weights);
      node.weights.assign(values.begin(), values.begin() + targets_);
    }
    return true;
  }

private:
  // Each property of a node is animated by one track; a node with a fixed matrix has no T, R, S to animate.
  bool claim(const Value& v, AnimatedProperty p) {
    if (p != AnimatedProperty::Weights && build_.scene.nodes[size_t(node_)].matrix)
      return v.fail("an object whose transform is a \"matrix\" cannot be animated by translate/rotate/scale "
                    "(give its transform as translate/rotate/scale)");
    auto [it, inserted] = claimed_.emplace(p, v.path());
    if (!inserted) return v.fail("this property is animated already, by " + it->second);
    return true;
  }
  void add(AnimationSampler s, AnimatedProperty p) {
    anim_.channels.push_back({int(anim_.samplers.size()), node_, p});
    anim_.samplers.push_back(std::move(s));
  }

  SceneBuild& build_;
  int node_, targets_;
  Animation& anim_;
  std::map<AnimatedProperty, std::string> claimed_;
};

} // namespace

bool readAnimation(const Value& v, SceneBuild& build, int node, const std::string& name, int morphTargets) {
  Animation anim;
  anim.name = name;
  AnimationReader reader(build, node, morphTargets, anim);
  if (v.isArray()) {
    if (v.size() == 0) return v.fail("must list at least one track");
    for (size_t i = 0; i < v.size(); ++i)
      if (!reader.track(v.at(i))) return false;
  } else if (v.isObject()) {
    if (!reader.track(v)) return false;
  } else {
    return v.expected("a track {\"times\": [...], ...} or an array of tracks");
  }
  anim.start = anim.samplers.front().input.front();
  anim.end = anim.samplers.front().input.back();
  for (const AnimationSampler& s : anim.samplers) {
    anim.start = std::min(anim.start, s.input.front());
    anim.end = std::max(anim.end, s.input.back());
  }
  build.scene.animations.push_back(std::move(anim));
  return true;
}

} // namespace rtr::scene::detail
