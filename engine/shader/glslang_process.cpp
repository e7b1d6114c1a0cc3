#include "shader/glslang_process.h"

#include <glslang/Public/ShaderLang.h>

namespace rtr::shader::detail {
namespace {

class GlslangProcess {
public:
  GlslangProcess() : ok_(glslang::InitializeProcess()) {}
  ~GlslangProcess() {
    if (ok_) glslang::FinalizeProcess();
  }
  GlslangProcess(const GlslangProcess&) = delete;
  GlslangProcess& operator=(const GlslangProcess&) = delete;
  bool ok() const { return ok_; }

private:
  bool ok_;
};

} // namespace

bool ensureGlslangProcess() {
  static const GlslangProcess process;
  return process.ok();
}

} // namespace rtr::shader::detail
