#include "app/viewer_clock.h"

#include <cmath>

namespace rtr::app {

AnimationClock::AnimationClock(std::pair<float, float> range, double start)
    : start_(range.first), end_(range.second), time_(start), playing_(range.second > range.first) {}

void AnimationClock::advance(double seconds) {
  if (!playing_ || !animated()) return;
  time_ += seconds;
  // Loop only forward past the end; a time before the start (set by hand) plays up to it first.
  if (time_ > end_) time_ = start_ + std::fmod(time_ - start_, end_ - start_);
}

void AnimationClock::step(int frames) {
  playing_ = false;
  time_ += frames * kStep;
}

} // namespace rtr::app
