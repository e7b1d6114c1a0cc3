#include "playground/shadertoy_uniforms.h"

namespace rtr::playground {

ShadertoyBlock packBlock(const ShadertoyInputs& in) {
  ShadertoyBlock b{};
  for (int i = 0; i < 3; ++i) b.resolution[i] = in.resolution[i];
  b.time = in.time;
  for (int i = 0; i < 4; ++i) {
    b.mouse[i] = in.mouse[i];
    b.date[i] = in.date[i];
  }
  b.timeDelta = in.timeDelta;
  b.frame = in.frame;
  b.frameRate = in.frameRate;
  b.sampleRate = in.sampleRate;
  for (int c = 0; c < kChannelCount; ++c) {
    b.channelTime[c][0] = in.channelTime[c];
    for (int i = 0; i < 3; ++i) b.channelResolution[c][i] = in.channelResolution[c][i];
  }
  return b;
}

} // namespace rtr::playground
