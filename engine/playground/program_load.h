#pragma once
// Loading a Shadertoy or multipass program for `rtr play`, once for every caller: the headless run, the
// window and its hot reload all describe, compile and load the program through buildProgram(), so a file
// that works headless works in the window and the window's errors read as the headless ones.
//   describe:  a Shadertoy file (channels from --channel0..3) or a multipass JSON / directory,
//   compile:   every present pass with its channel kinds and the Common file (multipass_compile.h),
//   textures:  the image and cube channels decoded (channel_textures.h), after a successful compile.
// Also here: what hot reload watches for a program, and the user uniforms of every pass (user_uniforms.h)
// with the bytes each pass uploads.
#include "playground/live_shader.h"
#include "playground/multipass_compile.h"
#include "playground/multipass_desc.h"
#include "playground/play_mode.h"
#include "playground/user_uniforms.h"

#include <array>
#include <cstddef>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace rtr::playground {

// The program's description: the file as a single Shadertoy pass with `channelFiles` images, or a
// multipass JSON/directory (which names its own channels; channel files given for one are an error).
Result<MultipassDesc> describeProgram(const std::filesystem::path& input, PlayMode mode,
                                      const std::string (&channelFiles)[4]);

struct ProgramBuild {
  std::string error; // one line when the description or a channel image failed ("" otherwise)
  MultipassDesc desc;
  MultipassCompile compiled; // empty when the description failed
  bool ok() const { return error.empty() && compiled.ok(); }
  // Why not ok: the one line (with a newline), or every failing pass's diagnostics; "" when ok.
  std::string messages() const;
  // Compile errors (0 for a description or channel error).
  size_t errorCount() const { return error.empty() ? compiled.errorCount() : 0; }
  // Every present pass's warnings, printed as compilers print them, each line ending in a newline.
  std::string warnings() const;
  // The program multipass.h runs (only when ok()).
  MultipassProgram program() const { return makeProgram(desc, compiled); }
};

ProgramBuild buildProgram(const std::filesystem::path& input, PlayMode mode,
                          const std::string (&channelFiles)[4]);

// What a change of should rebuild `build`: the input (JSON; for a directory every file name the directory
// format reads, present or not, so a new buffer_b.glsl is picked up), the Common file, each pass file and
// its #includes, and the channel image files.
std::vector<std::filesystem::path> programFiles(const std::filesystem::path& input,
                                                const ProgramBuild& build);

// LiveShader's build function (live_shader.h) for a program: buildProgram; Build::value is the
// ProgramBuild (also on failure), messages are messages() or, when ok, warnings().
BuildFunction programBuildFunction(const std::filesystem::path& input, PlayMode mode,
                                   const std::string (&channelFiles)[4]);

// The user uniforms (loose `uniform float speed;`) of every pass, kept by name across rebuilds (see
// UserUniforms::update), and their std140 bytes in the form Multipass::render takes.
class ProgramUniforms {
public:
  // From a successful compile: each present pass's reflection and source; absent passes are emptied.
  void update(const MultipassCompile& compiled);
  std::array<UserUniforms, kPassCount>& passes() { return passes_; }
  const std::array<UserUniforms, kPassCount>& passes() const { return passes_; }
  bool empty() const; // no pass has a uniform to offer
  // Packs the current values (call after edits, before render()).
  void pack();
  // The packed bytes, one span per pass (empty for a pass without a user block).
  std::span<const std::span<const std::byte>> bytes() const { return spans_; }

private:
  std::array<UserUniforms, kPassCount> passes_;
  std::array<std::vector<std::byte>, kPassCount> packed_;
  std::array<std::span<const std::byte>, kPassCount> spans_;
};

} // namespace rtr::playground
