#pragma once
// ImGui widgets for the playground's user uniforms (playground/user_uniforms.h): a slider per float or
// int value over its hinted range (default [0, 1] / [0, 10]), a colour picker for a `// color` vec3/vec4,
// a checkbox per bool component, a drag field per matrix column. Every edit goes through
// UserUniforms::set, so the value is marked edited and survives the next reload (by name, while its type
// stays); an edited value gets a "reset" button back to the file's default (which is then followed again
// on reloads). Limits: call between ImGui::Begin/End of some window; labels are the uniform names, so two
// passes' uniforms of one name need their own ImGui ID scope (drawProgramUniforms gives each pass one).
#include "playground/program_load.h"
#include "playground/user_uniforms.h"

namespace rtr::app {

// The widgets of one pass's uniforms, plus a line per skipped one. True when a value changed this frame.
bool drawUserUniforms(playground::UserUniforms& uniforms);

// Every pass's uniforms under its pass name ("Image", "Buffer A", ...; no heading when only one pass has
// any) and re-packs the bytes when something changed. True when a value changed this frame.
bool drawProgramUniforms(playground::ProgramUniforms& uniforms);

} // namespace rtr::app
