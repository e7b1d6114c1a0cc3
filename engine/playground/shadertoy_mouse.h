#pragma once
// Shadertoy's iMouse, as its page computes it from the left button (pixels from the bottom-left, like
// fragCoord):
//   xy  the cursor while the button is held; after release the last held position stays,
//   zw  the position of the last click,
//   z   positive while the button is held, negated once it is released,
//   w   positive only on the frame of the click, negated on every other frame.
// Before the first click iMouse is (0, 0, 0, 0). The window feeds it each frame; `--mouse x,y,cx,cy`
// gives headless runs the four values directly (signs included).
#include "core/result.h"

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>
#include <string>

namespace rtr::playground {

class ShadertoyMouse {
public:
  // One frame: is the button held now, did it go down during this frame, where is the cursor.
  void update(bool held, bool pressedThisFrame, glm::vec2 cursorBottomLeft);
  glm::vec4 iMouse() const;

private:
  glm::vec2 pos_{0.0f}, click_{0.0f};
  bool down_ = false, clickedNow_ = false;
};

// "x,y,cx,cy" (four finite numbers) as --mouse gives them; an error names the option.
Result<glm::vec4> parseMouseOption(const std::string& text);

} // namespace rtr::playground
