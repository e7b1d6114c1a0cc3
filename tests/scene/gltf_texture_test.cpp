// glTF textures (engine/scene/gltf_texture.*): images from data: URIs, GLB buffer views and external files
// (PNGs written here with OpenImageIO), samplers, KHR_texture_transform, TEXCOORD_1, material slots, the
// TextureCoordinateTest sample, and one-line errors with JSON paths. Expected values are written out here.
#include "gltf_test_files.h"

#include <OpenImageIO/imageio.h>
#include <algorithm>
#include <cmath>
#include <glm/mat3x3.hpp>

namespace rtr::scene::gltftest {
namespace {

// A 4x4 RGB PNG: texel (x, y) = (x*60, y*60, 200).
uint8_t texel(int x, int y, int c) {
  return uint8_t(c == 0 ? x * 60 : c == 1 ? y * 60 : 200);
}

std::vector<uint8_t> pngBytes() {
  const fs::path file = test::testOutputDir() / "gltf-texture-source.png";
  auto out = OIIO::ImageOutput::create(file.string());
  EXPECT_TRUE(out);
  std::vector<uint8_t> px;
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x)
      for (int c = 0; c < 3; ++c) px.push_back(texel(x, y, c));
  EXPECT_TRUE(out->open(file.string(), OIIO::ImageSpec(4, 4, 3, OIIO::TypeDesc::UINT8)));
  EXPECT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, px.data()));
  EXPECT_TRUE(out->close());
  std::ifstream in(file, std::ios::binary);
  return std::vector<uint8_t>((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

std::string pngDataUri() {
  return "data:image/png;base64," + base64(pngBytes());
}

// The triangle with one material whose baseColorTexture is texture 0 of image `image`.
json texturedModel(const json& image, const json& textureInfo = {{"index", 0}}) {
  json j = triangleModel();
  j["images"] = json::array({image});
  j["textures"] = json::array({{{"source", 0}}});
  j["materials"] =
      json::array({{{"name", "m"}, {"pbrMetallicRoughness", {{"baseColorTexture", textureInfo}}}}});
  j["meshes"][0]["primitives"][0]["material"] = 0;
  return j;
}

void expectSourceTexels(const Texture& t) {
  ASSERT_EQ(t.image.width, 4);
  ASSERT_EQ(t.image.height, 4);
  ASSERT_EQ(t.image.levels[0].bytes.size(), 64u);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x) {
      const uint8_t* p = &t.image.levels[0].bytes[size_t(y * 4 + x) * 4];
      for (int c = 0; c < 3; ++c) EXPECT_EQ(p[c], texel(x, y, c)) << x << "," << y << " channel " << c;
      EXPECT_EQ(p[3], 255);
    }
}

bool hasWarning(const Scene& s, const std::string& part) {
  return std::any_of(s.warnings.begin(), s.warnings.end(),
                     [&](const std::string& w) { return w.find(part) != std::string::npos; });
}

std::string importError(const json& j, const std::string& name = "t.gltf") {
  const fs::path file = writeJson(j, name);
  return errorOf(importGltf(file), file);
}

TEST(gltfTexture, DataUriPngBecomesAnSrgbBaseColourTextureWithItsMipChain) {
  const fs::path file = writeJson(texturedModel({{"uri", pngDataUri()}}));
  auto r = importGltf(file);
  ASSERT_TRUE(r.ok()) << r.error().message;
  ASSERT_EQ(r->textures.size(), 1u);
  const Texture& t = r->textures[0];
  EXPECT_EQ(t.image.format, TexelFormat::RGBA8_SRGB);
  EXPECT_EQ(t.mips, MipSource::Image);
  expectSourceTexels(t);
  ASSERT_EQ(t.image.levels.size(), 3u); // 4x4, 2x2, 1x1
  EXPECT_EQ(t.image.levels[2].width, 1);
  const TextureSlot& s = r->materials[0].slot(TextureSlotId::BaseColor);
  EXPECT_EQ(s.texture, 0);
  EXPECT_EQ(s.texCoord, 0);
  EXPECT_EQ(s.transform, glm::mat3(1.0f));
  EXPECT_EQ(s.sampler, gfx::SamplerDesc{}); // no sampler: glTF's defaults
  for (TextureSlotId other : {TextureSlotId::Emissive, TextureSlotId::Occlusion, TextureSlotId::Normal})
    EXPECT_EQ(r->materials[0].slot(other).texture, -1);
  EXPECT_FALSE(hasWarning(*r, "ignored")) << (r->warnings.empty() ? "" : r->warnings[0]);
}

TEST(gltfTexture, OneImageAsColourAndAsDataMakesTwoTextures) {
  json j = texturedModel({{"uri", pngDataUri()}});
  j["materials"][0]["emissiveTexture"] = {{"index", 0}};
  j["materials"][0]["occlusionTexture"] = {{"index", 0}, {"strength", 0.25}};
  j["materials"][0]["normalTexture"] = {{"index", 0}, {"scale", 2.5}};
  auto r = importGltf(writeJson(j));
  ASSERT_TRUE(r.ok()) << r.error().message;
  ASSERT_EQ(r->textures.size(), 2u);
  EXPECT_EQ(r->textures[0].image.format, TexelFormat::RGBA8_SRGB);
  EXPECT_EQ(r->textures[1].image.format, TexelFormat::RGBA8_UNORM);
  EXPECT_EQ(r->textures[0].image.levels[0].bytes, r->textures[1].image.levels[0].bytes); // same bytes
  const Material& m = r->materials[0];
  EXPECT_EQ(m.slot(TextureSlotId::BaseColor).texture, 0);
  EXPECT_EQ(m.slot(TextureSlotId::Emissive).texture, 0);
  EXPECT_EQ(m.slot(TextureSlotId::Occlusion).texture, 1);
  EXPECT_EQ(m.slot(TextureSlotId::Normal).texture, 1);
  EXPECT_FLOAT_EQ(m.slot(TextureSlotId::Occlusion).scale, 0.25f);
  EXPECT_FLOAT_EQ(m.slot(TextureSlotId::Normal).scale, 2.5f);
  EXPECT_FLOAT_EQ(m.slot(TextureSlotId::BaseColor).scale, 1.0f);
}

TEST(gltfTexture, GlbBufferViewImage) {
  Bin bin = triangleBin();
  const std::vector<uint8_t> png = pngBytes();
  const size_t offset = (bin.bytes.size() + 3) / 4 * 4;
  bin.bytes.resize(offset, 0);
  bin.bytes.insert(bin.bytes.end(), png.begin(), png.end());
  json j = texturedModel({{"bufferView", 2}, {"mimeType", "image/png"}});
  j["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", png.size()}});
  std::vector<uint8_t> padded = bin.bytes;
  while (padded.size() % 4) padded.push_back(0);
  j["buffers"] = json::array({{{"byteLength", padded.size()}}});
  const fs::path file = writeBytes(testDir() / "t.glb", makeGlb(j, padded));
  auto r = importGltf(file);
  ASSERT_TRUE(r.ok()) << r.error().message;
  ASSERT_EQ(r->textures.size(), 1u);
  expectSourceTexels(r->textures[0]);
}

