// Compile errors of Shadertoy mode: the line and column of the user's file (the injected preamble shifts
// nothing), the quoted source line and a caret under the column, and no crash on files that are not
// Shadertoy shaders.
#include "playground/diagnostic_print.h"
#include "playground/shadertoy_source.h"

#include <gtest/gtest.h>

namespace rtr::test {
namespace {

using playground::compileShadertoy;

TEST(ShadertoyDiagnostics, ErrorCarriesTheUsersLineAndColumn) {
  const std::string src = "void mainImage(out vec4 fragColor, in vec2 fragCoord)\n"
                          "{\n"
                          "    vec2 uv = fragCoord / iResolution.xy;\n"
                          "    fragColor = vec4(uv, undefinedThing, 1.0);\n"
                          "}\n";
  auto c = compileShadertoy(src, "shaders/bad.glsl");
  ASSERT_FALSE(c.ok());
  const auto& e = c.compilation.errors.front();
  EXPECT_EQ(e.file, "shaders/bad.glsl");
  EXPECT_EQ(e.line, 4);
  EXPECT_EQ(e.column, 26);
  EXPECT_EQ(playground::printDiagnostic(e, c.fileName, c.source),
            "shaders/bad.glsl:4:26: error: 'undefinedThing': undeclared identifier\n"
            "    fragColor = vec4(uv, undefinedThing, 1.0);\n"
            "                         ^");
}

TEST(ShadertoyDiagnostics, ErrorOnTheFirstLineIsLineOne) {
  auto c =
      compileShadertoy("float f = nope;\nvoid mainImage(out vec4 c, in vec2 p) { c = vec4(f); }\n", "a.glsl");
  ASSERT_FALSE(c.ok());
  EXPECT_EQ(c.compilation.errors.front().line, 1);
  EXPECT_EQ(c.compilation.errors.front().column, 11);
}

TEST(ShadertoyDiagnostics, CaretKeepsTabsSoItLinesUp) {
  const std::string src = "void mainImage(out vec4 c, in vec2 p)\n{\n\tc = vec4(bad);\n}\n";
  auto c = compileShadertoy(src, "t.glsl");
  ASSERT_FALSE(c.ok());
  const auto& e = c.compilation.errors.front();
  EXPECT_EQ(e.line, 3);
  EXPECT_EQ(e.column, 11);
  const std::string printed = playground::printDiagnostic(e, c.fileName, c.source);
  EXPECT_NE(printed.find("\n\tc = vec4(bad);\n\t         ^"), std::string::npos) << printed;
}

TEST(ShadertoyDiagnostics, MissingMainImageIsAnErrorNotACrash) {
  auto c = compileShadertoy("void notMainImage(out vec4 c, in vec2 p) { c = vec4(1); }\n", "m.glsl");
  ASSERT_FALSE(c.ok());
  const std::string all = shader::formatDiagnostics(c.compilation.errors);
  EXPECT_NE(all.find("mainImage"), std::string::npos) << all;
}

TEST(ShadertoyDiagnostics, MessageAboutAnotherFilePrintsNoSourceLine) {
  shader::Diagnostic d{"other.glsl", 2, 3, "error", "boom", {}};
  EXPECT_EQ(playground::printDiagnostic(d, "main.glsl", "a\nb\nc\n"), "other.glsl:2:3: error: boom");
  shader::Diagnostic beyond{"main.glsl", 9, 1, "error", "past the end", {}};
  EXPECT_EQ(playground::printDiagnostic(beyond, "main.glsl", "a\nb\n"), "main.glsl:9:1: error: past the end");
}

TEST(ShadertoyDiagnostics, AGoodShaderCompilesWithNoErrors) {
  auto c = compileShadertoy("void mainImage(out vec4 c, in vec2 p) { c = vec4(p / iResolution.xy, 0, 1); }",
                            "g.glsl");
  EXPECT_TRUE(c.ok()) << shader::formatDiagnostics(c.compilation.errors);
  ASSERT_FALSE(c.compilation.spirv.words.empty());
  EXPECT_EQ(c.compilation.spirv.words[0], shader::kSpirvMagic);
}

} // namespace
} // namespace rtr::test
