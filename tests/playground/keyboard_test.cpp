// The keyboard texture: its three rows for scripted keys (CPU), the GLFW -> JavaScript keyCode mapping,
// and a shader reading it through a channel (GPU, exact 0/1 values).
#include "multipass_support.h"
#include "playground/keyboard_texture.h"

namespace rtr::test {
namespace {

using playground::KeyboardTexture;

TEST(KeyboardTexture, RowsAreHeldPressedThisFrameAndToggled) {
  KeyboardTexture k;
  const int a = 65, space = 32;
  k.updateKeyCodes(std::vector<int>{a}, std::vector<int>{a});
  EXPECT_EQ(k.value(a, 0), 255);
  EXPECT_EQ(k.value(a, 1), 255);
  EXPECT_EQ(k.value(a, 2), 255);
  k.updateKeyCodes(std::vector<int>{a}, {}); // still held
  EXPECT_EQ(k.value(a, 0), 255);
  EXPECT_EQ(k.value(a, 1), 0) << "pressed lasts one frame";
  EXPECT_EQ(k.value(a, 2), 255);
  k.updateKeyCodes({}, {}); // released
  EXPECT_EQ(k.value(a, 0), 0);
  EXPECT_EQ(k.value(a, 2), 255) << "the toggle stays until the next press";
  k.updateKeyCodes(std::vector<int>{a, space}, std::vector<int>{a, space});
  EXPECT_EQ(k.value(a, 2), 0) << "a second press toggles back";
  EXPECT_EQ(k.value(space, 2), 255);
  EXPECT_EQ(k.value(66, 0), 0) << "other keys untouched";
  k.reset();
  EXPECT_EQ(k.value(space, 2), 0);
}

TEST(KeyboardTexture, GenerationChangesOnlyWithTheTexels) {
  KeyboardTexture k;
  const uint64_t g0 = k.generation();
  k.updateKeyCodes({}, {});
  EXPECT_EQ(k.generation(), g0);
  k.updateKeyCodes(std::vector<int>{70}, {});
  EXPECT_NE(k.generation(), g0);
}

TEST(KeyboardTexture, GlfwKeysMapToJavaScriptKeyCodes) {
  EXPECT_EQ(KeyboardTexture::jsKeyCode(65), 65);   // GLFW_KEY_A -> 'A'
  EXPECT_EQ(KeyboardTexture::jsKeyCode(32), 32);   // space
  EXPECT_EQ(KeyboardTexture::jsKeyCode(263), 37);  // GLFW_KEY_LEFT -> ArrowLeft
  EXPECT_EQ(KeyboardTexture::jsKeyCode(265), 38);  // up
  EXPECT_EQ(KeyboardTexture::jsKeyCode(262), 39);  // right
  EXPECT_EQ(KeyboardTexture::jsKeyCode(264), 40);  // down
  EXPECT_EQ(KeyboardTexture::jsKeyCode(340), 16);  // left shift
  EXPECT_EQ(KeyboardTexture::jsKeyCode(290), 112); // F1
  EXPECT_EQ(KeyboardTexture::jsKeyCode(-1), -1);
  KeyboardTexture k;
  k.update(std::vector<int>{263}, std::vector<int>{263});
  EXPECT_EQ(k.value(37, 0), 255);
  const TextureImage im = k.image();
  EXPECT_EQ(im.width, 256);
  EXPECT_EQ(im.height, 3);
  EXPECT_EQ(im.levels[0].bytes[size_t(37) * 4], 255);           // row 0, red
  EXPECT_EQ(im.levels[0].bytes[size_t(256 + 37) * 4], 255);     // row 1
  EXPECT_EQ(im.levels[0].bytes[size_t(256 + 38) * 4 + 3], 255); // opaque alpha
}

class KeyboardChannel : public MultipassVkTest {};

TEST_F(KeyboardChannel, ShaderReadsTheRowsOfTheScriptedKeys) {
  const auto dir = scratchDir("keyboard", "channel");
  auto m = build(
      dir,
      {{"image.glsl",
        "void mainImage(out vec4 c, in vec2 p) {\n"
        "  int key = p.x < 1.0 ? 65 : 32;\n"
        "  c = vec4(texelFetch(iChannel0, ivec2(key, 0), 0).x, texelFetch(iChannel0, ivec2(key, 1), 0).x,\n"
        "           texelFetch(iChannel0, ivec2(key, 2), 0).x, 0);\n}\n"},
       {"m.json", R"({"image": {"file": "image.glsl", "channels": [{"keyboard": true}]}})"}},
      "m.json", 2, 1);
  ASSERT_TRUE(m);
  playground::HeadlessClock clock;
  clock.width = 2;
  clock.height = 1;
  m->keyboard().update(std::vector<int>{65}, std::vector<int>{65}); // GLFW_KEY_A goes down
  auto first = m->render(playground::inputsForFrame(clock, 0), true);
  ASSERT_TRUE(first.ok()) << first.error().message;
  Image im = *first;
  EXPECT_EQ(im.channel(0, 0, 0), 1.0f);
  EXPECT_EQ(im.channel(0, 0, 1), 1.0f);
  EXPECT_EQ(im.channel(0, 0, 2), 1.0f);
  EXPECT_EQ(im.channel(1, 0, 0), 0.0f) << "space is not down";
  m->keyboard().update(std::vector<int>{65}, {}); // held, no new press
  auto second = m->render(playground::inputsForFrame(clock, 1), true);
  ASSERT_TRUE(second.ok()) << second.error().message;
  im = *second;
  EXPECT_EQ(im.channel(0, 0, 0), 1.0f);
  EXPECT_EQ(im.channel(0, 0, 1), 0.0f) << "the pressed row is refreshed on the GPU";
  EXPECT_EQ(im.channel(0, 0, 2), 1.0f);
}

} // namespace
} // namespace rtr::test
