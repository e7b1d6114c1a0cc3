#include "shader/diagnostic.h"

#include <array>
#include <cctype>
#include <string_view>
#include <utility>

namespace rtr::shader {
namespace {

struct Prefix {
  std::string_view text;
  std::string_view severity;
};

// glslang's TInfoSinkBase::prefix spellings (none is a prefix of another).
constexpr std::array<Prefix, 6> kPrefixes = {{
    {"INTERNAL ERROR: ", "error"},
    {"UNIMPLEMENTED: ", "error"},
    {"UNKNOWN ERROR: ", "error"},
    {"ERROR: ", "error"},
    {"WARNING: ", "warning"},
    {"NOTE: ", "note"},
}};

// Bison token names glslang prints in "syntax error, unexpected X" for punctuation, and their text.
constexpr std::array<std::pair<std::string_view, std::string_view>, 14> kPunctuation = {{
    {"RIGHT_BRACE", "}"},
    {"LEFT_BRACE", "{"},
    {"RIGHT_PAREN", ")"},
    {"LEFT_PAREN", "("},
    {"RIGHT_BRACKET", "]"},
    {"LEFT_BRACKET", "["},
    {"SEMICOLON", ";"},
    {"COMMA", ","},
    {"DOT", "."},
    {"COLON", ":"},
    {"EQUAL", "="},
    {"QUESTION", "?"},
    {"PLUS", "+"},
    {"STAR", "*"},
}};

bool isIdentChar(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

bool startsWith(std::string_view s, std::string_view p) {
  return s.substr(0, p.size()) == p;
}

bool isInteger(std::string_view s) {
  if (!s.empty() && s.front() == '-') s.remove_prefix(1);
  if (s.empty() || s.size() > 9) return false;
  for (char c : s)
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  return true;
}

// (1-based column of the first occurrence, number of occurrences) of `token` in `lineText`.
// Identifier-like tokens match whole words only.
std::pair<int, int> findToken(const std::string& lineText, const std::string& token) {
  if (token.empty()) return {0, 0};
  const bool word = isIdentChar(token.front()) && isIdentChar(token.back());
  int first = 0, count = 0;
  for (size_t pos = lineText.find(token); pos != std::string::npos; pos = lineText.find(token, pos + 1)) {
    const size_t after = pos + token.size();
    const bool leftOk = pos == 0 || !isIdentChar(lineText[pos - 1]);
    const bool rightOk = after >= lineText.size() || !isIdentChar(lineText[after]);
    if (word && !(leftOk && rightOk)) continue;
    if (count++ == 0) first = int(pos) + 1;
  }
  return {first, count};
}

// Line `line` (1-based) of `text` without its line ending; empty view if out of range.
std::string lineOf(const std::string& text, int line) {
  size_t start = 0;
  for (int i = 1; i < line; ++i) {
    start = text.find('\n', start);
    if (start == std::string::npos) return {};
    ++start;
  }
  size_t end = text.find('\n', start);
  std::string s = text.substr(start, end == std::string::npos ? std::string::npos : end - start);
  if (!s.empty() && s.back() == '\r') s.pop_back();
  return s;
}

// Splits "<name>:<line>: <body>" at the first ":<integer>: "; false when the message has no location.
bool splitLocation(std::string_view rest, std::string& name, int& line, std::string_view& body) {
  for (size_t colon = rest.find(':'); colon != std::string_view::npos; colon = rest.find(':', colon + 1)) {
    if (colon == 0) continue;
    const size_t end = rest.find(':', colon + 1);
    if (end == std::string_view::npos) return false;
    const std::string_view num = rest.substr(colon + 1, end - colon - 1);
    if (!isInteger(num) || rest.substr(end + 1, 1) != " ") continue;
    name = std::string(rest.substr(0, colon));
    line = std::stoi(std::string(num));
    body = rest.substr(end + 2);
    return true;
  }
  return false;
}

// The column of what the message is about, found in the source line; 1 when it cannot be pinned down.
// A token that occurs more than once on the line is ambiguous, except for an undeclared identifier:
// glslang stops at the first error, so the identifier's first use on the line is the one it rejected.
int guessColumn(const std::string& lineText, const Diagnostic& d) {
  if (!d.token.empty()) {
    const auto [column, count] = findToken(lineText, d.token);
    if (count == 1 || (count > 1 && d.message.find("undeclared identifier") != std::string::npos))
      return column;
  }
  const size_t u = d.message.find("unexpected ");
  if (u != std::string::npos) {
    const std::string_view rest = std::string_view(d.message).substr(u + 11);
    for (const auto& [name, text] : kPunctuation) {
      if (startsWith(rest, name) && (rest.size() == name.size() || !isIdentChar(rest[name.size()]))) {
        const auto [column, count] = findToken(lineText, std::string(text));
        if (count == 1) return column;
      }
    }
  }
  return 1;
}

// Builds the message text; "#include" failures name the header first instead of glslang's suffix.
void setMessage(Diagnostic& d, std::string_view reason) {
  static constexpr std::string_view kHeaderSuffix = " for header name: ";
  const size_t h = reason.rfind(kHeaderSuffix);
  if (d.token == "#include" && h != std::string_view::npos) {
    const std::string_view header = reason.substr(h + kHeaderSuffix.size());
    d.message = "#include \"" + std::string(header) + "\": " + std::string(trim(reason.substr(0, h)));
    d.token = std::string(header); // the column then points at the header name
    return;
  }
  d.message = d.token.empty() ? std::string(reason) : "'" + d.token + "': " + std::string(reason);
}

} // namespace

int findTokenColumn(const std::string& lineText, const std::string& token) {
  return findToken(lineText, token).first;
}

std::string formatDiagnostic(const Diagnostic& d) {
  std::string out = d.file;
  if (d.line > 0) out += ":" + std::to_string(d.line) + ":" + std::to_string(d.column > 0 ? d.column : 1);
  if (!out.empty()) out += ": ";
  return out + d.severity + ": " + d.message;
}

std::string formatDiagnostics(const std::vector<Diagnostic>& ds) {
  std::string out;
  for (const Diagnostic& d : ds) {
    if (!out.empty()) out += '\n';
    out += formatDiagnostic(d);
  }
  return out;
}

std::vector<Diagnostic> parseGlslangLog(const std::string& log, const std::string& mainFile,
                                        const SourceLookup& sourceText) {
  std::vector<Diagnostic> out;
  bool lastKept = false; // whether the previous prefixed line became a diagnostic (for continuations)
  size_t start = 0;
  while (start < log.size()) {
    size_t end = log.find('\n', start);
    if (end == std::string::npos) end = log.size();
    const std::string_view raw = std::string_view(log).substr(start, end - start);
    start = end + 1;

    const Prefix* prefix = nullptr;
    for (const Prefix& p : kPrefixes) {
      if (startsWith(raw, p.text)) {
        prefix = &p;
        break;
      }
    }
    if (!prefix) {
      if (lastKept && !trim(raw).empty()) out.back().message += " " + std::string(trim(raw));
      continue;
    }
    const std::string_view rest = raw.substr(prefix->text.size());
    lastKept = false;
    // "2 compilation errors.  No code generated." and the like only summarise.
    if (!rest.empty() && std::isdigit(static_cast<unsigned char>(rest.front())) &&
        rest.find(" compilation ") != std::string_view::npos && rest.find(':') == std::string_view::npos)
      continue;

    Diagnostic d;
    d.severity = std::string(prefix->severity);
    std::string_view body = rest;
    if (splitLocation(rest, d.file, d.line, body)) {
      if (isInteger(d.file)) d.file = std::stoi(d.file) >= 0 ? mainFile : "<preamble>";
    } else {
      d.file = mainFile;
    }
    std::string_view reason = body;
    if (startsWith(body, "'")) {
      const size_t close = body.find("' : ", 1);
      if (close != std::string_view::npos) {
        d.token = std::string(body.substr(1, close - 1));
        reason = body.substr(close + 4);
      }
    }
    reason = trim(reason);
    if (d.token.empty() && reason == "compilation terminated") continue;
    setMessage(d, reason);

    if (d.line > 0) {
      const std::string* text = sourceText ? sourceText(d.file) : nullptr;
      d.column = text ? guessColumn(lineOf(*text, d.line), d) : 1;
    }
    out.push_back(std::move(d));
    lastKept = true;
  }
  return out;
}

} // namespace rtr::shader
