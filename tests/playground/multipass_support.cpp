#include "multipass_support.h"

#include "core/image_io.h"
#include "playground/channel_textures.h"

namespace rtr::test {

std::unique_ptr<playground::Multipass> MultipassVkTest::build(const std::filesystem::path& dir,
                                                              const std::map<std::string, std::string>& files,
                                                              const std::string& json, int width,
                                                              int height) {
  for (const auto& [name, text] : files) writeText(dir / name, text);
  auto desc =
      json.empty() ? playground::loadMultipassDirectory(dir) : playground::loadMultipassJson(dir / json);
  EXPECT_TRUE(desc.ok()) << (desc.ok() ? "" : desc.error().message);
  if (!desc) return nullptr;
  auto compiled = playground::compileMultipass(*desc);
  EXPECT_TRUE(compiled.ok()) << compiled.diagnostics();
  if (!compiled.ok()) return nullptr;
  auto loaded = playground::loadChannelTextures(*desc);
  EXPECT_TRUE(loaded.ok()) << (loaded.ok() ? "" : loaded.error().message);
  if (!loaded) return nullptr;
  auto m =
      playground::Multipass::create(ctx(), playground::makeProgram(*desc, compiled),
                                    {uint32_t(width), uint32_t(height), gfx::ColorFormat::RGBA16_SFLOAT});
  EXPECT_TRUE(m.ok()) << (m.ok() ? "" : m.error().message);
  return m ? std::move(*m) : nullptr;
}

Image MultipassVkTest::run(playground::Multipass& program, int frames) {
  playground::HeadlessClock clock;
  clock.width = int(program.info().width);
  clock.height = int(program.info().height);
  clock.frames = frames;
  Image last;
  auto r = playground::runHeadless(program, clock, false, [&](int, const Image& im) -> Result<void> {
    last = im;
    return {};
  });
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().message);
  return last;
}

void writePng(const std::filesystem::path& path, const std::vector<std::array<uint8_t, 3>>& texels, int w,
              int h) {
  Image im = Image::makeU8(w, h, false);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 4; ++c)
        im.u8[im.index(x, y, c)] = c == 3 ? 255 : texels[size_t(y * w + x)][size_t(c)];
  auto ok = writeImage(path, im);
  EXPECT_TRUE(ok.ok()) << (ok.ok() ? "" : ok.error().message);
}

} // namespace rtr::test
