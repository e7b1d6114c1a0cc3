#pragma once
// `rtr render --frames START:END:STEP -o out_%04d.png`: the times of an image sequence, the file name of
// each frame, and a progress bar for a terminal.
#include "core/result.h"

#include <cstdio>
#include <string>
#include <vector>

namespace rtr::cli {

// "0:2:0.5" -> 0, 0.5, 1, 1.5, 2 (END included when it falls on a step, within 1e-4 of a step). STEP > 0,
// END >= START, at most 100000 frames; one-line errors naming the option.
Result<std::vector<float>> parseFrameRange(const std::string& spec);

// An output pattern with exactly one integer conversion %d or %0Nd (N <= 9) and no other % but "%%".
// The frame number is the index in the sequence (0, 1, 2, ...).
Result<void> checkFramePattern(const std::string& pattern);
std::string framePath(const std::string& pattern, int index);

// "[#####.....] 12/40  t = 1.200 s" rewritten in place on a terminal; silent elsewhere (the caller prints a
// line per frame instead).
class ProgressBar {
public:
  ProgressBar(int total, std::FILE* out);
  bool active() const { return tty_; }
  void update(int done, float time);
  void finish();

private:
  int total_;
  std::FILE* out_;
  bool tty_;
};

} // namespace rtr::cli
