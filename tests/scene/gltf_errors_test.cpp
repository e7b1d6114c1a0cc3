// Bad glTF input: each case gives one line that starts with the file and names the problem; nothing
// crashes, hangs or allocates without bound. Files are generated here from a valid triangle
// (gltf_test_files.h), breaking one thing at a time.
#include "gltf_test_files.h"
#include "scene/gltf_limits.h"

#include <chrono>

namespace rtr::scene::gltftest {
namespace {

std::string importError(const json& j, const std::string& name = "t.gltf") {
  const fs::path file = writeJson(j, name);
  return errorOf(importGltf(file), file);
}

TEST(gltfErrors, ValidBaseModelImports) { // the base every other case breaks must itself be valid
  auto r = importGltf(writeJson(triangleModel()));
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->meshes.size(), 1u);
}

TEST(gltfErrors, MissingFile) {
  const fs::path file = testDir() / "absent.gltf";
  EXPECT_EQ(errorOf(importGltf(file), file), file.string() + ": no such file");
}

TEST(gltfErrors, MalformedJsonGivesLineAndColumn) {
  // Line 2 is `  "nodes": [ }`: the stray '}' is column 14.
  const fs::path file =
      writeText(testDir() / "t.gltf", "{\"asset\": {\"version\": \"2.0\"},\n  \"nodes\": [ }\n");
  const std::string m = errorOf(importGltf(file), file);
  EXPECT_EQ(m.rfind(file.string() + ":2:14: ", 0), 0u) << m;
  EXPECT_CONTAINS(m, "syntax error");
}

TEST(gltfErrors, EmptyFile) {
  const fs::path file = writeText(testDir() / "t.gltf", "");
  EXPECT_CONTAINS(errorOf(importGltf(file), file),
                  ":1:1: syntax error while parsing value - unexpected end of input");
}

TEST(gltfErrors, BadBase64DataUri) {
  json j = triangleModel();
  j["buffers"][0]["uri"] = "data:application/octet-stream;base64,AAAA!AAA";
  const std::string m = importError(j);
  EXPECT_CONTAINS(m, "$.buffers[0].uri: invalid base64: character 0x21 at offset 4");
}

TEST(gltfErrors, DataUriShorterThanByteLength) {
  Bin bin = triangleBin();
  json j = triangleModel(bin);
  bin.bytes.resize(40);
  j["buffers"][0]["uri"] = dataUri(bin.bytes);
  EXPECT_CONTAINS(importError(j), "$.buffers[0].uri: data URI holds 40 bytes but byteLength is 44");
}

TEST(gltfErrors, DataUriWithUnsupportedMediaType) {
  json j = triangleModel();
  j["buffers"][0]["uri"] = "data:text/csv;base64,AAAA";
  EXPECT_CONTAINS(importError(j), "$.buffers[0].uri: unsupported data URI 'data:text/csv;base64'");
}

TEST(gltfErrors, MissingBufferFile) {
  json j = triangleModel();
  j["buffers"][0]["uri"] = "missing.bin";
  const std::string m = importError(j);
  EXPECT_CONTAINS(m, "$.buffers[0].uri: buffer file 'missing.bin' not found");
}

TEST(gltfErrors, BufferFileOfWrongSize) {
  Bin bin = triangleBin();
  json j = triangleModel(bin);
  j["buffers"][0]["uri"] = "short.bin";
  bin.bytes.resize(20);
  writeBytes(testDir() / "short.bin", bin.bytes);
  EXPECT_CONTAINS(importError(j), "has 20 bytes but byteLength is 44");
}

TEST(gltfErrors, AccessorRunsPastItsBufferView) {
  json j = triangleModel();
  j["accessors"][1]["count"] = 4; // 4 x 12 bytes > the view's 36
  EXPECT_CONTAINS(importError(j), "$.accessors[1]: byteOffset 0 + byteStride 12 x (count 4 - 1) + element "
                                  "size 12 exceeds bufferView 1's byteLength 36");
}

TEST(gltfErrors, AccessorOffsetPastItsBufferView) {
  json j = triangleModel();
  j["accessors"][1]["byteOffset"] = 4;
  EXPECT_CONTAINS(importError(j), "$.accessors[1]: byteOffset 4");
}

TEST(gltfErrors, StridedAccessorRunsPastItsBufferView) {
  json j = triangleModel();
  j["bufferViews"][1]["byteStride"] = 16; // 16 x 2 + 12 = 44 > 36
  EXPECT_CONTAINS(importError(j), "byteStride 16 x (count 3 - 1) + element size 12 exceeds");
}

TEST(gltfErrors, StrideSmallerThanElement) {
  json j = triangleModel();
  j["bufferViews"][1]["byteStride"] = 4;
  EXPECT_CONTAINS(importError(j),
                  "$.bufferViews[1]: byteStride 4 is smaller than accessor 1's element size 12");
}

TEST(gltfErrors, BufferViewRunsPastItsBuffer) {
  json j = triangleModel();
  j["bufferViews"][1]["byteLength"] = 40; // 8 + 40 > 44
  EXPECT_CONTAINS(importError(j), "$.bufferViews[1]: byteOffset 8 + byteLength 40 does not fit in buffer 0 "
                                  "(44 bytes)");
}

TEST(gltfErrors, IndexValueOutOfRange) {
  Bin bin;
  bin.put<uint16_t>({0, 1, 3});
  bin.put<float>({0, 0, 0, 1, 0, 0, 0, 1, 0});
  EXPECT_CONTAINS(importError(triangleModel(bin)),
                  "$.meshes[0].primitives[0].indices: index 3 at position 2 is out of range (the primitive "
                  "has 3 vertices)");
}

TEST(gltfErrors, AbsurdCountIsRejectedBeforeAllocating) {
  json j = triangleModel();
  j["accessors"][1]["count"] = uint64_t(1) << 31;
  const auto start = std::chrono::steady_clock::now();
  EXPECT_CONTAINS(importError(j), "$.accessors[1]: byteOffset 0 + byteStride 12 x (count 2147483648 - 1)");
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(2));
}

