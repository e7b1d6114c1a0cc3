#include "shader/stage.h"

#include <gtest/gtest.h>

namespace rtr::shader {
namespace {

TEST(ShaderStage, FromDoubleExtension) {
  const std::pair<const char*, Stage> cases[] = {
      {"lit.vert.glsl", Stage::Vertex},          {"a/b/lit.frag.glsl", Stage::Fragment},
      {"x.geom.glsl", Stage::Geometry},          {"x.comp.glsl", Stage::Compute},
      {"x.tesc.glsl", Stage::TessControl},       {"x.tese.glsl", Stage::TessEvaluation},
      {"dir.frag/lit.vert.glsl", Stage::Vertex}, {"LIT.FRAG.GLSL", Stage::Fragment},
  };
  for (const auto& [path, stage] : cases) {
    Result<Stage> s = stageFromPath(path);
    ASSERT_TRUE(s.ok()) << path << ": " << s.error().message;
    EXPECT_EQ(*s, stage) << path;
  }
}

TEST(ShaderStage, FromSingleExtension) {
  EXPECT_EQ(*stageFromPath("name.vert"), Stage::Vertex);
  EXPECT_EQ(*stageFromPath("name.frag"), Stage::Fragment);
  EXPECT_EQ(*stageFromPath("name.comp"), Stage::Compute);
}

TEST(ShaderStage, UnknownIsAnErrorNeverVertex) {
  for (const char* path :
       {"name.glsl", "name.txt", "name", "name.vs", "name.vert.txt", "name.glsl.vert.x", "vert", ".glsl"}) {
    Result<Stage> s = stageFromPath(path);
    ASSERT_FALSE(s.ok()) << path << " gave stage " << stageName(*s);
    EXPECT_EQ(s.error().message.rfind(std::string(path) + ": cannot tell the shader stage", 0), 0u)
        << s.error().message;
  }
}

TEST(ShaderStage, SuffixRoundTrips) {
  for (int i = 0; i < int(Stage::Count); ++i) {
    const Stage stage = Stage(i);
    Result<Stage> s = stageFromPath("x." + std::string(stageSuffix(stage)) + ".glsl");
    ASSERT_TRUE(s.ok());
    EXPECT_EQ(*s, stage);
  }
}

} // namespace
} // namespace rtr::shader
