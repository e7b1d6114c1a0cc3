// Channel inputs: iChannelResolution per channel, Shadertoy's vertical flip, filter and wrap per
// channel, cube maps. Values are written into pixels of a float target; 8-bit texels 0 and 255 and the
// sizes are exact, a linear midpoint is 0.5 within 1/255 (the filter weights' precision).
#include "multipass_support.h"
#include "playground/channel_textures.h"
#include "support/paths.h"

namespace rtr::test {
namespace {

class Channels : public MultipassVkTest {};

TEST_F(Channels, ResolutionIsEachChannelsSize) {
  const auto dir = scratchDir("channels", "resolution");
  writePng(dir / "tex.png", std::vector<std::array<uint8_t, 3>>(5 * 3, {9, 9, 9}), 5, 3);
  auto m = build(dir,
                 {{"a.glsl", "void mainImage(out vec4 c, in vec2 p) { c = vec4(1); }\n"},
                  {"image.glsl", "void mainImage(out vec4 c, in vec2 p) {\n"
                                 "  c = vec4(iChannelResolution[int(p.x)], 0);\n}\n"},
                  {"m.json", R"({"buffers": {"A": {"file": "a.glsl"}},
                                 "image": {"file": "image.glsl",
                                           "channels": [{"image": "tex.png"}, {"keyboard": true}, {"buffer": "A"}, null]}})"}},
                 "m.json", 4, 1);
  ASSERT_TRUE(m);
  const Image im = run(*m, 1);
  const float expected[4][3] = {{5, 3, 1}, {256, 3, 1}, {4, 1, 1}, {0, 0, 0}};
  for (int c = 0; c < 4; ++c)
    for (int i = 0; i < 3; ++i)
      EXPECT_EQ(im.channel(c, 0, i), expected[c][i]) << "channel " << c << " [" << i << "]";
}

TEST_F(Channels, ImagesAreFlippedUprightUnlessVflipIsOff) {
  // A 1x2 image: top row red, bottom row blue. Flipped (the default), texel (0, 0) is the bottom-left
  // (blue) and uv (0.5, 0.75) is the upper half (red): the image appears upright.
  const auto dir = scratchDir("channels", "vflip");
  writePng(dir / "tb.png", {{255, 0, 0}, {0, 0, 255}}, 1, 2);
  auto m = build(dir,
                 {{"image.glsl", "void mainImage(out vec4 c, in vec2 p) {\n"
                                 "  if (p.x < 1.0) c = texelFetch(iChannel0, ivec2(0), 0);\n"
                                 "  else if (p.x < 2.0) c = texture(iChannel0, vec2(0.5, 0.75));\n"
                                 "  else c = texelFetch(iChannel1, ivec2(0), 0);\n}\n"},
                  {"m.json", R"({"image": {"file": "image.glsl", "channels": [
                                   {"image": "tb.png", "filter": "nearest"},
                                   {"image": "tb.png", "filter": "nearest", "vflip": false}]}})"}},
                 "m.json", 3, 1);
  ASSERT_TRUE(m);
  const Image im = run(*m, 1);
  EXPECT_EQ(im.channel(0, 0, 2), 1.0f) << "flipped: texel (0,0) is the bottom row (blue)";
  EXPECT_EQ(im.channel(0, 0, 0), 0.0f);
  EXPECT_EQ(im.channel(1, 0, 0), 1.0f) << "flipped: the upper half shows the top row (red)";
  EXPECT_EQ(im.channel(2, 0, 0), 1.0f) << "vflip false: texel (0,0) is the file's first (top) row";
}

