#include "render/frame_plan.h"

#include "core/transform.h"
#include "gfx/shading.h"
#include "render/deformation.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <numeric>

namespace rtr::render {
namespace {

// The viewer's toggles win over the effect and the material (they exist to look at what a state does).
// Draw order is left as the material decided: forcing "over" on opaque objects does not sort them.
void applyOverrides(const StateOverrides& o, gfx::PipelineDesc& desc) {
  if (o.cull) desc.raster.cull = *o.cull;
  if (o.polygon) desc.raster.polygon = *o.polygon;
  if (o.depthTest) {
    desc.depthStencil.depthTest = *o.depthTest;
    if (!*o.depthTest) desc.depthStencil.depthWrite = false; // writes happen only where the test runs
  }
  if (o.blend) {
    const uint8_t mask = desc.blend.targets[0].writeMask; // the equation changes, not what is written
    switch (*o.blend) {
    case BlendPreset::Off:
      desc.blend.targets[0] = gfx::BlendTargetState{};
      break;
    case BlendPreset::Over:
      desc.blend.targets[0] = gfx::blendOver();
      break;
    case BlendPreset::PremultipliedOver:
      desc.blend.targets[0] = gfx::blendPremultipliedOver();
      break;
    case BlendPreset::Additive:
      desc.blend.targets[0] = gfx::blendAdditive();
      break;
    }
    desc.blend.targets[0].writeMask = mask;
  }
}

gfx::InstanceData instanceRecord(const glm::mat4& model) {
  gfx::InstanceData o;
  o.model = model;
  // Normals transform by core's normal matrix (note §4.1.7): sign(det)·cof(M), the transpose of the
  // adjoint, a positive multiple of M⁻ᵀ that needs no inverse, so a singular model (a zero scale) gives
  // finite normals (those it collapses become zero; the shaders shade a zero normal as unlit, no NaN).
  const glm::mat3 n = normalMatrix(model).matrix;
  for (int c = 0; c < 3; ++c) o.normal[c] = glm::vec4(n[c], 0.0f);
  return o;
}

// True when the upper 3x3 is a rotation times a uniform scale (or a rotation): then the normal matrix is
// the 3x3 itself up to a positive factor, and the shader can skip it (the cheap cases of §4.1.7).
bool rotationWithUniformScale(const glm::mat4& m) {
  return normalMatrix(m).kind != NormalCase::General;
}

// The per-model constants of §5.5.1, with the shading library's own formulas.
GpuMaterial materialRecord(const scene::Material& m, const glm::vec3& ambient) {
  GpuMaterial g{};
  const glm::vec3 cdiff(m.baseColor);
  g.baseColor = m.baseColor;
  g.Kd = glm::vec4(shading::diffuseConstant(cdiff), m.alphaCutoff);
  g.Ks = glm::vec4(shading::specularConstant(m.specular, m.shininess), m.shininess);
  g.Ka = glm::vec4(ambient * cdiff, 0.0f);
  g.emissive = glm::vec4(m.emissive, 0.0f);
  return g;
}

bool hasVertexColors(const scene::Mesh& mesh) {
  for (const auto& v : mesh.vertices)
    if (v.color != glm::vec4(1.0f)) return true;
  return false;
}

// Some sampled slot reads TEXCOORD_1 (a projected base colour reads no UV set).
bool readsSecondUvSet(const scene::Material& m, const TextureSet& t) {
  for (int s = 0; s < scene::kTextureSlots; ++s) {
    const bool projected = s == int(scene::TextureSlotId::BaseColor) && t.projector != 0;
    if ((t.bits & (1 << s)) && !projected && m.textures[size_t(s)].texCoord == 1) return true;
  }
  return false;
}

// Without a uv1 array (or with one of the wrong length) TEXCOORD_1 reads as TEXCOORD_0 (scene::Mesh::uv1),
// which the one-set variant does by itself.
bool hasSecondUvSet(const scene::Mesh& mesh) {
  return !mesh.uv1.empty() && mesh.uv1.size() == mesh.vertices.size();
}

std::string effectFor(const scene::Material& m) {
  const bool builtin = m.effect == "lit" || m.effect == "unlit";
  if (builtin) return m.shading == scene::ShadingFrequency::Flat ? "lit-flat" : "lit";
  return m.effect;
}

} // namespace

scene::DirectionalLight defaultLight() {
  scene::DirectionalLight l;
  l.name = "default";
  l.toLight = glm::normalize(glm::vec3(0.4f, 1.0f, 0.6f));
  l.irradiance = glm::vec3(3.14159265f);
  return l;
}

Result<FramePlan> planFrame(const scene::Scene& scene, const FrameOptions& options, EffectStateFn effectState,
                            void* user) {
  FramePlan plan;
  const float aspect = float(options.width) / float(options.height);
  auto cam = setupCamera(scene, options.camera, aspect);
  if (!cam) return cam.error();
  plan.camera = *cam;
  plan.clear =
      options.clear ? *options.clear : scene.clearColor.value_or(glm::vec4(0.02f, 0.02f, 0.025f, 1.0f));

  std::vector<scene::DirectionalLight> lights = scene.lights;
  if (lights.empty()) lights.push_back(defaultLight());
  for (const auto& l : lights)
    plan.lights.push_back({glm::vec4(glm::normalize(l.toLight), 0.0f), glm::vec4(l.irradiance, 0.0f)});

  plan.frame.view = plan.camera.view;
  plan.frame.proj = plan.camera.proj;
  plan.frame.viewProj = plan.camera.proj * plan.camera.view;
  plan.frame.eye = plan.camera.eye;
  plan.frame.ambient = glm::vec4(scene.ambient, 0.0f);
  plan.frame.counts[0] = uint32_t(plan.lights.size());

  struct Blended {
    PlannedDraw draw;
    float depth;
  };
  std::vector<Blended> blended;
  const scene::Material fallback;
  std::vector<int> meshColors(scene.meshes.size(), -1); // -1 unknown, else 0/1
  DeformationPacker deformation(scene);
  std::vector<int> materialSets(scene.materials.size(), -1); // material -> index into plan.textureSets
  const std::vector<glm::mat4> identity{glm::mat4(1.0f)};
  for (const auto& object : scene.objects) {
    if (object.mesh < 0 || object.mesh >= int(scene.meshes.size()))
      return makeError("object '" + object.name + "' names mesh " + std::to_string(object.mesh) +
                       ", which does not exist");
    const scene::Material& m = object.material >= 0 && object.material < int(scene.materials.size())
                                   ? scene.materials[object.material]
                                   : fallback;
    PlannedDraw d;
    d.mesh = object.mesh;
    d.effect = effectFor(m);
    d.material = materialRecord(m, scene.ambient);
    if (meshColors[object.mesh] < 0) meshColors[object.mesh] = hasVertexColors(scene.meshes[object.mesh]);
    d.variant.shadingFrequency = int(m.shading);
    d.variant.vertexColor = meshColors[object.mesh];
    d.variant.lightCount = int(plan.lights.size());
    d.variant.alphaMask = m.alphaMode == scene::AlphaMode::Mask;
    // Blend and alpha-to-coverage pipelines read the pixel's alpha: the shader writes it.
    d.variant.alphaBlend =
        m.alphaMode == scene::AlphaMode::Blend || m.alphaMode == scene::AlphaMode::Coverage;
    d.variant.doubleSided = m.doubleSided;
    d.variant.unlit = m.unlit || m.effect == "unlit";
    d.variant.orthographic = plan.camera.orthographic;
    if (object.material >= 0 && object.material < int(scene.materials.size())) {
      int& set = materialSets[size_t(object.material)];
      if (set < 0) {
        auto t = textureSetFor(scene, m);
        if (!t) return t.error();
        set = t->bits ? int(plan.textureSets.size()) : 0;
        if (t->bits) plan.textureSets.push_back(*t);
      }
      d.textureSet = set;
      const TextureSet& t = plan.textureSets[size_t(set)];
      d.variant.textures = t.bits;
      d.variant.projector = t.projector;
      d.variant.textureFilter = t.filter;
      d.variant.uvSets = readsSecondUvSet(m, t) && hasSecondUvSet(scene.meshes[object.mesh]) ? 2 : 1;
    }
    auto deform = deformation.add(object);
    if (!deform) return deform.error();
    d.variant.skinning = deform->skinning;
    d.variant.morphTargets = deform->morphTargets;
    d.material.draw = deform->draw;
    const std::vector<glm::mat4>& transforms = deform->skinning ? identity : object.transforms;
    d.variant.normalMatrix = !std::all_of(transforms.begin(), transforms.end(), rotationWithUniformScale);
    auto state = effectState(user, d.effect);
    if (!state) return state.error();
    d.desc = *state;
    d.desc.inputAssembly.topology = scene.meshes[object.mesh].topology;
    if (m.doubleSided) d.desc.raster.cull = gfx::CullMode::None;
    if (m.alphaMode == scene::AlphaMode::Coverage)
      d.desc.multisample.alphaToCoverage = d.desc.multisample.alphaToOne = true; // stored alpha 1, as opaque
    if (m.alphaMode == scene::AlphaMode::Blend) {
      d.desc.blend.targets[0] = gfx::blendOver();
      d.desc.depthStencil.depthWrite = false; // blended surfaces are tested against, never hide, what follows
    }
    applyOverrides(options.overrides, d.desc);
    d.desc.multisample.samples = uint8_t(options.samples);
    d.desc.targets.colorCount = 1;
    d.desc.targets.color[0] = options.format;
    if (d.desc.targets.depth == gfx::DepthFormat::None)
      d.desc.targets.depth = d.desc.depthStencil.stencilTest ? gfx::DepthFormat::D32_SFLOAT_S8_UINT
                                                             : gfx::DepthFormat::D32_SFLOAT;

    const auto& mesh = scene.meshes[object.mesh];
    const glm::vec3 localCenter = 0.5f * (mesh.boundsMin + mesh.boundsMax);
    const bool splitInstances = options.drawPerObject || m.alphaMode == scene::AlphaMode::Blend;
    // A reflecting model transform (negative determinant, note §4.1.3) reverses the winding of every
    // triangle on screen, so a mirrored instance's front faces are the other winding: such instances get
    // the opposite frontFace, in a draw of their own (consecutive instances with the same handedness share
    // one, so the order of instances is kept).
    const gfx::FrontFace front = d.desc.raster.front;
    const auto handed = [front](bool mirrored) {
      if (!mirrored) return front;
      return front == gfx::FrontFace::CounterClockwise ? gfx::FrontFace::Clockwise
                                                       : gfx::FrontFace::CounterClockwise;
    };
    d.firstInstance = uint32_t(plan.instances.size());
    d.instanceCount = 0;
    for (size_t i = 0; i < transforms.size(); ++i) {
      const glm::mat4& model = transforms[i];
      const bool mirrored = flipsWinding(model);
      plan.instances.push_back(instanceRecord(model));
      if (!splitInstances) {
        if (d.instanceCount > 0 && handed(mirrored) != d.desc.raster.front) {
          plan.draws.push_back(d);
          d.firstInstance = uint32_t(plan.instances.size() - 1);
          d.instanceCount = 0;
        }
        d.desc.raster.front = handed(mirrored);
        ++d.instanceCount;
        continue;
      }
      PlannedDraw one = d;
      one.desc.raster.front = handed(mirrored);
      one.firstInstance = uint32_t(plan.instances.size() - 1);
      one.instanceCount = 1;
      if (m.alphaMode == scene::AlphaMode::Blend) {
        const glm::mat4& toWorld = deform->restToWorld ? *deform->restToWorld : model;
        const glm::vec4 viewPos = plan.camera.view * toWorld * glm::vec4(localCenter, 1.0f);
        blended.push_back({one, viewPos.z}); // view space looks down -Z: smaller z is farther
      } else {
        plan.draws.push_back(one);
      }
    }
    if (!splitInstances && d.instanceCount > 0) plan.draws.push_back(d);
  }
  std::stable_sort(blended.begin(), blended.end(),
                   [](const Blended& a, const Blended& b) { return a.depth < b.depth; });
  for (const auto& b : blended) plan.draws.push_back(b.draw);
  deformation.finish(plan.skinning, plan.morphDeltas, plan.morphWeights);
  return plan;
}

} // namespace rtr::render
