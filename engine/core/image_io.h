#pragma once
// Image files through OpenImageIO. Writes go to a temporary file beside the target, then rename(), so a
// failure never leaves a partial file. .png is written 8-bit (float images are sRGB-encoded and
// quantised on the way), .exr as 32-bit float (8-bit images are decoded to linear first when sRGB).
#include "core/image.h"
#include "core/result.h"

#include <filesystem>

namespace rtr {

// A path checkWritableImagePath refuses is bad input (ErrorTier::BadInput); a write that fails after that
// (disk full or a file-size limit mid-way, no memory for the converted copy, the rename) is
// ErrorTier::Failed. Either way no file is left at `path` or beside it.
Result<void> writeImage(const std::filesystem::path& path, const Image& image);

// Reads any format OpenImageIO knows into RGBA (missing channels: G=B=R for grey, A=1).
// 8-bit files become U8 images; everything else becomes F32.
Result<Image> readImage(const std::filesystem::path& path);

// Checks up front that an output path can be written (extension known, folder exists and is writable),
// so that a command fails before rendering, not after.
Result<void> checkWritableImagePath(const std::filesystem::path& path);

} // namespace rtr
