// iMouse after a scripted drag, frame by frame, against Shadertoy's rules (playground/shadertoy_mouse.h):
// press at (10, 20), drag through (30, 40) to (50, 60), release, move on; then a second click. Expected
// values are written out by hand from the rules, not produced by the code.
#include "playground/shadertoy_mouse.h"

#include <glm/gtx/string_cast.hpp>
#include <gtest/gtest.h>

namespace rtr::test {
namespace {

using playground::ShadertoyMouse;

void expectMouse(const ShadertoyMouse& m, glm::vec4 want, const char* when) {
  EXPECT_EQ(m.iMouse(), want) << when << ": got " << glm::to_string(m.iMouse());
}

TEST(ShadertoyMouse, ScriptedDragFollowsShadertoysSignRules) {
  ShadertoyMouse m;
  expectMouse(m, {0, 0, 0, 0}, "before any click");
  m.update(false, false, {5, 5});
  expectMouse(m, {0, 0, 0, 0}, "hovering without a click");
  m.update(true, true, {10, 20});
  expectMouse(m, {10, 20, 10, 20}, "click frame: z and w positive");
  m.update(true, false, {30, 40});
  expectMouse(m, {30, 40, 10, -20}, "dragging: z positive, w negated after the click frame");
  m.update(true, false, {50, 60});
  expectMouse(m, {50, 60, 10, -20}, "still dragging");
  m.update(false, false, {70, 80});
  expectMouse(m, {50, 60, -10, -20}, "released: xy keep the last held position, z negated");
  m.update(false, false, {90, 100});
  expectMouse(m, {50, 60, -10, -20}, "moving without the button changes nothing");
  m.update(true, true, {200, 100});
  expectMouse(m, {200, 100, 200, 100}, "a second click starts over");
}

TEST(ShadertoyMouse, ClickReleasedWithinOneFrameIsAClickWithoutDrag) {
  ShadertoyMouse m;
  m.update(false, true, {12, 34});
  expectMouse(m, {12, 34, -12, 34}, "w positive on its frame, z already released");
  m.update(false, false, {0, 0});
  expectMouse(m, {12, 34, -12, -34}, "next frame");
}

TEST(ShadertoyMouse, OptionTakesFourFiniteNumbers) {
  auto ok = playground::parseMouseOption("1.5,2,-3,4");
  ASSERT_TRUE(ok) << ok.error().message;
  EXPECT_EQ(*ok, glm::vec4(1.5f, 2.0f, -3.0f, 4.0f));
  for (const char* bad : {"", "1,2,3", "1,2,3,4,5", "1,2,3,x", "1,2,3,", "1,,3,4", "inf,0,0,0"}) {
    auto r = playground::parseMouseOption(bad);
    ASSERT_FALSE(r) << bad;
    EXPECT_NE(r.error().message.find("--mouse"), std::string::npos) << r.error().message;
  }
}

} // namespace
} // namespace rtr::test
