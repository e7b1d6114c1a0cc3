#pragma once
// Effect files (note §3.8): one JSON file that names the shaders of a pass and all of its fixed-function
// state, plus parameter defaults. The built-in materials are effects too (shaders/effects/*.json).
#include "core/result.h"
#include "gfx/pipeline_desc.h"

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace rtr::scene {

struct Effect {
  std::string name;
  std::filesystem::path file;     // the effect file (empty for built-ins parsed from embedded text)
  std::filesystem::path vertex;   // GLSL source paths, resolved relative to the effect file
  std::filesystem::path geometry; // optional (empty: no geometry shader)
  std::filesystem::path fragment;
  gfx::PipelineDesc state; // full fixed-function state; targets are filled by the renderer
  std::map<std::string, std::vector<float>> params; // parameter name -> default value (1-4 floats)
};

// Parses an effect from JSON text; `file` is used for messages and to resolve shader paths.
// Errors: "file:line:column: message" for syntax, "file: $.path.to.key: message" for content,
// unknown keys with the nearest valid key suggested.
Result<Effect> parseEffect(const std::string& jsonText, const std::filesystem::path& file);
Result<Effect> loadEffect(const std::filesystem::path& file);

struct Material;
// An effect's "params" are the defaults of the materials that use it: the built-in material fields named
// base_color, specular, shininess, emissive and alpha_cutoff take the effect's values (a scalar colour
// fills every channel but base_color's); a scene file's material keys then override them. Other
// parameter names are kept by the effect for its shaders.
void applyEffectDefaults(const Effect& effect, Material& material);

} // namespace rtr::scene
