#pragma once
// glslang's process-wide state (built-in symbol tables) is set up once, on the first compile, by a
// function-local static whose destructor calls glslang::FinalizeProcess at exit. C++ runs that
// initialisation exactly once even when two threads compile first at the same time.
// Limit: threads still compiling when main() returns race the finaliser; join them before exit.
namespace rtr::shader::detail {

// True when glslang is initialised (the same answer on every call).
bool ensureGlslangProcess();

} // namespace rtr::shader::detail
