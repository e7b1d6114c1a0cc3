// Textures in scene files (docs/scene-format.md, "Textures"): every key of "textures", of the materials'
// texture slots, of samplers and projectors lands in the right Scene field, and every mistake is one line
// with its JSON path. Image files are written here (core/image_io, OpenImageIO) into a fresh folder.
#include "core/image_io.h"
#include "core/texture_procedural.h"
#include "scene/load.h"
#include "support/paths.h"

#include <cstring>
#include <fstream>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

namespace rtr::scene {
namespace {

namespace fs = std::filesystem;

Result<Scene> parse(const std::string& members, const fs::path& file = "scene.json") {
  return parseSceneJson("{" + members + (members.empty() ? "" : ", ") + R"("objects": []})", file);
}

Scene parsed(const std::string& members, const fs::path& file = "scene.json") {
  auto r = parse(members, file);
  EXPECT_TRUE(r.ok()) << r.error().message;
  return r.ok() ? std::move(*r) : Scene{};
}

std::string errorOf(const std::string& members, const fs::path& file = "scene.json") {
  auto r = parse(members, file);
  if (r.ok()) return "(parsed without error)";
  EXPECT_EQ(r.error().message.find('\n'), std::string::npos) << "one line";
  return r.error().message;
}

const std::string kChecker = R"("checker": {"procedural": {"type": "checker", "size": 64, "squares": 4}})";

// A scene with the checker texture and one material whose body is `material`.
std::string withMaterial(const std::string& material, const std::string& moreTextures = "") {
  return R"("textures": {)" + kChecker + moreTextures + R"(}, "materials": {"m": {)" + material + "}}";
}

const Material& onlyMaterial(const Scene& s) {
  static const Material none;
  return s.materials.empty() ? none : s.materials[0];
}

fs::path freshDir(const std::string& name) {
  const fs::path dir = test::testOutputDir() / "scene-json-textures" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void writePng(const fs::path& file, int w, int h, uint8_t value) {
  Image im = Image::makeU8(w, h);
  std::fill(im.u8.begin(), im.u8.end(), value);
  for (size_t i = 3; i < im.u8.size(); i += 4) im.u8[i] = 255;
  auto r = writeImage(file, im);
  ASSERT_TRUE(r.ok()) << r.error().message;
}

// --- "textures" -------------------------------------------------------------------------------------------

TEST(SceneJsonTextures, ProceduralCheckerWithDefaultBoxMips) {
  Scene s = parsed(R"("textures": {)" + kChecker + "}");
  ASSERT_EQ(s.textures.size(), 1u);
  const Texture& t = s.textures[0];
  EXPECT_EQ(t.name, "checker");
  EXPECT_EQ(t.mips, MipSource::Image);
  EXPECT_EQ(t.image.width, 64);
  EXPECT_EQ(t.image.format, TexelFormat::RGBA8_SRGB);
  EXPECT_EQ(t.image.levels.size(), 7u); // 64, 32, ..., 1
  // A white/black checker of 16-texel squares: each texel of level 2 (16x16) averages 4x4 texels inside one
  // square, so the squares (now 4 texels wide) stay pure white and black.
  EXPECT_EQ(t.image.levels[2].bytes[0], 255);
  EXPECT_EQ(t.image.levels[2].bytes[4 * 4], 0);
}

TEST(SceneJsonTextures, MipmapsNoneGpuAndFilters) {
  Scene s = parsed(R"("textures": {
      "a": {"procedural": {"type": "uv-grid", "size": [64, 32], "cells": [8, 4]}, "mipmaps": "none"},
      "b": {"procedural": {"type": "uv-grid"}, "mipmaps": "gpu"},
      "c": {"procedural": {"type": "gradient", "size": [16, 4]}, "mipmaps": "kaiser"},
      "d": {"procedural": {"type": "checker", "size": [13, 7], "squares": 1}, "mipmaps": "triangle"},
      "e": {"procedural": {"type": "checker"}, "mipmaps": "lanczos3", "colorspace": "linear"}})");
  ASSERT_EQ(s.textures.size(), 5u);
  EXPECT_EQ(s.textures[0].mips, MipSource::None);
  EXPECT_EQ(s.textures[0].image.levels.size(), 1u);
  EXPECT_EQ(s.textures[0].image.width, 64);
  EXPECT_EQ(s.textures[0].image.height, 32);
  EXPECT_EQ(s.textures[1].mips, MipSource::Gpu);
  EXPECT_EQ(s.textures[1].image.levels.size(), 1u); // the blits make the rest
  EXPECT_EQ(s.textures[2].mips, MipSource::Image);
  EXPECT_EQ(s.textures[2].image.levels.size(), 5u);
  EXPECT_EQ(s.textures[3].image.levels.size(), 4u); // 13x7, 6x3, 3x1, 1x1
  EXPECT_EQ(s.textures[4].image.format, TexelFormat::RGBA8_UNORM);
  EXPECT_EQ(s.textures[4].image.levels.size(), 9u);
}

TEST(SceneJsonTextures, ProceduralParametersReachTheTexels) {
  Scene s = parsed(R"("textures": {
      "g": {"procedural": {"type": "gradient", "size": [4, 1], "color_a": 0, "color_b": [1, 1, 1],
                           "space": "srgb"}, "mipmaps": "none"},
      "k": {"procedural": {"type": "checker", "size": 2, "squares": 2, "color_a": [1, 0, 0, 0.5],
                           "color_b": 0.5}, "mipmaps": "none", "colorspace": "linear"},
      "f": {"procedural": {"type": "sdf-glyph", "size": 32, "spread": 2}, "mipmaps": "none"}})");
  ASSERT_EQ(s.textures.size(), 3u);
  // Even in code values: t = 0.125 .. 0.875 -> 32, 96, 159, 223 stored in the sRGB texture.
  const auto& g = s.textures[0].image.levels[0].bytes;
  EXPECT_EQ(g[0], 32);
  EXPECT_EQ(g[4], 96);
  EXPECT_EQ(g[8], 159);
  EXPECT_EQ(g[12], 223);
  const auto& k = s.textures[1].image.levels[0].bytes;
  EXPECT_EQ((std::vector<int>{k[0], k[1], k[2], k[3], k[4]}), (std::vector<int>{255, 0, 0, 128, 128}));
  EXPECT_EQ(s.textures[2].image.format, TexelFormat::RGBA8_UNORM);
  EXPECT_EQ(s.textures[2].image.width, 32);
}

TEST(SceneJsonTextures, TintLevels) {
  Scene s = parsed(R"("textures": {
      "all": {"procedural": {"type": "checker", "size": 8}, "tint_levels": true},
      "some": {"procedural": {"type": "checker", "size": 8}, "tint_levels": [[0, 0, 1], [1, 1, 0, 1]],
               "tint_first_level": 1, "colorspace": "linear"}})");
  ASSERT_EQ(s.textures.size(), 2u);
  const auto& all = s.textures[0].image.levels;
  ASSERT_EQ(all.size(), 4u);
  EXPECT_EQ((std::vector<int>{all[0].bytes[0], all[0].bytes[1], all[0].bytes[2]}),
            (std::vector<int>{255, 0, 0}));
  EXPECT_EQ((std::vector<int>{all[1].bytes[0], all[1].bytes[1], all[1].bytes[2]}),
            (std::vector<int>{0, 255, 0}));
  const auto& some = s.textures[1].image.levels;
  EXPECT_EQ(some[0].bytes[0], 255); // level 0 keeps the checker (white top-left square)
  EXPECT_EQ(some[0].bytes[4 * 7], 0);
  EXPECT_EQ((std::vector<int>{some[1].bytes[0], some[1].bytes[2]}), (std::vector<int>{0, 255}));
  EXPECT_EQ((std::vector<int>{some[2].bytes[0], some[2].bytes[1], some[2].bytes[2]}),
            (std::vector<int>{255, 255, 0}));
  EXPECT_EQ(some[3].bytes[2], 255); // cycles back to blue
}