TEST(gltfErrors, AbsurdCountWithoutBufferView) { // zeros by the spec: nothing bounds it but the budget
  json j = triangleModel();
  j["accessors"][1].erase("bufferView");
  j["accessors"][1]["count"] = uint64_t(1) << 40;
  EXPECT_CONTAINS(importError(j), "limit of this importer");
}

TEST(gltfErrors, AbsurdIndexCount) {
  json j = triangleModel();
  j["accessors"][0]["count"] = uint64_t(1) << 31;
  EXPECT_CONTAINS(importError(j), "$.accessors[0]: byteOffset 0 + byteStride 2 x (count 2147483648 - 1)");
}

TEST(gltfErrors, UnusedAccessorIsCheckedToo) {
  json j = triangleModel();
  j["accessors"].push_back({{"bufferView", 1},
                            {"byteOffset", 32},
                            {"componentType", 5126},
                            {"count", 1},
                            {"type", "VEC2"}}); // 32 + 8 > 36, referenced by nothing
  EXPECT_CONTAINS(importError(j),
                  "$.accessors[2]: byteOffset 32 + byteStride 8 x (count 1 - 1) + element size 8 "
                  "exceeds bufferView 1's byteLength 36");
}

TEST(gltfErrors, MatrixAccessorSizesIncludeColumnPadding) {
  // MAT3 of UNSIGNED_BYTE: 3 columns of 3 bytes, each padded to 4: 12 bytes, not 9 (glTF 2.0 §3.6.2.4).
  Bin bin = triangleBin();
  const size_t at = bin.put<uint8_t>({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1});
  json j = triangleModel(bin);
  j["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", at}, {"byteLength", 11}});
  j["accessors"].push_back({{"bufferView", 2}, {"componentType", 5121}, {"count", 1}, {"type", "MAT3"}});
  EXPECT_CONTAINS(importError(j),
                  "$.accessors[2]: byteOffset 0 + byteStride 12 x (count 1 - 1) + element size 12 "
                  "exceeds bufferView 2's byteLength 11");
}

