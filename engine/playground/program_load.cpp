#include "playground/program_load.h"

#include "playground/channel_textures.h"
#include "playground/diagnostic_print.h"

#include <algorithm>

namespace rtr::playground {
namespace fs = std::filesystem;

Result<MultipassDesc> describeProgram(const fs::path& input, PlayMode mode,
                                      const std::string (&channelFiles)[4]) {
  if (mode == PlayMode::Shadertoy) return singlePassDesc(input, channelFiles);
  for (const auto& c : channelFiles)
    if (!c.empty())
      return makeError("--channel0..3 apply to a single Shadertoy shader; " + input.string() +
                       " is a multipass program: name its channels in its JSON");
  std::error_code ec;
  if (fs::is_directory(input, ec)) return loadMultipassDirectory(input);
  return loadMultipassJson(input);
}

std::string ProgramBuild::messages() const {
  if (!error.empty()) return error + "\n";
  return compiled.diagnostics();
}

std::string ProgramBuild::warnings() const {
  std::string out;
  for (const auto& p : compiled.passes)
    if (p)
      for (const auto& w : p->compilation.spirv.warnings)
        out += printDiagnostic(w, p->fileName, p->source) + "\n";
  return out;
}

ProgramBuild buildProgram(const fs::path& input, PlayMode mode, const std::string (&channelFiles)[4]) {
  ProgramBuild b;
  auto desc = describeProgram(input, mode, channelFiles);
  if (!desc) {
    b.error = desc.error().message;
    return b;
  }
  b.desc = std::move(*desc);
  b.compiled = compileMultipass(b.desc);
  if (!b.compiled.ok()) return b; // textures are decoded only for a program that will run
  if (auto ok = loadChannelTextures(b.desc); !ok) b.error = ok.error().message;
  return b;
}

std::vector<fs::path> programFiles(const fs::path& input, const ProgramBuild& build) {
  std::vector<fs::path> files;
  auto add = [&](const fs::path& p) {
    if (p.empty()) return;
    const fs::path abs = fs::absolute(p).lexically_normal();
    if (std::find(files.begin(), files.end(), abs) == files.end()) files.push_back(abs);
  };
  std::error_code ec;
  if (fs::is_directory(input, ec)) {
    for (const char* name : {"common.glsl", "buffer_a.glsl", "buffer_b.glsl", "buffer_c.glsl",
                             "buffer_d.glsl", "image.glsl", "channels.json"})
      add(input / name);
  } else {
    add(input);
  }
  add(build.desc.common);
  for (int p = 0; p < kPassCount; ++p) {
    const PassDesc& pass = build.desc.passes[p];
    if (!pass.present) continue;
    add(pass.file);
    if (build.compiled.passes[p])
      for (const auto& inc : build.compiled.passes[p]->compilation.spirv.includedFiles) add(inc);
    for (const ChannelSpec& c : pass.channels) {
      if (c.type == ChannelType::Image) add(c.image);
      if (c.type == ChannelType::Cube)
        for (const auto& face : c.cubeFaces) add(face);
    }
  }
  return files;
}

BuildFunction programBuildFunction(const fs::path& input, PlayMode mode,
                                   const std::string (&channelFiles)[4]) {
  std::array<std::string, 4> channels;
  std::copy(std::begin(channelFiles), std::end(channelFiles), channels.begin());
  return [input, mode, channels] {
    std::string files[4];
    std::copy(channels.begin(), channels.end(), files);
    auto built = std::make_shared<ProgramBuild>(buildProgram(input, mode, files));
    Build b;
    b.ok = built->ok();
    b.messages = b.ok ? built->warnings() : built->messages();
    b.watched = programFiles(input, *built);
    b.value = std::move(built);
    return b;
  };
}

void ProgramUniforms::update(const MultipassCompile& compiled) {
  for (int p = 0; p < kPassCount; ++p) {
    if (compiled.passes[p] && compiled.passes[p]->ok())
      passes_[p].update(compiled.passes[p]->compilation.spirv.reflection, compiled.passes[p]->source);
    else
      passes_[p] = UserUniforms();
  }
  pack();
}

bool ProgramUniforms::empty() const {
  return std::all_of(passes_.begin(), passes_.end(),
                     [](const UserUniforms& u) { return u.uniforms().empty(); });
}

void ProgramUniforms::pack() {
  for (int p = 0; p < kPassCount; ++p) {
    packed_[p] = passes_[p].pack();
    spans_[p] = packed_[p];
  }
}

} // namespace rtr::playground
