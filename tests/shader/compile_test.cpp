#include "shader/compiler.h"
#include "shader_test_util.h"

#include <gtest/gtest.h>

namespace rtr::shader {
namespace {

const char* kVertex = R"(#version 450
layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inColor;
layout(location = 0) out vec3 color;
void main() {
  gl_Position = vec4(inPosition, 1.0);
  color = inColor;
}
)";

const char* kFragment = R"(#version 450
layout(location = 0) in vec3 color;
layout(location = 0) out vec4 outColor;
void main() { outColor = vec4(color, 1.0); }
)";

// Line 5, column 19 is the 'u' of undeclaredThing.
const char* kUndeclared = R"(#version 450
layout(location = 0) out vec4 color;
void main() {
  float a = 1.0;
  color = vec4(a, undeclaredThing, 0.0, 1.0);
}
)";

CompileOptions options(Stage stage, const std::string& fileName) {
  CompileOptions o;
  o.stage = stage;
  o.fileName = fileName;
  return o;
}

// The message of an expected failure, or a note that it unexpectedly compiled.
std::string errorOf(const Result<Spirv>& r) {
  return r.ok() ? "<compiled>" : r.error().message;
}

std::string firstLine(const std::string& s) {
  return s.substr(0, s.find('\n'));
}

TEST(ShaderCompile, VertexAndFragmentToSpirv) {
  for (const auto& [stage, source] :
       {std::pair{Stage::Vertex, kVertex}, std::pair{Stage::Fragment, kFragment}}) {
    Result<Spirv> r = compileGlsl(source, options(stage, "tri"));
    ASSERT_TRUE(r.ok()) << r.error().message;
    ASSERT_GT(r->words.size(), 5u); // header alone is 5 words
    EXPECT_EQ(r->words[0], kSpirvMagic);
    EXPECT_EQ(r->words[1], 0x00010600u) << "SPIR-V version word should be 1.6";
    EXPECT_TRUE(r->log.empty()) << r->log;
  }
}

TEST(ShaderCompile, DefaultVersionIs450WhenSourceHasNone) {
  // `in`/`out` with locations and gl_Position need a desktop 4xx version; 110 would reject layout().
  Result<Spirv> r =
      compileGlsl(std::string(kFragment).substr(13), options(Stage::Fragment, "noversion.frag"));
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->words[0], kSpirvMagic);
}

TEST(ShaderCompile, UndeclaredIdentifierReportsFileLineAndColumn) {
  Result<Spirv> r = compileGlsl(kUndeclared, options(Stage::Fragment, "shaders/my_effect.frag.glsl"));
  EXPECT_EQ(firstLine(errorOf(r)),
            "shaders/my_effect.frag.glsl:5:19: error: 'undeclaredThing': undeclared identifier");
}

TEST(ShaderCompile, SyntaxErrorPointsAtTheUnexpectedToken) {
  const char* src = "#version 450\nvoid main() {\n  int x = 1 + ;\n}\n";
  Compilation c = compileGlslDetailed(src, options(Stage::Fragment, "bad.frag"));
  ASSERT_EQ(c.errors.size(), 1u) << formatDiagnostics(c.errors);
  EXPECT_EQ(c.errors[0].file, "bad.frag");
  EXPECT_EQ(c.errors[0].line, 3);
  EXPECT_EQ(c.errors[0].column, 15); // the ';'
  EXPECT_EQ(c.errors[0].severity, "error");
  EXPECT_NE(c.errors[0].message.find("unexpected SEMICOLON"), std::string::npos) << c.errors[0].message;
  EXPECT_TRUE(c.spirv.words.empty());
}

TEST(ShaderCompile, FivePreambleLinesKeepUserLineNumbers) {
  CompileOptions o = options(Stage::Fragment, "with_preamble.frag");
  o.preamble = "#define ONE 1\n#define TWO 2\nconst float kThree = 3.0;\n"
               "layout(set = 0, binding = 0) uniform Globals { float time; } globals;\n#define FIVE 5\n";
  Result<Spirv> r = compileGlsl(kUndeclared, o);
  EXPECT_EQ(firstLine(errorOf(r)),
            "with_preamble.frag:5:19: error: 'undeclaredThing': undeclared identifier");

  // Defines go through the preamble too; the lines still match.
  o.defines = {{"A", "1"}, {"B", "2.0"}, {"C", ""}};
  r = compileGlsl(kUndeclared, o);
  EXPECT_EQ(firstLine(errorOf(r)),
            "with_preamble.frag:5:19: error: 'undeclaredThing': undeclared identifier");
}

TEST(ShaderCompile, PreambleDeclarationsAndDefinesAreVisible) {
  CompileOptions o = options(Stage::Fragment, "uses_preamble.frag");
  o.preamble = "const float kGain = 2.0;\n";
  o.defines = {{"TINT", "vec3(1.0, 0.5, 0.25)"}};
  const char* src =
      "#version 450\nlayout(location = 0) out vec4 c;\nvoid main() { c = vec4(TINT * kGain, 1); }\n";
  Result<Spirv> r = compileGlsl(src, o);
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->words[0], kSpirvMagic);
}

TEST(ShaderCompile, ErrorInsidePreambleNamesPreambleLine) {
  CompileOptions o = options(Stage::Fragment, "user.frag");
  o.defines = {{"X", "1"}, {"Y", "2"}};
  o.preamble = "const float ok = 1.0;\n#error preamble line two\n";
  Result<Spirv> r = compileGlsl("#version 450\nvoid main() {}\n", o);
  EXPECT_EQ(firstLine(errorOf(r)), "<preamble>:2:1: error: '#error': preamble line two");
}