// Accessors may alias one another, so per-accessor checks alone do not bound memory: the importer keeps
// running totals (gltf::Budget). A file that actually exceeds them needs ~400 MB; the totals are tested here.
TEST(gltfErrors, BudgetSumsAcrossChargesAndRefusesBeyondItsLimit) {
  gltf::Budget budget(100);
  EXPECT_TRUE(budget.take(60));
  EXPECT_TRUE(budget.take(40)); // exactly the limit
  EXPECT_FALSE(budget.take(1));
  EXPECT_EQ(budget.used(), 100u); // a refused charge takes nothing
  gltf::Budget huge(gltf::kMaxTotalVertices);
  EXPECT_FALSE(huge.take(SIZE_MAX)); // no wrap-around
  EXPECT_EQ(huge.used(), 0u);
}

TEST(gltfErrors, UnsupportedComponentTypes) {
  json j = triangleModel();
  j["accessors"][1]["componentType"] = 5125; // UNSIGNED_INT positions
  EXPECT_CONTAINS(importError(j),
                  "attributes.POSITION: accessor 1 has unsupported component type UNSIGNED_INT");
  j = triangleModel();
  j["accessors"][0]["componentType"] = 5126; // FLOAT indices (one, to fit the 6-byte view)
  j["accessors"][0]["count"] = 1;
  EXPECT_CONTAINS(importError(j), ".indices: accessor 0 has unsupported component type FLOAT");
  j = triangleModel();
  j["accessors"][1]["componentType"] = 5130; // DOUBLE: tinygltf accepts it, glTF does not
  EXPECT_CONTAINS(importError(j), "$.accessors[1]: unsupported component type 5130 or type VEC3");
  j = triangleModel();
  j["accessors"][1]["componentType"] = 7; // not even tinygltf accepts this
  EXPECT_CONTAINS(importError(j), "componentType");
}

TEST(gltfErrors, WrongAccessorType) {
  json j = triangleModel();
  j["accessors"][1]["type"] = "VEC2";
  EXPECT_CONTAINS(importError(j), "accessor 1 has type VEC2, expected VEC3");
}

TEST(gltfErrors, MeshIndexOutOfRange) {
  json j = triangleModel();
  j["nodes"][0]["mesh"] = 5;
  EXPECT_CONTAINS(importError(j), "$.nodes[0].mesh: mesh 5 does not exist (the file has 1)");
}