TEST(SceneJsonTextures, FilesResolveAgainstTheSceneFolder) {
  const fs::path dir = freshDir("files");
  fs::create_directories(dir / "img");
  writePng(dir / "img" / "grey.png", 8, 4, 100);
  Scene s = parsed(R"("textures": {"lin": {"file": "img/grey.png", "colorspace": "linear", "mipmaps": "box"},
                                   "srgb": {"file": "img/grey.png", "mipmaps": "none"}})",
                   dir / "scene.json");
  ASSERT_EQ(s.textures.size(), 2u);
  EXPECT_EQ(s.textures[0].image.format, TexelFormat::RGBA8_UNORM);
  EXPECT_EQ(s.textures[0].image.levels.size(), 4u);
  EXPECT_EQ(s.textures[0].image.levels[0].bytes[0], 100);
  EXPECT_EQ(s.textures[1].image.format, TexelFormat::RGBA8_SRGB);
  EXPECT_EQ(s.textures[1].image.levels.size(), 1u);

  const std::string missing = errorOf(R"("textures": {"t": {"file": "img/nope.png"}})", dir / "scene.json");
  EXPECT_EQ(missing.rfind((dir / "scene.json").string() +
                              ": $.textures.t.file: " + (dir / "img" / "nope.png").string() + ": ",
                          0),
            0u)
      << missing;
}

