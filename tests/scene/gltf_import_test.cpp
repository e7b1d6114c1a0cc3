// glTF import with known answers: small files generated here (gltf_test_files.h) whose expected scene is
// computed by hand in the comments — transforms, attribute decoding, flat normals, topologies, materials,
// cameras, lights, .glb and external buffers.
#include "gltf_test_files.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

namespace rtr::scene::gltftest {
namespace {

using gfx::PrimitiveTopology;

Scene importOk(const json& j, const std::string& name = "t.gltf") {
  auto r = importGltf(writeJson(j, name));
  EXPECT_TRUE(r.ok()) << r.error().message;
  return r.ok() ? std::move(r.value()) : Scene{};
}

void expectVec3(const glm::vec3& actual, const glm::vec3& expected, float eps = 1e-5f) {
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(actual[k], expected[k], eps) << "component " << k;
}

glm::vec3 worldPosition(const Scene& s, size_t object, size_t vertex) {
  const Object& o = s.objects[object];
  return glm::vec3(o.transforms[0] * glm::vec4(s.meshes[size_t(o.mesh)].vertices[vertex].position, 1.0f));
}

bool hasWarning(const Scene& s, const std::string& part) {
  return std::any_of(s.warnings.begin(), s.warnings.end(),
                     [&](const std::string& w) { return w.find(part) != std::string::npos; });
}

// A one-primitive model over `bin` with POSITION = accessor 0 (float VEC3, `count` vertices at 0).
json pointsModel(const Bin& bin, size_t count) {
  json j = triangleModel(bin);
  j["bufferViews"] = json::array({{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", count * 12}}});
  j["accessors"] =
      json::array({{{"bufferView", 0}, {"componentType", 5126}, {"count", count}, {"type", "VEC3"}}});
  j["meshes"][0]["primitives"][0] = {{"attributes", {{"POSITION", 0}}}};
  return j;
}

// Adds a buffer view + accessor for data already in `bin` at `offset`; returns the accessor index.
int addAccessor(json& j, size_t offset, size_t byteLength, int componentType, size_t count, const char* type,
                bool normalized = false) {
  j["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", byteLength}});
  json a = {{"bufferView", j["bufferViews"].size() - 1},
            {"componentType", componentType},
            {"count", count},
            {"type", type}};
  if (normalized) a["normalized"] = true;
  j["accessors"].push_back(a);
  return int(j["accessors"].size() - 1);
}

TEST(gltfImport, TrsNodePlacesTheTriangle) {
  // T = (1, 2, 3), R = 90 degrees about +Z (x, y, z, w) = (0, 0, sin 45, cos 45), S = 2.
  // World = T R S p:  (0,0,0) -> (1,2,3);  (1,0,0) -> S (2,0,0) -> R (0,2,0) -> (1,4,3);
  //                   (0,1,0) -> S (0,2,0) -> R (-2,0,0) -> (-1,2,3).
  json j = triangleModel();
  const double h = std::sqrt(0.5);
  j["nodes"][0]["translation"] = {1, 2, 3};
  j["nodes"][0]["rotation"] = {0, 0, h, h};
  j["nodes"][0]["scale"] = {2, 2, 2};
  const Scene s = importOk(j);
  ASSERT_EQ(s.objects.size(), 1u);
  expectVec3(worldPosition(s, 0, 0), {1, 2, 3});
  expectVec3(worldPosition(s, 0, 1), {1, 4, 3});
  expectVec3(worldPosition(s, 0, 2), {-1, 2, 3});
  EXPECT_EQ(s.objects[0].name, "tri");
}

TEST(gltfImport, ChildTransformsComposeWithTheParent) {
  // Parent: translate (10, 0, 0) then rotate 180 degrees about +Y (0, 1, 0, 0): (x, y, z) -> (-x, y, -z).
  // Child: translate (0, 0, 1). (1,0,0) -> child (1,0,1) -> rotate (-1,0,-1) -> (9, 0, -1).
  json j = triangleModel();
  j["nodes"] = json::parse(R"([{"translation": [10, 0, 0], "rotation": [0, 1, 0, 0], "children": [1]},
                               {"translation": [0, 0, 1], "mesh": 0}])");
  const Scene s = importOk(j);
  ASSERT_EQ(s.objects.size(), 1u);
  expectVec3(worldPosition(s, 0, 1), {9, 0, -1});
  expectVec3(worldPosition(s, 0, 2), {10, 1, -1});
}

TEST(gltfImport, MatrixIsColumnMajor) {
  // Columns: x -> (0,1,0), y -> (-1,0,0), z -> (0,0,1), translation (5,6,7): a 90 degree turn about Z.
  json j = triangleModel();
  j["nodes"][0]["matrix"] = {0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1, 0, 5, 6, 7, 1};
  const Scene s = importOk(j);
  expectVec3(worldPosition(s, 0, 1), {5, 7, 7}); // (1,0,0) -> (0,1,0) + t
  expectVec3(worldPosition(s, 0, 2), {4, 6, 7}); // (0,1,0) -> (-1,0,0) + t
}

TEST(gltfImport, SceneSelection) {
  json j = triangleModel();
  j["nodes"].push_back({{"mesh", 0}, {"name", "second"}});
  j["scenes"].push_back({{"nodes", {1}}});
  j["scene"] = 1;
  Scene s = importOk(j);
  ASSERT_EQ(s.objects.size(), 1u);
  EXPECT_EQ(s.objects[0].name, "second");
  j.erase("scene"); // no default: scenes[0]
  s = importOk(j);
  ASSERT_EQ(s.objects.size(), 1u);
  EXPECT_EQ(s.objects[0].name, "tri");
  j.erase("scenes"); // no scenes at all: every root node, with a warning
  s = importOk(j);
  EXPECT_EQ(s.objects.size(), 2u);
  EXPECT_TRUE(hasWarning(s, "no scenes defined"));
}

TEST(gltfImport, FlatNormalsSplitVerticesAtACrease) {
  // Two triangles sharing edge v0-v1, folded 90 degrees; v0 = (0,0,0), v1 = (1,0,0), v2 = (0,1,0), v3 =
  // (0,0,1): n(v0,v1,v2) = (1,0,0) x (0,1,0) = +Z;  n(v1,v0,v3) = (-1,0,0) x (-1,0,1) = (0, 1, 0). v0 and v1
  // are used by both faces with different normals: one copy each, 6 vertices in all.
  Bin bin;
  bin.put<float>({0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1});
  const size_t idx = bin.put<uint16_t>({0, 1, 2, 1, 0, 3});
  json j = pointsModel(bin, 4);
  j["meshes"][0]["primitives"][0]["indices"] = addAccessor(j, idx, 12, 5123, 6, "SCALAR");
  const Scene s = importOk(j);
  const Mesh& m = s.meshes[0];
  ASSERT_EQ(m.vertices.size(), 6u);
  ASSERT_EQ(m.indices.size(), 6u);
  for (int c = 0; c < 3; ++c) expectVec3(m.vertices[m.indices[size_t(c)]].normal, {0, 0, 1});
  for (int c = 3; c < 6; ++c) expectVec3(m.vertices[m.indices[size_t(c)]].normal, {0, 1, 0});
  // Corner positions are unchanged by the split.
  expectVec3(m.vertices[m.indices[3]].position, {1, 0, 0});
  expectVec3(m.vertices[m.indices[4]].position, {0, 0, 0});
}

TEST(gltfImport, TriangleStripWithoutNormalsBecomesAFlatList) {
  // Strip v0..v3 = (0,0,0), (1,0,0), (0,1,0), (1,1,1). Vulkan's order: triangle 0 = (0,1,2), normal +Z;
  // triangle 1 = (1, 3, 2): (0,1,1) x (-1,1,0) = (-1, -1, 1) / sqrt 3.
  Bin bin;
  bin.put<float>({0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 1});
  json j = pointsModel(bin, 4);
  j["meshes"][0]["primitives"][0]["mode"] = 5;
  const Scene s = importOk(j);
  const Mesh& m = s.meshes[0];
  EXPECT_EQ(m.topology, PrimitiveTopology::TriangleList);
  ASSERT_EQ(m.indices.size(), 6u);
  EXPECT_EQ(m.vertices[m.indices[0]].position, glm::vec3(0, 0, 0));
  EXPECT_EQ(m.vertices[m.indices[4]].position, glm::vec3(1, 1, 1));
  expectVec3(m.vertices[m.indices[0]].normal, {0, 0, 1});
  const float r = 1.0f / std::sqrt(3.0f);
  expectVec3(m.vertices[m.indices[3]].normal, {-r, -r, r});
  EXPECT_EQ(m.vertices.size(), 6u); // v1 and v2 are shared by both faces: one copy each
}

TEST(gltfImport, StripWithNormalsKeepsItsTopology) {
  Bin bin;
  bin.put<float>({0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0});
  const size_t nrm = bin.put<float>({0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1});
  json j = pointsModel(bin, 4);
  j["meshes"][0]["primitives"][0]["mode"] = 5;
  j["meshes"][0]["primitives"][0]["attributes"]["NORMAL"] = addAccessor(j, nrm, 48, 5126, 4, "VEC3");
  const Scene s = importOk(j);
  EXPECT_EQ(s.meshes[0].topology, PrimitiveTopology::TriangleStrip);
  EXPECT_EQ(s.meshes[0].vertices.size(), 4u);
  EXPECT_TRUE(s.meshes[0].indices.empty());
}

TEST(gltfImport, PointAndLineModes) {
  Bin bin;
  bin.put<float>({0, 0, 0, 1, 0, 0, 0, 1, 0});
  json j = pointsModel(bin, 3);
  j["meshes"][0]["primitives"][0]["mode"] = 0;
  EXPECT_EQ(importOk(j).meshes[0].topology, PrimitiveTopology::PointList);
  j["meshes"][0]["primitives"][0]["mode"] = 1;
  EXPECT_EQ(importOk(j).meshes[0].topology, PrimitiveTopology::LineList);
  j["meshes"][0]["primitives"][0]["mode"] = 2; // LINE_LOOP: a strip back to the start
  const Scene loop = importOk(j);
  EXPECT_EQ(loop.meshes[0].topology, PrimitiveTopology::LineStrip);
  EXPECT_EQ(loop.meshes[0].indices, (std::vector<uint32_t>{0, 1, 2, 0}));
  j["meshes"][0]["primitives"][0]["mode"] = 6;
  EXPECT_EQ(importOk(j).meshes[0].topology,
            PrimitiveTopology::TriangleList); // fan without normals: a flat list
}

TEST(gltfImport, IndexComponentTypes) {
  for (int type : {5121, 5123, 5125}) {
    SCOPED_TRACE(type);
    Bin bin;
    bin.put<float>({0, 0, 0, 1, 0, 0, 0, 1, 0});
    size_t idx = 0, length = 0;
    if (type == 5121) idx = bin.put<uint8_t>({2, 1, 0}), length = 3;
    if (type == 5123) idx = bin.put<uint16_t>({2, 1, 0}), length = 6;
    if (type == 5125) idx = bin.put<uint32_t>({2, 1, 0}), length = 12;
    json j = pointsModel(bin, 3);
    j["meshes"][0]["primitives"][0]["indices"] = addAccessor(j, idx, length, type, 3, "SCALAR");
    const Scene s = importOk(j);
    EXPECT_EQ(s.meshes[0].indices, (std::vector<uint32_t>{2, 1, 0}));
    expectVec3(s.meshes[0].vertices[0].normal, {0, 0, -1}); // (2,1,0) winds clockwise seen from +Z
  }
}

TEST(gltfImport, InterleavedAttributesWithByteStride) {
  // One view, stride 24: position then normal per vertex.
  Bin bin;
  bin.put<float>({0, 0, 0, 0, 0, 1, 1, 0, 0, 0, 1, 0, 0, 1, 0, 1, 0, 0});
  json j = pointsModel(bin, 3);
  j["bufferViews"][0] = {{"buffer", 0}, {"byteLength", 72}, {"byteStride", 24}};
  j["accessors"].push_back(
      {{"bufferView", 0}, {"byteOffset", 12}, {"componentType", 5126}, {"count", 3}, {"type", "VEC3"}});
  j["meshes"][0]["primitives"][0]["attributes"]["NORMAL"] = 1;
  const Mesh m = importOk(j).meshes[0];
  expectVec3(m.vertices[1].position, {1, 0, 0});
  expectVec3(m.vertices[1].normal, {0, 1, 0});
  expectVec3(m.vertices[2].position, {0, 1, 0});
  expectVec3(m.vertices[2].normal, {1, 0, 0});
}

TEST(gltfImport, ColorsAndTexcoordsInEveryEncoding) {
  Bin bin;
  bin.put<float>({0, 0, 0, 1, 0, 0, 0, 1, 0});
  const size_t c8 = bin.put<uint8_t>({255, 0, 51, 0, 0, 102, 255, 0, 0, 0, 0, 0}); // VEC3, padded to 4 bytes
  const size_t c16 = bin.put<uint16_t>({65535, 0, 0, 32768, 0, 65535, 0, 65535, 0, 0, 65535, 0});
  const size_t uv = bin.put<uint16_t>({0, 65535, 32768, 0, 65535, 65535});
  json j = pointsModel(bin, 3);
  // u8 VEC3 colours need a stride of 4 per element: glTF aligns vertex attributes to 4 bytes.
  const int colors8 = addAccessor(j, c8, 12, 5121, 3, "VEC3", true);
  j["bufferViews"].back()["byteStride"] = 4;
  j["meshes"][0]["primitives"][0]["attributes"]["COLOR_0"] = colors8;
  j["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_0"] = addAccessor(j, uv, 12, 5123, 3, "VEC2", true);
  Mesh m = importOk(j).meshes[0];
  expectVec3(glm::vec3(m.vertices[0].color), {1, 0, 0.2f});
  EXPECT_EQ(m.vertices[0].color.a, 1.0f); // VEC3: opaque
  expectVec3(glm::vec3(m.vertices[1].color), {0, 0.4f, 1});
  EXPECT_NEAR(m.vertices[0].uv0.y, 1.0f, 1e-6f);
  EXPECT_NEAR(m.vertices[1].uv0.x, 32768.0f / 65535.0f, 1e-6f);
  j["meshes"][0]["primitives"][0]["attributes"]["COLOR_0"] = addAccessor(j, c16, 24, 5123, 3, "VEC4", true);
  m = importOk(j).meshes[0];
  EXPECT_EQ(m.vertices[0].color, glm::vec4(1, 0, 0, 32768.0f / 65535.0f));
  EXPECT_EQ(m.vertices[2].color, glm::vec4(0, 0, 1, 0));
  // Without COLOR_0 vertices are white.
  j["meshes"][0]["primitives"][0]["attributes"].erase("COLOR_0");
  EXPECT_EQ(importOk(j).meshes[0].vertices[0].color, glm::vec4(1.0f));
}

TEST(gltfImport, UnnormalizedColorIsRejected) {
  Bin bin;
  bin.put<float>({0, 0, 0, 1, 0, 0, 0, 1, 0});
  const size_t c8 = bin.put<uint8_t>({255, 0, 0, 255, 0, 0, 0, 255, 0, 0, 0, 255});
  json j = pointsModel(bin, 3);
  j["meshes"][0]["primitives"][0]["attributes"]["COLOR_0"] = addAccessor(j, c8, 12, 5121, 3, "VEC4");
  const fs::path file = writeJson(j);
  EXPECT_CONTAINS(errorOf(importGltf(file), file), "COLOR_0: accessor 1 (UNSIGNED_BYTE) must be normalized");
}

TEST(gltfImport, SparseAccessorReplacesElements) {
  // Base positions from the triangle; sparse sets vertex 2 to (5, 6, 7).
  Bin bin = triangleBin();
  const size_t idx = bin.put<uint8_t>({2});
  const size_t val = bin.put<float>({5, 6, 7});
  json j = triangleModel(bin);
  j["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", idx}, {"byteLength", 1}});
  j["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", val}, {"byteLength", 12}});
  j["accessors"][1]["sparse"] = {{"count", 1},
                                 {"indices", {{"bufferView", 2}, {"componentType", 5121}}},
                                 {"values", {{"bufferView", 3}}}};
  Scene s = importOk(j);
  expectVec3(s.meshes[0].vertices[1].position, {1, 0, 0});
  expectVec3(s.meshes[0].vertices[2].position, {5, 6, 7});
  // Without a bufferView the base is all zeros.
  j["accessors"][1].erase("bufferView");
  s = importOk(j);
  expectVec3(s.meshes[0].vertices[1].position, {0, 0, 0});
  expectVec3(s.meshes[0].vertices[2].position, {5, 6, 7});
}

