#pragma once
// The playground's benchmarks (rtr bench reload FILE, rtr bench play FILE), for docs/performance.md.
#include "cmd_bench.h"

namespace rtr::cli {

// `rtr bench reload FILE`: save -> new pixels latency of hot reload, median of --reloads (20) saves.
int runBenchReload(const BenchArgs& args);
// `rtr bench play FILE`: frame time of a Shadertoy shader at 800x450 (render + readback, as a window
// frame is uploaded from the host, and render alone).
int runBenchPlay(const BenchArgs& args);

} // namespace rtr::cli