TEST(SceneJsonTextures, EquirectAndCubeFiles) {
  const fs::path dir = freshDir("cube");
  writePng(dir / "sky.png", 16, 8, 200);
  for (const char* f : {"px", "nx", "py", "ny", "pz", "nz"})
    writePng(dir / (std::string(f) + ".png"), 4, 4, 50);
  Scene s = parsed(R"("textures": {"sky": {"equirect": "sky.png", "face_size": 4, "mipmaps": "none"},
                                   "sky2": {"equirect": "sky.png"},
                                   "box": {"cube": ["px.png", "nx.png", "py.png", "ny.png", "pz.png", "nz.png"]}})",
                   dir / "scene.json");
  ASSERT_EQ(s.textures.size(), 3u);
  EXPECT_TRUE(s.textures[0].image.cube);
  EXPECT_EQ(s.textures[0].image.layers, 6);
  EXPECT_EQ(s.textures[0].image.width, 4);
  EXPECT_EQ(s.textures[1].image.width, 4); // default face size: equirect width / 4
  EXPECT_EQ(s.textures[1].image.levels.size(), 3u);
  EXPECT_TRUE(s.textures[2].image.cube);
  EXPECT_EQ(s.textures[2].image.levels[0].bytes.size(), 6u * 4 * 4 * 4);
  const std::string bad = errorOf(R"("textures": {"c": {"cube": ["px.png", "nx.png"]}})", dir / "scene.json");
  EXPECT_EQ(bad, (dir / "scene.json").string() +
                     ": $.textures.c.cube: expected 6 face files (+X, -X, +Y, -Y, +Z, -Z), got 2");
}

TEST(SceneJsonTextures, SummedAreaTableOfAnotherTexture) {
  // The SAT may be listed before its source (sources are read first).
  Scene s = parsed(R"("textures": {"sat": {"sat_of": "checker"}, )" + kChecker + "}");
  ASSERT_EQ(s.textures.size(), 2u);
  EXPECT_EQ(s.textures[0].name, "checker");
  const Texture& sat = s.textures[1];
  EXPECT_EQ(sat.name, "sat");
  EXPECT_EQ(sat.mips, MipSource::None);
  EXPECT_EQ(sat.image.format, TexelFormat::RGBA32_SFLOAT);
  ASSERT_EQ(sat.image.levels.size(), 1u);
  // Zero-mean sums (the source's mean is subtracted, and kept for the filter to add back): half the
  // texels are white (1), half black, so the mean is 0.5 and the whole table sums to 0; alpha is 1
  // everywhere.
  EXPECT_EQ(sat.tableOffset, glm::vec4(0.5f, 0.5f, 0.5f, 1.0f));
  float last[4], first[4];
  std::memcpy(last, sat.image.levels[0].bytes.data() + (64 * 64 - 1) * 16, 16);
  std::memcpy(first, sat.image.levels[0].bytes.data(), 16);
  EXPECT_EQ(last[0], 0.0f);
  EXPECT_EQ(last[3], 0.0f);
  EXPECT_EQ(first[0] + sat.tableOffset.r, 1.0f); // texel (0, 0) of the checker is white
}

