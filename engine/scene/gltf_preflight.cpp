// Checks on the raw glTF JSON before tinygltf parses it (see gltf_preflight.h).
#include "scene/gltf_preflight.h"

#include "scene/gltf_limits.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <system_error>

namespace rtr::scene::gltf {
namespace {

using json = nlohmann::json;

Error contentError(const std::string& file, const std::string& where, const std::string& message) {
  return makeError(file + ": " + where + ": " + message);
}

// nlohmann reports "parse error at line L, column C: what"; rtr prints "file:L:C: what".
Error syntaxError(const std::string& file, bool binary, const json::parse_error& e, std::string_view text) {
  const std::string what = e.what();
  size_t line = 0, column = 0;
  std::string message = what;
  const size_t at = what.find("parse error at line ");
  if (at != std::string::npos &&
      std::sscanf(what.c_str() + at, "parse error at line %zu, column %zu", &line, &column) == 2) {
    const size_t colon = what.find(": ", at);
    if (colon != std::string::npos) message = what.substr(colon + 2);
  } else { // no position in the text: count it from the byte offset
    line = 1;
    for (size_t k = 0; k + 1 < e.byte && k < text.size(); ++k, ++column)
      if (text[k] == '\n') ++line, column = 0;
    ++column;
    const size_t bracket = what.find("] ");
    if (bracket != std::string::npos) message = what.substr(bracket + 2);
  }
  const std::string place = std::to_string(line) + (binary ? ", column " : ":") + std::to_string(column);
  return makeError(file + (binary ? ": JSON chunk line " + place + ": " : ":" + place + ": ") +
                   oneLine(message));
}

// The deepest nesting of [ and { outside strings. A scan of its own: nlohmann's callback parser, which
// could stop at a depth, takes time quadratic in the length of an array of objects.
int nestingDepth(std::string_view text) {
  int depth = 0, deepest = 0;
  bool inString = false;
  for (size_t k = 0; k < text.size(); ++k) {
    const char ch = text[k];
    if (inString) {
      if (ch == '\\')
        ++k;
      else if (ch == '"')
        inString = false;
    } else if (ch == '"') {
      inString = true;
    } else if (ch == '[' || ch == '{') {
      deepest = std::max(deepest, ++depth);
    } else if (ch == ']' || ch == '}') {
      --depth;
    }
  }
  return deepest;
}

bool isBase64Char(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '+' || c == '/';
}

// The byte count `data` decodes to, or an error naming the first bad character.
Result<size_t> base64Length(const std::string& file, const std::string& where, std::string_view data) {
  size_t end = data.size();
  while (end > 0 && data.size() - end < 2 && data[end - 1] == '=') --end; // up to two '=' of padding
  for (size_t k = 0; k < end; ++k) {
    if (isBase64Char(data[k])) continue;
    char hex[8];
    std::snprintf(hex, sizeof hex, "0x%02x", unsigned(static_cast<unsigned char>(data[k])));
    return contentError(file, where,
                        std::string("invalid base64: character ") + hex + " at offset " + std::to_string(k) +
                            " of the data");
  }
  if (end % 4 == 1 || (end < data.size() && data.size() % 4 != 0))
    return contentError(file, where,
                        "invalid base64: truncated data (" + std::to_string(data.size()) + " characters)");
  return end / 4 * 3 + (end % 4 ? end % 4 - 1 : 0);
}

Result<void> checkDataUri(const std::string& file, const std::string& where, const std::string& uri,
                          uint64_t byteLength) {
  const size_t comma = uri.find(',');
  if (comma == std::string::npos) return contentError(file, where, "malformed data URI (no ',')");
  const std::string header = uri.substr(5, comma - 5);
  if (header != "application/octet-stream;base64" && header != "application/gltf-buffer;base64")
    return contentError(file, where,
                        "unsupported data URI 'data:" + oneLine(header, 60) +
                            "' (expected data:application/octet-stream;base64 or "
                            "data:application/gltf-buffer;base64)");
  auto length = base64Length(file, where, std::string_view(uri).substr(comma + 1));
  RTR_TRY(length);
  if (*length != byteLength)
    return contentError(file, where,
                        "data URI holds " + std::to_string(*length) + " bytes but byteLength is " +
                            std::to_string(byteLength));
  return {};
}

Result<void> checkExternal(const std::string& file, const std::string& where, const std::string& uri,
                           uint64_t byteLength, const std::string& baseDir) {
  const std::string path = joinUriPath(baseDir, decodeUri(uri));
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status))
    return contentError(file, where,
                        "buffer file '" + oneLine(uri, 100) + "' not found (looked for " + path + ")");
  if (!std::filesystem::is_regular_file(status))
    return contentError(file, where, "buffer file '" + path + "' is not a regular file");
  const uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) return contentError(file, where, "cannot read the size of buffer file '" + path + "'");
  if (size != byteLength)
    return contentError(file, where,
                        "buffer file '" + path + "' has " + std::to_string(size) +
                            " bytes but byteLength is " + std::to_string(byteLength));
  return {};
}

