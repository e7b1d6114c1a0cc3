#pragma once
// Shadertoy mode's GLSL: what is wrapped around a shader pasted from Shadertoy so that it runs unchanged.
//
// The user's file is compiled as it is; everything Shadertoy provides is given to glslang as its
// preamble (shader::CompileOptions::preamble), which glslang places after `#version 450` and before the
// file's first line, so every diagnostic keeps the line numbers of the user's file. The preamble holds:
//   - the uniform block of shadertoy_uniforms.h (set 0, binding 0; members are global names such as iTime),
//   - iChannel0..3 as sampler2D (set 0, bindings 1..4),
//   - `#define iGlobalTime iTime` and `#define texture2D texture` for shaders from before 2017,
//   - a prototype of mainImage and the fragment main() calling it: main() may precede mainImage's body,
//     so no text has to follow the user's.
// main() passes fragCoord = (gl_FragCoord.x, iResolution.y - gl_FragCoord.y): Shadertoy's origin is the
// bottom-left pixel corner with centres at .5, Vulkan's framebuffer origin is the top-left. The colour is
// written unchanged (no encode in the shader; a UNORM target stores it as given); alpha is written as 1,
// because Shadertoy shows the Image pass on an opaque canvas whatever alpha the shader leaves.
// Limits: a file with its own `#version` or `main` is refused by glslang (as by Shadertoy); `#extension`
// lines in the file follow the preamble's declarations, which glslang accepts for the extensions tried.
#include "shader/compiler.h"

#include <filesystem>
#include <string>

namespace rtr::playground {

inline constexpr uint32_t kUniformBinding = 0;
inline constexpr uint32_t kFirstChannelBinding = 1; // iChannelN at binding 1 + N
// The user's loose uniforms (`uniform float speed;`), gathered into one block: see user_uniforms.h.
inline constexpr uint32_t kUserUniformBinding = 6;

// How one pass is compiled beyond its own text (multipass mode, channel inputs).
//   cube[N]: iChannelN is declared samplerCube (a cube-map input) instead of sampler2D, as Shadertoy
//            declares each channel by what is bound to it.
//   common:  the multipass "Common" file, included at the end of the preamble (`#include "<absolute
//            path>"`), so its code precedes the pass's and its messages name it with its own line numbers.
struct PassOptions {
  bool cube[4] = {false, false, false, false};
  std::filesystem::path common; // empty: none
};

// The preamble text described above (all channels sampler2D, no common code).
const std::string& shadertoyPreamble();
// The same with one pass's options.
std::string shadertoyPreamble(const PassOptions& options);
// The vertex shader of the fullscreen triangle (no vertex buffers; gl_VertexIndex 0..2).
const std::string& fullscreenVertexSource();

// A compile that keeps the user's text, so diagnostics can quote the offending line.
struct ShadertoyCompile {
  std::string fileName; // as diagnostics name it (the path as given)
  std::string source;   // the user's text
  shader::Compilation compilation;
  bool ok() const { return compilation.ok(); }
};

// Compiles `source` (named `fileName` in messages) as a Shadertoy Image pass fragment shader.
ShadertoyCompile compileShadertoy(const std::string& source, const std::string& fileName,
                                  const PassOptions& options = {});
// Reads `path` first; an unreadable file gives one diagnostic "path: error: cannot read ...".
ShadertoyCompile compileShadertoyFile(const std::filesystem::path& path, const PassOptions& options = {});

} // namespace rtr::playground
