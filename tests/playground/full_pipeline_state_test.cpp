// Full-pipeline mode on the engine side (playground/full_pipeline.h): state edits in the effect JSON
// reload and change the pixels as the state says, a broken edit keeps the last good effect and names the
// file and line, the geometry shader of the exploded example really moves geometry, and the stencil of
// the hologram example really stops double blending.
#include "full_pipeline_support.h"
#include "support/paths.h"
#include "support/run_cli.h"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace rtr::test {
namespace {

class FullPipelineState : public FullPipelineTest {
protected:
  // Renders the player's current effect at 64x64 into a UNORM target (stored values = shader values).
  Image frame(playground::EffectPlayer& player, int size = 64) {
    render::FrameOptions f;
    f.width = f.height = size;
    f.format = gfx::ColorFormat::RGBA8_UNORM;
    auto image = player.render(f);
    EXPECT_TRUE(image) << (image ? "" : image.error().message);
    return image ? *image : Image{};
  }
  static int byte(const Image& im, int x, int y, int c) { return im.u8[im.index(x, y, c)]; }
};

const std::string kFacing =
    "outColor = gl_FrontFacing ? vec4(1.0, 0.0, 0.0, 1.0) : vec4(0.0, 1.0, 0.0, 1.0);";

std::string depthAndCull(const std::string& cull) {
  return R"({"depth": {"test": true, "write": true}, "raster": {"cull": ")" + cull + R"("}})";
}

// The sphere's centre pixel sees its front face nearest; culling decides which face is left there.
TEST_F(FullPipelineState, CullEditReloadsAndPicksTheFace) {
  const auto dir = scratchDir("full_pipeline", "cull");
  const auto json = writeEffect(dir, "facing", depthAndCull("none"), kFacing);
  playground::EffectPlayer player(renderer(), json, {});
  ASSERT_TRUE(player.reload().ok);
  Image none = frame(player);
  ASSERT_FALSE(none.empty());
  EXPECT_EQ(byte(none, 32, 32, 0), 255) << "cull none: the front face is nearer";
  EXPECT_EQ(byte(none, 32, 32, 1), 0);

  writeEffect(dir, "facing", depthAndCull("front"), kFacing);
  const auto load = player.reload();
  ASSERT_TRUE(load.ok) << load.message;
  Image front = frame(player);
  EXPECT_EQ(byte(front, 32, 32, 0), 0) << "cull front: only the inside (back faces) is left";
  EXPECT_EQ(byte(front, 32, 32, 1), 255);

  writeEffect(dir, "facing", depthAndCull("front-and-back"), kFacing);
  ASSERT_TRUE(player.reload().ok);
  Image both = frame(player);
  int drawn = 0;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) drawn += byte(both, x, y, 0) == 255 || byte(both, x, y, 1) == 255;
  EXPECT_EQ(drawn, 0) << "cull front-and-back draws no triangle";
}

// Without a depth test both sphere layers reach the centre pixel: opaque keeps the last one (64 = 0.25),
// additive sums the clear colour and both layers (8 + 64 + 64, lavapipe blends at 8 bits).
TEST_F(FullPipelineState, BlendEditReloadsFromOpaqueToAdditive) {
  const auto dir = scratchDir("full_pipeline", "blend");
  const std::string quarter = "outColor = vec4(0.25, 0.0, 0.0, 1.0);";
  const auto json = writeEffect(dir, "quarter", R"({"raster": {"cull": "none"}})", quarter);
  playground::EffectPlayer player(renderer(), json, {});
  ASSERT_TRUE(player.reload().ok);
  const Image opaque = frame(player);
  ASSERT_FALSE(opaque.empty());
  EXPECT_NEAR(byte(opaque, 32, 32, 0), 64, 1);
  const int clearRed = byte(opaque, 0, 0, 0); // the corner shows the clear colour (0.03 -> 8)
  EXPECT_NEAR(clearRed, 8, 1);

  writeEffect(dir, "quarter", R"({"raster": {"cull": "none"}, "blend": {"targets": ["additive"]}})", quarter);
  ASSERT_TRUE(player.reload().ok);
  const Image additive = frame(player);
  EXPECT_NEAR(byte(additive, 32, 32, 0), clearRed + 128, 2) << "clear + two layers of 0.25";
  EXPECT_EQ(byte(additive, 0, 0, 0), clearRed) << "outside the sphere nothing is added";
}

