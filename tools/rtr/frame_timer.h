#pragma once
// Timing of repeated frames for rtr bench: per-frame milliseconds, summarised by median and minimum
// (the machine is noisy; medians of interleaved runs are what ratios are built from).
#include <algorithm>
#include <chrono>
#include <vector>

namespace rtr::cli {

struct FrameTimes {
  std::vector<double> ms;
  double median() const {
    if (ms.empty()) return 0.0;
    std::vector<double> v = ms;
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    double hi = v[v.size() / 2];
    if (v.size() % 2) return hi;
    double lo = *std::max_element(v.begin(), v.begin() + v.size() / 2);
    return 0.5 * (lo + hi);
  }
  double min() const { return ms.empty() ? 0.0 : *std::min_element(ms.begin(), ms.end()); }
};

// Runs fn() once and returns its wall time in milliseconds.
template <class F>
double timeMs(F&& fn) {
  const auto t0 = std::chrono::steady_clock::now();
  fn();
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

} // namespace rtr::cli
