#pragma once
// Shadertoy's per-frame inputs (https://www.shadertoy.com/howto, "Shader Inputs") with their exact
// meanings, and their std140 image in the uniform block the preamble declares (shadertoy_preamble.h).
//
//   iResolution         vec3   viewport in pixels; z is the pixel aspect ratio, always 1
//   iTime               float  seconds since the start (playback time)
//   iTimeDelta          float  seconds the last frame took (headless: exactly 1 / fps)
//   iFrameRate          float  frames per second (headless: --fps)
//   iFrame              int    frame number, 0 first
//   iMouse              vec4   xy: position while the button is down, zw: click position; signs as Shadertoy
//   iDate               vec4   year, month (0 = January), day of month (1..31), seconds since midnight
//   iChannelTime[4]     float  playback time of each channel (0: no channel here plays media)
//   iChannelResolution[4] vec3 size of each channel's texture in pixels (0 for an unbound channel)
//   iSampleRate         float  audio sample rate, 44100
#include <cstddef>
#include <cstdint>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace rtr::playground {

inline constexpr int kChannelCount = 4;
inline constexpr float kSampleRate = 44100.0f;

struct ShadertoyInputs {
  glm::vec3 resolution{0.0f, 0.0f, 1.0f};
  float time = 0.0f;
  float timeDelta = 0.0f;
  float frameRate = 0.0f;
  int32_t frame = 0;
  glm::vec4 mouse{0.0f};
  glm::vec4 date{0.0f};
  float channelTime[kChannelCount] = {};
  glm::vec3 channelResolution[kChannelCount] = {};
  float sampleRate = kSampleRate;
};

// The uniform block exactly as std140 lays it out (the order of the preamble's declarations; float and
// vec3 array elements are padded to 16 bytes by std140's array rule).
struct alignas(16) ShadertoyBlock {
  float resolution[3];
  float time;
  float mouse[4];
  float date[4];
  float timeDelta;
  int32_t frame;
  float frameRate;
  float sampleRate;
  float channelTime[kChannelCount][4];       // [i][0] used
  float channelResolution[kChannelCount][4]; // [i][0..2] used
};
static_assert(offsetof(ShadertoyBlock, mouse) == 16);
static_assert(offsetof(ShadertoyBlock, date) == 32);
static_assert(offsetof(ShadertoyBlock, timeDelta) == 48);
static_assert(offsetof(ShadertoyBlock, channelTime) == 64);
static_assert(offsetof(ShadertoyBlock, channelResolution) == 128);
static_assert(sizeof(ShadertoyBlock) == 192);

ShadertoyBlock packBlock(const ShadertoyInputs& in);

} // namespace rtr::playground
