#include "playground/multipass_compile.h"

#include "playground/diagnostic_print.h"

namespace rtr::playground {

bool MultipassCompile::ok() const {
  for (const auto& p : passes)
    if (p && !p->ok()) return false;
  return true;
}

size_t MultipassCompile::errorCount() const {
  size_t n = 0;
  for (const auto& p : passes)
    if (p) n += p->compilation.errors.size();
  return n;
}

std::string MultipassCompile::diagnostics() const {
  std::string out;
  for (const auto& p : passes)
    if (p && !p->ok()) out += printDiagnostics(p->compilation.errors, p->fileName, p->source);
  return out;
}

PassOptions passOptions(const MultipassDesc& desc, int pass) {
  PassOptions o;
  for (int c = 0; c < 4; ++c) o.cube[c] = desc.passes[pass].channels[c].type == ChannelType::Cube;
  o.common = desc.common;
  return o;
}

MultipassCompile compileMultipass(const MultipassDesc& desc) {
  MultipassCompile out;
  for (int p = 0; p < kPassCount; ++p)
    if (desc.passes[p].present)
      out.passes[p] = compileShadertoyFile(desc.passes[p].file, passOptions(desc, p));
  return out;
}

uint32_t userUniformBytes(const shader::Compilation& compilation) {
  for (const auto& b : compilation.spirv.reflection.uniformBlocks)
    if (b.set == 0 && b.binding == kUserUniformBinding) return b.size;
  return 0;
}

MultipassProgram makeProgram(const MultipassDesc& desc, const MultipassCompile& compiled) {
  MultipassProgram program;
  program.desc = desc;
  for (int p = 0; p < kPassCount; ++p) {
    if (!compiled.passes[p]) continue;
    program.spirv[p] = compiled.passes[p]->compilation.spirv.words;
    program.userUniformBytes[p] = userUniformBytes(compiled.passes[p]->compilation);
  }
  return program;
}

} // namespace rtr::playground