TEST(SceneJsonTextures, Errors) {
  EXPECT_EQ(errorOf(R"("textures": {"t": {"procedural": {"type": "checker"}, "mipmap": "box"}})"),
            "scene.json: $.textures.t: unknown key 'mipmap' (did you mean 'mipmaps'?)");
  EXPECT_EQ(
      errorOf(R"("textures": {"t": {"mipmaps": "box"}})"),
      "scene.json: $.textures.t: needs exactly one of \"file\", \"procedural\", \"cube\", \"equirect\", "
      "\"sat_of\"");
  EXPECT_EQ(
      errorOf(R"("textures": {"t": {"file": "a.png", "procedural": {"type": "checker"}}})"),
      "scene.json: $.textures.t: needs exactly one of \"file\", \"procedural\", \"cube\", \"equirect\", "
      "\"sat_of\"");
  EXPECT_EQ(
      errorOf(R"("textures": {"t": {"procedural": {"type": "chequer"}}})"),
      "scene.json: $.textures.t.procedural.type: unknown value 'chequer' (did you mean 'checker'? valid: "
      "checker, uv-grid, gradient, sdf-glyph)");
  EXPECT_EQ(errorOf(R"("textures": {"t": {"procedural": {"size": 4}}})"),
            "scene.json: $.textures.t.procedural: missing required key 'type'");
  EXPECT_EQ(
      errorOf(R"("textures": {"t": {"procedural": {"type": "uv-grid", "size": 30, "cells": 4}}})"),
      "scene.json: $.textures.t.procedural: uv-grid: size 30x30 is not a multiple of the cell counts 4x4");
  EXPECT_EQ(errorOf(R"("textures": {"t": {"procedural": {"type": "checker", "size": 0}}})"),
            "scene.json: $.textures.t.procedural.size: must be in [1, 4096] (got 0)");
  EXPECT_EQ(errorOf(R"("textures": {"t": {"procedural": {"type": "checker", "color_a": [2, 0, 0]}}})"),
            "scene.json: $.textures.t.procedural.color_a[0]: must be in [0, 1] (got 2)");
  EXPECT_EQ(
      errorOf(R"("textures": {"t": {"procedural": {"type": "sdf-glyph"}, "colorspace": "srgb"}})"),
      "scene.json: $.textures.t.procedural: a distance field is data: \"colorspace\" must be \"linear\" (or "
      "absent)");
  EXPECT_EQ(errorOf(R"("textures": {"t": {"procedural": {"type": "sdf-glyph", "size": 16, "spread": 8}}})"),
            "scene.json: $.textures.t.procedural.spread: must be <= size / 4 (4 texels)");
  EXPECT_EQ(errorOf(R"("textures": {"t": {"procedural": {"type": "checker"}, "colorspace": "sRGB"}})"),
            "scene.json: $.textures.t.colorspace: unknown value 'sRGB' (valid: srgb, linear)");
  EXPECT_EQ(
      errorOf(
          R"("textures": {"t": {"procedural": {"type": "checker"}, "mipmaps": "gpu", "tint_levels": true}})"),
      "scene.json: $.textures.t.tint_levels: tinted levels need the mip chain on the CPU (\"mipmaps\" other "
      "than \"gpu\")");
  EXPECT_EQ(
      errorOf(
          R"("textures": {"t": {"procedural": {"type": "checker", "size": 4, "squares": 2}, "tint_levels": true,
                                          "tint_first_level": 3}})"),
      "scene.json: $.textures.t.tint_first_level: the texture has 3 level(s); 3 is past the last");
  EXPECT_EQ(errorOf(R"("textures": {)" + kChecker + R"(, "s": {"sat_of": "chekcer"}})"),
            "scene.json: $.textures.s.sat_of: unknown texture 'chekcer' (did you mean 'checker'?)");
  EXPECT_EQ(
      errorOf(R"("textures": {)" + kChecker + R"(, "s": {"sat_of": "checker", "mipmaps": "box"}})"),
      "scene.json: $.textures.s.mipmaps: a summed-area table has one level: \"mipmaps\" must be \"none\"");
  EXPECT_EQ(
      errorOf(R"("textures": {)" + kChecker + R"(, "s": {"sat_of": "checker"}, "s2": {"sat_of": "s"}})"),
      "scene.json: $.textures.s2.sat_of: 's' is itself a summed-area table");
  EXPECT_EQ(errorOf(R"("textures": {"t": {"procedural": {"type": "checker"}, "face_size": 4}})"),
            "scene.json: $.textures.t.face_size: only with \"equirect\"");
  EXPECT_EQ(errorOf(R"("textures": [])"),
            "scene.json: $.textures: expected an object of named textures, got array");
}

