#include "render/effect_library.h"

#include "shader/compiler.h"
#include "shaders/builtin.h"

#include <fstream>
#include <sstream>

namespace rtr::render {
namespace {

Result<std::vector<uint32_t>> builtinStage(const std::filesystem::path& file) {
  auto words = shaders::builtinSpirv(file.filename().string());
  if (words.empty())
    return makeError("built-in shader '" + file.filename().string() + "' is missing from this build");
  return std::vector<uint32_t>(words.begin(), words.end());
}

Result<std::vector<uint32_t>> compileStage(const std::filesystem::path& file, shader::Stage stage) {
  shader::CompileOptions options;
  options.stage = stage;
  options.virtualFiles = [](const std::string& path) -> std::optional<std::string> {
    std::string_view text = shaders::builtinText(path);
    if (text.empty()) return std::nullopt;
    return std::string(text);
  };
  shader::Compilation c = shader::compileGlslFileDetailed(file, options);
  if (!c.ok()) {
    // One line for the CLI: the first diagnostic, with a count of the rest.
    std::string line = shader::formatDiagnostic(c.errors.front());
    if (c.errors.size() > 1) line += " (and " + std::to_string(c.errors.size() - 1) + " more)";
    return makeError(line);
  }
  return std::move(c.spirv.words);
}

Result<std::unique_ptr<LoadedEffect>> loadBuiltin(const std::string& name) {
  const std::string key = "effects/" + name + ".json";
  std::string_view text = shaders::builtinText(key);
  if (text.empty()) return makeError("unknown built-in effect '" + name + "'");
  auto effect = scene::parseEffect(std::string(text), "shaders/" + key);
  if (!effect) return effect.error();
  auto out = std::make_unique<LoadedEffect>();
  out->effect = std::move(*effect);
  auto vs = builtinStage(out->effect.vertex);
  if (!vs) return vs.error();
  out->vertex = std::move(*vs);
  auto fs = builtinStage(out->effect.fragment);
  if (!fs) return fs.error();
  out->fragment = std::move(*fs);
  if (!out->effect.geometry.empty()) {
    auto gs = builtinStage(out->effect.geometry);
    if (!gs) return gs.error();
    out->geometry = std::move(*gs);
  }
  return out;
}

Result<std::unique_ptr<LoadedEffect>> loadFile(const std::string& path) {
  auto effect = scene::loadEffect(path);
  if (!effect) return effect.error();
  auto out = std::make_unique<LoadedEffect>();
  out->effect = std::move(*effect);
  auto vs = compileStage(out->effect.vertex, shader::Stage::Vertex);
  if (!vs) return vs.error();
  out->vertex = std::move(*vs);
  auto fs = compileStage(out->effect.fragment, shader::Stage::Fragment);
  if (!fs) return fs.error();
  out->fragment = std::move(*fs);
  if (!out->effect.geometry.empty()) {
    auto gs = compileStage(out->effect.geometry, shader::Stage::Geometry);
    if (!gs) return gs.error();
    out->geometry = std::move(*gs);
  }
  return out;
}

} // namespace

Result<const LoadedEffect*> EffectLibrary::get(const std::string& nameOrPath) {
  if (auto it = effects_.find(nameOrPath); it != effects_.end())
    return static_cast<const LoadedEffect*>(it->second.get());
  const bool isFile = nameOrPath.find('/') != std::string::npos || nameOrPath.ends_with(".json");
  auto loaded = isFile ? loadFile(nameOrPath) : loadBuiltin(nameOrPath);
  if (!loaded) return loaded.error();
  const LoadedEffect* ptr = loaded->get();
  effects_.emplace(nameOrPath, std::move(*loaded));
  return ptr;
}

} // namespace rtr::render
