// The complete examples in docs/scene-format.md and docs/effect-format.md parse, so the documentation cannot
// drift from the reader unnoticed.
#include "scene/effect.h"
#include "scene/load.h"
#include "support/paths.h"

#include <fstream>
#include <gtest/gtest.h>
#include <sstream>

namespace rtr::scene {
namespace {

// The ```json blocks of a Markdown file.
std::vector<std::string> jsonBlocks(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::vector<std::string> blocks;
  std::string line, block;
  bool inside = false;
  while (std::getline(in, line)) {
    if (!inside && line.rfind("```json", 0) == 0) {
      inside = true;
      block.clear();
    } else if (inside && line.rfind("```", 0) == 0) {
      inside = false;
      blocks.push_back(block);
    } else if (inside) {
      block += line + "\n";
    }
  }
  return blocks;
}

bool isCompleteDocument(const std::string& block, const std::string& requiredKey) {
  return block.find("...") == std::string::npos &&
         block.find("\"" + requiredKey + "\"") != std::string::npos &&
         (block.rfind("{", 0) == 0 || block.rfind("//", 0) == 0);
}

TEST(DocsExamples, CompleteScenesInSceneFormatParse) {
  const auto doc = test::sourceDir() / "docs" / "scene-format.md";
  ASSERT_TRUE(std::filesystem::exists(doc)) << doc;
  int complete = 0;
  for (const std::string& block : jsonBlocks(doc)) {
    if (!isCompleteDocument(block, "objects")) continue;
    ++complete;
    auto r = parseSceneJson(block, "example.json");
    EXPECT_TRUE(r.ok()) << r.error().message << "\n" << block;
  }
  EXPECT_GE(complete, 1);
}

// Splits a block into its examples: a new one starts at each line beginning with `start`.
std::vector<std::string> splitExamples(const std::string& block, char start) {
  std::vector<std::string> out;
  std::istringstream lines(block);
  std::string line;
  while (std::getline(lines, line)) {
    if (line.empty() || line.rfind("//", 0) == 0) continue;
    if (line[0] == start || out.empty()) out.emplace_back();
    out.back() += line + "\n";
  }
  return out;
}

TEST(DocsExamples, SceneFragmentsInSceneFormatParse) {
  // Member examples ("camera": ..., "materials": ...) go into a scene with no objects, object examples into
  // its "objects"; the effect file a material example names is provided next to the scene.
  const auto doc = test::sourceDir() / "docs" / "scene-format.md";
  const auto dir = test::testOutputDir() / "docs_examples";
  std::filesystem::create_directories(dir / "effects");
  std::ofstream(dir / "effects" / "glow.json") << R"({"vertex": "v.glsl", "fragment": "f.glsl"})";
  // A material that names an effect loads it (its params are the material's defaults), shaders included.
  std::ofstream(dir / "effects" / "v.glsl") << "";
  std::ofstream(dir / "effects" / "f.glsl") << "";
  const std::string materials = R"("materials": {"red": {}})";
  int fragments = 0;
  for (const std::string& block : jsonBlocks(doc)) {
    if (block.find("...") != std::string::npos || block.find("\"gltf\"") != std::string::npos) continue;
    std::vector<std::string> scenes;
    if (block.rfind("\"transform\"", 0) == 0) {
      scenes.push_back(R"({"objects": [{"mesh": {"type": "cube"}, )" + block + "}]}");
    } else if (block.rfind("\"materials\"", 0) == 0) {
      scenes.push_back(R"({"objects": [], )" + block + "}");
    } else if (block.rfind("\"", 0) == 0) {
      for (const std::string& member : splitExamples(block, '"'))
        scenes.push_back("{" + materials + R"(, "objects": [], )" + member + "}");
    } else if (block.rfind("{\"", 0) == 0 && block.find("\"objects\"") == std::string::npos) {
      for (const std::string& object : splitExamples(block, '{'))
        scenes.push_back("{" + materials + R"(, "objects": [)" + object + "]}");
    }
    for (const std::string& scene : scenes) {
      ++fragments;
      auto r = parseSceneJson(scene, dir / "example.json");
      EXPECT_TRUE(r.ok()) << r.error().message << "\n" << scene;
    }
  }
  EXPECT_GE(fragments, 8);
}

TEST(DocsExamples, CompleteEffectsInEffectFormatParse) {
  const auto doc = test::sourceDir() / "docs" / "effect-format.md";
  ASSERT_TRUE(std::filesystem::exists(doc)) << doc;
  int complete = 0;
  for (const std::string& block : jsonBlocks(doc)) {
    if (!isCompleteDocument(block, "vertex")) continue;
    ++complete;
    auto r = parseEffect(block, "example.json");
    EXPECT_TRUE(r.ok()) << r.error().message << "\n" << block;
  }
  EXPECT_GE(complete, 1);
}

TEST(DocsExamples, StateFragmentsInEffectFormatParse) {
  // Blocks like `"raster": {...}` are members of "state": wrap each in a minimal effect.
  const auto doc = test::sourceDir() / "docs" / "effect-format.md";
  int fragments = 0;
  for (const std::string& block : jsonBlocks(doc)) {
    for (const char* key : {"\"raster\"", "\"stencil\"", "\"blend\""}) {
      if (block.rfind(key, 0) != 0) continue;
      std::istringstream lines(block);
      std::string stateMember, line;
      // A block may hold several alternative one-member examples, one per top-level line.
      while (std::getline(lines, line)) {
        if (line.rfind("\"", 0) == 0 && !stateMember.empty()) {
          auto r = parseEffect(R"({"vertex": "v", "fragment": "f", "state": {)" + stateMember + "}}",
                               "example.json");
          EXPECT_TRUE(r.ok()) << r.error().message << "\n" << stateMember;
          ++fragments;
          stateMember.clear();
        }
        stateMember += line + "\n";
      }
      auto r =
          parseEffect(R"({"vertex": "v", "fragment": "f", "state": {)" + stateMember + "}}", "example.json");
      EXPECT_TRUE(r.ok()) << r.error().message << "\n" << stateMember;
      ++fragments;
    }
  }
  EXPECT_GE(fragments, 5);
}

} // namespace
} // namespace rtr::scene