// --- materials --------------------------------------------------------------------------------------------

TEST(SceneJsonTextures, MaterialSlotsByNameAndByObject) {
  Scene s = parsed(withMaterial(R"("base_color_texture": "checker",
      "emissive_texture": {"texture": "checker", "texcoord": 1},
      "occlusion_texture": {"texture": "lin", "strength": 0.25},
      "normal_texture": {"texture": "lin", "scale": 0.5},
      "detail_texture": {"texture": "checker", "transform": {"offset": [0.5, 0.25], "rotation_deg": 90,
                                                             "scale": [2, 3]}})",
                                R"(, "lin": {"procedural": {"type": "checker"}, "colorspace": "linear"})"));
  const Material& m = onlyMaterial(s);
  EXPECT_EQ(m.slot(TextureSlotId::BaseColor).texture, 0);
  EXPECT_EQ(m.slot(TextureSlotId::BaseColor).texCoord, 0);
  EXPECT_EQ(m.slot(TextureSlotId::BaseColor).transform, glm::mat3(1.0f));
  EXPECT_EQ(m.slot(TextureSlotId::BaseColor).sampler, gfx::SamplerDesc{});
  EXPECT_EQ(m.slot(TextureSlotId::Emissive).texCoord, 1);
  EXPECT_EQ(m.slot(TextureSlotId::Occlusion).texture, 1);
  EXPECT_EQ(m.slot(TextureSlotId::Occlusion).scale, 0.25f);
  EXPECT_EQ(m.slot(TextureSlotId::Normal).scale, 0.5f);
  EXPECT_TRUE(s.warnings.empty()) << s.warnings.front();
  // T·R·S: (u, v) -> scale (2u, 3v) -> rotate 90° (u' = cos·u + sin·v, v' = -sin·u + cos·v) = (3v, -2u)
  // -> offset: (3v + 0.5, -2u + 0.25).
  const glm::mat3& t = m.slot(TextureSlotId::Detail).transform;
  const glm::vec3 a = t * glm::vec3(1, 0, 1), b = t * glm::vec3(0, 1, 1);
  EXPECT_NEAR(a.x, 0.5f, 1e-6f);
  EXPECT_NEAR(a.y, -1.75f, 1e-6f);
  EXPECT_NEAR(b.x, 3.5f, 1e-6f);
  EXPECT_NEAR(b.y, 0.25f, 1e-6f);
  EXPECT_EQ(a.z, 1.0f);
}

