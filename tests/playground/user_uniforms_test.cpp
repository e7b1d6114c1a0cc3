// User uniforms (playground/user_uniforms.h): loose uniforms of a Shadertoy file compiled through the real
// compileShadertoy, their hints, the std140 bytes (offsets worked out by hand below), and values kept by
// name across a reload. No Vulkan here.
#include "playground/shadertoy_source.h"
#include "playground/user_uniforms.h"

#include <cstring>
#include <gtest/gtest.h>

namespace rtr::test {
namespace {

using playground::UserUniforms;

shader::Reflection reflect(const std::string& source) {
  auto c = playground::compileShadertoy(source, "uniforms.glsl");
  EXPECT_TRUE(c.ok()) << shader::formatDiagnostics(c.compilation.errors);
  return c.compilation.spirv.reflection;
}

float floatAt(const std::vector<std::byte>& b, size_t offset) {
  float f = 0;
  EXPECT_LE(offset + 4, b.size());
  if (offset + 4 <= b.size()) std::memcpy(&f, b.data() + offset, 4);
  return f;
}
int32_t intAt(const std::vector<std::byte>& b, size_t offset) {
  int32_t i = 0;
  EXPECT_LE(offset + 4, b.size());
  if (offset + 4 <= b.size()) std::memcpy(&i, b.data() + offset, 4);
  return i;
}

// std140 by hand: speed 0, tint 16 (vec3 aligns to 16), count 28 (fits after the vec3), on 32,
// basis 48 (mat3 aligns to 16, three 16-byte columns), scale 96 (vec2 aligns to 8); size 104.
const char* kShader = R"(uniform float speed;   // 0.0, 10.0, 2.5
uniform vec3 tint;      // color
uniform int count;      // -3, 3
uniform bool on;        // 1
uniform mat3 basis;
uniform vec2 scale;     // just a comment
void mainImage(out vec4 c, in vec2 p) {
  c = vec4(tint * speed * float(count) * (on ? 1.0 : 0.0) + basis[0] + vec3(scale, 0.0), 1.0);
}
)";

TEST(UserUniforms, EveryLooseUniformIsListedWithItsBlockOffset) {
  UserUniforms u;
  u.update(reflect(kShader), kShader);
  ASSERT_EQ(u.uniforms().size(), 6u);
  const char* names[] = {"speed", "tint", "count", "on", "basis", "scale"};
  const uint32_t offsets[] = {0, 16, 28, 32, 48, 96};
  for (size_t i = 0; i < 6; ++i) {
    EXPECT_EQ(u.uniforms()[i].name, names[i]);
    EXPECT_EQ(u.uniforms()[i].offset, offsets[i]) << names[i];
  }
  EXPECT_EQ(u.blockSize(), 104u);
  EXPECT_TRUE(u.skipped().empty());
}

TEST(UserUniforms, HintsGiveRangeDefaultAndColour) {
  UserUniforms u;
  u.update(reflect(kShader), kShader);
  const auto* speed = u.find("speed");
  ASSERT_NE(speed, nullptr);
  EXPECT_EQ(speed->min, 0.0f);
  EXPECT_EQ(speed->max, 10.0f);
  EXPECT_EQ(speed->value[0], 2.5f);
  const auto* tint = u.find("tint");
  ASSERT_NE(tint, nullptr);
  EXPECT_TRUE(tint->color);
  EXPECT_EQ(tint->value[0], 1.0f); // a colour defaults to white
  EXPECT_EQ(tint->value[2], 1.0f);
  const auto* count = u.find("count");
  ASSERT_NE(count, nullptr);
  EXPECT_EQ(count->min, -3.0f);
  EXPECT_EQ(count->max, 3.0f);
  EXPECT_EQ(count->value[0], 0.0f); // 0 is inside the range
  EXPECT_EQ(u.find("on")->value[0], 1.0f);
  const auto* scale = u.find("scale"); // an ordinary comment: defaults
  ASSERT_NE(scale, nullptr);
  EXPECT_FALSE(scale->color);
  EXPECT_EQ(scale->min, 0.0f);
  EXPECT_EQ(scale->max, 1.0f);
}

TEST(UserUniforms, PackWritesEachTypeAtItsOffset) {
  UserUniforms u;
  u.update(reflect(kShader), kShader);
  const float tint[] = {0.25f, 0.5f, 0.75f};
  const float count[] = {-2.4f}; // rounds to -2
  ASSERT_TRUE(u.set("tint", tint));
  ASSERT_TRUE(u.set("count", count));
  const auto b = u.pack();
  ASSERT_EQ(b.size(), 104u);
  EXPECT_EQ(floatAt(b, 0), 2.5f);
  EXPECT_EQ(floatAt(b, 16), 0.25f);
  EXPECT_EQ(floatAt(b, 20), 0.5f);
  EXPECT_EQ(floatAt(b, 24), 0.75f);
  EXPECT_EQ(intAt(b, 28), -2);
  EXPECT_EQ(intAt(b, 32), 1); // bool true as 1
  // mat3 identity: columns 16 bytes apart, the fourth float of each column is padding (0).
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 4; ++r)
      EXPECT_EQ(floatAt(b, size_t(48 + 16 * c + 4 * r)), r == c ? 1.0f : 0.0f)
          << "column " << c << " row " << r;
  EXPECT_EQ(floatAt(b, 96), 0.0f);
}

