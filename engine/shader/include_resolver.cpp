#include "shader/include_resolver.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <system_error>

namespace rtr::shader {
namespace fs = std::filesystem;

namespace {

std::string normalName(const fs::path& p) {
  return p.lexically_normal().generic_string();
}

// "shaders/lit.frag" -> "shaders/"; "" stays "" (the current directory).
fs::path directoryOf(const std::string& name) {
  return fs::path(name).parent_path();
}

std::string describeDir(const fs::path& dir) {
  return dir.empty() ? std::string("./") : normalName(dir) + "/";
}

} // namespace

IncludeResolver::IncludeResolver(std::vector<fs::path> includeDirs, VirtualFileProvider virtualFiles)
    : includeDirs_(std::move(includeDirs)), virtualFiles_(std::move(virtualFiles)) {}

void IncludeResolver::setMainSource(const std::string& name, const std::string& text, const fs::path& dir) {
  mainName_ = name;
  mainDir_ = dir;
  IncludedSource main{name, text, false, {}, {}};
  sources_.insert_or_assign(name, std::move(main));
}

const std::string* IncludeResolver::textOf(const std::string& name) const {
  auto it = sources_.find(name);
  return it == sources_.end() ? nullptr : &it->second.text;
}

const IncludedSource* IncludeResolver::remember(IncludedSource source) {
  auto it = sources_.find(source.name);
  if (it != sources_.end() && it->second.isVirtual != source.isVirtual) {
    // A disk path and a virtual name spelled alike: keep them apart in messages.
    source.name = source.isVirtual ? "<built-in>/" + source.name : source.diskPath.generic_string();
    it = sources_.find(source.name);
  }
  if (it == sources_.end()) {
    if (source.isVirtual) {
      virtualNames_.push_back(source.virtualName);
      virtualIndex_.emplace(source.virtualName, source.name);
    } else {
      diskFiles_.push_back(source.diskPath);
    }
    it = sources_.emplace(source.name, std::move(source)).first;
  }
  return &it->second;
}

const IncludedSource* IncludeResolver::tryDisk(const fs::path& path, std::string& error) {
  const std::string name = normalName(path);
  if (auto it = sources_.find(name); it != sources_.end() && !it->second.isVirtual)
    return &it->second; // already read during this compile: the same text every time
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return nullptr;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error = "cannot read " + name + ": " + std::strerror(errno);
    return nullptr;
  }
  std::ostringstream text;
  text << in.rdbuf();
  fs::path abs = fs::weakly_canonical(fs::absolute(path, ec), ec);
  if (ec) abs = fs::absolute(path);
  return remember({name, text.str(), false, abs, {}});
}

const IncludedSource* IncludeResolver::tryVirtual(const std::string& name) {
  if (!virtualFiles_) return nullptr;
  if (auto it = virtualIndex_.find(name); it != virtualIndex_.end()) return &sources_.at(it->second);
  std::optional<std::string> text = virtualFiles_(name);
  if (!text) return nullptr;
  return remember({name, std::move(*text), true, {}, name});
}

const IncludedSource* IncludeResolver::resolve(const std::string& header, const std::string& includer,
                                               bool quoted, std::string& error) {
  error.clear();
  if (header.find('"') != std::string::npos) {
    error = "include names may not contain '\"'";
    return nullptr;
  }
  const fs::path headerPath(header);
  if (headerPath.is_absolute()) {
    if (const IncludedSource* s = tryDisk(headerPath, error)) return s;
    if (error.empty()) error = "no such file";
    return nullptr;
  }

  std::vector<std::string> searched;
  if (quoted) {
    auto it = sources_.find(includer);
    const bool includerIsVirtual = it != sources_.end() && it->second.isVirtual;
    const fs::path dir = includer == mainName_ ? mainDir_
                         : includerIsVirtual   ? directoryOf(it->second.virtualName)
                                               : directoryOf(includer);
    if (includerIsVirtual) {
      if (const IncludedSource* s = tryVirtual(normalName(dir / headerPath))) return s;
      searched.push_back("built-in " + describeDir(dir));
    } else {
      if (const IncludedSource* s = tryDisk(dir / headerPath, error)) return s;
      if (!error.empty()) return nullptr;
      searched.push_back(describeDir(dir));
    }
  }
  for (const fs::path& dir : includeDirs_) {
    if (const IncludedSource* s = tryDisk(dir / headerPath, error)) return s;
    if (!error.empty()) return nullptr;
    searched.push_back(describeDir(dir));
  }
  if (virtualFiles_) {
    if (const IncludedSource* s = tryVirtual(normalName(headerPath))) return s;
    searched.push_back("built-in files");
  }

  error = "not found (searched ";
  if (searched.empty()) error += "nowhere: no include directories";
  for (size_t i = 0; i < searched.size(); ++i) error += (i ? ", " : "") + searched[i];
  error += ")";
  return nullptr;
}

} // namespace rtr::shader