TEST(gltfTexture, ExternalImageFilesPercentDecoded) {
  const std::vector<uint8_t> png = pngBytes();
  fs::create_directories(testDir() / "maps");
  writeBytes(testDir() / "maps" / "my tex.png", png);
  auto r = importGltf(writeJson(texturedModel({{"uri", "maps/my%20tex.png"}})));
  ASSERT_TRUE(r.ok()) << r.error().message;
  ASSERT_EQ(r->textures.size(), 1u);
  expectSourceTexels(r->textures[0]);
  EXPECT_EQ(r->textures[0].name, "my tex.png");
}

TEST(gltfTexture, SamplerTable) {
  using gfx::AddressMode;
  using gfx::Filter;
  using gfx::MipmapMode;
  struct Case {
    json sampler;
    Filter mag, min;
    MipmapMode mip;
    float maxLod;
    AddressMode u, v;
  };
  const float none = gfx::kLodClampNone;
  const Case cases[] = {
      {json::object(), Filter::Linear, Filter::Linear, MipmapMode::Linear, none, AddressMode::Repeat,
       AddressMode::Repeat},
      {{{"magFilter", 9728}, {"minFilter", 9728}},
       Filter::Nearest,
       Filter::Nearest,
       MipmapMode::Nearest,
       0.25f,
       AddressMode::Repeat,
       AddressMode::Repeat},
      {{{"magFilter", 9729}, {"minFilter", 9729}},
       Filter::Linear,
       Filter::Linear,
       MipmapMode::Nearest,
       0.25f,
       AddressMode::Repeat,
       AddressMode::Repeat},
      {{{"minFilter", 9984}},
       Filter::Linear,
       Filter::Nearest,
       MipmapMode::Nearest,
       none,
       AddressMode::Repeat,
       AddressMode::Repeat},
      {{{"minFilter", 9985}},
       Filter::Linear,
       Filter::Linear,
       MipmapMode::Nearest,
       none,
       AddressMode::Repeat,
       AddressMode::Repeat},
      {{{"minFilter", 9986}},
       Filter::Linear,
       Filter::Nearest,
       MipmapMode::Linear,
       none,
       AddressMode::Repeat,
       AddressMode::Repeat},
      {{{"minFilter", 9987}},
       Filter::Linear,
       Filter::Linear,
       MipmapMode::Linear,
       none,
       AddressMode::Repeat,
       AddressMode::Repeat},
      {{{"wrapS", 33071}, {"wrapT", 33648}},
       Filter::Linear,
       Filter::Linear,
       MipmapMode::Linear,
       none,
       AddressMode::ClampToEdge,
       AddressMode::MirroredRepeat},
      {{{"wrapS", 33648}, {"wrapT", 10497}},
       Filter::Linear,
       Filter::Linear,
       MipmapMode::Linear,
       none,
       AddressMode::MirroredRepeat,
       AddressMode::Repeat},
  };
  const std::string uri = pngDataUri();
  for (const Case& c : cases) {
    SCOPED_TRACE(c.sampler.dump());
    json j = texturedModel({{"uri", uri}});
    j["samplers"] = json::array({c.sampler});
    j["textures"][0]["sampler"] = 0;
    auto r = importGltf(writeJson(j));
    ASSERT_TRUE(r.ok()) << r.error().message;
    const gfx::SamplerDesc& d = r->materials[0].slot(TextureSlotId::BaseColor).sampler;
    EXPECT_EQ(d.magFilter, c.mag);
    EXPECT_EQ(d.minFilter, c.min);
    EXPECT_EQ(d.mipmapMode, c.mip);
    EXPECT_EQ(d.maxLod, c.maxLod);
    EXPECT_EQ(d.minLod, 0.0f);
    EXPECT_EQ(d.addressU, c.u);
    EXPECT_EQ(d.addressV, c.v);
    EXPECT_FALSE(d.anisotropy);
  }
}