TEST(ShaderCompile, InvalidDefineIsRejectedBeforeCompiling) {
  CompileOptions o = options(Stage::Fragment, "user.frag");
  o.defines = {{"2BAD", "1"}};
  EXPECT_EQ(errorOf(compileGlsl("void main() {}", o)), "user.frag: error: invalid define name '2BAD'");
  o.defines = {{"GOOD", "1\n#error"}};
  EXPECT_EQ(errorOf(compileGlsl("void main() {}", o)),
            "user.frag: error: define GOOD: the value must be one line");
}

TEST(ShaderCompile, ErrorInADefineNamesTheDefine) {
  CompileOptions o = options(Stage::Fragment, "user.frag");
  o.defines = {{"A", "1"}, {"B", "1"}, {"A", "2"}};
  EXPECT_EQ(firstLine(errorOf(compileGlsl("#version 450\nvoid main() {}\n", o))),
            "<define A=2>: error: '#define': Macro redefined; different substitutions: A");
}

TEST(ShaderCompile, WarningsGoToTheLogNotTheErrors) {
  const char* src = "#version 450\n#extension GL_RTR_does_not_exist : warn\nvoid main() {}\n";
  Result<Spirv> r = compileGlsl(src, options(Stage::Fragment, "warn.frag"));
  ASSERT_TRUE(r.ok()) << r.error().message;
  ASSERT_EQ(r->warnings.size(), 1u);
  EXPECT_EQ(r->warnings[0].line, 2);
  EXPECT_EQ(r->log, "warn.frag:2:1: warning: '#extension': extension not supported: GL_RTR_does_not_exist");
}

TEST(ShaderCompile, MissingEntryPointIsALinkError) {
  Result<Spirv> r = compileGlsl("#version 450\nvoid notMain() {}\n", options(Stage::Fragment, "nomain.frag"));
  const std::string e = errorOf(r);
  EXPECT_EQ(e.rfind("nomain.frag: error: Linking fragment stage: Missing entry point", 0), 0u) << e;
}

// Counts instructions with `opcode` in a SPIR-V module (after the 5-word header).
int countOpcode(const std::vector<uint32_t>& words, uint32_t opcode) {
  int n = 0;
  for (size_t i = 5; i < words.size();) {
    const uint32_t length = words[i] >> 16;
    if (length == 0) return -1; // malformed
    n += (words[i] & 0xffffu) == opcode;
    i += length;
  }
  return n;
}

TEST(ShaderCompile, DebugInfoAddsLineInstructions) {
  constexpr uint32_t kOpLine = 8;
  CompileOptions o = options(Stage::Fragment, "debug.frag");
  Result<Spirv> plain = compileGlsl(kFragment, o);
  o.debugInfo = true;
  Result<Spirv> debug = compileGlsl(kFragment, o);
  ASSERT_TRUE(plain.ok() && debug.ok());
  EXPECT_EQ(countOpcode(plain->words, kOpLine), 0);
  EXPECT_GT(countOpcode(debug->words, kOpLine), 0);
}

TEST(ShaderCompile, QuoteInFileNameSurvivesIncludes) {
  // glslang writes the name into `#line N "name"` after an include; a '"' in it must not break that.
  CompileOptions o = options(Stage::Fragment, "odd\"name.frag");
  o.virtualFiles = [](const std::string& n) -> std::optional<std::string> {
    return n == "v.glsl" ? std::optional<std::string>("float v() { return 1.0; }\n") : std::nullopt;
  };
  const char* src = "#version 450\n#include <v.glsl>\nvoid main() { float x = v() + nope; }\n";
  EXPECT_EQ(firstLine(errorOf(compileGlsl(src, o))),
            "odd\"name.frag:3:31: error: 'nope': undeclared identifier");
}

TEST(ShaderCompile, NoStageIsAnError) {
  CompileOptions o;
  o.fileName = "x.glsl";
  EXPECT_EQ(errorOf(compileGlsl("void main() {}", o)), "x.glsl: error: no shader stage given");
}

TEST(ShaderCompile, FileStageComesFromItsName) {
  const auto dir = test::scratchDir();
  test::writeFile(dir / "tri.frag.glsl", kFragment);
  Result<Spirv> r = compileGlslFile(dir / "tri.frag.glsl", {});
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->words[0], kSpirvMagic);

  // A fragment-only built-in in a file named as a vertex shader fails: the name chose the stage.
  test::writeFile(dir / "frag_only.vert.glsl", "#version 450\nvoid main() { gl_FragDepth = 0.5; }\n");
  r = compileGlslFile(dir / "frag_only.vert.glsl", {});
  const std::string e = errorOf(r);
  EXPECT_EQ(e.rfind((dir / "frag_only.vert.glsl").string() + ":2:15: error: 'gl_FragDepth'", 0), 0u) << e;
}

TEST(ShaderCompile, FileWithUnknownStageOrMissingFileIsAnError) {
  const auto dir = test::scratchDir();
  test::writeFile(dir / "x.glsl", kFragment);
  std::string e = errorOf(compileGlslFile(dir / "x.glsl", {}));
  EXPECT_EQ(e.rfind((dir / "x.glsl").string() + ": error: cannot tell the shader stage", 0), 0u) << e;

  e = errorOf(compileGlslFile(dir / "absent.frag", {}));
  EXPECT_EQ(e, (dir / "absent.frag").string() + ": error: cannot read the file: No such file or directory");
}

} // namespace
} // namespace rtr::shader
