#pragma once
// Runs the built rtr CLI as a user would (a child process), capturing exit code, stdout and stderr.
// Shared by the CLI and playground tests.
#include <filesystem>
#include <string>
#include <vector>

namespace rtr::test {

struct CliRun {
  int exitCode = -1;
  std::string out, err;
  int errLines() const; // number of non-empty stderr lines
};

std::filesystem::path cliPath(); // $RTR_CLI, else buildDir()/rtr
// With `timeoutSeconds` > 0 the child is killed after that long (exit code 124, coreutils' timeout):
// for runs that end on an event (a window waiting for a reload) rather than by themselves.
// A sanitizer report on the child's stderr adds a test failure (support/sanitizer_report.h).
CliRun runCli(const std::vector<std::string>& args, int timeoutSeconds = 0);
// The same with `shellPrefix` put in front of the command line /bin/sh runs: environment assignments
// ("RTR_TEST_FAIL_ALLOCATION=3 "), or limits and signal dispositions ("ulimit -f 64; trap '' XFSZ; ").
CliRun runCliWith(const std::string& shellPrefix, const std::vector<std::string>& args, int timeoutSeconds = 0);

// A fresh empty folder testOutputDir()/suite/name for one test's files.
std::filesystem::path scratchDir(const std::string& suite, const std::string& name);
void writeText(const std::filesystem::path& p, const std::string& text);
std::string readBytes(const std::filesystem::path& p); // the whole file ("" when unreadable)

} // namespace rtr::test
