#pragma once
// Image comparison used by `rtr diff` and by every image test (one implementation, one metric).
// Differences are per channel on stored values scaled to [0,1] (8-bit: byte/255), over R, G, B and A.
#include "core/image.h"
#include "core/result.h"

#include <string>

namespace rtr {

struct DiffStats {
  int width = 0, height = 0;
  double maxAbs = 0.0;    // largest per-channel |a-b|
  double meanAbs = 0.0;   // mean of per-channel |a-b|
  double rmse = 0.0;      // root of mean squared per-channel difference
  double psnr = 0.0;      // 20*log10(1/rmse) in dB; +inf when identical
  double threshold = 0.0; // a pixel is "over" when any channel differs by more than this
  long long pixelsOver = 0;
  double shareOver = 0.0; // pixelsOver / (width*height), in [0,1]
};

// Sizes must match (else an Error naming both sizes). threshold is in [0,1] units (2/255 for "2 levels").
Result<DiffStats> compareImages(const Image& a, const Image& b, double threshold);

// Pass rule: shareOver <= maxShareOver.
inline bool passes(const DiffStats& s, double maxShareOver) {
  return s.shareOver <= maxShareOver;
}

// Heat map of per-pixel max channel difference: black = equal, through blue/green/yellow to red at
// `scale` (1.0 = full range); pixels over the threshold are never darker than dark red.
Image diffHeatmap(const Image& a, const Image& b, double threshold, double scale = 0.25);

std::string formatDiffStats(const DiffStats& s); // one line: "max=... mean=... rmse=... psnr=... over=N (P%)"

} // namespace rtr
