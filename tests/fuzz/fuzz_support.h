#pragma once
// Shared by the fuzz harnesses (tests/fuzz/*_fuzz.cpp). Each harness defines LLVMFuzzerTestOneInput, calls
// the entry point the rtr CLI uses on the input and checks the loaders' contract: a value, or an Error whose
// message is one non-empty line. A broken contract aborts, which libFuzzer (and the replay main) reports as a
// crash with the input that caused it.
// Loaders that take a path get the input written to a file in a per-process temp dir (removed at exit).
#include "core/result.h"

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace rtr::fuzz {

// A fresh directory under the system temp dir, created on first use, removed when the process exits.
const std::filesystem::path& tempDir();

// Writes `size` bytes to tempDir()/name (replacing it) and returns the path; aborts if it cannot.
std::filesystem::path writeInput(const std::string& name, const uint8_t* data, size_t size);
std::filesystem::path writeInput(const std::string& name, std::string_view text);

// Aborts, naming `what`, unless `message` is a non-empty single line (no '\n' or '\r').
void checkOneLine(const std::string& message, const char* what);

template <class T>
void checkResult(const Result<T>& result, const char* what) {
  if (!result.ok()) checkOneLine(result.error().message, what);
}

// Prints "fuzz: <what>: <why>" to stderr and aborts.
[[noreturn]] void fail(const char* what, const std::string& why);

} // namespace rtr::fuzz