// The hologram example with its stencil on and off: off, pixels where the front and back lattices cross
// are blended twice (brighter); on, once. Additive blending never darkens, so no pixel may get darker.
TEST_F(FullPipelineState, HologramStencilStopsDoubleBlending) {
  const auto src = sourceDir() / "assets" / "playground" / "effects";
  const auto dir = scratchDir("full_pipeline", "stencil");
  for (const char* f : {"hologram.json", "hologram.vert.glsl", "hologram.frag.glsl"})
    std::filesystem::copy_file(src / f, dir / f);
  playground::EffectPlayer player(renderer(), dir / "hologram.json", {});
  ASSERT_TRUE(player.reload().ok);
  const Image once = frame(player, 160);
  ASSERT_FALSE(once.empty());

  std::string text = readBytes(dir / "hologram.json");
  const std::string on = "\"test\": true";
  ASSERT_NE(text.find(on), std::string::npos);
  text.replace(text.find(on), on.size(), "\"test\": false");
  writeText(dir / "hologram.json", text);
  ASSERT_TRUE(player.reload().ok);
  const Image twice = frame(player, 160);

  int brighter = 0, darker = 0, lit = 0;
  for (int y = 0; y < 160; ++y)
    for (int x = 0; x < 160; ++x) {
      const int a = byte(once, x, y, 1), b = byte(twice, x, y, 1);
      lit += a > 60;
      brighter += b > a + 8;
      darker += b < a - 1;
    }
  EXPECT_GT(lit, 500) << "the lattice is drawn";
  EXPECT_GT(brighter, 50) << "crossings are blended twice without the stencil";
  EXPECT_EQ(darker, 0);
}

// A compile error keeps the last good effect (same pixels), names file:line, and a fix recovers.
TEST_F(FullPipelineState, BrokenShaderKeepsTheLastGoodEffect) {
  const auto dir = scratchDir("full_pipeline", "broken");
  const auto json =
      writeEffect(dir, "fix", R"({"raster": {"cull": "back"}})", "outColor = vec4(1.0, 0.0, 0.0, 1.0);");
  playground::EffectPlayer player(renderer(), json, {});
  ASSERT_TRUE(player.reload().ok);
  const Image good = frame(player);

  // fragmentShader() puts the body on line 6.
  writeText(dir / "fix.frag.glsl", fragmentShader("outColor = vec4(1.0, 0.0, 0.0, undefinedAlpha);"));
  const auto broken = player.reload();
  EXPECT_FALSE(broken.ok);
  EXPECT_EQ(broken.errors, 1u);
  EXPECT_NE(broken.errorLine.find("fix.frag.glsl:6:"), std::string::npos) << broken.errorLine;
  EXPECT_NE(broken.errorLine.find("undefinedAlpha"), std::string::npos) << broken.errorLine;
  EXPECT_NE(broken.message.find("^"), std::string::npos) << "a caret under the column:\n" << broken.message;
  const Image kept = frame(player);
  EXPECT_EQ(kept.u8, good.u8) << "the last good effect keeps rendering";

  writeText(dir / "fix.frag.glsl", fragmentShader("outColor = vec4(0.0, 0.0, 1.0, 1.0);"));
  ASSERT_TRUE(player.reload().ok);
  const Image fixed = frame(player);
  EXPECT_EQ(byte(fixed, 32, 32, 2), 255);
  EXPECT_EQ(byte(fixed, 32, 32, 0), 0);
}

// A state typo is one line with the JSON path and the nearest value, and changes nothing.
TEST_F(FullPipelineState, BadStateKeepsTheLastGoodEffect) {
  const auto dir = scratchDir("full_pipeline", "badstate");
  const auto json = writeEffect(dir, "facing", depthAndCull("none"), kFacing);
  playground::EffectPlayer player(renderer(), json, {});
  ASSERT_TRUE(player.reload().ok);
  const Image good = frame(player);
  writeEffect(dir, "facing", depthAndCull("fornt"), kFacing);
  const auto bad = player.reload();
  EXPECT_FALSE(bad.ok);
  EXPECT_EQ(bad.errorLine.find('\n'), std::string::npos);
  EXPECT_NE(bad.errorLine.find("$.state.raster.cull"), std::string::npos) << bad.errorLine;
  EXPECT_NE(bad.errorLine.find("did you mean 'front'"), std::string::npos) << bad.errorLine;
  EXPECT_EQ(frame(player).u8, good.u8);
}

