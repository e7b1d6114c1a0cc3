#include "shader/stage.h"

#include <array>
#include <cctype>
#include <string>

namespace rtr::shader {
namespace {

struct StageNames {
  std::string_view suffix;
  std::string_view name;
};

// Indexed by Stage; the static_assert keeps the table in step with the enum.
constexpr std::array<StageNames, 6> kStageNames = {{
    {"vert", "vertex"},
    {"tesc", "tessellation control"},
    {"tese", "tessellation evaluation"},
    {"geom", "geometry"},
    {"frag", "fragment"},
    {"comp", "compute"},
}};
static_assert(kStageNames.size() == size_t(Stage::Count));

std::string lower(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

} // namespace

std::string_view stageSuffix(Stage stage) {
  return stage < Stage::Count ? kStageNames[size_t(stage)].suffix : std::string_view("?");
}

std::string_view stageName(Stage stage) {
  return stage < Stage::Count ? kStageNames[size_t(stage)].name : std::string_view("unknown");
}

Result<Stage> stageFromPath(const std::filesystem::path& path) {
  std::filesystem::path name = path.filename();
  // "x.frag.glsl": the stage is the extension before ".glsl".
  if (lower(name.extension().string()) == ".glsl") name = name.stem();
  const std::string ext = lower(name.extension().string());
  for (size_t i = 0; i < kStageNames.size(); ++i) {
    if (ext.size() > 1 && std::string_view(ext).substr(1) == kStageNames[i].suffix) return Stage(i);
  }
  return makeError(path.string() +
                   ": cannot tell the shader stage from the file name (expected name.<stage>.glsl or "
                   "name.<stage> with <stage> one of vert, tesc, tese, geom, frag, comp)");
}

} // namespace rtr::shader
