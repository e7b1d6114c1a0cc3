// rtr diff A B: the comparison every image test uses (core/image_compare.h), as a command.
// Exit 0 when the images pass the rule (at most --fail-percent of the pixels have a channel differing by
// more than --fail), 1 when they do not, 2 for bad input (unreadable file, different sizes, bad option).
#include "cmd_diff.h"

#include "core/image_compare.h"
#include "core/image_io.h"

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>

namespace rtr::cli {
namespace {

// "0.01" or "2/255".
Result<double> parseThreshold(const std::string& s) {
  char* end = nullptr;
  double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() && *end == '/') {
    char* end2 = nullptr;
    const double d = std::strtod(end + 1, &end2);
    if (end2 != end + 1 && *end2 == '\0' && d > 0) return v / d;
  } else if (end != s.c_str() && *end == '\0' && std::isfinite(v) && v >= 0) {
    return v;
  }
  return makeError("--fail " + s + ": expected a threshold >= 0 such as 0.01 or 2/255");
}

} // namespace

CLI::App* addDiffCommand(CLI::App& app, DiffArgs& args) {
  CLI::App* cmd = app.add_subcommand(
      "diff", "Compare two images: max/mean difference, RMSE, PSNR, pixels over a threshold");
  cmd->add_option("a", args.a, "First image (e.g. the golden)")->required();
  cmd->add_option("b", args.b, "Second image (e.g. the actual)")->required();
  cmd->add_option("--fail", args.fail,
                  "Per-channel difference that makes a pixel fail, in [0,1] (0.01) or levels (2/255)")
      ->capture_default_str();
  cmd->add_option("--fail-percent", args.failPercent, "Percentage of failing pixels still allowed")
      ->capture_default_str();
  cmd->add_option("-o,--output", args.output, "Write a difference heat map (.png or .exr)");
  return cmd;
}

int runDiff(const DiffArgs& args) {
  auto threshold = parseThreshold(args.fail);
  if (!threshold) return reportError("diff", threshold.error());
  if (!(args.failPercent >= 0.0 && args.failPercent <= 100.0))
    return badInput("diff", "--fail-percent must be in [0, 100]");
  if (!args.output.empty())
    if (auto ok = checkWritableImagePath(args.output); !ok) return reportError("diff", ok.error());
  auto a = readImage(args.a);
  if (!a) return reportError("diff", a.error());
  auto b = readImage(args.b);
  if (!b) return reportError("diff", b.error());
  auto stats = compareImages(*a, *b, *threshold);
  if (!stats) return reportError("diff", stats.error());
  if (!args.output.empty())
    if (auto w = writeImage(args.output, diffHeatmap(*a, *b, *threshold)); !w)
      return reportError("diff", w.error());
  const bool pass = passes(*stats, args.failPercent / 100.0);
  std::printf("%s %s\n", pass ? "PASS" : "FAIL", formatDiffStats(*stats).c_str());
  return pass ? kExitOk : kExitFailure;
}

} // namespace rtr::cli
