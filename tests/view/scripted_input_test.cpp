// The windows' scripted input (app/scripted_input.h): the key script and the resize hook parse what the
// tests pass and refuse anything else with one line naming the source.
#include "app/scripted_input.h"

#include <GLFW/glfw3.h>
#include <gtest/gtest.h>

namespace rtr::app {
namespace {

TEST(ScriptedInput, KeyScriptMapsFramesToGlfwKeys) {
  auto keys = parseKeyScript("0:f12,3:c,3:space,10:escape", "--keys");
  ASSERT_TRUE(keys.ok()) << keys.error().message;
  EXPECT_EQ(keys->size(), 4u);
  EXPECT_EQ(keys->count(3), 2u);
  EXPECT_EQ(keys->find(0)->second, GLFW_KEY_F12);
  EXPECT_EQ(keys->find(10)->second, GLFW_KEY_ESCAPE);
  auto range = keys->equal_range(3);
  EXPECT_EQ(range.first->second, GLFW_KEY_C); // in the order given
  EXPECT_EQ(std::next(range.first)->second, GLFW_KEY_SPACE);
}

TEST(ScriptedInput, BadKeyScriptsAreOneLineNamingTheSource) {
  for (const char* bad : {"3", "x:c", "-1:c", "2:", "2:ctrl"}) {
    auto keys = parseKeyScript(bad, std::string("--keys ") + bad);
    ASSERT_FALSE(keys.ok()) << bad;
    EXPECT_EQ(keys.error().message.rfind(std::string("--keys ") + bad + ": expected F:KEY", 0), 0u)
        << keys.error().message;
    EXPECT_EQ(keys.error().message.find('\n'), std::string::npos);
  }
}

TEST(ScriptedInput, ResizeAtParsesFrameAndSizeAndRefusesTheRest) {
  auto r = parseResizeAt("5:320x200", "--resize-at");
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->frame, 5);
  EXPECT_EQ(r->width, 320);
  EXPECT_EQ(r->height, 200);
  for (const char* bad : {"", "5", "5:320", "5:0x200", "-1:320x200", "5:320x200x", "5:320x-2"}) {
    auto b = parseResizeAt(bad, "RTR_PLAY_RESIZE_AT=" + std::string(bad));
    ASSERT_FALSE(b.ok()) << bad;
    EXPECT_EQ(b.error().message,
              "RTR_PLAY_RESIZE_AT=" + std::string(bad) + ": expected F:WxH (frame index, new window size)");
  }
}

} // namespace
} // namespace rtr::app