glm::vec2 apply(const glm::mat3& m, float u, float v) {
  const glm::vec3 r = m * glm::vec3(u, v, 1.0f);
  return {r.x, r.y};
}

// The extension README's example: "only the lower left quadrant of the source image, rotated clockwise
// 90°" (offset [0, 1], rotation π/2, scale [0.5, 0.5]): the unit square's corners land on the corners of
// [0, 0.5] x [0.5, 1] (v down), (0,0) -> (0,1), (1,0) -> (0,0.5), (1,1) -> (0.5,0.5), (0,1) -> (0.5,1).
TEST(gltfTexture, KhrTextureTransformReadmeExample) {
  json info = {{"index", 0},
               {"extensions",
                {{"KHR_texture_transform",
                  {{"offset", {0, 1}}, {"rotation", 1.57079632679}, {"scale", {0.5, 0.5}}}}}}};
  json j = texturedModel({{"uri", pngDataUri()}}, info);
  j["extensionsUsed"] = {"KHR_texture_transform"};
  j["extensionsRequired"] = {"KHR_texture_transform"};
  auto r = importGltf(writeJson(j));
  ASSERT_TRUE(r.ok()) << r.error().message;
  const glm::mat3& m = r->materials[0].slot(TextureSlotId::BaseColor).transform;
  const float corners[4][4] = {{0, 0, 0, 1}, {1, 0, 0, 0.5f}, {1, 1, 0.5f, 0.5f}, {0, 1, 0.5f, 1}};
  for (const auto& c : corners) {
    const glm::vec2 uv = apply(m, c[0], c[1]);
    EXPECT_NEAR(uv.x, c[2], 1e-6f) << c[0] << "," << c[1];
    EXPECT_NEAR(uv.y, c[3], 1e-6f) << c[0] << "," << c[1];
  }
}