TEST(gltfImport, QuantizedPositions) { // KHR_mesh_quantization: normalized SHORT positions
  Bin bin;
  bin.put<int16_t>({0, 0, 0, 0, 32767, 0, 0, 0, -32767, 0, 0, 0});
  json j = pointsModel(bin, 3);
  j["bufferViews"][0] = {{"buffer", 0}, {"byteLength", 24}, {"byteStride", 8}};
  j["accessors"][0] = {
      {"bufferView", 0}, {"componentType", 5122}, {"normalized", true}, {"count", 3}, {"type", "VEC3"}};
  const Mesh m = importOk(j).meshes[0];
  expectVec3(m.vertices[1].position, {1, 0, 0});
  expectVec3(m.vertices[2].position, {-1, 0, 0});
}

TEST(gltfImport, MultiplePrimitivesAreMeshesOfTheirOwn) {
  json j = triangleModel();
  json prim = j["meshes"][0]["primitives"][0];
  j["meshes"][0]["primitives"].push_back(prim);
  const Scene s = importOk(j);
  ASSERT_EQ(s.meshes.size(), 2u);
  EXPECT_EQ(s.meshes[0].name, "triangle#0");
  EXPECT_EQ(s.meshes[1].name, "triangle#1");
  ASSERT_EQ(s.objects.size(), 2u);
  EXPECT_EQ(s.objects[0].name, "tri#0");
  EXPECT_EQ(s.objects[1].mesh, 1);
}

