#include "playground/full_pipeline.h"

#include "playground/diagnostic_print.h"
#include "scene/animation.h"
#include "scene/load.h"
#include "scene/meshes.h"
#include "shaders/builtin.h"

#include <algorithm>
#include <fstream>
#include <functional>
#include <sstream>
#include <system_error>

namespace rtr::playground {
namespace {

std::filesystem::path absoluteNormal(const std::filesystem::path& p) {
  std::error_code ec;
  std::filesystem::path a = std::filesystem::absolute(p, ec);
  return (ec ? p : a).lexically_normal();
}

// Messages name files as the user would type them: relative to the working directory when below it.
std::string displayName(const std::filesystem::path& p) {
  std::error_code ec;
  const std::filesystem::path rel = std::filesystem::relative(p, ec);
  if (ec || rel.empty() || *rel.begin() == "..") return p.string();
  return rel.string();
}

std::string readText(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The renderer's rules (render/effect_library.cpp): the stage from the effect's key, includes of the
// embedded shader library ("lib/shading.glsl", ...) before the disk.
StageCompile compileStage(const std::filesystem::path& file, shader::Stage stage) {
  StageCompile s;
  s.stage = stage;
  s.file = file;
  s.source = readText(file);
  shader::CompileOptions options;
  options.stage = stage;
  options.reflect = false;
  options.fileName = displayName(file);
  options.virtualFiles = [](const std::string& path) -> std::optional<std::string> {
    std::string_view text = shaders::builtinText(path);
    if (text.empty()) return std::nullopt;
    return std::string(text);
  };
  s.compilation = shader::compileGlslFileDetailed(file, options);
  return s;
}

struct MeshMaker {
  const char* name;
  std::function<scene::Mesh()> make;
};

const std::vector<MeshMaker>& meshMakers() {
  static const std::vector<MeshMaker> makers = {
      {"sphere", [] { return scene::makeUvSphere(); }},   {"cube", [] { return scene::makeCube(); }},
      {"plane", [] { return scene::makePlane(); }},       {"torus", [] { return scene::makeTorus(); }},
      {"cylinder", [] { return scene::makeCylinder(); }}, {"cone", [] { return scene::makeCone(); }},
  };
  return makers;
}

std::string firstLine(const std::string& text) {
  return text.substr(0, text.find('\n'));
}

} // namespace

const std::vector<std::string>& builtinMeshNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& m : meshMakers()) n.emplace_back(m.name);
    return n;
  }();
  return names;
}

Result<scene::Mesh> builtinMesh(const std::string& name) {
  for (const auto& m : meshMakers())
    if (name == m.name) {
      scene::Mesh mesh = m.make();
      mesh.name = name;
      return mesh;
    }
  std::string valid;
  for (const auto& n : builtinMeshNames()) valid += (valid.empty() ? "" : ", ") + n;
  return makeError("--mesh " + name + ": unknown mesh (valid: " + valid + ", or a scene/glTF file)");
}

bool EffectCheck::ok() const {
  return errorCount() == 0;
}

size_t EffectCheck::errorCount() const {
  size_t n = 0;
  for (const auto& s : stages) n += s.compilation.errors.size();
  return n;
}

std::string EffectCheck::diagnostics() const {
  std::string out;
  for (const auto& s : stages) out += printDiagnostics(s.compilation.errors, displayName(s.file), s.source);
  return out;
}

std::vector<std::filesystem::path> EffectCheck::files() const {
  std::vector<std::filesystem::path> out{absoluteNormal(effect.file)};
  auto add = [&out](const std::filesystem::path& p) {
    const auto a = absoluteNormal(p);
    if (std::find(out.begin(), out.end(), a) == out.end()) out.push_back(a);
  };
  for (const auto& s : stages) {
    add(s.file);
    for (const auto& inc : s.compilation.spirv.includedFiles) add(inc);
  }
  return out;
}

