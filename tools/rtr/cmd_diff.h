#pragma once
#include "common.h"

namespace rtr::cli {

struct DiffArgs {
  std::string a, b;
  std::string fail = "2/255"; // per-channel threshold in [0,1] units; "k/255" accepted
  double failPercent = 0.1;   // the share of pixels over the threshold that still passes, in percent
  std::string output;         // heat map
};

CLI::App* addDiffCommand(CLI::App& app, DiffArgs& args);
int runDiff(const DiffArgs& args);

} // namespace rtr::cli