Result<void> checkBuffer(const std::string& file, const Container& c, const json& b, size_t index,
                         const std::string& baseDir) {
  const std::string where = "$.buffers[" + std::to_string(index) + "]";
  if (!b.is_object()) return contentError(file, where, "must be an object");
  const auto length = b.find("byteLength");
  if (length == b.end() || !length->is_number_unsigned() || length->get<uint64_t>() == 0)
    return contentError(file, where + ".byteLength", "must be a positive integer");
  const uint64_t byteLength = length->get<uint64_t>();
  const auto uri = b.find("uri");
  if (uri == b.end()) {
    if (!c.binary || index != 0)
      return contentError(file, where, "uri is missing (only the first buffer of a .glb may omit it)");
    if (!c.bin) return contentError(file, where, "the .glb has no BIN chunk");
    if (byteLength > c.binSize)
      return contentError(file, where + ".byteLength",
                          std::to_string(byteLength) + " exceeds the BIN chunk's " +
                              std::to_string(c.binSize) + " bytes");
    return {};
  }
  if (!uri->is_string()) return contentError(file, where + ".uri", "must be a string");
  const std::string& text = uri->get_ref<const std::string&>();
  if (text.rfind("data:", 0) == 0) return checkDataUri(file, where + ".uri", text, byteLength);
  return checkExternal(file, where + ".uri", text, byteLength, baseDir);
}

uint64_t unsignedOr(const json& o, const char* key, uint64_t fallback) {
  const auto it = o.find(key);
  return it != o.end() && it->is_number_unsigned() ? it->get<uint64_t>() : fallback;
}

// tinygltf 2.7 passes an image's buffer view bytes to the image callback without checking that the view
// lies inside its buffer; check it here (the accessor code checks the views it reads itself).
Result<void> checkImageViews(const std::string& file, const json& root) {
  const auto images = root.find("images"), views = root.find("bufferViews"), buffers = root.find("buffers");
  if (images == root.end() || !images->is_array()) return {};
  for (size_t i = 0; i < images->size(); ++i) {
    const json& image = (*images)[i];
    if (!image.is_object() || !image.contains("bufferView")) continue;
    const uint64_t v = unsignedOr(image, "bufferView", UINT64_MAX);
    const std::string where = "$.images[" + std::to_string(i) + "].bufferView";
    if (views == root.end() || !views->is_array() || v >= views->size())
      return contentError(file, where, "buffer view does not exist");
    const json& view = (*views)[size_t(v)];
    const uint64_t b = view.is_object() ? unsignedOr(view, "buffer", UINT64_MAX) : UINT64_MAX;
    if (buffers == root.end() || !buffers->is_array() || b >= buffers->size())
      return contentError(file, "$.bufferViews[" + std::to_string(v) + "].buffer", "buffer does not exist");
    const uint64_t offset = unsignedOr(view, "byteOffset", 0),
                   length = unsignedOr(view, "byteLength", UINT64_MAX);
    const uint64_t size = unsignedOr((*buffers)[size_t(b)], "byteLength", 0);
    if (offset > size || length > size - offset) // named from the image, which is what the reader looks for
      return contentError(
          file, where,
          "bufferView " + std::to_string(v) + " out of range ($.bufferViews[" + std::to_string(v) +
              "]: byteOffset " + std::to_string(offset) + " + byteLength " +
              (length == UINT64_MAX ? std::string("(missing)") : std::to_string(length)) +
              " exceeds the byteLength " + std::to_string(size) + " of buffer " + std::to_string(b) + ")");
  }
  return {};
}

