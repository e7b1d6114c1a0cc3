// Shadertoy sources through the playground's source assembly and glslang (playground/shadertoy_source.h),
// as `rtr play shader.glsl` compiles them, then the user-uniform reflection the window's panel is built from
// (ProgramUniforms). No Vulkan device is involved. Contract checked: a successful compile has SPIR-V and
// no errors; a failed one has errors, each a located, non-empty one-line message.
#include "fuzz_support.h"
#include "playground/program_load.h"
#include "playground/shadertoy_source.h"

#include <string>

using namespace rtr;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string source(reinterpret_cast<const char*>(data), size);
  // The file name only matters to #include "x" (resolved beside it) and to messages.
  const std::string file = (fuzz::tempDir() / "shader.glsl").string();
  playground::ShadertoyCompile compiled = playground::compileShadertoy(source, file);
  const auto& c = compiled.compilation;
  if (c.ok()) {
    if (c.spirv.words.empty() || c.spirv.words[0] != shader::kSpirvMagic)
      fuzz::fail("compileShadertoy", "a successful compile without SPIR-V");
    playground::MultipassCompile program;
    program.passes[playground::kImagePass] = std::move(compiled);
    playground::ProgramUniforms uniforms;
    uniforms.update(program);
    uniforms.pack();
    return 0;
  }
  if (!c.spirv.words.empty()) fuzz::fail("compileShadertoy", "a failed compile with SPIR-V");
  for (const auto& d : c.errors) {
    if (d.file.empty()) fuzz::fail("compileShadertoy", "an error naming no file: " + d.message);
    fuzz::checkOneLine(d.message, "compileShadertoy error");
    fuzz::checkOneLine(shader::formatDiagnostic(d), "compileShadertoy formatted error");
  }
  return 0;
}
