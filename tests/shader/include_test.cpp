#include "shader/compiler.h"
#include "shader_test_util.h"

#include <algorithm>
#include <gtest/gtest.h>
#include <map>

namespace rtr::shader {
namespace {
namespace fs = std::filesystem;

// A fragment shader whose line 3 is the #include and which uses what the include defines.
std::string mainWith(const std::string& includeLine, const std::string& use = "tint()") {
  return "#version 450\nlayout(location = 0) out vec4 c;\n" + includeLine + "\nvoid main() { c = " + use +
         "; }\n";
}

const char* kTint = "vec4 tint() { return vec4(1.0, 0.5, 0.25, 1.0); }\n";

fs::path absoluteCanonical(const fs::path& p) {
  return fs::weakly_canonical(p);
}

std::string errorOf(const Result<Spirv>& r) {
  return r.ok() ? "<compiled>" : r.error().message;
}

TEST(ShaderInclude, RelativeToTheIncludingFile) {
  const auto dir = test::scratchDir();
  test::writeFile(dir / "fx/lib/tint.glsl", kTint);
  test::writeFile(dir / "fx/lib/wrap.glsl", "#include \"tint.glsl\"\n"); // relative to lib/, not fx/
  test::writeFile(dir / "fx/main.frag.glsl", mainWith("#include \"lib/wrap.glsl\""));
  Result<Spirv> r = compileGlslFile(dir / "fx/main.frag.glsl", {});
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->words[0], kSpirvMagic);
  const std::vector<fs::path> expected = {absoluteCanonical(dir / "fx/lib/wrap.glsl"),
                                          absoluteCanonical(dir / "fx/lib/tint.glsl")};
  EXPECT_EQ(r->includedFiles, expected);
  EXPECT_TRUE(r->includedVirtualFiles.empty());
}

TEST(ShaderInclude, IncludeDirsInOrderAndAngleBrackets) {
  const auto dir = test::scratchDir();
  test::writeFile(dir / "first/tint.glsl", kTint);
  test::writeFile(dir / "second/tint.glsl", "#error the second include dir must not be used\n");
  test::writeFile(dir / "src/main.frag", mainWith("#include <tint.glsl>"));
  CompileOptions o;
  o.includeDirs = {dir / "first", dir / "second"};
  Result<Spirv> r = compileGlslFile(dir / "src/main.frag", o);
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->includedFiles, std::vector<fs::path>{absoluteCanonical(dir / "first/tint.glsl")});
}

TEST(ShaderInclude, NextToTheFileBeatsIncludeDirs) {
  const auto dir = test::scratchDir();
  test::writeFile(dir / "src/tint.glsl", kTint);
  test::writeFile(dir / "inc/tint.glsl", "#error the include dir must lose to the neighbour\n");
  test::writeFile(dir / "src/main.frag", mainWith("#include \"tint.glsl\""));
  CompileOptions o;
  o.includeDirs = {dir / "inc"};
  Result<Spirv> r = compileGlslFile(dir / "src/main.frag", o);
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->includedFiles, std::vector<fs::path>{absoluteCanonical(dir / "src/tint.glsl")});
}

TEST(ShaderInclude, VirtualFilesAndTheirRelativeIncludes) {
  const std::map<std::string, std::string> builtins = {
      {"rtr/shading.glsl", "#include \"brdf.glsl\"\nvec4 tint() { return vec4(lambert()); }\n"},
      {"rtr/brdf.glsl", "float lambert() { return 0.318309886; }\n"},
  };
  CompileOptions o;
  o.stage = Stage::Fragment;
  o.fileName = "memory.frag";
  o.virtualFiles = [&](const std::string& name) -> std::optional<std::string> {
    auto it = builtins.find(name);
    return it == builtins.end() ? std::nullopt : std::optional<std::string>(it->second);
  };
  Result<Spirv> r = compileGlsl(mainWith("#include \"rtr/shading.glsl\""), o);
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->includedVirtualFiles, (std::vector<std::string>{"rtr/shading.glsl", "rtr/brdf.glsl"}));
  EXPECT_TRUE(r->includedFiles.empty());
}

TEST(ShaderInclude, MissingIncludeNamesTheIncludeLine) {
  const auto dir = test::scratchDir();
  test::writeFile(dir / "main.frag", mainWith("#include \"nowhere.glsl\""));
  CompileOptions o;
  o.fileName = "main.frag"; // messages use this name; includes are still looked for next to the file
  o.includeDirs = {dir / "inc"};
  Result<Spirv> r = compileGlslFile(dir / "main.frag", o);
  const std::string e = errorOf(r);
  // Line 3 is the #include; column 11 is the n of "nowhere.glsl".
  const std::string searched = dir.lexically_normal().generic_string() + "/, " +
                               (dir / "inc").lexically_normal().generic_string() + "/";
  EXPECT_EQ(e.substr(0, e.find('\n')),
            "main.frag:3:11: error: #include \"nowhere.glsl\": not found (searched " + searched + ")");
}

