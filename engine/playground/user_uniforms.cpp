#include "playground/user_uniforms.h"

#include "playground/shadertoy_source.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <map>
#include <optional>
#include <sstream>

namespace rtr::playground {
namespace {

struct Hint {
  bool color = false;
  std::vector<float> numbers; // range then defaults, or (after "color") defaults
};

bool isIdentChar(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
}

// Words and numbers of a hint comment: separators are commas and spaces. nullopt when some token is
// neither a number nor the word "color" first: an ordinary comment.
std::optional<Hint> parseHint(std::string text) {
  for (char& c : text)
    if (c == ',') c = ' ';
  std::istringstream in(text);
  Hint h;
  bool first = true;
  for (std::string tok; in >> tok; first = false) {
    if (first && (tok == "color" || tok == "colour")) {
      h.color = true;
      continue;
    }
    char* end = nullptr;
    const float v = std::strtof(tok.c_str(), &end);
    if (end != tok.c_str() + tok.size() || !std::isfinite(v)) return std::nullopt;
    h.numbers.push_back(v);
  }
  if (!h.color && h.numbers.empty()) return std::nullopt;
  return h;
}

// Hints by uniform name, from lines "uniform [precision] TYPE a[, b...]; // hint" of the main file.
std::map<std::string, Hint, std::less<>> readHints(const std::string& source) {
  std::map<std::string, Hint, std::less<>> hints;
  std::istringstream in(source);
  for (std::string line; std::getline(in, line);) {
    const size_t comment = line.find("//");
    if (comment == std::string::npos) continue;
    std::string code = line.substr(0, comment);
    const size_t u = code.find("uniform");
    const size_t semi = code.rfind(';');
    if (u == std::string::npos || semi == std::string::npos || semi < u) continue;
    if (u > 0 && isIdentChar(code[u - 1])) continue;
    std::string decl = code.substr(u + 7, semi - u - 7);
    if (decl.empty() || isIdentChar(decl[0]) || decl.find_first_of("{}()=[") != std::string::npos) continue;
    for (char& c : decl)
      if (c == ',') c = ' ';
    std::istringstream words(decl);
    std::vector<std::string> tokens;
    for (std::string w; words >> w;) tokens.push_back(w);
    // tokens: [precision] type name...
    size_t first = 1;
    if (!tokens.empty() && (tokens[0] == "lowp" || tokens[0] == "mediump" || tokens[0] == "highp")) first = 2;
    auto hint = parseHint(line.substr(comment + 2));
    if (!hint) continue;
    for (size_t i = first; i < tokens.size(); ++i) hints[tokens[i]] = *hint;
  }
  return hints;
}

// Why a member is not offered, or "" when it is.
std::string unsupportedReason(const shader::BlockMember& m) {
  if (m.arraySize > 0 || m.runtimeArray) return "arrays are not offered";
  const shader::ScalarType s = m.type.scalar;
  if (s != shader::ScalarType::Float && s != shader::ScalarType::Int && s != shader::ScalarType::UInt &&
      s != shader::ScalarType::Bool)
    return m.type.glsl + " is not offered";
  if (m.type.columns > 1 && (s != shader::ScalarType::Float || m.rowMajor))
    return "only column-major float matrices are offered";
  if (m.type.components < 1 || m.type.components > 4 || m.type.columns > 4) return "unexpected shape";
  return "";
}

UserUniform fromMember(const shader::BlockMember& m, const Hint* hint) {
  UserUniform u;
  u.name = m.name;
  u.type = m.type;
  u.offset = m.offset;
  const bool vector = m.type.columns == 1 && (m.type.components == 3 || m.type.components == 4);
  u.color = hint && hint->color && vector && m.type.scalar == shader::ScalarType::Float;
  if (u.isInteger()) u.max = 10.0f;
  if (u.isBool()) u.max = 1.0f;
  std::vector<float> defaults;
  if (hint) {
    defaults = hint->numbers;
    if (!hint->color && !u.isBool() && hint->numbers.size() >= 2) {
      u.min = std::min(hint->numbers[0], hint->numbers[1]);
      u.max = std::max(hint->numbers[0], hint->numbers[1]);
      defaults.erase(defaults.begin(), defaults.begin() + 2);
    } else if (!hint->color && !u.isBool()) {
      defaults.clear(); // a lone number is not a range
    }
  }
  const int n = u.count();
  for (int i = 0; i < n; ++i) {
    float v = 0.0f;
    if (!defaults.empty())
      v = defaults.size() == 1 ? defaults[0] : i < int(defaults.size()) ? defaults[size_t(i)] : 0.0f;
    else if (u.color)
      v = 1.0f;
    else if (m.type.columns > 1)
      v = i / m.type.components == i % m.type.components ? 1.0f : 0.0f; // identity
    else
      v = std::clamp(0.0f, u.min, u.max);
    if (u.isBool()) v = v != 0.0f ? 1.0f : 0.0f;
    u.defaultValue[size_t(i)] = v;
  }
  u.value = u.defaultValue;
  return u;
}

// One component at `offset`, converted to the uniform's scalar type.
void store(std::vector<std::byte>& out, uint32_t offset, const UserUniform& u, float v) {
  unsigned char bytes[4];
  if (u.type.scalar == shader::ScalarType::Float) {
    std::memcpy(bytes, &v, 4);
  } else if (u.type.scalar == shader::ScalarType::Int) {
    const int32_t x = int32_t(std::lround(std::clamp(v, -2147483648.0f, 2147483520.0f)));
    std::memcpy(bytes, &x, 4);
  } else {
    const uint32_t x =
        u.isBool() ? uint32_t(v != 0.0f) : uint32_t(std::llround(std::clamp(v, 0.0f, 4294967040.0f)));
    std::memcpy(bytes, &x, 4);
  }
  if (offset + 4 <= out.size()) std::memcpy(out.data() + offset, bytes, 4);
}

} // namespace

shader::CompileOptions::GlobalUniformBlock userUniformBlock() {
  return {0, kUserUniformBinding, kUserUniformBlockName};
}

void UserUniforms::update(const shader::Reflection& reflection, const std::string& source) {
  std::vector<UserUniform> old = std::move(uniforms_);
  uniforms_.clear();
  skipped_.clear();
  blockSize_ = 0;
  const shader::Block* block = reflection.findUniformBlock(kUserUniformBlockName);
  if (!block) return;
  blockSize_ = block->size;
  const auto hints = readHints(source);
  for (const shader::BlockMember& m : block->members) {
    if (std::string why = unsupportedReason(m); !why.empty()) {
      skipped_.push_back(m.name + ": " + why);
      continue;
    }
    auto h = hints.find(m.name);
    UserUniform u = fromMember(m, h == hints.end() ? nullptr : &h->second);
    for (const UserUniform& o : old)
      if (o.name == u.name && o.type.glsl == u.type.glsl && o.edited) {
        u.value = o.value;
        u.edited = true;
      }
    uniforms_.push_back(std::move(u));
  }
}

const UserUniform* UserUniforms::find(std::string_view name) const {
  for (const UserUniform& u : uniforms_)
    if (u.name == name) return &u;
  return nullptr;
}

bool UserUniforms::set(std::string_view name, std::span<const float> values) {
  for (UserUniform& u : uniforms_) {
    if (u.name != name) continue;
    if (int(values.size()) != u.count()) return false;
    std::copy(values.begin(), values.end(), u.value.begin());
    u.edited = true;
    return true;
  }
  return false;
}

std::vector<std::byte> UserUniforms::pack() const {
  std::vector<std::byte> out(blockSize_, std::byte{0});
  for (const UserUniform& u : uniforms_) {
    const int rows = u.type.components;
    for (int c = 0; c < int(u.type.columns); ++c)
      for (int r = 0; r < rows; ++r) {
        // std140: a matrix column takes a vec4 slot (16 bytes) whatever its row count.
        const uint32_t at = u.offset + uint32_t(c) * 16u + uint32_t(r) * 4u;
        store(out, at, u, u.value[size_t(c * rows + r)]);
      }
  }
  return out;
}

} // namespace rtr::playground