TEST_F(Channels, FilterAndWrapArePerChannel) {
  // A 2x1 image black | white. At u = 0.5 (the boundary) nearest picks one texel, linear gives 0.5.
  // At u = 1.25: repeat reads u = 0.25 (black), clamp reads the edge (white).
  const auto dir = scratchDir("channels", "filter-wrap");
  writePng(dir / "bw.png", {{0, 0, 0}, {255, 255, 255}}, 2, 1);
  auto m = build(dir,
                 {{"image.glsl", "void mainImage(out vec4 c, in vec2 p) {\n"
                                 "  int i = int(p.x);\n"
                                 "  if (i == 0) c = texture(iChannel0, vec2(0.5, 0.5));\n"
                                 "  else if (i == 1) c = texture(iChannel1, vec2(0.5, 0.5));\n"
                                 "  else if (i == 2) c = texture(iChannel0, vec2(1.25, 0.5));\n"
                                 "  else c = texture(iChannel2, vec2(1.25, 0.5));\n}\n"},
                  {"m.json", R"({"image": {"file": "image.glsl", "channels": [
                                   {"image": "bw.png", "filter": "nearest", "wrap": "repeat"},
                                   {"image": "bw.png", "filter": "linear"},
                                   {"image": "bw.png", "filter": "nearest", "wrap": "clamp"}]}})"}},
                 "m.json", 4, 1);
  ASSERT_TRUE(m);
  const Image im = run(*m, 1);
  const float nearest = im.channel(0, 0, 0);
  EXPECT_TRUE(nearest == 0.0f || nearest == 1.0f) << nearest;
  EXPECT_NEAR(im.channel(1, 0, 0), 0.5f, 1.0f / 255.0f) << "linear between black and white";
  EXPECT_EQ(im.channel(2, 0, 0), 0.0f) << "repeat: u 1.25 reads u 0.25 (black)";
  EXPECT_EQ(im.channel(3, 0, 0), 1.0f) << "clamp: u 1.25 reads the right edge (white)";
}

TEST_F(Channels, MipmapFilterBuildsTheChainAndSamplesIt) {
  // A 2x2 checker of black and white: its 1x1 level is the average 0.5; textureLod at level 1 reads it.
  const auto dir = scratchDir("channels", "mipmap");
  writePng(dir / "ck.png", {{0, 0, 0}, {255, 255, 255}, {255, 255, 255}, {0, 0, 0}}, 2, 2);
  auto m = build(dir,
                 {{"image.glsl",
                   "void mainImage(out vec4 c, in vec2 p) { c = textureLod(iChannel0, vec2(0.3), 1.0); }\n"},
                  {"m.json", R"({"image": {"file": "image.glsl", "channels": [{"image": "ck.png"}]}})"}},
                 "m.json", 1, 1);
  ASSERT_TRUE(m);
  EXPECT_NEAR(run(*m, 1).channel(0, 0, 0), 0.5f, 1.0f / 255.0f);
}

TEST_F(Channels, CubeChannelIsASamplerCubeOfTheSixFaces) {
  // assets/textures/cube: +X is a red/white checker, -X a cyan/white one; the 1x1 level averages each.
  const auto dir = scratchDir("channels", "cube");
  const std::string cube = (sourceDir() / "assets" / "textures" / "cube").string();
  auto m = build(
      dir,
      {{"image.glsl", "void mainImage(out vec4 c, in vec2 p) {\n"
                      "  c = textureLod(iChannel0, p.x < 1.0 ? vec3(1, 0, 0) : vec3(-1, 0, 0), 10.0);\n}\n"},
       {"m.json", R"({"image": {"file": "image.glsl", "channels": [{"cube": ")" + cube + R"("}]}})"}},
      "m.json", 2, 1);
  ASSERT_TRUE(m);
  const Image im = run(*m, 1);
  EXPECT_GT(im.channel(0, 0, 0), im.channel(0, 0, 1) + 0.2f) << "+X face: red over green";
  EXPECT_GT(im.channel(1, 0, 1), im.channel(1, 0, 0) + 0.2f) << "-X face: green over red";
}

TEST(ChannelTextures, FlipRowsReversesEveryLevel) {
  TextureImage t;
  t.width = 1;
  t.height = 3;
  t.format = TexelFormat::RGBA8_UNORM;
  t.levels.push_back({1, 3, {1, 0, 0, 0, 2, 0, 0, 0, 3, 0, 0, 0}});
  playground::flipRows(t);
  EXPECT_EQ(t.levels[0].bytes[0], 3);
  EXPECT_EQ(t.levels[0].bytes[4], 2);
  EXPECT_EQ(t.levels[0].bytes[8], 1);
}

} // namespace
} // namespace rtr::test
