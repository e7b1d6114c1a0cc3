#pragma once
// Structured compiler messages, and the reader that turns glslang's info log into them.
//
// glslang 12 writes "ERROR: <file>:<line>: '<token>' : <reason>" (no column). The reader recovers a
// column by finding the quoted token (or, for "unexpected RIGHT_BRACE"-style syntax errors, the named
// punctuation) in that line of the source text when the caller can supply it; otherwise column is 1.
// Limits: a token found more than once on the line gives column 1 (ambiguous), except an undeclared
// identifier, whose first use is the one glslang stopped at. Columns count bytes from 1. Lines moved by
// the user's own `#line` directives are taken as reported, so their columns may be 1.
#include <functional>
#include <string>
#include <vector>

namespace rtr::shader {

struct Diagnostic {
  std::string file;     // file name as given to the compiler, or the include's resolved name
  int line = 0;         // 1-based; 0 when the message has no location (e.g. a link error)
  int column = 0;       // 1-based byte column; 1 when the line is known but the column is not
  std::string severity; // "error", "warning" or "note"
  std::string message;  // e.g. "'xyz': undeclared identifier"
  std::string token;    // the token glslang quoted, if any (may be empty)
};

// "file:line:column: severity: message"; "file: severity: message" when line is 0.
std::string formatDiagnostic(const Diagnostic& d);
// One formatted diagnostic per line, no trailing newline.
std::string formatDiagnostics(const std::vector<Diagnostic>& ds);

// Returns the text of a file named in the log (the main file or an include), or nullptr if unknown.
using SourceLookup = std::function<const std::string*(const std::string& file)>;

// Parses a glslang info log. `mainFile` names messages that glslang attributes to a string number >= 0
// (sources passed without names) and messages without a location; negative string numbers are
// glslang's preambles and become "<preamble>". Summary lines ("2 compilation errors...") and the
// "compilation terminated" follow-up are dropped. Lines glslang did not prefix are appended to the
// previous message.
std::vector<Diagnostic> parseGlslangLog(const std::string& log, const std::string& mainFile = {},
                                        const SourceLookup& sourceText = {});

// The 1-based column of `token` in `lineText`, or 0 if absent. Identifier-like tokens match whole words.
int findTokenColumn(const std::string& lineText, const std::string& token);

} // namespace rtr::shader
