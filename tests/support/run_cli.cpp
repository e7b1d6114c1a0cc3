#include "support/run_cli.h"

#include "support/paths.h"
#include "support/sanitizer_report.h"

#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>
#include <sys/wait.h>

namespace rtr::test {
namespace {

std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

} // namespace

int CliRun::errLines() const {
  std::istringstream ss(err);
  std::string line;
  int n = 0;
  while (std::getline(ss, line)) n += !line.empty();
  return n;
}

std::filesystem::path cliPath() {
  if (const char* p = std::getenv("RTR_CLI"); p && *p) return p;
  return buildDir() / "rtr";
}

CliRun runCli(const std::vector<std::string>& args, int timeoutSeconds) {
  return runCliWith("", args, timeoutSeconds);
}

CliRun runCliWith(const std::string& shellPrefix, const std::vector<std::string>& args, int timeoutSeconds) {
  static int counter = 0;
  const auto dir = testOutputDir();
  const auto base = dir / ("cli-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
  std::string cmd = shellPrefix;
  cmd += timeoutSeconds > 0 ? "timeout -k 5 " + std::to_string(timeoutSeconds) + " " : "";
  cmd += quote(cliPath().string());
  for (const auto& a : args) cmd += " " + quote(a);
  cmd += " </dev/null >" + quote(base.string() + ".out") + " 2>" + quote(base.string() + ".err");
  const int status = std::system(cmd.c_str());
  CliRun r;
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
  r.out = readBytes(base.string() + ".out");
  r.err = readBytes(base.string() + ".err");
  std::filesystem::remove(base.string() + ".out");
  std::filesystem::remove(base.string() + ".err");
  expectNoSanitizerReport(r.err, "rtr " + (args.empty() ? std::string() : args.front()));
  return r;
}

std::filesystem::path scratchDir(const std::string& suite, const std::string& name) {
  const auto dir = testOutputDir() / suite / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

void writeText(const std::filesystem::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
}

std::string readBytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

} // namespace rtr::test