// T·R·S written out by hand for offset (0.1, 0.2), rotation 0.3, scale (2, 3):
// u' = 2 cos(0.3) u + 3 sin(0.3) v + 0.1, v' = -2 sin(0.3) u + 3 cos(0.3) v + 0.2; texCoord overridden.
TEST(gltfTexture, KhrTextureTransformMatrixAndTexCoordOverride) {
  json info = {{"index", 0},
               {"texCoord", 0},
               {"extensions",
                {{"KHR_texture_transform",
                  {{"offset", {0.1, 0.2}}, {"rotation", 0.3}, {"scale", {2, 3}}, {"texCoord", 1}}}}}};
  auto r = importGltf(writeJson(texturedModel({{"uri", pngDataUri()}}, info)));
  ASSERT_TRUE(r.ok()) << r.error().message;
  const TextureSlot& s = r->materials[0].slot(TextureSlotId::BaseColor);
  EXPECT_EQ(s.texCoord, 1);
  const double c = std::cos(0.3), sn = std::sin(0.3);
  const double rows[2][3] = {{2 * c, 3 * sn, 0.1}, {-2 * sn, 3 * c, 0.2}};
  for (int row = 0; row < 2; ++row)
    for (int col = 0; col < 3; ++col) EXPECT_NEAR(s.transform[col][row], rows[row][col], 1e-6) << row << col;
  EXPECT_NEAR(s.transform[0][2], 0.0, 1e-7);
  EXPECT_NEAR(s.transform[1][2], 0.0, 1e-7);
  EXPECT_NEAR(s.transform[2][2], 1.0, 1e-7);
  // Only some properties: the others keep their defaults.
  json scaleOnly = {{"index", 0}, {"extensions", {{"KHR_texture_transform", {{"scale", {4, 0.5}}}}}}};
  auto r2 = importGltf(writeJson(texturedModel({{"uri", pngDataUri()}}, scaleOnly)));
  ASSERT_TRUE(r2.ok()) << r2.error().message;
  const glm::vec2 uv = apply(r2->materials[0].slot(TextureSlotId::BaseColor).transform, 0.5f, 0.5f);
  EXPECT_NEAR(uv.x, 2.0f, 1e-6f);
  EXPECT_NEAR(uv.y, 0.25f, 1e-6f);
}

