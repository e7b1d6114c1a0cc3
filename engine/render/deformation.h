#pragma once
// The frame's vertex blending (note §4.4) and morphing (§4.5) data, packed once by planFrame for both
// backends in the layouts of gfx/shader_interface.h: joint palettes (one per skin and method used), morph
// deltas (one block per mesh), and morph weights (one block per object). Each object's variant
// (ShaderVariant::skinning, morphTargets) and push-constant offsets (GpuMaterial::draw) come from here.
//
// Rules:
// - An object is skinned when it names a skin and its mesh has JOINTS_0/WEIGHTS_0; a skin without joint
//   matrices, or a joint index beyond them, is an error (one line), never an out-of-bounds read.
// - A mesh with morph targets is morphed with the object's weights; missing weights are the mesh's
//   defaults, then 0. Targets must be empty or vertex-count long (checked).
// - Dual quaternions take each joint matrix's rigid part (core/dual_quaternion.h: the rotation of its
//   decomposition and its translation; scale and shear are dropped: DQS blends rigid transforms only).
#include "core/result.h"
#include "gfx/shader_interface.h"
#include "scene/scene.h"

#include <glm/vec4.hpp>
#include <map>
#include <set>
#include <utility>
#include <vector>

namespace rtr::render {

struct ObjectDeformation {
  int32_t skinning = 0;     // ShaderVariant::skinning
  int32_t morphTargets = 0; // ShaderVariant::morphTargets
  glm::uvec4 draw{0u};      // GpuMaterial::draw
  // For sorting blended objects: a transform taking the mesh's rest space near where the skin puts it
  // (the first joint's matrix), or none when unskinned.
  const glm::mat4* restToWorld = nullptr;
};

class DeformationPacker {
public:
  explicit DeformationPacker(const scene::Scene& scene) : scene_(scene) {}
  Result<ObjectDeformation> add(const scene::Object& object);
  // The packed buffers, each padded to at least one element.
  void finish(std::vector<glm::vec4>& skinning, std::vector<glm::vec4>& morphDeltas,
              std::vector<float>& morphWeights);

private:
  Result<uint32_t> palette(int skin, scene::SkinningMethod method, const scene::Mesh& mesh, int meshIndex);
  Result<uint32_t> deltas(const scene::Mesh& mesh, int meshIndex);

  const scene::Scene& scene_;
  std::vector<glm::vec4> skinning_, morphDeltas_;
  std::vector<float> morphWeights_;
  std::map<std::pair<int, int>, uint32_t> palettes_; // (skin, method) -> first vec4
  std::map<int, uint32_t> deltas_;                   // mesh -> first vec4
  std::set<std::pair<int, int>> checked_;            // (mesh, skin) whose joint indices fit the skin
};

// True when the object's mesh is drawn through its skin (it names one and the mesh has joints and weights).
bool isSkinned(const scene::Scene& scene, const scene::Object& object);

} // namespace rtr::render