TEST(UserUniforms, SetRefusesAnUnknownNameOrTheWrongCount) {
  UserUniforms u;
  u.update(reflect(kShader), kShader);
  const float two[] = {1.0f, 2.0f};
  EXPECT_FALSE(u.set("nope", two));
  EXPECT_FALSE(u.set("tint", two));
  EXPECT_EQ(u.find("tint")->value[0], 1.0f);
  EXPECT_FALSE(u.find("tint")->edited);
}

TEST(UserUniforms, EditedValuesSurviveAReloadByNameAndTypeChangeResets) {
  UserUniforms u;
  u.update(reflect(kShader), kShader);
  const float speed[] = {7.0f};
  const float scale[] = {0.5f, 0.25f};
  ASSERT_TRUE(u.set("speed", speed));
  ASSERT_TRUE(u.set("scale", scale));
  // The reload reorders the declarations (new offsets), changes scale's type and the hint of count.
  const char* v2 = R"(uniform vec3 scale;
uniform int count;      // -3, 3, 2
uniform float speed;    // 0.0, 10.0, 2.5
void mainImage(out vec4 c, in vec2 p) { c = vec4(scale * speed * float(count), 1.0); }
)";
  u.update(reflect(v2), v2);
  ASSERT_EQ(u.uniforms().size(), 3u);
  EXPECT_EQ(u.find("speed")->value[0], 7.0f) << "edited: kept";
  EXPECT_EQ(u.find("speed")->offset, 16u); // vec3 at 0, int at 12 (std140 packs it after the vec3)
  EXPECT_FALSE(u.find("scale")->edited) << "vec2 -> vec3: reset";
  EXPECT_EQ(u.find("scale")->value[0], 0.0f);
  EXPECT_EQ(u.find("count")->value[0], 2.0f) << "never edited: the file's new default";
  EXPECT_EQ(floatAt(u.pack(), 16), 7.0f);
}

TEST(UserUniforms, ArraysAreSkippedAndStayZero) {
  const char* src = R"(uniform float weights[3];
uniform float gain;
void mainImage(out vec4 c, in vec2 p) { c = vec4(weights[1] * gain); }
)";
  UserUniforms u;
  u.update(reflect(src), src);
  ASSERT_EQ(u.uniforms().size(), 1u);
  EXPECT_EQ(u.uniforms()[0].name, "gain");
  ASSERT_EQ(u.skipped().size(), 1u);
  EXPECT_EQ(u.skipped()[0], "weights: arrays are not offered");
  for (std::byte x : u.pack()) EXPECT_EQ(x, std::byte{0});
}

TEST(UserUniforms, AShaderWithoutLooseUniformsHasNoBlock) {
  const char* src = "void mainImage(out vec4 c, in vec2 p) { c = vec4(1.0); }\n";
  UserUniforms u;
  u.update(reflect(kShader), kShader);
  u.update(reflect(src), src);
  EXPECT_TRUE(u.uniforms().empty());
  EXPECT_EQ(u.blockSize(), 0u);
  EXPECT_TRUE(u.pack().empty());
}

} // namespace
} // namespace rtr::test
