#include "playground/diagnostic_print.h"

namespace rtr::playground {
namespace {

// Line `n` (1-based) of `text` without its end-of-line, or false when there is no such line.
bool sourceLine(const std::string& text, int n, std::string& line) {
  size_t begin = 0;
  for (int i = 1; i < n; ++i) {
    begin = text.find('\n', begin);
    if (begin == std::string::npos) return false;
    ++begin;
  }
  if (begin > text.size() || (begin == text.size() && n > 1)) return false;
  size_t end = text.find('\n', begin);
  line = text.substr(begin, end == std::string::npos ? std::string::npos : end - begin);
  if (!line.empty() && line.back() == '\r') line.pop_back();
  return true;
}

} // namespace

std::string printDiagnostic(const shader::Diagnostic& d, const std::string& file, const std::string& text) {
  std::string out = shader::formatDiagnostic(d);
  std::string line;
  if (d.line <= 0 || d.file != file || !sourceLine(text, d.line, line)) return out;
  std::string caret;
  const size_t column = size_t(d.column > 0 ? d.column : 1);
  for (size_t i = 0; i + 1 < column; ++i) caret += i < line.size() && line[i] == '\t' ? '\t' : ' ';
  return out + "\n" + line + "\n" + caret + "^";
}

std::string printDiagnostics(const std::vector<shader::Diagnostic>& ds, const std::string& file,
                             const std::string& text) {
  std::string out;
  for (const auto& d : ds) out += printDiagnostic(d, file, text) + "\n";
  return out;
}

} // namespace rtr::playground