TEST(gltfErrors, AccessorIndexOutOfRange) {
  json j = triangleModel();
  j["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = 9;
  EXPECT_CONTAINS(importError(j), "attributes.POSITION: accessor 9 does not exist (the file has 2)");
}

TEST(gltfErrors, MaterialIndexOutOfRange) {
  json j = triangleModel();
  j["meshes"][0]["primitives"][0]["material"] = 2;
  EXPECT_CONTAINS(importError(j), "$.meshes[0].primitives[0].material: material 2 does not exist");
}

TEST(gltfErrors, NodeCycle) {
  json j = triangleModel();
  j["nodes"] = json::parse(R"([{"children": [1]}, {"children": [2]}, {"mesh": 0, "children": [0]}])");
  EXPECT_CONTAINS(importError(j), "$.nodes[2].children[0]: node 0 is its own ancestor");
}

TEST(gltfErrors, NodeIsItsOwnChild) {
  json j = triangleModel();
  j["nodes"][0]["children"] = {0};
  EXPECT_CONTAINS(importError(j), "$.nodes[0].children[0]: node 0 is its own ancestor");
}

TEST(gltfErrors, NodeWithTwoParents) {
  // A diamond (0 -> 1, 2; both -> 3) is not a tree; walking it as one would duplicate node 3.
  json j = triangleModel();
  j["nodes"] = json::parse(R"([{"children": [1, 2]}, {"children": [3]}, {"children": [3]}, {"mesh": 0}])");
  EXPECT_CONTAINS(importError(j), "$.nodes[2].children[0]: node 3 is reached twice");
}

TEST(gltfErrors, ChildIndexOutOfRange) {
  json j = triangleModel();
  j["nodes"][0]["children"] = {7};
  EXPECT_CONTAINS(importError(j), "$.nodes[0].children[0]: node 7 does not exist");
}

TEST(gltfErrors, DeepHierarchyDoesNotOverflowTheStack) { // 100000 nested nodes: walked without recursion
  json j = triangleModel();
  json nodes = json::array();
  const int n = 100000;
  for (int i = 0; i < n; ++i) nodes.push_back(i + 1 < n ? json{{"children", {i + 1}}} : json{{"mesh", 0}});
  j["nodes"] = nodes;
  auto r = importGltf(writeJson(j));
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->objects.size(), 1u);
}

TEST(gltfErrors, MissingPosition) {
  json j = triangleModel();
  j["meshes"][0]["primitives"][0]["attributes"] = {{"NORMAL", 1}};
  EXPECT_CONTAINS(importError(j), "$.meshes[0].primitives[0].attributes: POSITION is missing");
}

TEST(gltfErrors, AttributeCountMismatch) {
  Bin bin = triangleBin();
  bin.put<float>({0, 0, 1, 0, 0, 1});
  json j = triangleModel(bin);
  j["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", 44}, {"byteLength", 24}});
  j["accessors"].push_back({{"bufferView", 2}, {"componentType", 5126}, {"count", 2}, {"type", "VEC3"}});
  j["meshes"][0]["primitives"][0]["attributes"]["NORMAL"] = 2;
  EXPECT_CONTAINS(importError(j), "attributes.NORMAL: accessor 2 has 2 elements but POSITION has 3");
}

TEST(gltfErrors, UnsupportedPrimitiveMode) {
  json j = triangleModel();
  j["meshes"][0]["primitives"][0]["mode"] = 9;
  EXPECT_CONTAINS(importError(j), "$.meshes[0].primitives[0].mode: unsupported primitive mode 9");
}

TEST(gltfErrors, SparseIndexOutOfRange) {
  Bin bin = triangleBin();
  const size_t idx = bin.put<uint16_t>({5});
  const size_t val = bin.put<float>({9, 9, 9});
  json j = triangleModel(bin);
  j["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", idx}, {"byteLength", 2}});
  j["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", val}, {"byteLength", 12}});
  j["accessors"][1]["sparse"] = {{"count", 1},
                                 {"indices", {{"bufferView", 2}, {"componentType", 5123}}},
                                 {"values", {{"bufferView", 3}}}};
  EXPECT_CONTAINS(importError(j), "$.accessors[1].sparse.indices: index 5 is out of range (count 3)");
}

TEST(gltfErrors, SparseValuesPastTheirView) {
  Bin bin = triangleBin();
  const size_t idx = bin.put<uint16_t>({0, 1});
  const size_t val = bin.put<float>({9, 9, 9});
  json j = triangleModel(bin);
  j["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", idx}, {"byteLength", 4}});
  j["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", val}, {"byteLength", 12}});
  j["accessors"][1]["sparse"] = {{"count", 2},
                                 {"indices", {{"bufferView", 2}, {"componentType", 5123}}},
                                 {"values", {{"bufferView", 3}}}};
  EXPECT_CONTAINS(importError(j), "$.accessors[1].sparse.values: 2 values do not fit in their bufferView");
}

