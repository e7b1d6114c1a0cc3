#include "shader/diagnostic.h"

#include <gtest/gtest.h>
#include <map>

namespace rtr::shader {
namespace {

// Logs below are copied from glslang 12 output seen while writing this wrapper.

TEST(ShaderDiagnostic, ParsesLocationTokenAndReason) {
  const std::string log = "ERROR: user.frag:4: 'xyz' : undeclared identifier \n"
                          "ERROR: user.frag:4: '' : compilation terminated \n"
                          "ERROR: 2 compilation errors.  No code generated.\n\n";
  const std::vector<Diagnostic> ds = parseGlslangLog(log, "user.frag");
  ASSERT_EQ(ds.size(), 1u) << formatDiagnostics(ds);
  EXPECT_EQ(ds[0].file, "user.frag");
  EXPECT_EQ(ds[0].line, 4);
  EXPECT_EQ(ds[0].column, 1) << "no source text given, so the column is unknown";
  EXPECT_EQ(ds[0].severity, "error");
  EXPECT_EQ(ds[0].token, "xyz");
  EXPECT_EQ(ds[0].message, "'xyz': undeclared identifier");
  EXPECT_EQ(formatDiagnostic(ds[0]), "user.frag:4:1: error: 'xyz': undeclared identifier");
}

TEST(ShaderDiagnostic, ColumnFromTheQuotedTokenInTheSourceLine) {
  const std::map<std::string, std::string> files = {
      {"a.frag", "#version 450\nvoid main() {\n  vec4 c = vec4(xyz);\n}\n"},
      {"lib/b.glsl", "// one\n  float f = xyzw + xyz;\n"},
  };
  auto lookup = [&](const std::string& name) -> const std::string* {
    auto it = files.find(name);
    return it == files.end() ? nullptr : &it->second;
  };
  const std::string log = "ERROR: a.frag:3: 'xyz' : undeclared identifier \n"
                          "ERROR: lib/b.glsl:2: 'xyz' : undeclared identifier \n"
                          "ERROR: unknown.glsl:2: 'xyz' : undeclared identifier \n";
  const std::vector<Diagnostic> ds = parseGlslangLog(log, "a.frag", lookup);
  ASSERT_EQ(ds.size(), 3u);
  EXPECT_EQ(ds[0].column, 17);
  EXPECT_EQ(ds[1].column, 20) << "whole words only: xyzw is not xyz";
  EXPECT_EQ(ds[2].column, 1) << "no text for the file";
}

TEST(ShaderDiagnostic, SyntaxErrorColumnFromPunctuationWhenUnambiguous) {
  const std::string text = "#version 450\nvoid main() { int x = 1 }\nvoid f() { g(1)); }\n";
  auto lookup = [&](const std::string&) { return &text; };
  const std::string log =
      "ERROR: s.frag:2: '' :  syntax error, unexpected RIGHT_BRACE, expecting COMMA or SEMICOLON\n"
      "ERROR: s.frag:3: '' :  syntax error, unexpected SEMICOLON\n"
      "ERROR: s.frag:3: '' :  syntax error, unexpected RIGHT_PAREN\n";
  const std::vector<Diagnostic> ds = parseGlslangLog(log, "s.frag", lookup);
  ASSERT_EQ(ds.size(), 3u);
  EXPECT_EQ(ds[0].column, 25); // the only '}' on line 2
  EXPECT_EQ(ds[0].message, "syntax error, unexpected RIGHT_BRACE, expecting COMMA or SEMICOLON");
  EXPECT_EQ(ds[1].column, 17); // the only ';' on line 3
  EXPECT_EQ(ds[2].column, 1) << "two ')' on the line: ambiguous, so no column is claimed";
}

TEST(ShaderDiagnostic, StringNumbersAndPreamble) {
  const std::string log = "ERROR: 0:7: 'foo' : undeclared identifier \n"
                          "ERROR: -1:2: '' :  syntax error, unexpected IDENTIFIER\n";
  const std::vector<Diagnostic> ds = parseGlslangLog(log, "main.vert");
  ASSERT_EQ(ds.size(), 2u);
  EXPECT_EQ(ds[0].file, "main.vert");
  EXPECT_EQ(ds[0].line, 7);
  EXPECT_EQ(ds[1].file, "<preamble>");
  EXPECT_EQ(ds[1].line, 2);
}

TEST(ShaderDiagnostic, LinkErrorsWithoutLocationAndWarnings) {
  const std::string log =
      "WARNING: w.frag:2: '#extension' : extension not supported: GL_X\n"
      "ERROR: Linking fragment stage: Missing entry point: Each stage requires one entry point\n"
      "  continued detail\n";
  const std::vector<Diagnostic> ds = parseGlslangLog(log, "w.frag");
  ASSERT_EQ(ds.size(), 2u);
  EXPECT_EQ(ds[0].severity, "warning");
  EXPECT_EQ(formatDiagnostic(ds[0]), "w.frag:2:1: warning: '#extension': extension not supported: GL_X");
  EXPECT_EQ(ds[1].line, 0);
  EXPECT_EQ(formatDiagnostic(ds[1]), "w.frag: error: Linking fragment stage: Missing entry point: Each stage "
                                     "requires one entry point continued detail");
}

TEST(ShaderDiagnostic, IncludeFailureNamesTheHeader) {
  const std::string text = "#version 450\n\n#include \"missing.glsl\"\n";
  auto lookup = [&](const std::string&) { return &text; };
  const std::string log =
      "ERROR: m.frag:3: '#include' : not found (searched ./) for header name: missing.glsl\n";
  const std::vector<Diagnostic> ds = parseGlslangLog(log, "m.frag", lookup);
  ASSERT_EQ(ds.size(), 1u);
  EXPECT_EQ(formatDiagnostic(ds[0]),
            "m.frag:3:11: error: #include \"missing.glsl\": not found (searched ./)");
}

TEST(ShaderDiagnostic, FileNamesWithColonsAndEmptyLog) {
  const std::vector<Diagnostic> ds = parseGlslangLog("ERROR: C:/x:y/a.frag:12: 'q' : bad \n", "m");
  ASSERT_EQ(ds.size(), 1u);
  // The first ":<number>: " ends the name, so colons elsewhere in the name survive.
  EXPECT_EQ(ds[0].file, "C:/x:y/a.frag");
  EXPECT_EQ(ds[0].line, 12);
  EXPECT_TRUE(parseGlslangLog("", "m").empty());
  EXPECT_TRUE(parseGlslangLog("\n\nrandom text\n", "m").empty());
}

TEST(ShaderDiagnostic, FindTokenColumn) {
  EXPECT_EQ(findTokenColumn("  foo(bar);", "bar"), 7);
  EXPECT_EQ(findTokenColumn("  foobar + bar", "bar"), 12);
  EXPECT_EQ(findTokenColumn("x = y;", "z"), 0);
  EXPECT_EQ(findTokenColumn("a += 1", "+="), 3);
  EXPECT_EQ(findTokenColumn("abc", ""), 0);
}

} // namespace
} // namespace rtr::shader