TEST(gltfImport, MaterialMapping) {
  json j = triangleModel();
  j["materials"] = json::parse(R"([{
    "name": "half-metal",
    "pbrMetallicRoughness": {"baseColorFactor": [0.8, 0.4, 0.2, 0.5], "metallicFactor": 0.5,
                             "roughnessFactor": 0.5},
    "emissiveFactor": [0.1, 0.2, 0.3], "doubleSided": true, "alphaMode": "MASK", "alphaCutoff": 0.25
  }])");
  j["meshes"][0]["primitives"][0]["material"] = 0;
  const Scene s = importOk(j);
  ASSERT_EQ(s.materials.size(), 1u); // no default material needed
  const Material& m = s.materials[0];
  EXPECT_EQ(m.effect, "lit");
  // c_diff = base (1 - 0.5); c_spec = 0.04 + (base - 0.04) 0.5; m = 2 / 0.5^4 - 2 = 30.
  expectVec3(glm::vec3(m.baseColor), {0.4f, 0.2f, 0.1f});
  EXPECT_FLOAT_EQ(m.baseColor.a, 0.5f);
  expectVec3(m.specular, {0.42f, 0.22f, 0.12f});
  EXPECT_FLOAT_EQ(m.shininess, 30.0f);
  expectVec3(m.emissive, {0.1f, 0.2f, 0.3f});
  EXPECT_TRUE(m.doubleSided);
  EXPECT_EQ(m.alphaMode, AlphaMode::Mask);
  EXPECT_FLOAT_EQ(m.alphaCutoff, 0.25f);
}

