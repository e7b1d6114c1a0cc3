#pragma once
// Runtime GLSL -> SPIR-V through glslang 12, for effect files and the shader playground.
// (Built-in shaders are compiled at build time; see shaders/CMakeLists.txt.)
//
// Target: Vulkan 1.3 / SPIR-V 1.6, GLSL 450 when the source has no #version, Vulkan GLSL rules.
// #include works without the user enabling GL_GOOGLE_include_directive (see include_resolver.h for
// the search order). Defines and the preamble are given to glslang as its preamble, so reported
// line numbers stay those of the user's file.
//
// Diagnostics name the user's file (fileName, or "<source>"), an included file by the name the resolver
// gave it, "<preamble>" with the line inside CompileOptions::preamble, or "<define NAME=VALUE>".
//
// Thread safety: compiles may run concurrently on any threads; each call owns its glslang objects, and
// glslang is initialised once per process (glslang_process.h). Nothing here aborts: every failure
// comes back as diagnostics.
//
// Specialization constants (`layout(constant_id = N) const ...`) compile as such; the caller supplies
// their values through VkSpecializationInfo when creating the pipeline. Nothing to do here.
#include "core/result.h"
#include "shader/diagnostic.h"
#include "shader/include_resolver.h"
#include "shader/reflection.h"
#include "shader/stage.h"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace rtr::shader {

constexpr uint32_t kSpirvMagic = 0x07230203;

struct CompileOptions {
  std::optional<Stage> stage; // required by compileGlsl; compileGlslFile derives it from the path if unset
  std::string fileName;       // name in messages ("<source>" if empty); compileGlslFile: the path by default
  // Where "x" includes of the main source are looked for first. Default: fileName's directory (the
  // current directory for a bare name); compileGlslFile: the file's directory, whatever fileName says.
  std::optional<std::filesystem::path> sourceDir;
  std::vector<std::filesystem::path> includeDirs; // searched in order, after the including file's dir
  VirtualFileProvider virtualFiles;               // built-in text, e.g. "rtr/shading.glsl"
  std::vector<std::pair<std::string, std::string>> defines; // {"NAME", "VALUE"} -> #define NAME VALUE
  std::string preamble;     // text seen before the source; messages about it say "<preamble>:line"
  int defaultVersion = 450; // when the source has no #version
  bool debugInfo = false;   // OpLine/OpSource debug info (glslangValidator -g)
  bool reflect = true;      // fill Spirv::reflection
  // Loose uniforms (`uniform float speed;` outside any block, as GL and Shadertoy-style tools allow and
  // Vulkan GLSL refuses): when set, glslang's relaxed Vulkan rules gather them, in declaration order, into
  // one std140 uniform block called `name` at (set, binding); the reflection lists it among uniformBlocks
  // with the loose names as its members. The block exists only when the shader declares such a uniform.
  // Limits: relaxed rules also accept other GL-isms (e.g. atomic_uint outside a block); loose opaque
  // uniforms (samplers) are not moved and keep whatever binding they declare (0 when none).
  struct GlobalUniformBlock {
    uint32_t set = 0;
    uint32_t binding = 0;
    std::string name = "rtr_GlobalUniforms";
  };
  std::optional<GlobalUniformBlock> relaxedUniforms;
};

struct Spirv {
  std::vector<uint32_t> words; // starts with kSpirvMagic
  std::string log;             // formatted warnings, one per line; often empty
  std::vector<Diagnostic> warnings;
  std::vector<std::filesystem::path> includedFiles; // disk files #included, absolute, each once
  std::vector<std::string> includedVirtualFiles;    // virtual files #included, each once
  Reflection reflection;
};

// Everything a compile produced, also when it failed: the playground shows `errors` and keeps watching
// `spirv.includedFiles` (filled as far as parsing got), so fixing an included file triggers a rebuild.
struct Compilation {
  Spirv spirv;                    // words empty unless ok()
  std::vector<Diagnostic> errors; // empty exactly when the compile succeeded
  bool ok() const { return errors.empty(); }
};

Compilation compileGlslDetailed(const std::string& source, const CompileOptions& options);
// Reads `path`; a missing or unreadable file is an error naming the path.
Compilation compileGlslFileDetailed(const std::filesystem::path& path, CompileOptions options);

// The same, with the errors as one Error: one formatDiagnostic line per error ("file:line:column: error:
// message", or "file: error: message" without a location), the first error first.
Result<Spirv> compileGlsl(const std::string& source, const CompileOptions& options);
Result<Spirv> compileGlslFile(const std::filesystem::path& path, CompileOptions options);

} // namespace rtr::shader
