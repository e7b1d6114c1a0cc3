#pragma once
// Finds the text of `#include`d shader files (GL_GOOGLE_include_directive) and remembers every file it
// handed out, for hot reload and build dependencies. No glslang types here; compiler.cpp adapts it.
//
// Search order, first hit wins:
//   #include "x"  1. next to the including file (on disk, or among virtual files if the includer is one)
//                 2. each include directory, in order        3. the virtual file provider, name "x"
//   #include <x>  steps 2 and 3 only.
// An absolute "x" is opened as it is. Virtual files let text embedded in the binary be included, e.g.
// "rtr/shading.glsl"; a disk file of the same relative name in an include directory takes precedence.
// Limits: no `#pragma once` (use #ifndef guards); names containing '"' are refused, because glslang
// quotes the name in the `#line` directives it wraps around each include.
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace rtr::shader {

// Returns the text of a virtual file such as "rtr/shading.glsl", or nullopt if there is none.
// Called on the compiling thread: a provider shared between threads must be safe to call concurrently.
using VirtualFileProvider = std::function<std::optional<std::string>(const std::string& name)>;

struct IncludedSource {
  std::string name; // the name messages use: the composed path, or the virtual name
  std::string text;
  bool isVirtual = false;
  std::filesystem::path diskPath; // absolute (weakly canonical) path of a disk file; empty if virtual
  std::string virtualName;        // the provider's name of a virtual file (usually == name)
};

class IncludeResolver {
public:
  IncludeResolver(std::vector<std::filesystem::path> includeDirs, VirtualFileProvider virtualFiles);

  // Registers the file being compiled under `name`, so diagnostics can quote its lines; its "x"
  // includes are looked for in `dir` first.
  void setMainSource(const std::string& name, const std::string& text, const std::filesystem::path& dir);

  // Resolves one #include from the file named `includer` (a name this resolver gave out, or the main
  // source). `quoted`: "x" rather than <x>. On failure returns nullptr and sets `error` to a phrase
  // naming the places searched.
  const IncludedSource* resolve(const std::string& header, const std::string& includer, bool quoted,
                                std::string& error);

  // The text of any source this resolver knows by name (main or included), or nullptr.
  const std::string* textOf(const std::string& name) const;

  // Files handed out so far, each once, in first-include order.
  const std::vector<std::filesystem::path>& includedFiles() const { return diskFiles_; }
  const std::vector<std::string>& includedVirtualFiles() const { return virtualNames_; }

private:
  const IncludedSource* tryDisk(const std::filesystem::path& path, std::string& error);
  const IncludedSource* tryVirtual(const std::string& name);
  const IncludedSource* remember(IncludedSource source);

  std::vector<std::filesystem::path> includeDirs_;
  VirtualFileProvider virtualFiles_;
  std::string mainName_;
  std::filesystem::path mainDir_;
  std::map<std::string, IncludedSource> sources_;   // by name; node-based, so text stays put for glslang
  std::map<std::string, std::string> virtualIndex_; // provider name -> name in sources_
  std::vector<std::filesystem::path> diskFiles_;
  std::vector<std::string> virtualNames_;
};

} // namespace rtr::shader
