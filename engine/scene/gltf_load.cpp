// File -> tinygltf::Model with bounded reads and one-line errors (see gltf_load.h).
#include "scene/gltf_load.h"

#include "scene/gltf_limits.h"
#include "scene/gltf_preflight.h"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <system_error>

namespace rtr::scene::gltf {
namespace {

constexpr uint32_t kGlbMagic = 0x46546C67;  // "glTF"
constexpr uint32_t kChunkJson = 0x4E4F534A; // "JSON"
constexpr uint32_t kChunkBin = 0x004E4942;  // "BIN\0"

// Reads a whole regular file of at most kMaxFileBytes; `problem` says why not.
bool readFileBounded(const std::string& path, std::vector<unsigned char>& out, std::string& problem) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) return problem = "no such file", false;
  if (!std::filesystem::is_regular_file(status)) return problem = "not a regular file", false;
  const uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) return problem = "cannot read the file's size", false;
  if (size > kMaxFileBytes)
    return problem =
               "file is larger than this importer's limit of " + std::to_string(kMaxFileBytes) + " bytes",
           false;
  std::ifstream in(path, std::ios::binary);
  out.resize(size_t(size));
  if (!in || !in.read(reinterpret_cast<char*>(out.data()), std::streamsize(size)))
    return problem = "cannot read the file", false;
  return true;
}

uint32_t u32(const unsigned char* p) {
  uint32_t v;
  std::memcpy(&v, p, 4); // GLB is little-endian, as is every host rtr supports
  return v;
}

// Splits a .glb into its JSON and BIN chunks, checking every length against the file (glTF 2.0 §4.4).
Result<Container> splitGlb(const std::string& file, const std::vector<unsigned char>& bytes) {
  auto bad = [&](const std::string& why) { return makeError(file + ": invalid .glb: " + why); };
  if (bytes.size() < 20) return bad("shorter than the 20-byte header and first chunk header");
  const uint32_t version = u32(&bytes[4]), length = u32(&bytes[8]);
  const uint64_t jsonLength = u32(&bytes[12]);
  if (version != 2) return bad("container version " + std::to_string(version) + " (expected 2)");
  if (length > bytes.size())
    return bad("header says " + std::to_string(length) + " bytes but the file has " +
               std::to_string(bytes.size()));
  if (u32(&bytes[16]) != kChunkJson) return bad("the first chunk is not JSON");
  if (jsonLength == 0 || 20 + jsonLength > length)
    return bad("the JSON chunk (" + std::to_string(jsonLength) + " bytes) does not fit in the file");
  Container c;
  c.binary = true;
  c.json = std::string_view(reinterpret_cast<const char*>(&bytes[20]), size_t(jsonLength));
  const uint64_t rest = length - 20 - jsonLength;
  if (rest == 0) return c;
  if (rest < 8) return bad("a truncated chunk header follows the JSON chunk");
  const uint64_t binOffset = 20 + jsonLength;
  const uint64_t binLength = u32(&bytes[size_t(binOffset)]);
  if (u32(&bytes[size_t(binOffset) + 4]) != kChunkBin) return bad("the second chunk is not BIN");
  if (binOffset + 8 + binLength > length)
    return bad("the BIN chunk (" + std::to_string(binLength) + " bytes) does not fit in the file");
  c.bin = &bytes[size_t(binOffset) + 8];
  c.binSize = size_t(binLength);
  return c;
}

// tinygltf's multi-line error text as one line.
std::string tinygltfMessage(const std::string& text) {
  std::string out;
  size_t start = 0;
  while (start < text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    const std::string line = oneLine(std::string_view(text).substr(start, end - start), 300);
    if (!line.empty()) out += (out.empty() ? "" : "; ") + line;
    start = end + 1;
  }
  return out.empty() ? "tinygltf failed without a message" : oneLine(out, 400);
}

// `text` without its lines equal to `line`.
std::string withoutLine(const std::string& text, const std::string& line) {
  std::string out;
  size_t start = 0;
  while (start < text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    if (text.compare(start, end - start, line) != 0) out.append(text, start, end - start).push_back('\n');
    start = end + 1;
  }
  return out;
}

// File-system callbacks for tinygltf: only regular files, size-capped, no path expansion.
bool fileExists(const std::string& path, void*) {
  std::error_code ec;
  return std::filesystem::is_regular_file(path, ec);
}
std::string expandFilePath(const std::string& path, void*) {
  return path;
}
bool readWholeFile(std::vector<unsigned char>* out, std::string* err, const std::string& path, void*) {
  std::string problem;
  if (readFileBounded(path, *out, problem)) return true;
  if (err) *err += path + ": " + problem + "\n";
  return false;
}
bool writeWholeFile(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
  if (err) *err += "the importer does not write files\n";
  return false;
}

// Keeps the encoded bytes of a data: URI or external-file image in image->image (as_is = true) for
// gltf_texture.cpp to decode with OpenImageIO; nothing is decoded here. For a bufferView image tinygltf
// passes bytes of a view it has not bounds-checked, so they are not read: gltf_texture.cpp reads the view
// itself, after checking it lies inside its buffer.
bool keepEncodedImage(tinygltf::Image* image, const int, std::string*, std::string*, int, int,
                      const unsigned char* bytes, int size, void*) {
  image->image.clear();
  image->as_is = false;
  if (image->bufferView >= 0 || bytes == nullptr || size <= 0) return true;
  image->image.assign(bytes, bytes + size);
  image->as_is = true;
  return true;
}

} // namespace

Result<LoadedModel> loadModel(const std::filesystem::path& path) {
  const std::string file = path.string();
  std::vector<unsigned char> bytes;
  std::string problem;
  if (!readFileBounded(file, bytes, problem)) return makeError(file + ": " + problem);
  const bool binary = bytes.size() >= 4 && u32(bytes.data()) == kGlbMagic;
  Container container;
  if (binary) {
    auto split = splitGlb(file, bytes);
    RTR_TRY(split);
    container = *split;
  } else {
    container.json = std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  }
  const std::string baseDir = path.parent_path().string();
  RTR_TRY(preflight(file, container, baseDir));

  tinygltf::TinyGLTF loader;
  loader.SetFsCallbacks({&fileExists, &expandFilePath, &readWholeFile, &writeWholeFile, nullptr});
  loader.SetImageLoader(&keepEncodedImage, nullptr);
  LoadedModel out;
  std::string err, warn;
  bool ok = false;
  try {
    ok = binary ? loader.LoadBinaryFromMemory(&out.model, &err, &warn, bytes.data(), u32(&bytes[8]), baseDir)
                : loader.LoadASCIIFromString(&out.model, &err, &warn, container.json.data(),
                                             unsigned(container.json.size()), baseDir);
  } catch (const std::exception& e) {
    return makeError(file + ": " + oneLine(e.what()));
  }
  if (!ok) return makeError(file + ": " + tinygltfMessage(err));
  // On success tinygltf may still have put notes into `err` (e.g. a malformed optional property). Its
  // note that a skin has no inverseBindMatrices is dropped: glTF makes them optional (identity).
  err = withoutLine(err, "'inverseBindMatrices' property is missing in Skin.");
  for (const std::string* text : {&err, &warn})
    if (!text->empty()) out.warnings.push_back(file + ": " + tinygltfMessage(*text));
  return out;
}

} // namespace rtr::scene::gltf