// Image data: URIs, checked like buffer URIs so that a bad one is named by its JSON path (tinygltf says
// only "Failed to decode 'uri' for image[i]", and takes a data URI of a media type it does not know for a
// file name). glTF 2.0 images are PNG or JPEG (§3.8.2 "Images"), so the media type is image/png or
// image/jpeg; application/octet-stream is also accepted (some exporters write it; the bytes' signature
// then decides, in gltf_texture.cpp). The data must be strict base64 and not empty.
Result<void> checkImageUris(const std::string& file, const json& root) {
  const auto images = root.find("images");
  if (images == root.end() || !images->is_array()) return {};
  for (size_t i = 0; i < images->size(); ++i) {
    const json& image = (*images)[i];
    if (!image.is_object()) continue;
    const auto uri = image.find("uri");
    if (uri == image.end() || !uri->is_string()) continue;
    const std::string& text = uri->get_ref<const std::string&>();
    if (text.rfind("data:", 0) != 0) continue;
    const std::string where = "$.images[" + std::to_string(i) + "].uri";
    const size_t comma = text.find(',');
    if (comma == std::string::npos) return contentError(file, where, "malformed data URI (no ',')");
    const std::string header = text.substr(5, comma - 5);
    const size_t semicolon = header.find(';');
    const std::string type = header.substr(0, semicolon);
    if (type != "image/png" && type != "image/jpeg" && type != "application/octet-stream")
      return contentError(file, where,
                          "unsupported image type '" + oneLine(type, 60) +
                              "' (glTF images are image/png or image/jpeg)");
    if (semicolon == std::string::npos || header.substr(semicolon) != ";base64")
      return contentError(file, where,
                          "unsupported data URI 'data:" + oneLine(header, 60) + "' (expected data:" + type +
                              ";base64)");
    auto length = base64Length(file, where, std::string_view(text).substr(comma + 1));
    RTR_TRY(length);
    if (*length == 0) return contentError(file, where, "the data URI holds no bytes");
  }
  return {};
}

