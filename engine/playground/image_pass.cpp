#include "playground/image_pass.h"

#include "playground/multipass.h"

namespace rtr::playground {

Result<std::unique_ptr<ImagePass>> ImagePass::create(const vk::Context& ctx, const ImagePassInfo& info,
                                                     std::span<const uint32_t> fragmentSpirv) {
  MultipassProgram program;
  program.desc.passes[kImagePass].present = true;
  program.spirv[kImagePass].assign(fragmentSpirv.begin(), fragmentSpirv.end());
  program.userUniformBytes[kImagePass] = info.userUniformBytes;
  auto m = Multipass::create(ctx, program, {info.width, info.height, info.format});
  if (!m) return m.error();
  std::unique_ptr<ImagePass> p(new ImagePass());
  p->multipass_ = std::move(*m);
  return p;
}

ImagePass::~ImagePass() = default;

Result<rtr::Image> ImagePass::render(const ShadertoyInputs& inputs, bool readback) {
  return multipass_->render(inputs, readback);
}

Result<rtr::Image> ImagePass::render(const ShadertoyInputs& inputs, std::span<const std::byte> userUniforms,
                                     bool readback) {
  std::span<const std::byte> perPass[kPassCount];
  perPass[kImagePass] = userUniforms;
  return multipass_->render(inputs, readback, perPass);
}

} // namespace rtr::playground