TEST(gltfImport, MaterialDefaultsAndModes) {
  json j = triangleModel();
  // glTF defaults: base 1, metallic 1, roughness 1 -> no diffuse, white specular, the widest lobe.
  j["materials"] = json::parse(R"([{}, {"alphaMode": "BLEND"},
    {"pbrMetallicRoughness": {"baseColorFactor": [0.5, 0.6, 0.7, 1.0], "metallicFactor": 1.0},
     "extensions": {"KHR_materials_unlit": {}}},
    {"pbrMetallicRoughness": {"roughnessFactor": 0.0, "metallicFactor": 0.0}}])");
  j["extensionsUsed"] = {"KHR_materials_unlit"};
  const Scene s = importOk(j);
  ASSERT_EQ(s.materials.size(), 5u); // four from the file + the default for the material-less primitive
  expectVec3(glm::vec3(s.materials[0].baseColor), {0, 0, 0});
  expectVec3(s.materials[0].specular, {1, 1, 1});
  EXPECT_EQ(s.materials[0].shininess, 1.0f);
  EXPECT_EQ(s.materials[0].alphaMode, AlphaMode::Opaque);
  EXPECT_FALSE(s.materials[0].doubleSided);
  EXPECT_EQ(s.materials[1].alphaMode, AlphaMode::Blend);
  EXPECT_TRUE(s.materials[2].unlit);
  EXPECT_EQ(s.materials[2].effect, "unlit");
  EXPECT_EQ(s.materials[2].baseColor, glm::vec4(0.5f, 0.6f, 0.7f, 1.0f)); // unlit: not darkened by metallic
  EXPECT_EQ(s.materials[3].shininess, 2048.0f); // roughness 0: the sharpest lobe allowed
  EXPECT_EQ(s.materials[3].baseColor, glm::vec4(1.0f));
  // The primitive has no material: it gets the appended default (white dielectric).
  EXPECT_EQ(s.objects[0].material, 4);
  EXPECT_EQ(s.materials[4].baseColor, glm::vec4(1.0f));
  expectVec3(s.materials[4].specular, {0.04f, 0.04f, 0.04f});
}

