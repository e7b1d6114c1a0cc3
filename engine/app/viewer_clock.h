#pragma once
// The viewer's animation time: plays with the wall clock, pauses (Space), steps by ±1/30 s ('.' and ','),
// and is set directly by the time slider or by the fixed-time screenshot path (T + i/60). While playing
// it loops over the scene's animation range [start, end] (scene::animationRange); a scene without
// animations keeps a still time. Pure arithmetic, no clock source: the caller passes elapsed seconds.
#include <utility>

namespace rtr::app {

class AnimationClock {
public:
  static constexpr double kStep = 1.0 / 30.0; // seconds per step key

  AnimationClock() = default;
  AnimationClock(std::pair<float, float> range, double start);

  // Adds `seconds` while playing; past the range's end the time wraps to its start (loop playback).
  void advance(double seconds);
  // Moves by `frames` steps and pauses (stepping while playing would be lost in the next advance).
  void step(int frames);
  void set(double seconds) { time_ = seconds; } // not clamped: poseAt clamps per animation
  void togglePlaying() { playing_ = !playing_; }
  void setPlaying(bool on) { playing_ = on; }

  bool playing() const { return playing_; }
  double time() const { return time_; }
  double start() const { return start_; }
  double end() const { return end_; }
  bool animated() const { return end_ > start_; }

private:
  double start_ = 0.0, end_ = 0.0, time_ = 0.0;
  bool playing_ = false;
};

} // namespace rtr::app
