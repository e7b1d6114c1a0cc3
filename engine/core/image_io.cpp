// Image files through OpenImageIO 2.4.
// Which formats, and what is stored (see image_io.h for the contract):
//   .png .jpg .jpeg  8-bit; F32 images are sRGB-encoded (they hold linear light), U8 bytes as they are.
//   .exr .hdr        32-bit float (.hdr: RGBE, alpha dropped); U8 images decoded to linear if srgb.
//   .tif .tiff       the image's own type: U8 bytes as they are, F32 as float.
// Formats without alpha (jpg, hdr) get R, G, B only. Alpha is never premultiplied or divided out, so
// the bytes of a PNG are exactly the bytes of the image. OpenImageIO picks the writer from the file name's
// extension, so the temporary file keeps the real extension: ".<stem>.tmp-<pid><ext>".
#include "core/image_io.h"

#include "core/image_convert.h"
#include "core/oiio_message.h"
#include "core/png_check.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>
#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <new>
#include <string>
#include <system_error>
#include <unistd.h>

namespace rtr {
namespace {

namespace fs = std::filesystem;
using OIIO::TypeDesc;

enum class Storage { U8, F32, Keep };

struct Format {
  const char* ext;
  Storage storage;
};

constexpr Format kFormats[] = {{".png", Storage::U8},   {".jpg", Storage::U8},  {".jpeg", Storage::U8},
                               {".exr", Storage::F32},  {".hdr", Storage::F32}, {".tif", Storage::Keep},
                               {".tiff", Storage::Keep}};

std::string lowerExtension(const fs::path& p) {
  std::string e = p.extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return e;
}

const Format* findFormat(const fs::path& p) {
  const std::string e = lowerExtension(p);
  for (const Format& f : kFormats)
    if (e == f.ext) return &f;
  return nullptr;
}

Error writeError(const fs::path& path, const std::string& why) {
  return makeError(path.string() + ": cannot write: " + why);
}

Error readError(const fs::path& path, const std::string& why) {
  return makeError(path.string() + ": cannot read: " + why);
}

// ".<stem>.tmp-<pid><ext>" beside the target: same folder (so rename() is atomic), same extension.
fs::path tempPathFor(const fs::path& path) {
  const std::string name =
      "." + path.stem().string() + ".tmp-" + std::to_string(::getpid()) + path.extension().string();
  return path.has_parent_path() ? path.parent_path() / name : fs::path(name);
}

// `bytes` into `file` with every step checked: OpenImageIO's own file writers may not notice a write that
// fails part-way (a full disk, a file-size limit) and leave a truncated file behind as a success.
Result<void> writeBytes(const fs::path& file, const std::vector<unsigned char>& bytes) {
  std::FILE* f = std::fopen(file.c_str(), "wb");
  if (!f) return makeFailure(std::strerror(errno));
  const bool wrote = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size() && std::fflush(f) == 0;
  const int writeErrno = errno;
  const bool closed = std::fclose(f) == 0;
  if (!wrote || !closed)
    return makeFailure(std::string(std::strerror(wrote ? errno : writeErrno)) + " after " +
                       std::to_string(bytes.size()) + " bytes were encoded");
  return {};
}

// Writes `image` (already converted to the stored type) to `file`; returns OpenImageIO's message on failure.
// Formats whose writer takes an IOProxy (PNG, EXR, TIFF, JPEG) are encoded in memory and written by
// writeBytes; any other goes through OpenImageIO's file writer.
Result<void> writeWithOiio(const fs::path& file, const Image& image) {
  auto out = OIIO::ImageOutput::create(file.string());
  if (!out) return makeFailure(oiioOneLine(OIIO::geterror()));
  const bool u8 = image.type == PixelType::U8;
  const TypeDesc type = u8 ? TypeDesc::UINT8 : TypeDesc::FLOAT;
  const int channels = out->supports("alpha") ? 4 : 3;
  OIIO::ImageSpec spec(image.width, image.height, channels, type);
  if (channels == 4) spec.alpha_channel = 3;
  if (u8 && image.srgb) spec.attribute("oiio:ColorSpace", "sRGB");
  // Our values are stored values, not premultiplied: without this OpenImageIO divides colour by alpha
  // when writing PNG/TIFF (and multiplies on read), which changes the bytes of any non-opaque pixel.
  spec.attribute("oiio:UnassociatedAlpha", 1);
  std::vector<unsigned char> encoded;
  OIIO::Filesystem::IOVecOutput memory(encoded);
  const bool inMemory = out->supports("ioproxy") && out->set_ioproxy(&memory);
  if (!out->open(file.string(), spec)) return makeFailure(oiioOneLine(out->geterror()));
  // Source pixels always have 4 channels; the x stride lets a 3-channel file skip alpha without a copy.
  const size_t texel = (u8 ? sizeof(uint8_t) : sizeof(float)) * 4;
  const void* data =
      u8 ? static_cast<const void*>(image.u8.data()) : static_cast<const void*>(image.f32.data());
  const bool wrote = out->write_image(type, data, OIIO::stride_t(texel));
  const bool closed = out->close();
  if (!wrote || !closed) return makeFailure(oiioOneLine(out->geterror()));
  if (inMemory) return writeBytes(file, encoded);
  return {};
}

Image storedForm(const Image& image, Storage storage) {
  switch (storage) {
  case Storage::U8:
    return toU8(image);
  case Storage::F32:
    return toLinearF32(image);
  case Storage::Keep:
    break;
  }
  return image;
}

} // namespace

Result<void> checkWritableImagePath(const fs::path& path) {
  if (!findFormat(path)) {
    const std::string e = path.extension().string();
    const std::string why =
        e.empty() ? std::string("no file extension") : "unknown image extension '" + e + "'";
    return writeError(path, why + " (use .png, .exr, .hdr, .tif or .jpg)");
  }
  const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::exists(dir, ec)) return writeError(path, "directory '" + dir.string() + "' does not exist");
  if (!fs::is_directory(dir, ec)) return writeError(path, "'" + dir.string() + "' is not a directory");
  if (::access(dir.c_str(), W_OK | X_OK) != 0)
    return writeError(path, "directory '" + dir.string() + "' is not writable");
  if (fs::is_directory(path, ec)) return writeError(path, "it is a directory");
  return {};
}

