#include "fuzz_support.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <unistd.h>

namespace rtr::fuzz {
namespace fs = std::filesystem;

namespace {

fs::path makeTempDir() {
  std::string pattern = (fs::temp_directory_path() / "rtr-fuzz-XXXXXX").string();
  if (mkdtemp(pattern.data()) == nullptr) fail("tempDir", "mkdtemp failed for " + pattern);
  return pattern;
}

void removeTempDir() {
  std::error_code ec;
  fs::remove_all(tempDir(), ec);
}

} // namespace

const fs::path& tempDir() {
  static const fs::path dir = makeTempDir();
  // Registered after `dir` is constructed, so it runs before `dir` is destroyed (exit runs handlers and
  // static destructors in the reverse order of their registration).
  static const bool registered = (std::atexit(removeTempDir), true);
  (void)registered;
  return dir;
}

fs::path writeInput(const std::string& name, const uint8_t* data, size_t size) {
  const fs::path path = tempDir() / name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (size > 0) out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
  out.close();
  if (!out) fail("writeInput", "cannot write " + path.string());
  return path;
}

fs::path writeInput(const std::string& name, std::string_view text) {
  return writeInput(name, reinterpret_cast<const uint8_t*>(text.data()), text.size());
}

void checkOneLine(const std::string& message, const char* what) {
  if (message.empty()) fail(what, "error with an empty message");
  if (message.find_first_of("\r\n") != std::string::npos)
    fail(what, "error message is not one line: \"" + message + "\"");
}

void fail(const char* what, const std::string& why) {
  std::fprintf(stderr, "fuzz: %s: %s\n", what, why.c_str());
  std::fflush(stderr);
  std::abort();
}

} // namespace rtr::fuzz