// Hot reload watches the effect, its stages and what they #include from disk.
TEST_F(FullPipelineState, WatchedFilesIncludeTheIncludes) {
  const auto dir = scratchDir("full_pipeline", "watch");
  writeText(dir / "tint.glsl", "const vec3 kTint = vec3(0.5);\n");
  const auto json =
      writeEffect(dir, "inc", R"({})", "#include \"tint.glsl\"\n  outColor = vec4(kTint, 1.0);");
  // An #include inside main() is not valid GLSL; put it at file scope instead.
  writeText(
      dir / "inc.frag.glsl",
      "#version 450\n#include \"lib/shading.glsl\"\n#include \"lib/interface.glsl\"\n#include \"tint.glsl\"\n"
      "layout(location = 0) out vec4 outColor;\n"
      "void main() { outColor = vec4(kTint, 1.0); }\n");
  playground::EffectPlayer player(renderer(), json, {});
  ASSERT_TRUE(player.reload().ok);
  const auto& w = player.watchedFiles();
  auto has = [&](const std::string& name) {
    return std::any_of(w.begin(), w.end(), [&](const auto& p) { return p.filename() == name; });
  };
  EXPECT_TRUE(has("inc.json"));
  EXPECT_TRUE(has("inc.vert.glsl"));
  EXPECT_TRUE(has("inc.frag.glsl"));
  EXPECT_TRUE(has("tint.glsl"));
  EXPECT_EQ(w.size(), 4u) << "the embedded library (lib/...) is not on disk";
}

// The geometry shader pushes every shard 0.12 out along its face normal (a quarter of the radius) and
// shrinks it to 0.7 of its size: shards are drawn beyond the outline of the same effect without its
// geometry stage, and gaps (the clear colour) open inside that outline.
TEST_F(FullPipelineState, ExplodedGeometryShaderMovesTheShards) {
  const auto src = sourceDir() / "assets" / "playground" / "effects";
  const auto dir = scratchDir("full_pipeline", "exploded");
  for (const char* f : {"exploded.json", "exploded.vert.glsl", "exploded.geom.glsl", "exploded.frag.glsl"})
    std::filesystem::copy_file(src / f, dir / f);
  playground::EffectPlayer player(renderer(), dir / "exploded.json", {});
  ASSERT_TRUE(player.reload().ok);
  const Image exploded = frame(player, 128);
  // The same effect without its geometry stage needs the vertex outputs the pixel shader reads.
  std::string text = readBytes(dir / "exploded.json");
  const std::string gs = "\"geometry\": \"exploded.geom.glsl\",";
  ASSERT_NE(text.find(gs), std::string::npos);
  text.erase(text.find(gs), gs.size());
  writeText(dir / "exploded.json", text);
  writeText(dir / "exploded.frag.glsl", fragmentShader("outColor = vec4(1.0);"));
  ASSERT_TRUE(player.reload().ok);
  const Image plain = frame(player, 128);
  // Drawn = differs from the clear colour (the corner pixel) in some channel.
  auto drawn = [](const Image& im, int x, int y) {
    for (int c = 0; c < 3; ++c)
      if (std::abs(int(im.u8[im.index(x, y, c)]) - int(im.u8[im.index(0, 0, c)])) > 2) return true;
    return false;
  };
  auto covered = [&](const Image& im) {
    int n = 0;
    for (int y = 0; y < im.height; ++y)
      for (int x = 0; x < im.width; ++x) n += drawn(im, x, y);
    return n;
  };
  EXPECT_GT(covered(plain), 2000) << "the plain sphere is drawn";
  int outside = 0, gaps = 0; // shards beyond the plain silhouette; clear colour inside it
  for (int y = 0; y < 128; ++y)
    for (int x = 0; x < 128; ++x) {
      outside += drawn(exploded, x, y) && !drawn(plain, x, y);
      gaps += drawn(plain, x, y) && !drawn(exploded, x, y);
    }
  EXPECT_GT(outside, 300) << "shards pushed beyond the radius";
  EXPECT_GT(gaps, 20) << "the shrunken shards leave gaps";
}

TEST(FullPipelineMeshes, EveryNamedMeshExistsAndUnknownNamesListThem) {
  for (const auto& name : playground::builtinMeshNames()) {
    auto m = playground::builtinMesh(name);
    ASSERT_TRUE(m) << name;
    EXPECT_GT(m->vertices.size(), 3u) << name;
  }
  auto bad = playground::builtinMesh("teapot");
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().message,
            "--mesh teapot: unknown mesh (valid: sphere, cube, plane, torus, cylinder, cone, or a scene/glTF "
            "file)");
}

} // namespace
} // namespace rtr::test
