#pragma once
// Internal: builds a Reflection from a linked glslang program (see reflection.h).
#include "shader/reflection.h"
#include "shader/stage.h"

namespace glslang {
class TProgram;
}

namespace rtr::shader::detail {

// Runs glslang's buildReflection on `program` (linked, still alive, on the compiling thread).
// Returns false if glslang could not build it.
bool reflectProgram(glslang::TProgram& program, Stage stage, Reflection& out);

} // namespace rtr::shader::detail
