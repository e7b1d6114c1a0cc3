// Effect files (note §3.8, docs/effect-format.md): shader paths, pipeline state, parameter defaults.
#include "scene/effect.h"
#include "scene/effect_state_json.h"
#include "scene/json_reader.h"

#include <cctype>
#include <system_error>

namespace rtr::scene {

using json::ObjectReader;
using json::Value;

namespace {

bool isIdentifier(const std::string& s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  return true;
}

// Shader paths are relative to the effect file (absolute paths are kept).
bool readShaderPath(const ObjectReader& o, std::string_view key, const std::filesystem::path& dir,
                    std::filesystem::path& out) {
  auto v = o.get(key);
  if (!v) return true;
  std::string s;
  if (!v->read(s)) return false;
  if (s.empty()) return v->fail("must not be empty");
  const std::filesystem::path p(s);
  out = (p.is_absolute() || dir.empty() ? p : dir / p).lexically_normal();
  return true;
}

bool readParams(const Value& v, std::map<std::string, std::vector<float>>& params) {
  if (!v.isObject()) return v.expected("an object of named parameters");
  for (const auto& item : v.json().items()) {
    const Value p(v.doc(), item.value(), json::memberPath(v.path(), item.key()));
    // Parameters become shader-visible names, so they must be GLSL identifiers.
    if (!isIdentifier(item.key()))
      return p.fail("parameter names must be identifiers ([A-Za-z_][A-Za-z0-9_]*)");
    std::vector<float> values;
    if (p.isNumber()) {
      values.resize(1);
      if (!p.read(values[0])) return false;
    } else if (p.isArray() && p.size() >= 1 && p.size() <= 4) {
      values.resize(p.size());
      if (!p.readFloats(values.data(), values.size())) return false;
    } else if (p.isArray()) {
      return p.fail("expected 1 to 4 numbers, got an array of " + std::to_string(p.size()));
    } else {
      return p.expected("a number or an array of 1 to 4 numbers");
    }
    params[item.key()] = std::move(values);
  }
  return true;
}

bool readEffect(const Value& root, const std::filesystem::path& dir, Effect& e) {
  auto o =
      ObjectReader::open(root, {"name", "description", "vertex", "geometry", "fragment", "state", "params"});
  if (!o) return false;
  std::string description;
  if (!o->require("vertex") || !o->require("fragment") || !o->opt("name", e.name) ||
      !o->opt("description", description) || !readShaderPath(*o, "vertex", dir, e.vertex) ||
      !readShaderPath(*o, "geometry", dir, e.geometry) || !readShaderPath(*o, "fragment", dir, e.fragment))
    return false;
  if (auto s = o->get("state"); s && !detail::readPipelineState(*s, e.state)) return false;
  if (auto p = o->get("params"); p && !readParams(*p, e.params)) return false;
  return true;
}

} // namespace

Result<Effect> parseEffect(const std::string& jsonText, const std::filesystem::path& file) {
  auto parsed = json::parse(jsonText, file);
  if (!parsed) return parsed.error();
  json::Document doc(file);
  Effect e;
  e.file = file;
  e.name = file.stem().string();
  std::filesystem::path dir;
  if (!file.empty()) {
    std::error_code ec;
    const std::filesystem::path abs = std::filesystem::absolute(file, ec);
    dir = (ec ? file : abs).lexically_normal().parent_path();
  }
  if (!readEffect(Value(doc, *parsed, "$"), dir, e)) return doc.error();
  return e;
}

// Unlike parseEffect (which also serves embedded built-ins), loading from disk checks that the shader files
// exist, so a typo in a path is reported against the effect file rather than by the shader compiler.
Result<Effect> loadEffect(const std::filesystem::path& file) {
  auto text = json::readTextFile(file);
  if (!text) return text.error();
  auto effect = parseEffect(*text, file);
  if (!effect) return effect;
  const std::pair<const char*, const std::filesystem::path*> shaders[] = {
      {"vertex", &effect->vertex}, {"geometry", &effect->geometry}, {"fragment", &effect->fragment}};
  for (const auto& [key, path] : shaders) {
    std::error_code ec;
    if (!path->empty() && !std::filesystem::is_regular_file(*path, ec))
      return makeError(file.string() + ": $." + key + ": no such file '" + path->string() + "'");
  }
  return effect;
}

} // namespace rtr::scene