TEST(ShaderInclude, ErrorInsideAnIncludeNamesTheIncludedFileAndItsLine) {
  const auto dir = test::scratchDir();
  test::writeFile(dir / "lib/broken.glsl", "// line 1\nvec4 tint() {\n  return vec4(notDefined);\n}\n");
  test::writeFile(dir / "main.frag", mainWith("#include \"lib/broken.glsl\""));
  const std::string e = errorOf(compileGlslFile(dir / "main.frag", {}));
  const std::string brokenName = (dir / "lib/broken.glsl").lexically_normal().generic_string();
  EXPECT_EQ(e.substr(0, e.find('\n')), brokenName + ":3:15: error: 'notDefined': undeclared identifier");
}

TEST(ShaderInclude, LinesAfterAnIncludeStayTrue) {
  const auto dir = test::scratchDir();
  test::writeFile(dir / "tint.glsl", std::string("// a\n// b\n// c\n") + kTint);
  // Line 3 includes, line 4 is main() and uses an undeclared name at column 33.
  test::writeFile(dir / "main.frag",
                  mainWith("#include \"tint.glsl\"", "tint() * vec4(missingAfterInclude)"));
  const std::string e = errorOf(compileGlslFile(dir / "main.frag", {}));
  EXPECT_EQ(e.substr(0, e.find('\n')),
            (dir / "main.frag").string() + ":4:33: error: 'missingAfterInclude': undeclared identifier");
}

TEST(ShaderInclude, GuardedHeaderIncludedTwiceIsListedOnce) {
  const auto dir = test::scratchDir();
  test::writeFile(dir / "tint.glsl",
                  std::string("#ifndef TINT_GLSL\n#define TINT_GLSL\n") + kTint + "#endif\n");
  test::writeFile(dir / "other.glsl", "#include \"tint.glsl\"\n");
  test::writeFile(dir / "main.frag", mainWith("#include \"tint.glsl\"\n#include \"other.glsl\""));
  Result<Spirv> r = compileGlslFile(dir / "main.frag", {});
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->includedFiles, (std::vector<fs::path>{absoluteCanonical(dir / "tint.glsl"),
                                                     absoluteCanonical(dir / "other.glsl")}));
}

TEST(ShaderInclude, AngleIncludeOfANameJustFoundQuotedSearchesIncludeDirs) {
  const auto dir = test::scratchDir();
  test::writeFile(dir / "src/a.glsl", std::string("#ifndef A_GLSL\n#define A_GLSL\n") + kTint + "#endif\n");
  test::writeFile(dir / "inc/a.glsl", "const float kFromIncludeDir = 1.0;\n");
  test::writeFile(dir / "src/main.frag",
                  mainWith("#include \"a.glsl\"\n#include <a.glsl>", "tint() * kFromIncludeDir"));
  CompileOptions o;
  o.includeDirs = {dir / "inc"};
  Result<Spirv> r = compileGlslFile(dir / "src/main.frag", o);
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->includedFiles, (std::vector<fs::path>{absoluteCanonical(dir / "src/a.glsl"),
                                                     absoluteCanonical(dir / "inc/a.glsl")}));
}

TEST(ShaderInclude, IncludeCycleIsAnErrorNotAHang) {
  const auto dir = test::scratchDir();
  test::writeFile(dir / "a.glsl", "#include \"b.glsl\"\n");
  test::writeFile(dir / "b.glsl", "#include \"a.glsl\"\n");
  test::writeFile(dir / "main.frag", mainWith("#include \"a.glsl\""));
  Compilation c = compileGlslFileDetailed(dir / "main.frag", {});
  ASSERT_FALSE(c.ok());
  EXPECT_NE(c.errors[0].message.find("an #include cycle?"), std::string::npos) << formatDiagnostics(c.errors);
  // The files seen are still reported, so a hot reloader can watch them while the error stands.
  EXPECT_EQ(c.spirv.includedFiles,
            (std::vector<fs::path>{absoluteCanonical(dir / "a.glsl"), absoluteCanonical(dir / "b.glsl")}));
}

TEST(ShaderInclude, FailedCompileStillListsIncludedFiles) {
  const auto dir = test::scratchDir();
  test::writeFile(dir / "lib.glsl", "float broken( {\n");
  test::writeFile(dir / "main.frag", mainWith("#include \"lib.glsl\""));
  Compilation c = compileGlslFileDetailed(dir / "main.frag", {});
  ASSERT_FALSE(c.ok());
  EXPECT_EQ(c.spirv.includedFiles, std::vector<fs::path>{absoluteCanonical(dir / "lib.glsl")});
  EXPECT_EQ(c.errors[0].file, (dir / "lib.glsl").lexically_normal().generic_string());
  EXPECT_EQ(c.errors[0].line, 1);
}

} // namespace
} // namespace rtr::shader