TEST(gltfTexture, TexCoord1IsReadAndSelected) {
  ModelBuilder b;
  const int uv0 = b.floats({0, 0, 1, 0, 0, 1}, "VEC2");
  const int uv1 = b.accessor<uint8_t>({0, 255, 255, 255, 0, 0, 0, 0}, 5121, "VEC2", true); // normalized
  b.j["accessors"][size_t(uv1)]["count"] = 3; // 6 bytes of values, padded to 8
  b.j["bufferViews"][size_t(b.j["accessors"][size_t(uv1)]["bufferView"])]["byteLength"] = 6;
  b.j["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_0"] = uv0;
  b.j["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_1"] = uv1;
  b.j["images"] = json::array({{{"uri", pngDataUri()}}});
  b.j["textures"] = json::array({{{"source", 0}}});
  b.j["materials"] =
      json::array({{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}, {"texCoord", 1}}}}},
                    {"emissiveTexture", {{"index", 0}, {"texCoord", 2}}}}});
  b.j["meshes"][0]["primitives"][0]["material"] = 0;
  const fs::path file = b.write();
  auto r = importGltf(file);
  ASSERT_TRUE(r.ok()) << r.error().message;
  const Mesh& mesh = r->meshes[0];
  ASSERT_EQ(mesh.uv1.size(), mesh.vertices.size());
  // Flat normals were made (no NORMAL): each vertex's uv1 still follows its original.
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    const glm::vec2 u0 = mesh.vertices[i].uv0;
    const glm::vec2 expected = u0 == glm::vec2(0, 0)   ? glm::vec2(0, 1)
                               : u0 == glm::vec2(1, 0) ? glm::vec2(1, 1)
                                                       : glm::vec2(0, 0);
    EXPECT_EQ(mesh.uv1[i], expected) << "vertex " << i;
  }
  EXPECT_EQ(r->materials[0].slot(TextureSlotId::BaseColor).texCoord, 1);
  // texCoord 2 is not supported: warned about, set 0 used.
  EXPECT_EQ(r->materials[0].slot(TextureSlotId::Emissive).texCoord, 0);
  EXPECT_NE(std::find(r->warnings.begin(), r->warnings.end(),
                      file.string() + ": $.materials[0].emissiveTexture: TEXCOORD_2 is not supported (rtr "
                                      "reads TEXCOORD_0 and TEXCOORD_1), using TEXCOORD_0"),
            r->warnings.end());
}

TEST(gltfTexture, MetallicRoughnessTextureIsReportedOnce) {
  json j = texturedModel({{"uri", pngDataUri()}});
  j["materials"][0]["pbrMetallicRoughness"]["metallicRoughnessTexture"] = {{"index", 0}};
  const fs::path file = writeJson(j);
  auto r = importGltf(file);
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(std::count_if(
                r->warnings.begin(), r->warnings.end(),
                [](const std::string& w) { return w.find("metallicRoughnessTexture") != std::string::npos; }),
            1);
  EXPECT_TRUE(hasWarning(*r, "material 'm': metallicRoughnessTexture ignored (the Blinn-Phong mapping takes "
                             "metallicFactor and roughnessFactor only"));
  EXPECT_EQ(r->textures.size(), 1u); // the base colour texture only; the ignored one is not decoded
}

TEST(gltfTexture, ImageErrors) {
  EXPECT_CONTAINS(importError(texturedModel({{"uri", "data:image/png;base64,AAAAAAAA"}})),
                  ": $.images[0]: cannot decode the data: URI: ");
  EXPECT_CONTAINS(importError(texturedModel({{"uri", "missing.png"}})),
                  ": $.images[0].uri: image file 'missing.png' not found (looked for ");
  writeText(testDir() / "bad.png", "not a png at all");
  EXPECT_CONTAINS(importError(texturedModel({{"uri", "bad.png"}})),
                  ": $.images[0]: cannot decode 'bad.png': ");
  std::vector<uint8_t> cut = pngBytes();
  cut.resize(cut.size() / 2);
  writeBytes(testDir() / "cut.png", cut);
  EXPECT_CONTAINS(importError(texturedModel({{"uri", "cut.png"}})),
                  ": $.images[0]: cannot decode 'cut.png': ");
  EXPECT_CONTAINS(importError(texturedModel({{"uri", "data:image/gif;base64,R0lGODlh"}})),
                  ": $.images[0].uri: unsupported image type 'image/gif' (glTF images are image/png or "
                  "image/jpeg)");
  json webp = texturedModel({{"bufferView", 1}, {"mimeType", "image/webp"}});
  EXPECT_CONTAINS(importError(webp), ": $.images[0].mimeType: unsupported image type 'image/webp'");
  json outside = texturedModel({{"bufferView", 7}, {"mimeType", "image/png"}});
  EXPECT_CONTAINS(importError(outside), ": $.images[0].bufferView: buffer view does not exist");
  // A buffer view of the triangle's own bytes: not an image.
  json notImage = texturedModel({{"bufferView", 1}, {"mimeType", "image/png"}});
  EXPECT_CONTAINS(importError(notImage), ": $.images[0]: cannot decode bufferView 1: ");
}

