#pragma once
// Compiling a multipass description: each present pass as a Shadertoy pass (shadertoy_source.h) with its
// channel kinds (samplerCube for cube channels) and the Common file, keeping every pass's compile so
// diagnostics can quote the user's lines; then the program multipass.h runs.
#include "playground/multipass.h"
#include "playground/shadertoy_source.h"

#include <array>
#include <optional>
#include <string>

namespace rtr::playground {

struct MultipassCompile {
  std::array<std::optional<ShadertoyCompile>, kPassCount> passes; // present passes only
  bool ok() const;
  // Every failing pass's messages as printDiagnostics prints them (source line and caret).
  std::string diagnostics() const;
  size_t errorCount() const;
};

PassOptions passOptions(const MultipassDesc& desc, int pass);
MultipassCompile compileMultipass(const MultipassDesc& desc);
// The program of a successful compile (SPIR-V and user-block sizes); channel textures must be loaded in
// `desc` before Multipass::create.
MultipassProgram makeProgram(const MultipassDesc& desc, const MultipassCompile& compiled);

// The size of the user-uniform block (set 0, kUserUniformBinding) a compile declares, 0 when none.
uint32_t userUniformBytes(const shader::Compilation& compilation);

} // namespace rtr::playground
