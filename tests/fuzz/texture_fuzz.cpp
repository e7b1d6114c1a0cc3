// Image files through loadTexture (core/texture_image.h), the OpenImageIO path that scene textures and
// playground channels load by. OpenImageIO picks its reader by the file's extension first, so the first
// byte of the input chooses it (kExtensions[byte % 8]) and the rest is the file (the corpus files carry
// that byte); bit 3 of it reads the file as sRGB colour (set) or linear data (clear).
// maxDimension is 4096 here (the CLI passes the device's limit, 16384 on lavapipe), so a valid header
// asking for the largest allowed image stays inside the fuzzer's memory limit (4096^2 RGBA float = 256 MiB).
#include "core/texture_image.h"
#include "fuzz_support.h"

#include <string>

namespace {
constexpr const char* kExtensions[] = {".png", ".jpg", ".tga", ".exr", ".hdr", ".bmp", ".gif", ".tif"};
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const std::string name = std::string("image") + kExtensions[data[0] % 8];
  const auto path = rtr::fuzz::writeInput(name, data + 1, size - 1);
  const auto space = (data[0] >> 3) & 1 ? rtr::ColorSpace::Srgb : rtr::ColorSpace::Linear;
  auto image = rtr::loadTexture(path, space, 4096);
  rtr::fuzz::checkResult(image, "loadTexture");
  if (image.ok()) {
    const auto& t = *image;
    const size_t expected = size_t(t.width) * size_t(t.height) * size_t(rtr::texelBytes(t.format));
    if (t.levels.size() != 1 || t.width < 1 || t.height < 1 || t.width > 4096 || t.height > 4096 ||
        t.levels[0].bytes.size() != expected)
      rtr::fuzz::fail("loadTexture", "a texture whose size does not match its bytes");
  }
  return 0;
}