TEST(gltfTexture, ReferenceErrors) {
  const std::string uri = pngDataUri();
  EXPECT_CONTAINS(
      importError(texturedModel({{"uri", uri}}, {{"index", 3}})),
      ": $.materials[0].pbrMetallicRoughness.baseColorTexture.index: texture 3 does not exist (the "
      "file has 1 textures)");
  json j = texturedModel({{"uri", uri}});
  j["materials"][0]["normalTexture"] = {{"index", 1}};
  EXPECT_CONTAINS(importError(j), ": $.materials[0].normalTexture.index: texture 1 does not exist");
  json source = texturedModel({{"uri", uri}});
  source["textures"][0]["source"] = 4;
  EXPECT_CONTAINS(importError(source),
                  ": $.textures[0].source: image 4 does not exist (the file has 1 images)");
  json noSource = texturedModel({{"uri", uri}});
  noSource["textures"][0].erase("source");
  EXPECT_CONTAINS(importError(noSource), ": $.textures[0]: has no source image");
  json sampler = texturedModel({{"uri", uri}});
  sampler["textures"][0]["sampler"] = 2;
  EXPECT_CONTAINS(importError(sampler),
                  ": $.textures[0].sampler: sampler 2 does not exist (the file has 0 samplers)");
  struct Bad {
    const char* key;
    int value;
    const char* message;
  };
  const Bad bad[] = {{"magFilter", 9984, ": $.samplers[0].magFilter: unknown filter 9984"},
                     {"minFilter", 1234, ": $.samplers[0].minFilter: unknown filter 1234"},
                     {"wrapS", 1, ": $.samplers[0].wrapS: unknown wrap mode 1"},
                     {"wrapT", 33069, ": $.samplers[0].wrapT: unknown wrap mode 33069"}};
  for (const Bad& b : bad) {
    json s = texturedModel({{"uri", uri}});
    s["samplers"] = json::array({{{b.key, b.value}}});
    s["textures"][0]["sampler"] = 0;
    EXPECT_CONTAINS(importError(s), b.message);
  }
  json transform = texturedModel(
      {{"uri", uri}},
      json::parse(R"({"index": 0, "extensions": {"KHR_texture_transform": {"offset": [1, 2, 3]}}})"));
  EXPECT_CONTAINS(importError(transform), ": $.materials[0].pbrMetallicRoughness.baseColorTexture.extensions."
                                          "KHR_texture_transform.offset: must be an array of 2 numbers");
  json rotation = texturedModel(
      {{"uri", uri}},
      json::parse(R"({"index": 0, "extensions": {"KHR_texture_transform": {"rotation": "left"}}})"));
  EXPECT_CONTAINS(importError(rotation), "KHR_texture_transform.rotation: must be a finite number");
}

TEST(gltfTexture, TextureCoordinateTestSample) {
  RTR_REQUIRE_SAMPLE("TextureCoordinateTest");
  auto r = importGltf(samplePath("TextureCoordinateTest"));
  ASSERT_TRUE(r.ok()) << r.error().message;
  ASSERT_EQ(r->textures.size(), 1u); // one image, used as base colour only
  const Texture& t = r->textures[0];
  EXPECT_EQ(t.image.format, TexelFormat::RGBA8_SRGB);
  EXPECT_EQ(t.image.width, 512);
  EXPECT_EQ(t.image.height, 512);
  EXPECT_EQ(t.image.levels.size(), 10u);
  int textured = 0;
  for (const Material& m : r->materials) {
    const TextureSlot& s = m.slot(TextureSlotId::BaseColor);
    if (m.name == "BackPlaneMat") {
      EXPECT_EQ(s.texture, -1);
      continue;
    }
    EXPECT_EQ(s.texture, 0) << m.name;
    EXPECT_EQ(s.texCoord, 0) << m.name;
    ++textured;
  }
  EXPECT_EQ(textured, 4);
  EXPECT_FALSE(hasWarning(*r, "ignored"));
}

} // namespace
} // namespace rtr::scene::gltftest