TEST(SceneJsonTextures, SamplerKeys) {
  Scene s = parsed(withMaterial(R"("base_color_texture": {"texture": "checker", "sampler": {
      "mag": "nearest", "min": "nearest", "mipmap": "nearest", "wrap": ["clamp-to-border", "mirrored-repeat"],
      "border": [0.1, 0.2, 0.3, 0.4], "lod_bias": -1.5, "min_lod": 1, "max_lod": 3, "anisotropy": 16,
      "compare": "less"}},
      "detail_texture": {"texture": "checker", "sampler": {"mipmap": "none", "wrap": "mirror-clamp-to-edge",
                                                           "border": "opaque-white", "anisotropy": 1}})"));
  const gfx::SamplerDesc& a = onlyMaterial(s).slot(TextureSlotId::BaseColor).sampler;
  EXPECT_EQ(a.magFilter, gfx::Filter::Nearest);
  EXPECT_EQ(a.minFilter, gfx::Filter::Nearest);
  EXPECT_EQ(a.mipmapMode, gfx::MipmapMode::Nearest);
  EXPECT_EQ(a.addressU, gfx::AddressMode::ClampToBorder);
  EXPECT_EQ(a.addressV, gfx::AddressMode::MirroredRepeat);
  EXPECT_EQ(a.addressW, gfx::AddressMode::Repeat);
  EXPECT_EQ(a.borderColor, gfx::BorderColor::FloatCustom);
  EXPECT_EQ(a.customBorderColor[3], 0.4f);
  EXPECT_EQ(a.mipLodBias, -1.5f);
  EXPECT_EQ(a.minLod, 1.0f);
  EXPECT_EQ(a.maxLod, 3.0f);
  EXPECT_TRUE(a.anisotropy);
  EXPECT_EQ(a.maxAnisotropy, 16.0f);
  EXPECT_TRUE(a.compare);
  EXPECT_EQ(a.compareOp, gfx::CompareOp::Less);
  const gfx::SamplerDesc& d = onlyMaterial(s).slot(TextureSlotId::Detail).sampler;
  EXPECT_EQ(d.mipmapMode, gfx::MipmapMode::Nearest); // "none": the Vulkan idiom
  EXPECT_EQ(d.maxLod, 0.25f);
  EXPECT_EQ(d.magFilter, gfx::Filter::Linear);
  EXPECT_EQ(d.addressU, gfx::AddressMode::MirrorClampToEdge);
  EXPECT_EQ(d.addressW, gfx::AddressMode::MirrorClampToEdge);
  EXPECT_EQ(d.borderColor, gfx::BorderColor::FloatOpaqueWhite);
  EXPECT_FALSE(d.anisotropy);
}

TEST(SceneJsonTextures, SamplerErrors) {
  auto err = [](const std::string& sampler) {
    return errorOf(
        withMaterial(R"("base_color_texture": {"texture": "checker", "sampler": )" + sampler + "}"));
  };
  const std::string at = "scene.json: $.materials.m.base_color_texture.sampler";
  EXPECT_EQ(err(R"({"mag_filter": "linear"})"), at + ": unknown key 'mag_filter' (did you mean 'mag'?)");
  EXPECT_EQ(err(R"({"wrap": "clamp"})"),
            at +
                ".wrap: unknown value 'clamp' (did you mean 'clamp-to-edge'? valid: repeat, mirrored-repeat, "
                "clamp-to-edge, clamp-to-border, mirror-clamp-to-edge)");
  EXPECT_EQ(err(R"({"wrap": ["repeat"]})"),
            at + ".wrap: expected 2 or 3 address modes ([u, v] or [u, v, w]), got 1");
  EXPECT_EQ(err(R"({"anisotropy": 17})"), at + ".anisotropy: must be in [1, 16] (got 17)");
  EXPECT_EQ(err(R"({"min_lod": 4, "max_lod": 2})"), at + ".max_lod: max_lod (2) must be >= min_lod (4)");
  EXPECT_EQ(err(R"({"mipmap": "none", "max_lod": 2})"),
            at + ".max_lod: \"mipmap\": \"none\" sets max_lod to 0.25; do not give both");
  EXPECT_EQ(err(R"({"border": "black"})"),
            at + ".border: unknown value 'black' (valid: transparent-black, opaque-black, opaque-white)");
  EXPECT_EQ(err(R"({"compare": "lequal"})").rfind(at + ".compare: unknown value 'lequal'", 0), 0u);
  EXPECT_EQ(
      err(R"({"unnormalized_coordinates": true, "min": "nearest"})"),
      at + ".unnormalized_coordinates: unnormalized coordinates need the same \"mag\" and \"min\" filter");
  EXPECT_EQ(err(R"({"unnormalized_coordinates": true, "mipmap": "nearest", "max_lod": 0})"),
            at + ".unnormalized_coordinates: unnormalized coordinates need \"wrap\" clamp-to-edge or "
                 "clamp-to-border "
                 "on u and v");
  Scene ok = parsed(withMaterial(R"("base_color_texture": {"texture": "checker", "sampler":
      {"unnormalized_coordinates": true, "mipmap": "nearest", "max_lod": 0, "wrap": "clamp-to-edge"}})"));
  EXPECT_TRUE(onlyMaterial(ok).slot(TextureSlotId::BaseColor).sampler.unnormalizedCoordinates);
}

