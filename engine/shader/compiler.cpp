#include "shader/compiler.h"

#include "shader/glslang_process.h"
#include "shader/glslang_reflection.h"
#include "shader/loose_uniforms.h"

#include <array>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <deque>
#include <fstream>
#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>
#include <sstream>

namespace rtr::shader {
namespace {

constexpr std::array<EShLanguage, 6> kLanguage = {EShLangVertex,   EShLangTessControl, EShLangTessEvaluation,
                                                  EShLangGeometry, EShLangFragment,    EShLangCompute};
static_assert(kLanguage.size() == size_t(Stage::Count));

// Deeper nesting than this is taken as an include cycle (glslang sets no limit of its own).
constexpr size_t kMaxIncludeDepth = 64;

// The text handed to glslang's setPreamble: it is glslang's string -1, so lines of the user's source
// keep their numbers. Line 1 enables #include; then one line per define; then the user's preamble.
struct Preamble {
  std::string text;
  std::vector<std::string> defineLines; // "NAME=VALUE", for messages about line 2 + i
  int userFirstLine = 0;
};

bool isIdentifier(const std::string& s) {
  if (s.empty() || std::isdigit(static_cast<unsigned char>(s[0]))) return false;
  for (char c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
  return true;
}

Result<Preamble> buildPreamble(const CompileOptions& o) {
  Preamble p;
  p.text = "#extension GL_GOOGLE_include_directive : enable\n";
  for (const auto& [name, value] : o.defines) {
    if (!isIdentifier(name)) return makeError("invalid define name '" + name + "'");
    if (value.find_first_of("\r\n") != std::string::npos)
      return makeError("define " + name + ": the value must be one line");
    p.text += "#define " + name + " " + value + "\n";
    p.defineLines.push_back(name + "=" + value);
  }
  p.userFirstLine = 2 + int(p.defineLines.size());
  p.text += o.preamble;
  if (!o.preamble.empty() && o.preamble.back() != '\n') p.text += '\n';
  return p;
}

// Turns glslang's preamble line numbers into the define or the user-preamble line they came from.
void remapPreamble(Diagnostic& d, const Preamble& p) {
  if (d.file != "<preamble>") return;
  if (d.line >= 2 && d.line < p.userFirstLine) {
    d.file = "<define " + p.defineLines[size_t(d.line - 2)] + ">";
    d.line = 0;
    d.column = 0;
  } else if (d.line >= p.userFirstLine) {
    d.line -= p.userFirstLine - 1;
  }
}

// Adapts IncludeResolver to glslang. For "x" glslang calls includeLocal and, if that fails,
// includeSystem; for <x> only includeSystem. The resolver does the whole search in the first call, so
// the includeSystem that follows a failed includeLocal repeats its failure instead of searching again.
class Includer final : public glslang::TShader::Includer {
public:
  explicit Includer(IncludeResolver& resolver) : resolver_(resolver) {}

  IncludeResult* includeLocal(const char* header, const char* includer, size_t depth) override {
    IncludeResult* result = include(header, includer, depth, true);
    if (result->headerName.empty()) failedLocal_ = {header, includer};
    return result;
  }
  IncludeResult* includeSystem(const char* header, const char* includer, size_t depth) override {
    const bool repeat =
        failedLocal_ && *failedLocal_ == std::pair<std::string, std::string>{header, includer};
    failedLocal_.reset();
    return repeat ? failure(messages_.back()) : include(header, includer, depth, false);
  }
  void releaseInclude(IncludeResult* result) override { delete result; }

private:
  IncludeResult* include(const char* header, const char* includer, size_t depth, bool quoted) {
    if (depth > kMaxIncludeDepth) {
      messages_.push_back("nested more than " + std::to_string(kMaxIncludeDepth) +
                          " deep (an #include cycle? guard the file with #ifndef)");
      return failure(messages_.back());
    }
    std::string error;
    const IncludedSource* s = resolver_.resolve(header, includer, quoted, error);
    if (!s) {
      messages_.push_back(error);
      return failure(messages_.back());
    }
    return new IncludeResult(s->name, s->text.data(), s->text.size(), nullptr);
  }
  // glslang reports headerData of a result with an empty name as the error text.
  IncludeResult* failure(const std::string& message) {
    return new IncludeResult("", message.data(), message.size(), nullptr);
  }

  IncludeResolver& resolver_;
  std::deque<std::string> messages_; // deque: glslang holds pointers into earlier messages
  std::optional<std::pair<std::string, std::string>> failedLocal_; // (header, includer)
};

void addDiagnostics(Compilation& out, std::vector<Diagnostic> ds) {
  for (Diagnostic& d : ds) {
    if (d.severity == "error")
      out.errors.push_back(std::move(d));
    else
      out.spirv.warnings.push_back(std::move(d));
  }
}

// SpvBuildLogger lines: "error: x", "warning: x", "TBD functionality: x", "Missing functionality: x".
void addSpvLog(Compilation& out, const std::string& log, const std::string& file) {
  std::istringstream in(log);
  for (std::string line; std::getline(in, line);) {
    if (line.empty()) continue;
    const bool error = line.rfind("error: ", 0) == 0;
    Diagnostic d{file, 0, 0, error ? "error" : "warning", error ? line.substr(7) : line, {}};
    (error ? out.errors : out.spirv.warnings).push_back(std::move(d));
  }
}

void fail(Compilation& out, const std::string& file, std::string message) {
  out.errors.push_back({file, 0, 0, "error", std::move(message), {}});
}

// Parse, link, generate SPIR-V and reflect; the glslang objects live only inside this call.
void runGlslang(const std::string& source, const CompileOptions& options, const std::string& fileName,
                const Preamble& preamble, Compilation& out) {
  const Stage stage = *options.stage;
  const EShLanguage language = kLanguage[size_t(stage)];
  EShMessages messages = EShMessages(EShMsgSpvRules | EShMsgVulkanRules);
  if (options.debugInfo) messages = EShMessages(messages | EShMsgDebugInfo);

  IncludeResolver resolver(options.includeDirs, options.virtualFiles);
  resolver.setMainSource(fileName, source,
                         options.sourceDir.value_or(std::filesystem::path(fileName).parent_path()));
  auto sourceText = [&](const std::string& name) -> const std::string* {
    return name == "<preamble>" ? &preamble.text : resolver.textOf(name);
  };
  auto collect = [&](const char* log) {
    std::vector<Diagnostic> ds = parseGlslangLog(log ? log : "", fileName, sourceText);
    for (Diagnostic& d : ds) remapPreamble(d, preamble);
    addDiagnostics(out, std::move(ds));
    out.spirv.includedFiles = resolver.includedFiles();
    out.spirv.includedVirtualFiles = resolver.includedVirtualFiles();
  };

  glslang::TShader shader(language);
  const char* text = source.data();
  const int length = int(source.size());
  const char* name = fileName.c_str();
  shader.setStringsWithLengthsAndNames(&text, &length, &name, 1);
  shader.setPreamble(preamble.text.c_str());
  shader.setEnvInput(glslang::EShSourceGlsl, language, glslang::EShClientVulkan, 100);
  shader.setEnvClient(glslang::EShClientVulkan, glslang::EShTargetVulkan_1_3);
  shader.setEnvTarget(glslang::EShTargetSpv, glslang::EShTargetSpv_1_6);
  if (options.relaxedUniforms) {
    shader.setEnvInputVulkanRulesRelaxed();
    shader.setGlobalUniformBlockName(options.relaxedUniforms->name.c_str());
    shader.setGlobalUniformSet(options.relaxedUniforms->set);
    shader.setGlobalUniformBinding(options.relaxedUniforms->binding);
  }
  Includer includer(resolver);
  const bool parsed = shader.parse(GetDefaultResources(), options.defaultVersion, ENoProfile, false, false,
                                   messages, includer);
  collect(shader.getInfoLog());
  if (!parsed) {
    if (out.errors.empty()) fail(out, fileName, "glslang rejected the shader without a message");
    return;
  }

  glslang::TProgram program; // declared after the shader: glslang needs it destroyed first
  program.addShader(&shader);
  const bool linked = program.link(messages);
  collect(program.getInfoLog());
  if (!linked) {
    if (out.errors.empty()) fail(out, fileName, "glslang could not link the shader");
    return;
  }

  glslang::SpvOptions spvOptions;
  spvOptions.generateDebugInfo = options.debugInfo;
  spv::SpvBuildLogger logger;
  std::vector<unsigned int> words;
  glslang::GlslangToSpv(*program.getIntermediate(language), words, &logger, &spvOptions);
  addSpvLog(out, logger.getAllMessages(), fileName);
  if (!out.errors.empty()) return;
  if (words.empty() || words[0] != kSpirvMagic) return fail(out, fileName, "glslang produced no SPIR-V");
  out.spirv.words.assign(words.begin(), words.end());

  if (options.reflect && !detail::reflectProgram(program, stage, out.spirv.reflection))
    fail(out, fileName, "glslang could not reflect the shader");
}

Result<Spirv> toResult(Compilation c) {
  if (!c.ok()) return makeError(formatDiagnostics(c.errors));
  return std::move(c.spirv);
}

// glslang writes the main file's name into `#line N "name"` after each include, where a '"' would end
// the string early; such names go to glslang with '\'' instead and are put back in the diagnostics.
std::string nameForGlslang(const std::string& fileName) {
  std::string s = fileName;
  for (char& c : s)
    if (c == '"') c = '\'';
  return s;
}

void restoreName(std::vector<Diagnostic>& ds, const std::string& glslangName, const std::string& fileName) {
  for (Diagnostic& d : ds)
    if (d.file == glslangName) d.file = fileName;
}

} // namespace

Compilation compileGlslDetailed(const std::string& source, const CompileOptions& options) {
  Compilation out;
  const std::string fileName = options.fileName.empty() ? "<source>" : options.fileName;
  if (!options.stage || *options.stage >= Stage::Count) {
    fail(out, fileName, "no shader stage given");
    return out;
  }
  if (!detail::ensureGlslangProcess()) {
    fail(out, fileName, "glslang failed to initialise");
    return out;
  }
  Result<Preamble> preamble = buildPreamble(options);
  if (!preamble) {
    fail(out, fileName, preamble.error().message);
    return out;
  }
  if (options.relaxedUniforms) { // glslang 12 crashes on this case under relaxed rules (loose_uniforms.h)
    if (auto retype = findLooseUniformRetype(options.preamble, source, fileName)) {
      out.errors.push_back(*retype);
      return out;
    }
  }
  const std::string glslangName = nameForGlslang(fileName);
  runGlslang(source, options, glslangName, *preamble, out);
  if (glslangName != fileName) {
    restoreName(out.errors, glslangName, fileName);
    restoreName(out.spirv.warnings, glslangName, fileName);
  }
  if (!out.ok()) out.spirv.words.clear();
  out.spirv.log = formatDiagnostics(out.spirv.warnings);
  return out;
}

Compilation compileGlslFileDetailed(const std::filesystem::path& path, CompileOptions options) {
  if (options.fileName.empty()) options.fileName = path.string();
  if (!options.sourceDir) options.sourceDir = path.parent_path();
  Compilation out;
  if (!options.stage) {
    Result<Stage> stage = stageFromPath(path);
    if (!stage) {
      std::string message = stage.error().message; // "path: cannot tell ..."; the diagnostic names the file
      const std::string prefix = path.string() + ": ";
      if (message.rfind(prefix, 0) == 0) message.erase(0, prefix.size());
      fail(out, options.fileName, message);
      return out;
    }
    options.stage = *stage;
  }
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    fail(out, options.fileName, "cannot read the file: it is a directory");
    return out;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    fail(out, options.fileName, std::string("cannot read the file: ") + std::strerror(errno));
    return out;
  }
  std::ostringstream text;
  text << in.rdbuf();
  return compileGlslDetailed(text.str(), options);
}

Result<Spirv> compileGlsl(const std::string& source, const CompileOptions& options) {
  return toResult(compileGlslDetailed(source, options));
}

Result<Spirv> compileGlslFile(const std::filesystem::path& path, CompileOptions options) {
  return toResult(compileGlslFileDetailed(path, std::move(options)));
}

} // namespace rtr::shader
