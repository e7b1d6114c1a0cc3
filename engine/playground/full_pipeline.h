#pragma once
// The playground's full-pipeline mode (rtr play EFFECT.json): an effect file (scene/effect.h: vertex,
// optional geometry and fragment shaders, the whole PipelineDesc state, parameter defaults) shown on a
// built-in mesh or a scene, drawn by render::Renderer like any material (no second renderer). Shaders see
// the engine interface of docs/effect-format.md (frame block, lights, material push constants).
//
// Hot reload: EffectPlayer::reload() re-reads the effect JSON and compiles its stages here first, with
// the renderer's include rules (the embedded shader library), so a broken edit is reported with the
// user's file:line:column and the renderer keeps its last good effect and pipelines; only a good edit
// makes the renderer drop them (Renderer::reloadEffects()). Limits: the check compiles each stage once
// more than the renderer does (the renderer compiles its own copy on the next frame); the effect's own
// params (other than the built-in material fields) are not passed to the shaders yet.
#include "core/image.h"
#include "core/result.h"
#include "render/renderer.h"
#include "scene/effect.h"
#include "scene/scene.h"
#include "shader/compiler.h"

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace rtr::playground {

// --mesh names: scene/meshes.h's shapes at their default sizes (a sphere of radius 0.5, a unit cube, ...).
const std::vector<std::string>& builtinMeshNames();
Result<scene::Mesh> builtinMesh(const std::string& name); // unknown: Error listing the names

// One stage of an effect, compiled as the renderer compiles it.
struct StageCompile {
  shader::Stage stage = shader::Stage::Vertex;
  std::filesystem::path file;
  std::string source; // the file's text, for the diagnostics' source lines ("" when unreadable)
  shader::Compilation compilation;
};

struct EffectCheck {
  scene::Effect effect;
  std::vector<StageCompile> stages; // vertex, geometry (when the effect has one), fragment
  bool ok() const;
  size_t errorCount() const;
  // Every stage's errors as compilers print them (file:line:column: error: message, the source line, a
  // caret; playground/diagnostic_print.h), each ending with a newline; "" when ok().
  std::string diagnostics() const;
  // What hot reload watches: the effect file, its stage files and their #included disk files (absolute).
  std::vector<std::filesystem::path> files() const;
};

// Reads the effect (a JSON or missing-file problem is the Error, one line: "file: $.path: message") and
// compiles each stage (compile errors are in the returned stages, not an Error).
Result<EffectCheck> checkEffect(const std::filesystem::path& effectFile);

// What the effect is drawn on: a built-in mesh (with a framing camera and the default light), or a
// scene/glTF file whose every material takes the effect (keeping its own colours, cameras and lights).
struct EffectSubject {
  std::string mesh = "sphere";
  std::filesystem::path scene; // non-empty: used instead of `mesh`
};

// The scene the effect is shown on. On a built-in mesh the material takes the effect's parameter
// defaults (base_color, specular, ...); the clear colour is a dark blue-grey.
Result<scene::Scene> effectScene(const std::filesystem::path& effectFile, const scene::Effect& effect,
                                 const EffectSubject& subject);

// A full-pipeline session on a renderer: load, reload on edits (last good kept on failure), frames.
class EffectPlayer {
public:
  struct Load {
    bool ok = false;
    size_t errors = 0;     // compile errors (0 for a JSON error)
    std::string message;   // why not ok: the printed diagnostics, or the one-line JSON error
    std::string errorLine; // the first line of `message` (file:line:column: ... or file: $.path: ...)
  };

  EffectPlayer(render::Renderer& renderer, std::filesystem::path effectFile, EffectSubject subject);

  // Reads the effect and its shaders again (the first call loads them). Success: the new effect and
  // scene are current and the renderer's cached copies are dropped. Failure: nothing changes (the last
  // good effect keeps rendering), the returned Load says why.
  Load reload();
  // reload() with a check the caller already made (rtr play checks the effect before it opens a device).
  Load apply(Result<EffectCheck> check);
  bool loaded() const { return loaded_; } // some load has succeeded

  // Renders the current effect (the scene posed at `time` seconds); Error before a successful load.
  Result<Image> render(const render::FrameOptions& frame, float time = 0.0f);
  // The same from `camera` instead of the scene's choice (the window's orbit camera).
  Result<Image> render(const render::FrameOptions& frame, float time, const scene::Camera& camera);
  // The scene the effect is shown on (for the window's framing and camera bounds).
  const scene::Scene& scene() const { return scene_; }

  // The files of the last load attempt (also a failed one, so fixing an included file reloads).
  const std::vector<std::filesystem::path>& watchedFiles() const { return watched_; }
  const scene::Effect& effect() const { return effect_; }

private:
  render::Renderer& renderer_;
  std::filesystem::path file_;
  EffectSubject subject_;
  scene::Effect effect_;
  scene::Scene scene_;
  std::vector<std::filesystem::path> watched_;
  bool loaded_ = false;
};

} // namespace rtr::playground
