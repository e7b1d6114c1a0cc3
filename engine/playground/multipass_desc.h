#pragma once
// Multipass programs as Shadertoy builds them: a Common file, Buffers A-D and the Image pass, each pass
// with four channel inputs. This file describes such a program (what the user wrote) and reads it from
// a JSON file or a directory; multipass.h runs it. Format (docs/playground.md):
//
//   { "common": "common.glsl",                                  optional
//     "buffers": { "A": { "file": "a.glsl", "channels": [...] }, ... "D" },   optional, any of A-D
//     "image":   { "file": "image.glsl", "channels": [...] } }                 required
//
// A channel entry is null (unbound: reads opaque black) or one of
//   {"buffer": "A"}                               a buffer's RGBA32F content (filter linear, wrap clamp)
//   {"image": "tex.png", "filter": "nearest|linear|mipmap", "wrap": "clamp|repeat", "vflip": true}
//                                                 defaults mipmap, repeat, vflip true (Shadertoy's)
//   {"cube": "dir" | ["+X", "-X", "+Y", "-Y", "+Z", "-Z" files]}
//                                                 a dir holds px nx py ny pz nz .png; default mipmap
//   {"keyboard": true}                            the 256x3 keyboard texture (keyboard_texture.h)
// "filter" and "wrap" are accepted on every kind. Paths are relative to the JSON file's directory.
// A directory holds image.glsl and optionally common.glsl, buffer_a.glsl .. buffer_d.glsl; its channels
// come from channels.json beside them ({"A": [...], "image": [...]}) or, without it, iChannel0..3 of
// every pass read Buffers A..D where present (so a buffer reads itself: feedback).
// Errors are one line: "file:line:column: message" for JSON syntax, "file: $.buffers.A.channels[1]: ..."
// for content (unknown keys name the nearest valid one), "dir: ..." for a directory.
// Limits: no sound, video or webcam channels; no per-channel vflip for cubes (Shadertoy shows cube faces
// unflipped); buffers have no mip chain ("mipmap" on a buffer samples it linearly).
#include "core/result.h"
#include "core/texture_image.h"

#include <array>
#include <filesystem>
#include <memory>
#include <string>

namespace rtr::playground {

inline constexpr int kBufferCount = 4;              // Buffers A..D
inline constexpr int kPassCount = kBufferCount + 1; // + Image
inline constexpr int kImagePass = kBufferCount;     // index of the Image pass; buffers are 0..3
const char* passName(int pass);                     // "Buffer A".."Buffer D", "Image"

enum class ChannelType : uint8_t { None, Buffer, Image, Cube, Keyboard };
enum class ChannelFilter : uint8_t { Nearest, Linear, Mipmap };
enum class ChannelWrap : uint8_t { Clamp, Repeat };

struct ChannelSpec {
  ChannelType type = ChannelType::None;
  int buffer = 0;                                 // Buffer: 0..3 = A..D
  std::filesystem::path image;                    // Image: the file
  std::array<std::filesystem::path, 6> cubeFaces; // Cube: +X -X +Y -Y +Z -Z
  ChannelFilter filter = ChannelFilter::Linear;
  ChannelWrap wrap = ChannelWrap::Clamp;
  bool vflip = true;                           // Image only
  std::shared_ptr<const TextureImage> texture; // Image/Cube: filled by loadChannelTextures
};

struct PassDesc {
  bool present = false;
  std::filesystem::path file;
  std::array<ChannelSpec, 4> channels;
};

struct MultipassDesc {
  std::filesystem::path origin;            // the JSON file or directory (messages)
  std::filesystem::path common;            // empty: no Common file
  std::array<PassDesc, kPassCount> passes; // A, B, C, D, Image (always present)
};

// The JSON format above.
Result<MultipassDesc> loadMultipassJson(const std::filesystem::path& path);
// The directory format above.
Result<MultipassDesc> loadMultipassDirectory(const std::filesystem::path& dir);
// Shadertoy mode: one Image pass from `file`, channel N from `channelFiles[N]` when not empty (an image
// file with the image defaults, or a directory of six cube faces).
MultipassDesc singlePassDesc(const std::filesystem::path& file, const std::string (&channelFiles)[4]);

} // namespace rtr::playground
