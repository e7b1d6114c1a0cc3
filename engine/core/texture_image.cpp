// Texture loading and CPU mip generation through OpenImageIO 2.4 (see texture_image.h for the contract).
// Mip levels are filtered successively (level i+1 from level i) from a float copy in linear light, so the
// 8-bit quantisation of one level never feeds the next. OpenImageIO 2.4 has no Kaiser filter, so a
// Kaiser-windowed sinc is supplied as a Filter2D; the others are OpenImageIO's own, at their default widths
// (box 1, triangle 2, lanczos3 6, in destination texels, as resize() measures them).
#include "core/texture_image.h"

#include "core/bmp_check.h"
#include "core/exr_check.h"
#include "core/image_convert.h"
#include "core/oiio_message.h"
#include "core/png_check.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/filter.h>
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <exception>
#include <memory>
#include <string>
#include <system_error>

namespace rtr {
namespace {

namespace fs = std::filesystem;
using OIIO::TypeDesc;

Error loadError(const std::string& name, const std::string& why) {
  return makeError(name + ": cannot load texture: " + why);
}
Error loadError(const fs::path& path, const std::string& why) {
  return loadError(path.string(), why);
}

TypeDesc oiioType(TexelFormat f) {
  switch (f) {
  case TexelFormat::RGBA8_SRGB:
  case TexelFormat::RGBA8_UNORM:
    return TypeDesc::UINT8;
  case TexelFormat::RGBA16_SFLOAT:
    return TypeDesc::HALF;
  case TexelFormat::RGBA32_SFLOAT:
    break;
  }
  return TypeDesc::FLOAT;
}

// Expands `channels` interleaved values per pixel to RGBA: grey -> R=G=B, missing alpha -> `one`.
template <class T>
std::vector<T> expandToRgba(const std::vector<T>& src, size_t pixels, int channels, T one) {
  std::vector<T> dst(pixels * 4);
  const bool grey = channels <= 2;
  const int alpha = channels == 2 ? 1 : channels == 4 ? 3 : -1;
  for (size_t p = 0; p < pixels; ++p) {
    const T* s = &src[p * size_t(channels)];
    T* d = &dst[p * 4];
    d[0] = s[0];
    d[1] = grey ? s[0] : s[1];
    d[2] = grey ? s[0] : s[2];
    d[3] = alpha >= 0 ? s[alpha] : one;
  }
  return dst;
}

template <class T>
std::vector<uint8_t> asBytes(const std::vector<T>& v) {
  std::vector<uint8_t> out(v.size() * sizeof(T));
  std::memcpy(out.data(), v.data(), out.size());
  return out;
}

// Reads the opened image `in` ("name" starts every error) into a one-level TextureImage.
Result<TextureImage> readOpened(OIIO::ImageInput& in, const std::string& name, ColorSpace colorSpace,
                                int maxDimension) {
  const OIIO::ImageSpec spec = in.spec();
  const int channels = spec.nchannels;
  if (spec.deep || spec.depth > 1) return loadError(name, "not a flat 2D image");
  if (spec.width <= 0 || spec.height <= 0) return loadError(name, "image has zero size");
  if (channels < 1 || channels > 4)
    return loadError(name, std::to_string(channels) + " channels (textures have 1 to 4)");
  if (spec.width > maxDimension || spec.height > maxDimension)
    return loadError(name, std::to_string(spec.width) + "x" + std::to_string(spec.height) +
                               " exceeds the maximum texture size " + std::to_string(maxDimension));

  TextureImage t;
  t.width = spec.width;
  t.height = spec.height;
  const size_t pixels = size_t(spec.width) * size_t(spec.height);
  MipLevel level{spec.width, spec.height, {}};
  // A reader may fill the missing rest of a truncated file and only record an error, so the error state
  // is checked after reading as well as the return value.
  if (spec.format == TypeDesc::UINT8) {
    std::vector<uint8_t> raw(pixels * size_t(channels));
    if (!in.read_image(0, 0, 0, channels, TypeDesc::UINT8, raw.data()) || in.has_error())
      return loadError(name, oiioOneLine(in.geterror()));
    t.format = colorSpace == ColorSpace::Srgb ? TexelFormat::RGBA8_SRGB : TexelFormat::RGBA8_UNORM;
    level.bytes = expandToRgba<uint8_t>(raw, pixels, channels, 255);
  } else {
    std::vector<float> raw(pixels * size_t(channels));
    if (!in.read_image(0, 0, 0, channels, TypeDesc::FLOAT, raw.data()) || in.has_error())
      return loadError(name, oiioOneLine(in.geterror()));
    std::vector<float> rgba = expandToRgba<float>(raw, pixels, channels, 1.0f);
    if (!spec.format.is_floating_point() && colorSpace == ColorSpace::Srgb)
      for (size_t i = 0; i < rgba.size(); ++i)
        if (i % 4 != 3) rgba[i] = srgbToLinear(rgba[i]);
    t.format = TexelFormat::RGBA32_SFLOAT;
    level.bytes = asBytes(rgba);
  }
  t.levels.push_back(std::move(level));
  return t;
}

// A PNG's size against the caller's maximum, from its IHDR (the same line readOpened gives).
Result<void> checkPngSize(const PngHeader& h, const std::string& name, int maxDimension) {
  if (h.width > uint32_t(maxDimension) || h.height > uint32_t(maxDimension))
    return loadError(name, std::to_string(h.width) + "x" + std::to_string(h.height) +
                               " exceeds the maximum texture size " + std::to_string(maxDimension));
  return {};
}

// The same for an OpenEXR's dataWindow, checked before OpenEXR sizes its tables by it.
Result<void> checkExrSize(const ExrHeader& h, const std::string& name, int maxDimension) {
  if (h.width > maxDimension || h.height > maxDimension)
    return loadError(name, std::to_string(h.width) + "x" + std::to_string(h.height) +
                               " exceeds the maximum texture size " + std::to_string(maxDimension));
  return {};
}

Result<TextureImage> readTexture(const fs::path& path, ColorSpace colorSpace, int maxDimension) {
  // PNGs are checked before libpng sees them, which would print its own line for a broken one
  // (core/png_check.h); files of other formats go straight to OpenImageIO.
  auto png = checkPngFile(path);
  if (!png) return loadError(path, png.error().message);
  if (png->isPng) RTR_TRY(checkPngSize(png->header, path.string(), maxDimension));
  // OpenEXR allocates what its header declares before reading it (core/exr_check.h).
  auto exr = checkExrFile(path);
  if (!exr) return loadError(path, exr.error().message);
  if (exr->isExr) RTR_TRY(checkExrSize(exr->header, path.string(), maxDimension));
  // OpenImageIO's BMP reader faults on some header combinations (core/bmp_check.h).
  auto bmp = checkBmpFile(path);
  if (!bmp) return loadError(path, bmp.error().message);
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1); // texel values as stored; no premultiplication on read
  auto in = OIIO::ImageInput::open(path.string(), &config);
  if (!in) return loadError(path, oiioOneLine(OIIO::geterror()));
  return readOpened(*in, path.string(), colorSpace, maxDimension);
}

// A file name whose extension selects OpenImageIO's reader for `bytes` (their signature), or "" when the
// bytes have none that is known here.
std::string formatHint(const uint8_t* b, size_t n) {
  auto starts = [&](std::initializer_list<uint8_t> sig) {
    return n >= sig.size() && std::equal(sig.begin(), sig.end(), b);
  };
  if (starts({0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'})) return "memory.png";
  if (starts({0xFF, 0xD8, 0xFF})) return "memory.jpg";
  if (starts({0x76, 0x2F, 0x31, 0x01})) return "memory.exr";
  if (starts({'#', '?'})) return "memory.hdr";
  if (starts({'B', 'M'})) return "memory.bmp";
  if (starts({'G', 'I', 'F', '8'})) return "memory.gif";
  if (starts({'I', 'I', 42, 0}) || starts({'M', 'M', 0, 42})) return "memory.tif";
  return "";
}

Result<TextureImage> readMemory(const uint8_t* bytes, size_t size, const std::string& name,
                                ColorSpace colorSpace, int maxDimension) {
  if (isPng(bytes, size)) { // as for files (readTexture)
    auto png = checkPng(bytes, size);
    if (!png) return loadError(name, png.error().message);
    RTR_TRY(checkPngSize(*png, name, maxDimension));
  }
  if (isExr(bytes, size)) { // as for files (readTexture)
    auto exr = checkExr(bytes, size);
    if (!exr) return loadError(name, exr.error().message);
    RTR_TRY(checkExrSize(*exr, name, maxDimension));
  }
  if (isBmp(bytes, size)) {
    auto bmp = checkBmp(bytes, size);
    if (!bmp) return loadError(name, bmp.error().message);
  }
  OIIO::Filesystem::IOMemReader proxy(bytes, size);
  void* proxyPointer = &proxy;
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  config.attribute("oiio:ioproxy", TypeDesc::PTR, &proxyPointer);
  std::string hint = formatHint(bytes, size);
  const bool signature = !hint.empty();
  if (!signature) hint = "memory" + fs::path(name).extension().string();
  auto in = OIIO::ImageInput::open(hint, &config, &proxy);
  if (!in) {
    std::string why = oiioOneLine(OIIO::geterror());
    // When no reader accepts the bytes, OpenImageIO says that the made-up file name "does not exist",
    // which would mislead (garbage bytes named "x.png" tried by the extension's reader end up here).
    if (hint == "memory" || (!signature && why.find("does not exist") != std::string::npos))
      return loadError(name, "unknown image format (no PNG, JPEG, OpenEXR, HDR, BMP, GIF or TIFF signature)");
    for (size_t at; (at = why.find(hint)) != std::string::npos;) why.replace(at, hint.size(), "the image");
    return loadError(name, why);
  }
  return readOpened(*in, name, colorSpace, maxDimension);
}

// Kaiser-windowed sinc: sinc(x) * I0(beta*sqrt(1-(x/r)^2)) / I0(beta) for |x| < r, x in destination texels.
class KaiserFilter final : public OIIO::Filter2D {
public:
  KaiserFilter() : Filter2D(2 * kRadius, 2 * kRadius) {}
  bool separable() const override { return true; }
  float operator()(float x, float y) const override { return xfilt(x) * yfilt(y); }
  float xfilt(float x) const override { return eval(x); }
  float yfilt(float y) const override { return eval(y); }
  OIIO::string_view name() const override { return "kaiser"; }

private:
  static constexpr float kRadius = 3.0f;
  static constexpr double kBeta = 4.0;
  static double besselI0(double x) { // power series; converges fast for the |x| <= beta used here
    double sum = 1.0, term = 1.0;
    for (int k = 1; k < 30; ++k) {
      term *= (x / (2.0 * k)) * (x / (2.0 * k));
      sum += term;
    }
    return sum;
  }
  static float eval(float x) {
    const double ax = std::fabs(double(x));
    if (ax >= kRadius) return 0.0f;
    const double px = M_PI * ax;
    const double sinc = ax < 1e-6 ? 1.0 : std::sin(px) / px;
    const double t = ax / kRadius;
    return float(sinc * besselI0(kBeta * std::sqrt(1.0 - t * t)) / besselI0(kBeta));
  }
};

// Overlap weights of source texels [i, i+1) with destination texel d's footprint [d*s/n, (d+1)*s/n).
struct Footprint {
  int first = 0;
  std::vector<float> weights; // sum to 1
};
std::vector<Footprint> areaFootprints(int srcSize, int dstSize) {
  std::vector<Footprint> out(static_cast<size_t>(dstSize));
  const double scale = double(srcSize) / double(dstSize);
  for (int d = 0; d < dstSize; ++d) {
    const double lo = d * scale, hi = (d + 1) * scale;
    Footprint& f = out[size_t(d)];
    f.first = int(std::floor(lo));
    for (int i = f.first; i < srcSize && i < hi; ++i)
      f.weights.push_back(float((std::min(hi, i + 1.0) - std::max(lo, double(i))) / scale));
  }
  return out;
}

// Exact area average (separable): rows first, then columns. Float RGBA in, float RGBA out.
OIIO::ImageBuf areaBox(const OIIO::ImageBuf& src, int dstW, int dstH) {
  const int sw = src.spec().width, sh = src.spec().height;
  std::vector<float> in(size_t(sw) * size_t(sh) * 4), mid(size_t(dstW) * size_t(sh) * 4, 0.0f),
      out(size_t(dstW) * size_t(dstH) * 4, 0.0f);
  src.get_pixels(src.roi(), TypeDesc::FLOAT, in.data());
  const std::vector<Footprint> fx = areaFootprints(sw, dstW), fy = areaFootprints(sh, dstH);
  for (int y = 0; y < sh; ++y)
    for (int x = 0; x < dstW; ++x)
      for (size_t k = 0; k < fx[size_t(x)].weights.size(); ++k)
        for (int c = 0; c < 4; ++c)
          mid[(size_t(y) * dstW + x) * 4 + c] +=
              fx[size_t(x)].weights[k] * in[(size_t(y) * sw + fx[size_t(x)].first + k) * 4 + c];
  for (int y = 0; y < dstH; ++y)
    for (size_t k = 0; k < fy[size_t(y)].weights.size(); ++k)
      for (int x = 0; x < dstW; ++x)
        for (int c = 0; c < 4; ++c)
          out[(size_t(y) * dstW + x) * 4 + c] +=
              fy[size_t(y)].weights[k] * mid[((fy[size_t(y)].first + k) * dstW + x) * 4 + c];
  OIIO::ImageBuf dst(OIIO::ImageSpec(dstW, dstH, 4, TypeDesc::FLOAT));
  dst.set_pixels(dst.roi(), TypeDesc::FLOAT, out.data());
  return dst;
}

const char* oiioFilterName(MipFilter f) {
  switch (f) {
  case MipFilter::Box: // computed by areaBox; OpenImageIO's name kept for completeness
    return "box";
  case MipFilter::Triangle:
    return "triangle";
  case MipFilter::Lanczos3:
    break;
  case MipFilter::Kaiser:
    return "kaiser";
  }
  return "lanczos3";
}

// Level bytes -> float RGBA in linear light (sRGB RGB decoded; alpha always linear).
OIIO::ImageBuf toLinearFloat(const MipLevel& level, TexelFormat format) {
  OIIO::ImageSpec spec(level.width, level.height, 4, oiioType(format));
  OIIO::ImageBuf wrapped(spec, const_cast<uint8_t*>(level.bytes.data()));
  OIIO::ImageBuf linear(OIIO::ImageSpec(level.width, level.height, 4, TypeDesc::FLOAT));
  std::vector<float> values(size_t(level.width) * size_t(level.height) * 4);
  wrapped.get_pixels(wrapped.roi(), TypeDesc::FLOAT, values.data());
  if (format == TexelFormat::RGBA8_SRGB)
    for (size_t i = 0; i < values.size(); ++i)
      if (i % 4 != 3) values[i] = srgbToLinear(values[i]);
  linear.set_pixels(linear.roi(), TypeDesc::FLOAT, values.data());
  return linear;
}

// Float RGBA in linear light -> level bytes (sRGB-encoded and rounded for RGBA8_SRGB, rounded for UNORM).
MipLevel fromLinearFloat(const OIIO::ImageBuf& linear, TexelFormat format) {
  const OIIO::ImageSpec& spec = linear.spec();
  MipLevel level{spec.width, spec.height, {}};
  const size_t count = size_t(spec.width) * size_t(spec.height) * 4;
  std::vector<float> values(count);
  linear.get_pixels(linear.roi(), TypeDesc::FLOAT, values.data());
  if (format == TexelFormat::RGBA8_SRGB || format == TexelFormat::RGBA8_UNORM) {
    level.bytes.resize(count);
    const bool srgb = format == TexelFormat::RGBA8_SRGB;
    for (size_t i = 0; i < count; ++i)
      level.bytes[i] =
          quantizeUnorm8(srgb && i % 4 != 3 ? linearToSrgb(std::clamp(values[i], 0.0f, 1.0f)) : values[i]);
    return level;
  }
  level.bytes.resize(count * size_t(oiioType(format).size()));
  OIIO::ImageBuf out(OIIO::ImageSpec(spec.width, spec.height, 4, oiioType(format)), level.bytes.data());
  out.set_pixels(out.roi(), TypeDesc::FLOAT, values.data());
  return level;
}

// Levels 1..count-1 of one layer, each filtered from the one above in linear light.
Result<std::vector<MipLevel>> layerChain(const MipLevel& base, TexelFormat format, int count,
                                         MipFilter filter) {
  std::vector<MipLevel> out;
  KaiserFilter kaiser;
  OIIO::ImageBuf above = toLinearFloat(base, format);
  for (int i = 1; i < count; ++i) {
    const int w = mipSize(base.width, i), h = mipSize(base.height, i);
    OIIO::ImageBuf below(OIIO::ImageSpec(w, h, 4, TypeDesc::FLOAT));
    bool ok = true;
    if (filter == MipFilter::Box)
      below = areaBox(above, w, h);
    else if (filter == MipFilter::Kaiser)
      ok = OIIO::ImageBufAlgo::resize(below, above, &kaiser);
    else
      ok = OIIO::ImageBufAlgo::resize(below, above, oiioFilterName(filter));
    if (!ok)
      return makeError("generateMipsCpu: level " + std::to_string(i) + ": " + oiioOneLine(below.geterror()));
    out.push_back(fromLinearFloat(below, format));
    above = std::move(below);
  }
  return out;
}

} // namespace

int texelBytes(TexelFormat format) {
  return 4 * int(oiioType(format).size());
}

int mipLevelCount(int width, int height) {
  if (width <= 0 || height <= 0) return 0;
  int levels = 1;
  for (int s = std::max(width, height); s > 1; s >>= 1) ++levels;
  return levels;
}

int mipSize(int size, int level) {
  return std::max(1, size >> level);
}

Result<TextureImage> loadTexture(const fs::path& path, ColorSpace colorSpace, int maxDimension) {
  std::error_code ec;
  if (!fs::exists(path, ec)) return loadError(path, "no such file");
  if (fs::is_directory(path, ec)) return loadError(path, "it is a directory");
  try {
    return readTexture(path, colorSpace, maxDimension);
  } catch (const std::exception& e) {
    return loadError(path, oiioOneLine(e.what()));
  }
}

Result<TextureImage> loadTextureFromMemory(const uint8_t* bytes, size_t size, const std::string& displayName,
                                           ColorSpace colorSpace, int maxDimension) {
  if (bytes == nullptr || size == 0) return loadError(displayName, "no image data (0 bytes)");
  try {
    return readMemory(bytes, size, displayName, colorSpace, maxDimension);
  } catch (const std::exception& e) {
    return loadError(displayName, oiioOneLine(e.what()));
  }
}

Result<void> generateMipsCpu(TextureImage& image, MipFilter filter) {
  if (image.levels.empty() || image.width <= 0 || image.height <= 0 || image.layers < 1)
    return makeError("generateMipsCpu: texture has no level 0");
  const MipLevel& base = image.levels[0];
  const size_t layerBytes = size_t(base.width) * size_t(base.height) * size_t(texelBytes(image.format));
  if (base.width != image.width || base.height != image.height ||
      base.bytes.size() != layerBytes * size_t(image.layers))
    return makeError("generateMipsCpu: level 0 bytes do not match " + std::to_string(image.width) + "x" +
                     std::to_string(image.height) + " x " + std::to_string(image.layers) + " layers");
  const int count = mipLevelCount(image.width, image.height);
  std::vector<MipLevel> levels(static_cast<size_t>(count));
  levels[0] = base;
  for (int i = 1; i < count; ++i) levels[size_t(i)] = {mipSize(image.width, i), mipSize(image.height, i), {}};
  try {
    for (int layer = 0; layer < image.layers; ++layer) {
      const auto first = base.bytes.begin() + std::ptrdiff_t(layerBytes * size_t(layer));
      MipLevel one{base.width, base.height, std::vector<uint8_t>(first, first + std::ptrdiff_t(layerBytes))};
      auto chain = layerChain(one, image.format, count, filter);
      RTR_TRY(chain);
      for (int i = 1; i < count; ++i) {
        std::vector<uint8_t>& dst = levels[size_t(i)].bytes;
        dst.insert(dst.end(), (*chain)[size_t(i - 1)].bytes.begin(), (*chain)[size_t(i - 1)].bytes.end());
      }
    }
  } catch (const std::exception& e) {
    return makeError(std::string("generateMipsCpu: ") + oiioOneLine(e.what()));
  }
  image.levels = std::move(levels);
  return {};
}

std::vector<float> decodeLinear(const TextureImage& image, int level, int layer) {
  if (level < 0 || size_t(level) >= image.levels.size() || layer < 0 || layer >= image.layers) return {};
  const MipLevel& l = image.levels[size_t(level)];
  const size_t layerBytes = size_t(l.width) * size_t(l.height) * size_t(texelBytes(image.format));
  if (l.width <= 0 || l.height <= 0 || l.bytes.size() != layerBytes * size_t(image.layers)) return {};
  const auto first = l.bytes.begin() + std::ptrdiff_t(layerBytes * size_t(layer));
  const MipLevel one{l.width, l.height, std::vector<uint8_t>(first, first + std::ptrdiff_t(layerBytes))};
  const OIIO::ImageBuf linear = toLinearFloat(one, image.format);
  std::vector<float> out(size_t(l.width) * size_t(l.height) * 4);
  linear.get_pixels(linear.roi(), TypeDesc::FLOAT, out.data());
  return out;
}

std::vector<uint8_t> encodeLinear(const std::vector<float>& rgba, int width, int height, TexelFormat format) {
  if (width <= 0 || height <= 0 || rgba.size() != size_t(width) * size_t(height) * 4) return {};
  OIIO::ImageBuf linear(OIIO::ImageSpec(width, height, 4, TypeDesc::FLOAT));
  linear.set_pixels(linear.roi(), TypeDesc::FLOAT, rgba.data());
  return fromLinearFloat(linear, format).bytes;
}

} // namespace rtr