Result<EffectCheck> checkEffect(const std::filesystem::path& effectFile) {
  auto effect = scene::loadEffect(effectFile);
  if (!effect) return effect.error();
  EffectCheck c;
  c.effect = std::move(*effect);
  c.effect.file = effectFile;
  c.stages.push_back(compileStage(c.effect.vertex, shader::Stage::Vertex));
  if (!c.effect.geometry.empty())
    c.stages.push_back(compileStage(c.effect.geometry, shader::Stage::Geometry));
  c.stages.push_back(compileStage(c.effect.fragment, shader::Stage::Fragment));
  return c;
}

Result<scene::Scene> effectScene(const std::filesystem::path& effectFile, const scene::Effect& effect,
                                 const EffectSubject& subject) {
  // The renderer loads effects by path (anything with a '/' or ending in .json): give it one that does
  // not depend on the working directory.
  const std::string effectKey = absoluteNormal(effectFile).string();
  if (!subject.scene.empty()) {
    auto loaded = scene::loadScene(subject.scene);
    if (!loaded) return loaded.error();
    if (loaded->materials.empty()) loaded->materials.emplace_back();
    for (auto& m : loaded->materials) m.effect = effectKey;
    for (auto& o : loaded->objects)
      if (o.material < 0) o.material = 0; // objects without a material take the effect too
    return loaded;
  }
  auto mesh = builtinMesh(subject.mesh);
  if (!mesh) return mesh.error();
  scene::Scene s;
  s.source = effectFile;
  s.meshes.push_back(std::move(*mesh));
  scene::Material m;
  m.name = effect.name;
  m.effect = effectKey;
  scene::applyEffectDefaults(effect, m);
  s.materials.push_back(m);
  scene::Object o;
  o.name = subject.mesh;
  o.mesh = 0;
  o.material = 0;
  s.objects.push_back(o);
  s.ambient = glm::vec3(0.05f);
  s.clearColor = glm::vec4(0.03f, 0.035f, 0.05f, 1.0f);
  // No camera and no light: the renderer frames the scene and uses its default light (render/camera_setup.h,
  // render/frame_plan.h), the same defaults `rtr render` gives a scene without them.
  return s;
}

EffectPlayer::EffectPlayer(render::Renderer& renderer, std::filesystem::path effectFile,
                           EffectSubject subject)
    : renderer_(renderer), file_(std::move(effectFile)), subject_(std::move(subject)) {
  watched_.push_back(absoluteNormal(file_));
}

EffectPlayer::Load EffectPlayer::reload() {
  return apply(checkEffect(file_));
}

EffectPlayer::Load EffectPlayer::apply(Result<EffectCheck> check) {
  Load load;
  if (!check) {
    load.message = load.errorLine = check.error().message;
    return load; // keep watching what the last attempt named: the JSON is the file to fix
  }
  watched_ = check->files();
  if (!check->ok()) {
    load.errors = check->errorCount();
    load.message = check->diagnostics();
    load.errorLine = firstLine(load.message);
    return load;
  }
  auto scene = effectScene(file_, check->effect, subject_);
  if (!scene) {
    load.message = load.errorLine = scene.error().message;
    return load;
  }
  effect_ = std::move(check->effect);
  scene_ = std::move(*scene);
  renderer_.reloadEffects();
  loaded_ = true;
  load.ok = true;
  return load;
}

Result<Image> EffectPlayer::render(const render::FrameOptions& frame, float time) {
  if (!loaded_) return makeError(file_.string() + ": no effect loaded");
  if (auto posed = scene::poseAt(scene_, time); !posed) return posed.error();
  return renderer_.render(scene_, frame);
}

Result<Image> EffectPlayer::render(const render::FrameOptions& frame, float time,
                                   const scene::Camera& camera) {
  if (!loaded_) return makeError(file_.string() + ": no effect loaded");
  if (auto posed = scene::poseAt(scene_, time); !posed) return posed.error();
  // The camera joins the scene for this frame only, so reloads and the scene's own cameras are untouched.
  render::FrameOptions f = frame;
  f.camera = int(scene_.cameras.size());
  scene_.cameras.push_back(camera);
  auto image = renderer_.render(scene_, f);
  scene_.cameras.pop_back();
  return image;
}

} // namespace rtr::playground