TEST(SceneJsonTextures, ProjectorFrames) {
  Scene s = parsed(withMaterial(
      R"("base_color_texture": "checker", "projector": {"type": "planar", "center": [1, 2, 3], "axis": [2, 0, 0], "scale": 2})"));
  const Material& m = onlyMaterial(s);
  EXPECT_EQ(m.projector, Projector::Planar);
  // Frame F = T(center) · R(+Y -> axis) · S(2): projector (0, 1, 0) is world center + 2 · x̂.
  const glm::vec4 origin = m.projectorMatrix * glm::vec4(1, 2, 3, 1),
                  up = m.projectorMatrix * glm::vec4(3, 2, 3, 1);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(origin[i], 0.0f, 1e-6f);
  EXPECT_NEAR(up.x, 0.0f, 1e-6f);
  EXPECT_NEAR(up.y, 1.0f, 1e-6f);
  EXPECT_NEAR(up.z, 0.0f, 1e-6f);
  Scene down = parsed(withMaterial(
      R"("base_color_texture": "checker", "projector": {"type": "cylindrical", "axis": [0, -1, 0]})"));
  const glm::vec4 p = onlyMaterial(down).projectorMatrix * glm::vec4(0, -1, 0, 1);
  EXPECT_NEAR(p.y, 1.0f, 1e-6f);
  Scene tr = parsed(withMaterial(
      R"("base_color_texture": "checker", "projector": {"type": "spherical", "transform": {"translate": [0, 1, 0], "scale": 0.5}})"));
  EXPECT_EQ(onlyMaterial(tr).projector, Projector::Spherical);
  const glm::vec4 q = onlyMaterial(tr).projectorMatrix * glm::vec4(0, 1.5f, 0, 1);
  EXPECT_NEAR(q.y, 1.0f, 1e-6f);
  Scene plain =
      parsed(withMaterial(R"("base_color_texture": "checker", "projector": "planar", "filter": "bicubic")"));
  EXPECT_EQ(onlyMaterial(plain).projector, Projector::Planar);
  EXPECT_EQ(onlyMaterial(plain).projectorMatrix, glm::mat4(1.0f));
  EXPECT_EQ(onlyMaterial(plain).filter, TextureFilter::Bicubic);
}

TEST(SceneJsonTextures, CubeMapNeedsTheCubeProjector) {
  const fs::path dir = freshDir("cube-material");
  writePng(dir / "sky.png", 16, 8, 200);
  const std::string textures = R"("textures": {"sky": {"equirect": "sky.png"}}, )";
  Scene s = parsed(textures + R"("materials": {"m": {"base_color_texture": "sky", "projector": "cube"}})",
                   dir / "scene.json");
  EXPECT_EQ(onlyMaterial(s).projector, Projector::Cube);
  EXPECT_EQ(
      errorOf(textures + R"("materials": {"m": {"base_color_texture": "sky"}})", dir / "scene.json"),
      (dir / "scene.json").string() +
          ": $.materials.m.base_color_texture: texture 'sky' is a cube map: only as base_color_texture with "
          "\"projector\": \"cube\"");
  EXPECT_EQ(errorOf(withMaterial(R"("base_color_texture": "checker", "projector": "cube")")),
            "scene.json: $.materials.m.projector: the cube projector needs a cube map as base_color_texture");
}