TEST(gltfErrors, RequiredExtensionNotSupported) {
  json j = triangleModel();
  j["extensionsRequired"] = {"KHR_draco_mesh_compression"};
  j["extensionsUsed"] = {"KHR_draco_mesh_compression"};
  EXPECT_CONTAINS(importError(j), "$.extensionsRequired[0]: extension 'KHR_draco_mesh_compression' is "
                                  "required but not supported");
}

TEST(gltfErrors, DeeplyNestedJson) { // tinygltf would recurse once per level of `extras`
  std::string deep(100000, '[');
  deep += std::string(100000, ']');
  std::string text = triangleModel().dump();
  text.insert(1, "\"extras\": " + deep + ",");
  const fs::path file = writeText(testDir() / "t.gltf", text);
  EXPECT_CONTAINS(errorOf(importGltf(file), file), "JSON nested deeper than 64 levels");
}

TEST(gltfErrors, SceneIndexOutOfRange) {
  json j = triangleModel();
  j["scene"] = 3;
  EXPECT_CONTAINS(importError(j), "$.scene: scene 3 does not exist (the file has 1)");
}

TEST(gltfErrors, NodeMatrixOfWrongSize) {
  json j = triangleModel();
  j["nodes"][0]["matrix"] = {1, 0, 0, 1};
  EXPECT_CONTAINS(importError(j), "$.nodes[0].matrix: expected 16 numbers, got 4");
}

TEST(gltfErrors, ZeroQuaternion) {
  json j = triangleModel();
  j["nodes"][0]["rotation"] = {0, 0, 0, 0};
  EXPECT_CONTAINS(importError(j), "$.nodes[0].rotation: quaternion has zero length");
}

TEST(gltfErrors, InvalidCamera) {
  json j = triangleModel();
  j["cameras"] = json::parse(R"([{"type": "perspective", "perspective": {"yfov": 0.0, "znear": 0.1}}])");
  j["nodes"][0]["camera"] = 0;
  EXPECT_CONTAINS(importError(j), "$.cameras[0].perspective.yfov: must be between 0 and pi");
  j["cameras"] = json::parse(R"([{"type": "orthographic", "orthographic": {"xmag": 1, "ymag": 0, "znear": 0,
                                  "zfar": 1}}])");
  EXPECT_CONTAINS(importError(j), "$.cameras[0].orthographic.ymag: must be a non-zero number");
  j["nodes"][0]["camera"] = 4;
  EXPECT_CONTAINS(importError(j), "$.nodes[0].camera: camera 4 does not exist");
}

TEST(gltfErrors, LightIndexOutOfRange) {
  json j = triangleModel();
  j["extensionsUsed"] = {"KHR_lights_punctual"};
  j["extensions"] = json::parse(R"({"KHR_lights_punctual": {"lights": [{"type": "directional"}]}})");
  j["nodes"][0]["extensions"] = json::parse(R"({"KHR_lights_punctual": {"light": 1}})");
  EXPECT_CONTAINS(importError(j), "$.nodes[0].extensions.KHR_lights_punctual.light: light 1 does not exist");
}

TEST(gltfErrors, ImageBufferViewPastItsBuffer) { // tinygltf 2.7 would hand out bytes past the buffer
  json j = triangleModel();
  j["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", 40}, {"byteLength", 1000}});
  j["images"] = json::array({{{"bufferView", 2}, {"mimeType", "image/png"}}});
  EXPECT_CONTAINS(importError(j), "$.images[0].bufferView: bufferView 2 out of range ($.bufferViews[2]: "
                                  "byteOffset 40 + byteLength 1000 exceeds the byteLength");
}

