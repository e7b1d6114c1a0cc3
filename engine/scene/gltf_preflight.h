#pragma once
// Internal to the glTF importer: checks made on the raw JSON before tinygltf sees it, so the common ways a
// file is broken get one precise line instead of tinygltf's messages (which can quote a whole data URI):
//  - JSON syntax errors, as "file:line:column: message" (for a .glb: "file: JSON chunk line L, column C");
//  - nesting deeper than kMaxJsonDepth (tinygltf recurses into `extras`; a deep file would overflow the
//    stack);
//  - every buffer: byteLength a positive integer; a data: URI must be application/octet-stream or
//    application/gltf-buffer, strict base64 (no whitespace), decoding to exactly byteLength bytes;
//    an external file must exist, be a regular file and be exactly byteLength bytes long (tinygltf's
//    rule); a buffer without uri is only allowed as the first buffer of a .glb, whose BIN chunk must hold
//    byteLength bytes;
//  - images: a bufferView must lie inside its buffer (named from $.images[i].bufferView); a data: URI must be
//    image/png, image/jpeg (or application/octet-stream) with strict, non-empty base64;
//  - animations: non-empty channels and samplers; every channel has a sampler index and a target with a
//    node index and a path string; every sampler has input and output accessor indices (tinygltf would
//    drop such channels silently, shifting the indices of later ones).
#include "core/result.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace rtr::scene::gltf {

struct Container {
  std::string_view json;
  bool binary = false;          // .glb
  const uint8_t* bin = nullptr; // the GLB BIN chunk's payload, if any
  size_t binSize = 0;
};

// `file` is the path as printed; `baseDir` is where relative URIs are resolved ("" = current directory).
Result<void> preflight(const std::string& file, const Container& container, const std::string& baseDir);

// "dir/name" as tinygltf joins them (also when name is absolute).
std::string joinUriPath(const std::string& baseDir, const std::string& name);
// %XX and '+' decoding as tinygltf applies to URIs.
std::string decodeUri(const std::string& uri);
// `text` on one line (control characters become spaces), cut to `maxChars` with "..." when longer.
std::string oneLine(std::string_view text, size_t maxChars = 200);

} // namespace rtr::scene::gltf
