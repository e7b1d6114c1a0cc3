#pragma once
// Headless Shadertoy mode (rtr play FILE -o OUT.png): frames 0..N-1 of the Image pass with the inputs of
// headless_clock.h, each frame rendered (so later multipass buffers see every frame), the ones asked for
// read back and handed to the caller.
#include "core/image.h"
#include "core/result.h"
#include "playground/headless_clock.h"
#include "playground/image_pass.h"
#include "playground/multipass.h"

#include <filesystem>
#include <functional>
#include <span>

namespace rtr::playground {

// Called with each frame the caller wants (see runHeadless); an error stops the run.
using FrameSink = std::function<Result<void>(int frame, const rtr::Image& image)>;

// Renders clock.frames frames of `fragmentSpirv` into a `format` target; every frame goes to `sink` when
// `everyFrame`, else only the last one.
Result<void> runHeadless(const vk::Context& ctx, std::span<const uint32_t> fragmentSpirv,
                         const HeadlessClock& clock, gfx::ColorFormat format, bool everyFrame,
                         const FrameSink& sink);

// The same for a multipass program already created at the clock's size (buffers keep their content
// between calls; restart() first for a fresh run), with each pass's user-uniform bytes (as
// Multipass::render takes them; program_load.h's ProgramUniforms gives the files' defaults).
Result<void> runHeadless(Multipass& program, const HeadlessClock& clock, bool everyFrame,
                         const FrameSink& sink,
                         std::span<const std::span<const std::byte>> userUniforms = {});

// The image as it goes into `path`: for 8-bit files (.png, .jpg) a float frame is quantised as it is
// (value * 255, clamped, rounded; no sRGB encode, as Shadertoy shows the Image pass's values unencoded);
// everything else is returned unchanged for core/image_io's rules.
rtr::Image imageForFile(const rtr::Image& frame, const std::filesystem::path& path);

} // namespace rtr::playground
