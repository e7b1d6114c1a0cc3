#pragma once
// The user's own uniforms in the playground: loose declarations such as `uniform float speed;` in a
// Shadertoy file (which Vulkan GLSL refuses and GL-era tools accept). The compile gathers them through
// glslang's relaxed Vulkan rules (shader::CompileOptions::relaxedUniforms = userUniformBlock()) into one
// std140 block, set 0, binding kUserUniformBinding (shadertoy_source.h), named kUserUniformBlockName.
// This file turns that block's reflection into a list of editable values (sliders, colour pickers: see
// app/user_uniforms_ui.h) and packs them into the bytes the pass uploads:
//
//   auto compiled = compileShadertoyFile(path);               // relaxed uniforms on
//   uniforms.update(compiled.compilation.spirv.reflection, compiled.source);
//   pass->render(inputs, uniforms.pack(), readback);          // bytes for set 0, binding 6
//
// Hints come from a trailing comment on the declaration line, in the user's main file:
//   uniform float speed;   // 0.0, 10.0            slider range [0, 10]
//   uniform float speed;   // 0.0, 10.0, 2.5       ... and its default value
//   uniform vec3 tint;     // color                colour picker (vec3/vec4), default white
//   uniform vec3 tint;     // color 1.0, 0.5, 0.2  ... with a default
//   uniform bool on;       // 1                    a bool's default (checkbox)
// Without a hint: float range [0, 1], int/uint [0, 10], default 0 clamped into the range (a matrix
// defaults to identity). Any other comment is ordinary text and ignored.
//
// Reloads: update() keeps, by name, every value the user edited (set() or the UI) whose GLSL type is
// unchanged; a changed type, or a value never edited, takes the file's (possibly new) default, so editing
// a hint's default in the file shows on the next reload.
// Limits: scalars and vectors of float/int/uint/bool and column-major float matrices are offered; loose
// arrays, structs, doubles and row-major matrices are listed in skipped() and stay zero in the block
// (glslang 12 reflects a wrong array stride for this block). Values are held as float, so int values
// beyond 2^24 are not exact. Hints are read from the main file only (a uniform declared in an #included
// file gets the defaults).
#include "shader/compiler.h"
#include "shader/reflection.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace rtr::playground {

inline constexpr const char* kUserUniformBlockName = "rtr_UserUniforms";

// What compileShadertoy gives shader::CompileOptions::relaxedUniforms: set 0, binding kUserUniformBinding,
// named kUserUniformBlockName.
shader::CompileOptions::GlobalUniformBlock userUniformBlock();

struct UserUniform {
  std::string name;
  shader::ValueType type; // scalar: Float, Int, UInt or Bool; components 1..4; columns > 1 for a matrix
  uint32_t offset = 0;    // bytes from the start of the block (std140; a matrix column is 16 bytes)
  bool color = false;     // "// color" hint on a vec3/vec4
  float min = 0.0f, max = 1.0f;
  std::array<float, 16> value{};        // components; a matrix column-major (column c, row r at c*rows + r)
  std::array<float, 16> defaultValue{}; // the file's default, for a "reset" button
  bool edited = false;                  // set by the user: kept across reloads

  int count() const { return int(type.components) * int(type.columns); }
  bool isBool() const { return type.scalar == shader::ScalarType::Bool; }
  bool isInteger() const {
    return type.scalar == shader::ScalarType::Int || type.scalar == shader::ScalarType::UInt;
  }
};

class UserUniforms {
public:
  // Rebuilds the list from a successful compile's reflection (no user block: the list empties) and the
  // main file's text (for hints). Edited values survive as described above.
  void update(const shader::Reflection& reflection, const std::string& source);

  const std::vector<UserUniform>& uniforms() const { return uniforms_; }
  std::vector<UserUniform>& uniforms() { return uniforms_; }
  const UserUniform* find(std::string_view name) const;

  // Sets a uniform's components (count() values) and marks it edited. False when there is no such
  // uniform or the count differs; nothing changes then.
  bool set(std::string_view name, std::span<const float> values);

  uint32_t blockSize() const { return blockSize_; } // 0 when the shader declares no loose uniform
  // The block's std140 bytes (blockSize() of them; empty when 0): each value converted to its type
  // (int rounded, bool as 0/1), everything else zero.
  std::vector<std::byte> pack() const;
  // Loose uniforms that are not offered, with the reason: "weights: arrays are not offered".
  const std::vector<std::string>& skipped() const { return skipped_; }

private:
  std::vector<UserUniform> uniforms_;
  std::vector<std::string> skipped_;
  uint32_t blockSize_ = 0;
};

} // namespace rtr::playground