TEST(gltfImport, TexturedMaterialWithAnUndecodableImageFails) {
  // The image bytes are not a PNG at all: textures are decoded now (gltf_texture_test.cpp has the rest).
  json j = triangleModel();
  j["images"] = json::array({{{"uri", "data:image/png;base64,AAAA"}}});
  j["textures"] = json::array({{{"source", 0}}});
  j["materials"] = json::parse(R"([{"name": "tex", "pbrMetallicRoughness": {"baseColorTexture": {"index": 0},
                                   "baseColorFactor": [0.2, 0.4, 0.6, 1.0], "metallicFactor": 0},
                                   "normalTexture": {"index": 0}}])");
  j["meshes"][0]["primitives"][0]["material"] = 0;
  const fs::path file = writeJson(j);
  EXPECT_CONTAINS(errorOf(importGltf(file), file), ": $.images[0]: cannot decode the data: URI: ");
}

TEST(gltfImport, PerspectiveCameraWithoutFarOrAspect) {
  json j = triangleModel();
  j["cameras"] =
      json::parse(R"([{"type": "perspective", "name": "cam", "perspective": {"yfov": 1.0, "znear": 0.5}}])");
  // The node is scaled by 3 and turned 90 degrees about +Y (0, sin 45, 0, cos 45): the camera keeps
  // the rotation and translation only. Its -Z (view direction) becomes world -X.
  const double h = std::sqrt(0.5);
  j["nodes"].push_back(
      {{"camera", 0}, {"translation", {0, 1, 5}}, {"rotation", {0, h, 0, h}}, {"scale", {3, 3, 3}}});
  j["scenes"][0]["nodes"].push_back(1);
  const Scene s = importOk(j);
  ASSERT_EQ(s.cameras.size(), 1u);
  const Camera& c = s.cameras[0];
  EXPECT_EQ(c.name, "cam");
  EXPECT_FALSE(c.aspect.has_value());
  EXPECT_FLOAT_EQ(c.znear, 0.5f);
  EXPECT_FLOAT_EQ(c.zfar, 0.5f * 1e5f); // "infinite": znear x kInfiniteFarRatio
  expectVec3(glm::vec3(c.cameraToWorld * glm::vec4(0, 0, -1, 0)), {-1, 0, 0});
  expectVec3(glm::vec3(c.cameraToWorld * glm::vec4(0, 1, 0, 0)), {0, 1, 0});
  expectVec3(glm::vec3(c.cameraToWorld[3]), {0, 1, 5});
}

