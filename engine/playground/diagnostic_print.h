#pragma once
// Compiler messages as compilers print them: "file:line:column: error: message", then the offending
// source line and a caret under the column. Tabs before the column are kept in the caret line so the
// caret lines up in a terminal whatever its tab width.
// Limits: the source line is quoted only for messages about the file whose text is given (an included
// file's messages print the first line alone); a column beyond the line's end puts the caret after it.
#include "shader/diagnostic.h"

#include <string>
#include <vector>

namespace rtr::playground {

// One message: its formatDiagnostic line, plus "\n<source line>\n<caret line>" when `file` is the
// message's file and its line exists in `text`. No trailing newline.
std::string printDiagnostic(const shader::Diagnostic& d, const std::string& file, const std::string& text);
// Every message, each ending with a newline.
std::string printDiagnostics(const std::vector<shader::Diagnostic>& ds, const std::string& file,
                             const std::string& text);

} // namespace rtr::playground