TEST(gltfErrors, ImageDataUriCheckedWithItsPath) { // tinygltf's own message has no JSON path
  json j = triangleModel();
  j["images"] = json::array({{{"uri", "data:image/png;base64,ab!d"}}});
  EXPECT_CONTAINS(importError(j), "$.images[0].uri: invalid base64: character 0x21 at offset 2 of the data");
  j["images"][0]["uri"] = "data:image/webp;base64,UklGRg==";
  EXPECT_CONTAINS(importError(j), "$.images[0].uri: unsupported image type 'image/webp' (glTF images are "
                                  "image/png or image/jpeg)");
  j["images"][0]["uri"] = "data:image/jpeg;base64";
  EXPECT_CONTAINS(importError(j), "$.images[0].uri: malformed data URI (no ',')");
}

TEST(gltfErrors, TinygltfErrorsBecomeOneLine) { // a problem only tinygltf checks: its text, one line
  json j = triangleModel();
  j.erase("asset");
  EXPECT_CONTAINS(importError(j), "\"asset\" object not found");
}

// --- .glb containers ---

fs::path writeGlb(std::vector<uint8_t> bytes) {
  return writeBytes(testDir() / "t.glb", bytes);
}

json glbTriangle(const Bin& bin) {
  json j = triangleModel(bin);
  j["buffers"] = json::array({{{"byteLength", bin.bytes.size()}}}); // data in the BIN chunk
  return j;
}

TEST(gltfErrors, GlbTruncated) {
  const Bin bin = triangleBin();
  std::vector<uint8_t> glb = makeGlb(glbTriangle(bin), bin.bytes);
  glb.resize(glb.size() - 10);
  const fs::path file = writeGlb(glb);
  EXPECT_CONTAINS(errorOf(importGltf(file), file), "invalid .glb: header says");
}

TEST(gltfErrors,
     GlbBinChunkOverrunsTheFile) { // the chunk's length field lies by 8 bytes (tinygltf misses this)
  const Bin bin = triangleBin();
  std::vector<uint8_t> glb = makeGlb(glbTriangle(bin), bin.bytes);
  const size_t jsonLength = size_t(glb[12]) | size_t(glb[13]) << 8;
  const uint32_t lie = 44 + 8;
  std::memcpy(&glb[20 + jsonLength], &lie, 4);
  const fs::path file = writeGlb(glb);
  EXPECT_CONTAINS(errorOf(importGltf(file), file), "invalid .glb: the BIN chunk (52 bytes) does not fit");
}

TEST(gltfErrors, GlbBufferLongerThanBinChunk) {
  const Bin bin = triangleBin();
  json j = glbTriangle(bin);
  j["buffers"][0]["byteLength"] = 48;
  const fs::path file = writeGlb(makeGlb(j, bin.bytes));
  EXPECT_CONTAINS(errorOf(importGltf(file), file),
                  "$.buffers[0].byteLength: 48 exceeds the BIN chunk's 44 bytes");
}

TEST(gltfErrors, GlbWrongVersionAndMagic) {
  const Bin bin = triangleBin();
  std::vector<uint8_t> glb = makeGlb(glbTriangle(bin), bin.bytes);
  glb[4] = 1;
  fs::path file = writeGlb(glb);
  EXPECT_CONTAINS(errorOf(importGltf(file), file), "invalid .glb: container version 1 (expected 2)");
  glb[0] = 'x'; // no longer a .glb: read as JSON, which it is not
  file = writeGlb(glb);
  EXPECT_CONTAINS(errorOf(importGltf(file), file), file.string() + ":1:1: syntax error");
}

TEST(gltfErrors, GlbSyntaxErrorNamesTheJsonChunk) {
  const Bin bin = triangleBin();
  std::vector<uint8_t> glb = makeGlb(glbTriangle(bin), bin.bytes);
  glb[20] = '['; // `[` then `"asset"...:` is a syntax error at the first ':'
  const fs::path file = writeGlb(glb);
  EXPECT_CONTAINS(errorOf(importGltf(file), file), ": JSON chunk line 1, column ");
}

} // namespace
} // namespace rtr::scene::gltftest