TEST(gltfImport, CamerasComeInNodeIndexOrder) {
  json j = triangleModel();
  j["cameras"] = json::parse(R"([
      {"type": "perspective", "name": "a", "perspective": {"yfov": 1.0, "znear": 0.1}},
      {"type": "perspective", "name": "b", "perspective": {"yfov": 1.0, "znear": 0.1}}])");
  j["nodes"].push_back({{"camera", 1}});
  j["nodes"].push_back({{"camera", 0}});
  j["scenes"][0]["nodes"] = {2, 1, 0}; // visited 2, 1, 0; listed by node index
  const Scene s = importOk(j);
  ASSERT_EQ(s.cameras.size(), 2u);
  EXPECT_EQ(s.cameras[0].name, "b");
  EXPECT_EQ(s.cameras[1].name, "a");
}

TEST(gltfImport, DirectionalLightFromItsNode) {
  // The node turns -90 degrees about +X (x, y, z, w) = (-sin 45, 0, 0, cos 45): local +Z -> world +Y, so
  // the light shines down (-Y) and toLight = +Y. E = color x intensity = (1, 0.5, 0.25) x 2.
  json j = triangleModel();
  j["extensionsUsed"] = {"KHR_lights_punctual"};
  j["extensions"] = json::parse(R"({"KHR_lights_punctual": {"lights": [
      {"type": "directional", "name": "sun", "color": [1, 0.5, 0.25], "intensity": 2},
      {"type": "point", "name": "bulb"}]}})");
  const double h = std::sqrt(0.5);
  j["nodes"].push_back(
      {{"rotation", {-h, 0, 0, h}}, {"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}});
  j["nodes"].push_back({{"extensions", {{"KHR_lights_punctual", {{"light", 1}}}}}});
  j["scenes"][0]["nodes"] = {0, 1, 2};
  const Scene s = importOk(j);
  ASSERT_EQ(s.lights.size(), 1u); // the point light is left out
  EXPECT_EQ(s.lights[0].name, "sun");
  expectVec3(s.lights[0].toLight, {0, 1, 0});
  expectVec3(s.lights[0].irradiance, {2, 1, 0.5f});
  EXPECT_TRUE(hasWarning(s, "light 'bulb': point lights are not supported yet, ignored"));
}

TEST(gltfImport, GlbWithBinChunk) {
  const Bin bin = triangleBin();
  json j = triangleModel(bin);
  j["buffers"] = json::array({{{"byteLength", bin.bytes.size()}}});
  const fs::path file = writeBytes(testDir() / "t.glb", makeGlb(j, bin.bytes));
  auto r = importGltf(file);
  ASSERT_TRUE(r.ok()) << r.error().message;
  ASSERT_EQ(r->meshes.size(), 1u);
  EXPECT_EQ(r->meshes[0].indices, (std::vector<uint32_t>{0, 1, 2}));
  expectVec3(r->meshes[0].vertices[2].position, {0, 1, 0});
}

TEST(gltfImport, ExternalBufferFile) {
  const Bin bin = triangleBin();
  json j = triangleModel(bin);
  j["buffers"][0]["uri"] = "tri%20data.bin"; // URIs are percent-decoded
  writeBytes(testDir() / "tri data.bin", bin.bytes);
  const Scene s = importOk(j);
  ASSERT_EQ(s.meshes.size(), 1u);
  expectVec3(s.meshes[0].vertices[1].position, {1, 0, 0});
}

} // namespace
} // namespace rtr::scene::gltftest
