#pragma once
// Shadertoy's keyboard input: a 256x3 texture indexed by JavaScript keyCode (x = keyCode, 65 = 'A').
//   row 0: 1 while the key is held
//   row 1: 1 on the frame the key went down (cleared on the next update)
//   row 2: toggles on every press (0 at start)
// Shaders read it as texelFetch(iChannelN, ivec2(keyCode, row), 0).x, or with texture() at the texel
// centres. Stored as RGBA8_UNORM with the value in red (255 = 1.0), green and blue 0, alpha 255; Shadertoy
// uses a single-channel texture, whose .x reads the same.
// Keys arrive as GLFW key codes (the window's input) and are mapped to keyCodes here; keys without a
// JavaScript keyCode are ignored. Limits: no modifier sides (both Shift keys are keyCode 16, as in
// browsers); the numeric keypad maps to its browser codes (96..111) regardless of Num Lock.
#include "core/texture_image.h"

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace rtr::playground {

class KeyboardTexture {
public:
  static constexpr int kWidth = 256, kHeight = 3;

  // The JavaScript keyCode of a GLFW key, or -1 when it has none.
  static int jsKeyCode(int glfwKey);
  // Every GLFW key that has a keyCode (for a window building its list of held keys).
  static const std::vector<int>& mappedGlfwKeys();

  // One frame: the GLFW keys held now and those that went down since the last update.
  void update(std::span<const int> held, std::span<const int> pressedThisFrame);
  // The same with JavaScript keyCodes (0..255; others ignored).
  void updateKeyCodes(std::span<const int> held, std::span<const int> pressedThisFrame);
  void reset(); // all rows 0 (restart)

  uint8_t value(int keyCode, int row) const { return texels_[size_t(row) * kWidth + size_t(keyCode)]; }
  // Bumped whenever a texel changes, so the GPU copy is refreshed only then.
  uint64_t generation() const { return generation_; }
  // RGBA8_UNORM, one level, rows in the order above (row 0 first).
  TextureImage image() const;
  // The same bytes (kWidth * kHeight * 4).
  std::vector<uint8_t> rgba() const;

private:
  std::array<uint8_t, kWidth * kHeight> texels_{};
  uint64_t generation_ = 0;
};

} // namespace rtr::playground
