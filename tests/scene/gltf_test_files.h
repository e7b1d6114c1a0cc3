#pragma once
// Helpers for the glTF importer tests: glTF files written by the test itself (JSON built with nlohmann,
// binary data packed here and base64-encoded here, independently of the importer), and the Khronos
// samples under sharedDir()/gltf-samples.
#include "scene/load.h"
#include "support/paths.h"

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace rtr::scene::gltftest {

namespace fs = std::filesystem;
using json = nlohmann::json;

// Little-endian binary data with 4-byte alignment of every array (glTF requires it for floats).
struct Bin {
  std::vector<uint8_t> bytes;

  template <class T>
  size_t put(std::initializer_list<T> values) {
    const size_t offset = (bytes.size() + 3) / 4 * 4;
    // A fresh vector rather than resize(): GCC 12 warns (falsely) about resize's memmove here.
    std::vector<uint8_t> grown(offset + values.size() * sizeof(T), 0);
    if (!bytes.empty()) std::memcpy(grown.data(), bytes.data(), bytes.size());
    bytes.swap(grown);
    size_t at = offset;
    for (T v : values) {
      std::memcpy(bytes.data() + at, &v, sizeof(T));
      at += sizeof(T);
    }
    return offset;
  }
};

inline std::string base64(const std::vector<uint8_t>& data) {
  static const char* alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (size_t i = 0; i < data.size(); i += 3) {
    const uint32_t b0 = data[i], b1 = i + 1 < data.size() ? data[i + 1] : 0,
                   b2 = i + 2 < data.size() ? data[i + 2] : 0;
    const uint32_t triple = b0 << 16 | b1 << 8 | b2;
    out += alphabet[triple >> 18 & 63];
    out += alphabet[triple >> 12 & 63];
    out += i + 1 < data.size() ? alphabet[triple >> 6 & 63] : '=';
    out += i + 2 < data.size() ? alphabet[triple & 63] : '=';
  }
  return out;
}

inline std::string dataUri(const std::vector<uint8_t>& data) {
  return "data:application/octet-stream;base64," + base64(data);
}

// The bytes of the minimal indexed triangle: uint16 indices {0, 1, 2} at 0 (6 bytes, 2 of padding),
// positions (0,0,0), (1,0,0), (0,1,0) as float VEC3 at 8 (36 bytes). 44 bytes, as Khronos' Triangle.
inline Bin triangleBin() {
  Bin bin;
  bin.put<uint16_t>({0, 1, 2});
  bin.put<float>({0, 0, 0, 1, 0, 0, 0, 1, 0});
  return bin;
}

// A valid glTF of that triangle on one node; tests break one thing at a time.
inline json triangleModel(const Bin& bin = triangleBin()) {
  json j = json::parse(R"({
    "asset": {"version": "2.0"},
    "scene": 0,
    "scenes": [{"nodes": [0]}],
    "nodes": [{"mesh": 0, "name": "tri"}],
    "meshes": [{"name": "triangle", "primitives": [{"attributes": {"POSITION": 1}, "indices": 0}]}],
    "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 6},
                    {"buffer": 0, "byteOffset": 8, "byteLength": 36}],
    "accessors": [{"bufferView": 0, "componentType": 5123, "count": 3, "type": "SCALAR"},
                  {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC3"}]
  })");
  j["buffers"] = json::array({{{"byteLength", bin.bytes.size()}, {"uri", dataUri(bin.bytes)}}});
  return j;
}

// A folder of the current test's own under the build's test-output folder, emptied on first use.
inline fs::path testDir() {
  static std::string current;
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string name = std::string(info->test_suite_name()) + "." + info->name();
  const fs::path dir = test::testOutputDir() / "gltf" / name;
  if (current != name) {
    current = name;
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  return dir;
}

inline fs::path writeText(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

inline fs::path writeBytes(const fs::path& path, const std::vector<uint8_t>& bytes) {
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
  return path;
}

// A .glb: header, JSON chunk (space-padded), BIN chunk (zero-padded) when `bin` is not empty.
inline std::vector<uint8_t> makeGlb(const json& j, const std::vector<uint8_t>& bin) {
  std::string text = j.dump();
  while (text.size() % 4) text += ' ';
  std::vector<uint8_t> payload = bin;
  while (payload.size() % 4) payload.push_back(0);
  Bin out;
  const uint32_t length = uint32_t(12 + 8 + text.size() + (bin.empty() ? 0 : 8 + payload.size()));
  out.put<uint32_t>({0x46546C67, 2, length, uint32_t(text.size()), 0x4E4F534A});
  out.bytes.insert(out.bytes.end(), text.begin(), text.end());
  if (!bin.empty()) {
    out.put<uint32_t>({uint32_t(payload.size()), 0x004E4942});
    out.bytes.insert(out.bytes.end(), payload.begin(), payload.end());
  }
  return out.bytes;
}

inline fs::path writeJson(const json& j, const std::string& name = "t.gltf") {
  return writeText(testDir() / name, j.dump());
}

// A glTF model grown by a test, starting from the triangle above (accessor 0: indices, 1: positions):
// accessor() packs values into the binary data with a buffer view and an accessor of their own; write()
// embeds the data as a data: URI and writes the file.
struct ModelBuilder {
  Bin bin = triangleBin();
  json j = triangleModel(bin);

  static size_t componentsOf(const std::string& type) {
    return type == "SCALAR" ? 1 : type == "VEC2" ? 2 : type == "VEC3" ? 3 : type == "VEC4" ? 4 : 16;
  }

  // componentType 5126 FLOAT, 5121 UNSIGNED_BYTE, 5123 UNSIGNED_SHORT, ...
  template <class T>
  int accessor(std::initializer_list<T> values, int componentType, const std::string& type,
               bool normalized = false) {
    const size_t offset = bin.put<T>(values);
    j["bufferViews"].push_back(
        {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", values.size() * sizeof(T)}});
    json a = {{"bufferView", j["bufferViews"].size() - 1},
              {"componentType", componentType},
              {"count", values.size() / componentsOf(type)},
              {"type", type}};
    if (normalized) a["normalized"] = true;
    j["accessors"].push_back(a);
    return int(j["accessors"].size() - 1);
  }
  int floats(std::initializer_list<float> values, const std::string& type) {
    return accessor<float>(values, 5126, type);
  }

  fs::path write(const std::string& name = "t.gltf") {
    j["buffers"] = json::array({{{"byteLength", bin.bytes.size()}, {"uri", dataUri(bin.bytes)}}});
    return writeJson(j, name);
  }
};

// The error line, after checking it is one line that starts with the file's path.
inline std::string errorOf(const Result<Scene>& r, const fs::path& file) {
  if (r.ok()) return "(imported without error)";
  const std::string& m = r.error().message;
  EXPECT_EQ(m.find('\n'), std::string::npos) << "one line expected: " << m;
  EXPECT_EQ(m.rfind(file.string(), 0), 0u) << "must start with the file: " << m;
  return m;
}

inline ::testing::AssertionResult contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "\"" << text << "\"\n  does not contain \"" << part << "\"";
}
#define EXPECT_CONTAINS(text, part) EXPECT_TRUE(::rtr::scene::gltftest::contains(text, part))

inline fs::path samplePath(const std::string& model) {
  return test::sharedDir() / "gltf-samples" / model / (model + ".gltf");
}

// Skips the current test when the Khronos samples are not installed.
#define RTR_REQUIRE_SAMPLE(model)                                                                            \
  do {                                                                                                       \
    if (!std::filesystem::exists(::rtr::scene::gltftest::samplePath(model)))                                 \
      GTEST_SKIP() << "glTF sample not found: " << ::rtr::scene::gltftest::samplePath(model)                 \
                   << " (set RTR_SHARED_DIR)";                                                               \
  } while (0)

} // namespace rtr::scene::gltftest
