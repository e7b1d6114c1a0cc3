#include "frame_sequence.h"

#include <cmath>
#include <cstdlib>
#include <unistd.h>

namespace rtr::cli {
namespace {

bool parseNumber(const std::string& s, float& out) {
  if (s.empty()) return false;
  char* end = nullptr;
  out = std::strtof(s.c_str(), &end);
  return *end == '\0' && std::isfinite(out);
}

} // namespace

Result<std::vector<float>> parseFrameRange(const std::string& spec) {
  const std::string usage = "--frames " + spec + ": expected START:END:STEP in seconds, e.g. 0:2:0.04";
  const size_t a = spec.find(':'), b = a == std::string::npos ? a : spec.find(':', a + 1);
  if (b == std::string::npos || spec.find(':', b + 1) != std::string::npos) return makeError(usage);
  float start, end, step;
  if (!parseNumber(spec.substr(0, a), start) || !parseNumber(spec.substr(a + 1, b - a - 1), end) ||
      !parseNumber(spec.substr(b + 1), step))
    return makeError(usage);
  if (!(step > 0.0f)) return makeError("--frames " + spec + ": STEP must be positive");
  if (end < start) return makeError("--frames " + spec + ": END must not be before START");
  const double count = std::floor((double(end) - start) / step + 1e-4) + 1;
  if (count > 100000) return makeError("--frames " + spec + ": more than 100000 frames");
  std::vector<float> times;
  for (int i = 0; i < int(count); ++i) times.push_back(float(double(start) + i * double(step)));
  return times;
}

Result<void> checkFramePattern(const std::string& pattern) {
  int conversions = 0;
  for (size_t i = 0; i < pattern.size(); ++i) {
    if (pattern[i] != '%') continue;
    if (i + 1 < pattern.size() && pattern[i + 1] == '%') {
      ++i;
      continue;
    }
    size_t j = i + 1;
    if (j < pattern.size() && pattern[j] == '0') ++j;
    if (j < pattern.size() && pattern[j] >= '1' && pattern[j] <= '9') ++j;
    if (j >= pattern.size() || pattern[j] != 'd')
      return makeError("-o " + pattern +
                       ": only %d or %0Nd (N = 1..9) may name the frame number (write %% for %)");
    ++conversions;
    i = j;
  }
  if (conversions != 1)
    return makeError("-o " + pattern +
                     ": with --frames the output needs exactly one frame number, e.g. out_%04d.png");
  return {};
}

std::string framePath(const std::string& pattern, int index) {
  std::string out;
  for (size_t i = 0; i < pattern.size(); ++i) {
    if (pattern[i] != '%') {
      out += pattern[i];
      continue;
    }
    if (pattern[i + 1] == '%') {
      out += '%';
      ++i;
      continue;
    }
    size_t j = i + 1;
    int width = 0;
    if (pattern[j] == '0') ++j;
    if (pattern[j] >= '1' && pattern[j] <= '9') width = pattern[j++] - '0';
    std::string digits = std::to_string(index);
    if (int(digits.size()) < width) digits.insert(0, size_t(width) - digits.size(), '0');
    out += digits;
    i = j; // at the 'd'
  }
  return out;
}

ProgressBar::ProgressBar(int total, std::FILE* out)
    : total_(total), out_(out), tty_(isatty(fileno(out)) != 0) {}

void ProgressBar::update(int done, float time) {
  if (!tty_) return;
  constexpr int kWidth = 30;
  const int filled = total_ > 0 ? done * kWidth / total_ : kWidth;
  std::string bar(size_t(filled), '#');
  bar.append(size_t(kWidth - filled), '.');
  std::fprintf(out_, "\r[%s] %d/%d  t = %.3f s", bar.c_str(), done, total_, double(time));
  std::fflush(out_);
}

void ProgressBar::finish() {
  if (tty_) std::fprintf(out_, "\n");
}

} // namespace rtr::cli