// tinygltf 2.7 silently drops an animation channel without `sampler` or without `target.node` /
// `target.path` (and keeps one without `target` with node -1), which would shift the indices of the
// channels after it; a sampler without `input` or `output` fails the whole load without a JSON path. So
// these are checked here, each with its path. (A channel without target.node may, per glTF 2.0, animate
// something an extension defines; rtr supports none, so it is an error rather than silently nothing.)
Result<void> checkAnimations(const std::string& file, const json& root) {
  const auto animations = root.find("animations");
  if (animations == root.end()) return {};
  if (!animations->is_array()) return contentError(file, "$.animations", "must be an array");
  auto index = [](const json& o, const char* key) {
    const auto it = o.find(key);
    return it != o.end() && it->is_number_unsigned();
  };
  for (size_t a = 0; a < animations->size(); ++a) {
    const json& anim = (*animations)[a];
    const std::string where = "$.animations[" + std::to_string(a) + "]";
    if (!anim.is_object()) return contentError(file, where, "must be an object");
    for (const char* list : {"channels", "samplers"}) {
      const auto it = anim.find(list);
      if (it == anim.end() || !it->is_array() || it->empty())
        return contentError(file, where + "." + list, "must be a non-empty array");
    }
    const json& channels = anim["channels"];
    for (size_t c = 0; c < channels.size(); ++c) {
      const json& ch = channels[c];
      const std::string at = where + ".channels[" + std::to_string(c) + "]";
      if (!ch.is_object()) return contentError(file, at, "must be an object");
      if (!index(ch, "sampler")) return contentError(file, at + ".sampler", "must be a sampler index");
      const auto target = ch.find("target");
      if (target == ch.end() || !target->is_object())
        return contentError(file, at + ".target", "must be an object naming a node and a path");
      if (!index(*target, "node"))
        return contentError(file, at + ".target.node",
                            "must be a node index (channels that animate anything but a node are not "
                            "supported)");
      const auto path = target->find("path");
      if (path == target->end() || !path->is_string())
        return contentError(file, at + ".target.path", "must be a string");
    }
    const json& samplers = anim["samplers"];
    for (size_t s = 0; s < samplers.size(); ++s) {
      const std::string at = where + ".samplers[" + std::to_string(s) + "]";
      if (!samplers[s].is_object()) return contentError(file, at, "must be an object");
      for (const char* key : {"input", "output"})
        if (!index(samplers[s], key)) return contentError(file, at + "." + key, "must be an accessor index");
      const auto interpolation = samplers[s].find("interpolation");
      if (interpolation != samplers[s].end() && !interpolation->is_string())
        return contentError(file, at + ".interpolation", "must be a string");
    }
  }
  return {};
}

} // namespace

std::string joinUriPath(const std::string& baseDir, const std::string& name) {
  if (baseDir.empty()) return name;
  return baseDir.back() == '/' ? baseDir + name : baseDir + "/" + name;
}

std::string decodeUri(const std::string& uri) {
  auto hex = [](char ch) -> int {
    if (ch >= '0' && ch <= '9') return ch - '0';
    if (ch >= 'a' && ch <= 'f') return ch - 'a' + 10;
    if (ch >= 'A' && ch <= 'F') return ch - 'A' + 10;
    return 0;
  };
  std::string out;
  for (size_t i = 0; i < uri.size(); ++i) {
    if (uri[i] == '+') {
      out += ' ';
    } else if (uri[i] == '%' && i + 2 < uri.size()) {
      out += char(hex(uri[i + 1]) << 4 | hex(uri[i + 2]));
      i += 2;
    } else {
      out += uri[i];
    }
  }
  return out;
}

std::string oneLine(std::string_view text, size_t maxChars) {
  std::string out;
  for (char ch : text.substr(0, maxChars)) out += static_cast<unsigned char>(ch) < 0x20 ? ' ' : ch;
  while (!out.empty() && out.back() == ' ') out.pop_back();
  if (text.size() > maxChars) out += "...";
  return out;
}

Result<void> preflight(const std::string& file, const Container& c, const std::string& baseDir) {
  if (nestingDepth(c.json) > kMaxJsonDepth)
    return makeError(file + ": JSON nested deeper than " + std::to_string(kMaxJsonDepth) +
                     " levels (limit of this importer)");
  json root;
  try {
    root = json::parse(c.json.begin(), c.json.end());
  } catch (const json::parse_error& e) {
    return syntaxError(file, c.binary, e, c.json);
  } catch (const std::exception& e) {
    return makeError(file + ": invalid JSON: " + oneLine(e.what()));
  }
  if (!root.is_object()) return makeError(file + ": $: the top level must be a JSON object");
  const auto buffers = root.find("buffers");
  if (buffers != root.end()) {
    if (!buffers->is_array()) return contentError(file, "$.buffers", "must be an array");
    for (size_t i = 0; i < buffers->size(); ++i) RTR_TRY(checkBuffer(file, c, (*buffers)[i], i, baseDir));
  }
  RTR_TRY(checkImageViews(file, root));
  RTR_TRY(checkImageUris(file, root));
  return checkAnimations(file, root);
}

} // namespace rtr::scene::gltf