Result<void> writeImage(const fs::path& path, const Image& image) {
  RTR_TRY(checkWritableImagePath(path));
  if (image.empty() || !hasConsistentStorage(image))
    return writeError(path, "image is empty or its pixel buffer does not match " +
                                std::to_string(image.width) + "x" + std::to_string(image.height));
  // From here on the path was checked: a failure (the disk full mid-way, a quota, no memory for the
  // converted copy) is a failed request, not bad input. The temporary file is removed either way.
  const fs::path temp = tempPathFor(path);
  Result<void> written = makeFailure("");
  try {
    written = writeWithOiio(temp, storedForm(image, findFormat(path)->storage));
  } catch (const std::bad_alloc&) {
    written = makeFailure("out of host memory (std::bad_alloc) for the " + std::to_string(image.width) + "x" +
                          std::to_string(image.height) + " image");
  } catch (const std::exception& e) {
    written = makeFailure(e.what());
  }
  std::error_code ec;
  if (!written) {
    fs::remove(temp, ec);
    return makeFailure(path.string() + ": cannot write: " + written.error().message);
  }
  fs::rename(temp, path, ec);
  if (ec) {
    const std::string why = ec.message();
    fs::remove(temp, ec);
    return makeFailure(path.string() + ": cannot write: rename from temporary file failed: " + why);
  }
  return {};
}

