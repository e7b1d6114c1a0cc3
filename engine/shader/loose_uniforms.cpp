#include "shader/loose_uniforms.h"

#include <cctype>
#include <map>
#include <utility>
#include <vector>

namespace rtr::shader {
namespace {

struct Token {
  std::string text;
  int line = 0;
  int column = 0;
};

bool identStart(char c) {
  return std::isalpha(static_cast<unsigned char>(c)) || c == '_';
}
bool identChar(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
}

// Identifiers and single punctuation characters, without comments and preprocessor lines.
std::vector<Token> tokenize(const std::string& s) {
  std::vector<Token> out;
  int line = 1;
  size_t lineStart = 0;
  bool lineHasToken = false;
  for (size_t i = 0; i < s.size();) {
    const char c = s[i];
    if (c == '\n') {
      ++line;
      lineStart = ++i;
      lineHasToken = false;
    } else if (c == '/' && i + 1 < s.size() && s[i + 1] == '/') {
      while (i < s.size() && s[i] != '\n') ++i;
    } else if (c == '/' && i + 1 < s.size() && s[i + 1] == '*') {
      i += 2;
      while (i < s.size() && !(s[i] == '*' && i + 1 < s.size() && s[i + 1] == '/')) {
        if (s[i] == '\n') {
          ++line;
          lineStart = i + 1;
        }
        ++i;
      }
      i += 2;
    } else if (c == '#' && !lineHasToken) { // a directive, with backslash continuations
      while (i < s.size() && s[i] != '\n') {
        if (s[i] == '\\' && i + 1 < s.size() && s[i + 1] == '\n') {
          ++line;
          i += 2;
          lineStart = i;
          continue;
        }
        ++i;
      }
    } else if (std::isspace(static_cast<unsigned char>(c))) {
      ++i;
    } else {
      const size_t start = i;
      if (identStart(c))
        while (i < s.size() && identChar(s[i])) ++i;
      else
        ++i;
      out.push_back({s.substr(start, i - start), line, int(start - lineStart) + 1});
      lineHasToken = true;
    }
  }
  return out;
}

bool isPrecision(const std::string& t) {
  return t == "highp" || t == "mediump" || t == "lowp" || t == "flat" || t == "smooth" ||
         t == "noperspective";
}

using Declared = std::map<std::string, std::pair<std::string, int>>; // name -> (type, line; 0: preamble)

std::optional<Diagnostic> scan(const std::string& text, const std::string& fileName, bool preamble,
                               Declared& declared) {
  const std::vector<Token> tokens = tokenize(text);
  int depth = 0;
  for (size_t i = 0; i < tokens.size(); ++i) {
    const std::string& t = tokens[i].text;
    if (t == "{") ++depth;
    if (t == "}" && depth > 0) --depth;
    if (depth != 0 || t != "uniform") continue;
    size_t j = i + 1;
    while (j < tokens.size() && isPrecision(tokens[j].text)) ++j;
    if (j + 1 >= tokens.size() || !identStart(tokens[j].text[0])) continue;
    const std::string type = tokens[j].text;
    if (tokens[j + 1].text == "{") continue; // a block, not a loose uniform
    // Declarators: NAME [array] [= init], NAME ..., up to ';' at bracket depth 0.
    int nest = 0;
    bool expectName = true;
    for (size_t k = j + 1; k < tokens.size(); ++k) {
      const Token& d = tokens[k];
      if (d.text == "(" || d.text == "[") ++nest;
      if ((d.text == ")" || d.text == "]") && nest > 0) --nest;
      if (nest == 0 && (d.text == ";" || d.text == "{" || d.text == "}")) break;
      if (nest == 0 && d.text == ",") expectName = true;
      if (nest == 0 && d.text == "=") expectName = false;
      if (!expectName || nest != 0 || !identStart(d.text[0])) continue;
      expectName = false;
      auto [it, fresh] = declared.try_emplace(d.text, type, preamble ? 0 : d.line);
      if (!fresh && it->second.first != type && !preamble)
        return Diagnostic{fileName,
                          d.line,
                          d.column,
                          "error",
                          "'" + d.text + "' : loose uniform redeclared as " + type + " (declared " +
                              it->second.first +
                              (it->second.second == 0 ? std::string(" by the preamble")
                                                      : " on line " + std::to_string(it->second.second)) +
                              ")",
                          d.text};
    }
  }
  return std::nullopt;
}

} // namespace

std::optional<Diagnostic> findLooseUniformRetype(const std::string& preamble, const std::string& source,
                                                 const std::string& fileName) {
  Declared declared;
  scan(preamble, fileName, true, declared);
  return scan(source, fileName, false, declared);
}

} // namespace rtr::shader
