#pragma once
// A guard for glslang 12 (Debian 12's glslang-dev): with Vulkan's relaxed rules
// (CompileOptions::relaxedUniforms), a loose uniform declared twice with different types
// (`uniform vec4 a; uniform vec3 a;`) makes TParseContextBase::growGlobalUniformBlock dereference a null
// pointer, a segmentation fault inside glslang (found by the shadertoy fuzz harness,
// tests/fuzz/corpus/shadertoy/bug-uniform-retype.glsl). The compiler scans the source for that case first
// and reports it as a normal error instead of calling glslang.
// The scan is lexical: comments and preprocessor lines are skipped, braces tracked, and only declarations
// at global scope that start with `uniform` (after any layout(...) and precision qualifiers) and are not
// blocks are read. Limits: declarations made by macros or in #included files are not seen (glslang would
// still crash on such a redeclaration); array sizes are not compared.
#include "shader/diagnostic.h"

#include <optional>
#include <string>

namespace rtr::shader {

// The first loose uniform that redeclares an earlier one with another type, as an error located at the
// redeclaration ("'a' : loose uniform redeclared as vec3 (declared vec4 on line 1)"), or nothing. The
// preamble's declarations count too (a Shadertoy file's `uniform vec4 iChannel3;` meets the preamble's
// sampler2D; found by the fuzzer as bug-uniform-retype-preamble.glsl).
std::optional<Diagnostic> findLooseUniformRetype(const std::string& preamble, const std::string& source,
                                                 const std::string& fileName);

} // namespace rtr::shader