namespace {

// Expands `channels` interleaved values per pixel to RGBA: grey -> R=G=B, missing alpha -> 1.
template <class T>
void expandToRgba(const std::vector<T>& src, int channels, int alphaChannel, T one, std::vector<T>& dst) {
  const size_t pixels = dst.size() / 4;
  for (size_t p = 0; p < pixels; ++p) {
    const T* s = &src[p * size_t(channels)];
    T* d = &dst[p * 4];
    const bool grey = channels <= 2;
    d[0] = s[0];
    d[1] = grey ? s[0] : s[1];
    d[2] = grey ? s[0] : s[2];
    d[3] = alphaChannel >= 0 ? s[alphaChannel] : one;
  }
}

Result<Image> readWithOiio(const fs::path& path) {
  // A broken PNG would make libpng print a line of its own (core/png_check.h); it is refused here first.
  auto png = checkPngFile(path);
  if (!png) return readError(path, png.error().message);
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1); // keep the file's values; no premultiplication on read
  auto in = OIIO::ImageInput::open(path.string(), &config);
  if (!in) return readError(path, oiioOneLine(OIIO::geterror()));
  const OIIO::ImageSpec spec = in->spec();
  const int channels = spec.nchannels;
  if (spec.deep) return readError(path, "deep images are not supported");
  if (spec.width <= 0 || spec.height <= 0 || channels <= 0 || spec.depth > 1)
    return readError(path, "not a 2D image with pixels");
  if (double(spec.width) * double(spec.height) * std::max(channels, 4) > double(1u << 30))
    return readError(path, std::to_string(spec.width) + "x" + std::to_string(spec.height) + " is too large");

  // Alpha: where OpenImageIO says it is; else channel 1 of grey+alpha or channel 3 of RGBA.
  int alpha = spec.alpha_channel;
  if (alpha < 0 && (channels == 2 || channels >= 4)) alpha = channels == 2 ? 1 : 3;
  const size_t values = size_t(spec.width) * size_t(spec.height) * size_t(channels);
  const std::string colorSpace = spec.get_string_attribute("oiio:ColorSpace");
  const bool linearFile = colorSpace == "Linear" || colorSpace == "linear";

  // A reader may fill the missing rest of a truncated file and only record an error (libjpeg's "premature
  // end"), so the error state is checked after reading as well as the return value.
  if (spec.format == TypeDesc::UINT8) {
    std::vector<uint8_t> raw(values);
    if (!in->read_image(0, 0, 0, channels, TypeDesc::UINT8, raw.data()) || in->has_error())
      return readError(path, oiioOneLine(in->geterror()));
    Image im = Image::makeU8(spec.width, spec.height, /*srgbEncoded=*/!linearFile);
    expandToRgba<uint8_t>(raw, channels, alpha, 255, im.u8);
    return im;
  }
  std::vector<float> raw(values);
  if (!in->read_image(0, 0, 0, channels, TypeDesc::FLOAT, raw.data()) || in->has_error())
    return readError(path, oiioOneLine(in->geterror()));
  Image im = Image::makeF32(spec.width, spec.height);
  expandToRgba<float>(raw, channels, alpha, 1.0f, im.f32);
  // F32 images hold linear values: deeper integer files (16-bit PNG/TIFF) that OpenImageIO reports as
  // sRGB are decoded; integer files with no colour space are taken as they are.
  const bool srgbIntegerFile = !spec.format.is_floating_point() && colorSpace == "sRGB";
  if (srgbIntegerFile)
    for (size_t i = 0; i < im.f32.size(); ++i)
      if (i % 4 != 3) im.f32[i] = srgbToLinear(im.f32[i]);
  return im;
}

} // namespace

Result<Image> readImage(const fs::path& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) return readError(path, "no such file");
  if (fs::is_directory(path, ec)) return readError(path, "it is a directory");
  try {
    return readWithOiio(path);
  } catch (const std::exception& e) {
    return readError(path, e.what());
  }
}

} // namespace rtr
