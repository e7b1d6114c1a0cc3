#include "playground/headless.h"

#include "core/image_convert.h"

#include <algorithm>
#include <cctype>

namespace rtr::playground {

Result<void> runHeadless(const vk::Context& ctx, std::span<const uint32_t> fragmentSpirv,
                         const HeadlessClock& clock, gfx::ColorFormat format, bool everyFrame,
                         const FrameSink& sink) {
  RTR_TRY(check(clock));
  auto pass = ImagePass::create(ctx, {uint32_t(clock.width), uint32_t(clock.height), format}, fragmentSpirv);
  if (!pass) return pass.error();
  for (int i = 0; i < clock.frames; ++i) {
    const bool wanted = everyFrame || i == clock.frames - 1;
    auto image = (*pass)->render(inputsForFrame(clock, i), wanted);
    if (!image) return image.error();
    if (wanted) RTR_TRY(sink(i, *image));
  }
  return {};
}

Result<void> runHeadless(Multipass& program, const HeadlessClock& clock, bool everyFrame,
                         const FrameSink& sink, std::span<const std::span<const std::byte>> userUniforms) {
  RTR_TRY(check(clock));
  for (int i = 0; i < clock.frames; ++i) {
    const bool wanted = everyFrame || i == clock.frames - 1;
    auto image = program.render(inputsForFrame(clock, i), wanted, userUniforms);
    if (!image) return image.error();
    if (wanted) RTR_TRY(sink(i, *image));
  }
  return {};
}

rtr::Image imageForFile(const rtr::Image& frame, const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  const bool eightBit = ext == ".png" || ext == ".jpg" || ext == ".jpeg";
  if (!eightBit || frame.type != PixelType::F32) return frame;
  rtr::Image out = rtr::Image::makeU8(frame.width, frame.height, /*srgbEncoded=*/false);
  for (size_t i = 0; i < out.u8.size(); ++i) out.u8[i] = quantizeUnorm8(frame.f32[i]);
  return out;
}

} // namespace rtr::playground
