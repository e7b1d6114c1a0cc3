#include "playground/shadertoy_mouse.h"

#include <cmath>
#include <cstdlib>
#include <sstream>

namespace rtr::playground {

void ShadertoyMouse::update(bool held, bool pressedThisFrame, glm::vec2 cursor) {
  clickedNow_ = pressedThisFrame;
  if (clickedNow_) click_ = cursor;
  // A press and release inside one frame is a click without a drag: w is positive, z already negated.
  down_ = held && (down_ || clickedNow_);
  if (down_ || clickedNow_) pos_ = cursor;
}

glm::vec4 ShadertoyMouse::iMouse() const {
  return {pos_.x, pos_.y, down_ ? click_.x : -click_.x, clickedNow_ ? click_.y : -click_.y};
}

Result<glm::vec4> parseMouseOption(const std::string& text) {
  glm::vec4 m(0.0f);
  std::stringstream ss(text);
  std::string part;
  int n = 0;
  while (std::getline(ss, part, ',')) {
    char* end = nullptr;
    const float v = std::strtof(part.c_str(), &end);
    if (n >= 4 || part.empty() || *end != '\0' || !std::isfinite(v)) n = 5;
    if (n < 4) m[n] = v;
    ++n;
  }
  if (n != 4 || text.empty() || text.back() == ',')
    return makeError("--mouse " + text + ": expected x,y,cx,cy (pixels, as Shadertoy's iMouse)");
  return m;
}

} // namespace rtr::playground