TEST(SceneJsonTextures, MaterialErrorsAndWarnings) {
  EXPECT_EQ(
      errorOf(withMaterial(R"("base_color_texture": "chekcer")")),
      "scene.json: $.materials.m.base_color_texture: unknown texture 'chekcer' (did you mean 'checker'?)");
  EXPECT_EQ(
      errorOf(R"("materials": {"m": {"base_color_texture": "x"}})"),
      "scene.json: $.materials.m.base_color_texture: unknown texture 'x' (the file defines no \"textures\")");
  EXPECT_EQ(
      errorOf(withMaterial(R"("base_color_textur": "checker")")),
      "scene.json: $.materials.m: unknown key 'base_color_textur' (did you mean 'base_color_texture'?)");
  EXPECT_EQ(
      errorOf(withMaterial(R"("base_color_texture": {"texture": "checker", "scale": 2})")),
      "scene.json: $.materials.m.base_color_texture: unknown key 'scale' (valid: texture, sampler, texcoord, "
      "transform)");
  EXPECT_EQ(
      errorOf(withMaterial(R"("normal_texture": {"texture": "checker", "strength": 2})")),
      "scene.json: $.materials.m.normal_texture: unknown key 'strength' (valid: texture, sampler, texcoord, "
      "transform, scale)");
  EXPECT_EQ(errorOf(withMaterial(R"("emissive_texture": {"texture": "checker", "texcoord": 2})")),
            "scene.json: $.materials.m.emissive_texture.texcoord: must be in [0, 1] (got 2)");
  EXPECT_EQ(errorOf(withMaterial(R"("detail_texture": {"texture": "checker", "transform": {"rotate": 1}})")),
            "scene.json: $.materials.m.detail_texture.transform: unknown key 'rotate' (valid: offset, "
            "rotation_deg, scale)");
  EXPECT_EQ(errorOf(withMaterial(R"("filter": "bicubic")")),
            "scene.json: $.materials.m.filter: filters the base colour texture: give base_color_texture");
  EXPECT_EQ(errorOf(withMaterial(R"("base_color_texture": "checker", "filter": "summed-area")")),
            "scene.json: $.materials.m.filter: needs a summed-area table (a texture with \"sat_of\") as "
            "base_color_texture");
  EXPECT_EQ(
      errorOf(withMaterial(R"("projector": "planar")")),
      "scene.json: $.materials.m.projector: a projector makes the base colour texture's coordinates: give "
      "base_color_texture");
  EXPECT_EQ(errorOf(withMaterial(
                R"("base_color_texture": "checker", "projector": {"type": "planar", "axis": [0, 0, 0]})")),
            "scene.json: $.materials.m.projector.axis: must not be zero");
  EXPECT_EQ(
      errorOf(withMaterial(
          R"("base_color_texture": "checker", "projector": {"type": "uv", "center": [0, 0, 0]})")),
      "scene.json: $.materials.m.projector: the \"uv\" projector reads the mesh's texture coordinates; it "
      "takes no frame");
  EXPECT_EQ(
      errorOf(withMaterial(R"("base_color_texture": "checker", "filter": "sdf")")),
      "scene.json: $.materials.m.filter: unknown value 'sdf' (valid: hardware, bicubic, distance-field, "
      "summed-area)");
  // A summed-area table with its filter parses; an sRGB texture in a data slot parses with a warning.
  Scene sat = parsed(withMaterial(R"("base_color_texture": "sat", "filter": "summed-area")",
                                  R"(, "sat": {"sat_of": "checker"})"));
  EXPECT_EQ(onlyMaterial(sat).filter, TextureFilter::SummedArea);
  EXPECT_TRUE(sat.warnings.empty());
  Scene warned = parsed(withMaterial(R"("normal_texture": "checker")"));
  ASSERT_EQ(warned.warnings.size(), 1u);
  EXPECT_EQ(warned.warnings[0],
            "scene.json: $.materials.m.normal_texture: texture 'checker' is sRGB-encoded, but "
            "normal_texture holds linear data (give it \"colorspace\": \"linear\")");
}

} // namespace
} // namespace rtr::scene
