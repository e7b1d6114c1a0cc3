// glTF textures, images and samplers -> scene textures and texture slots (see gltf_texture.h).
#include "scene/gltf_texture.h"

#include "scene/gltf_preflight.h"

#include <cmath>
#include <filesystem>
#include <system_error>

namespace rtr::scene::gltf {
namespace {

namespace fs = std::filesystem;
using gfx::AddressMode;
using gfx::Filter;
using gfx::MipmapMode;

// Vulkan spec (VkSamplerCreateInfo): maxLod 0.25 with mipmapMode nearest samples level 0 only, the
// equivalent of OpenGL's non-mipmapped minification filters.
constexpr float kNoMipmapsMaxLod = 0.25f;

std::string count(const char* what, size_t n) {
  return "(the file has " + std::to_string(n) + " " + what + ")";
}

Result<AddressMode> wrapMode(const Context& ctx, int value, const std::string& where) {
  switch (value) {
  case 33071:
    return AddressMode::ClampToEdge;
  case 33648:
    return AddressMode::MirroredRepeat;
  case 10497:
    return AddressMode::Repeat;
  default:
    return ctx.error(where, "unknown wrap mode " + std::to_string(value) +
                                " (expected 33071 CLAMP_TO_EDGE, 33648 MIRRORED_REPEAT or 10497 REPEAT)");
  }
}

// A number array of `n` finite values, or an error at `where`.
Result<std::vector<float>> numbers(const Context& ctx, const tinygltf::Value& v, size_t n,
                                   const std::string& where) {
  if (!v.IsArray() || v.ArrayLen() != n)
    return ctx.error(where, "must be an array of " + std::to_string(n) + " numbers");
  std::vector<float> out;
  for (size_t i = 0; i < n; ++i) {
    const tinygltf::Value& e = v.Get(int(i));
    if (!e.IsNumber() || !std::isfinite(e.GetNumberAsDouble()))
      return ctx.error(where, "must be an array of " + std::to_string(n) + " finite numbers");
    out.push_back(float(e.GetNumberAsDouble()));
  }
  return out;
}

// KHR_texture_transform of a textureInfo, if any: the slot's matrix and texCoord override.
Result<void> applyTransform(const Context& ctx, const TextureRef& ref, const std::string& where,
                            TextureSlot& slot, int& texCoord) {
  if (ref.extensions == nullptr) return {};
  const auto it = ref.extensions->find("KHR_texture_transform");
  if (it == ref.extensions->end()) return {};
  const std::string at = where + ".extensions.KHR_texture_transform";
  const tinygltf::Value& e = it->second;
  if (!e.IsObject()) return ctx.error(at, "must be an object");
  glm::vec2 offset(0.0f), scale(1.0f);
  float rotation = 0.0f;
  if (e.Has("offset")) {
    auto v = numbers(ctx, e.Get("offset"), 2, at + ".offset");
    RTR_TRY(v);
    offset = {(*v)[0], (*v)[1]};
  }
  if (e.Has("scale")) {
    auto v = numbers(ctx, e.Get("scale"), 2, at + ".scale");
    RTR_TRY(v);
    scale = {(*v)[0], (*v)[1]};
  }
  if (e.Has("rotation")) {
    const tinygltf::Value& r = e.Get("rotation");
    if (!r.IsNumber() || !std::isfinite(r.GetNumberAsDouble()))
      return ctx.error(at + ".rotation", "must be a finite number (radians)");
    rotation = float(r.GetNumberAsDouble());
  }
  if (e.Has("texCoord")) {
    const tinygltf::Value& t = e.Get("texCoord");
    if (!t.IsInt() || t.GetNumberAsInt() < 0) return ctx.error(at + ".texCoord", "must be an integer >= 0");
    texCoord = t.GetNumberAsInt();
  }
  slot.transform = textureTransform(offset, rotation, scale);
  return {};
}

bool isDataUri(const std::string& uri) {
  return uri.rfind("data:", 0) == 0;
}

} // namespace

glm::mat3 textureTransform(glm::vec2 offset, float rotation, glm::vec2 scale) {
  const float c = std::cos(rotation), s = std::sin(rotation);
  // glm is column-major: each group of three is one column.
  const glm::mat3 t(1.0f, 0.0f, 0.0f, 0.0f, 1.0f, 0.0f, offset.x, offset.y, 1.0f);
  const glm::mat3 r(c, -s, 0.0f, s, c, 0.0f, 0.0f, 0.0f, 1.0f);
  const glm::mat3 sc(scale.x, 0.0f, 0.0f, 0.0f, scale.y, 0.0f, 0.0f, 0.0f, 1.0f);
  return t * r * sc;
}

Result<gfx::SamplerDesc> convertSampler(const Context& ctx, int index, const std::string& where) {
  gfx::SamplerDesc d; // glTF's defaults: linear, linear-mipmap-linear, repeat
  if (index < 0) return d;
  if (size_t(index) >= ctx.model.samplers.size())
    return ctx.error(where, "sampler " + std::to_string(index) + " does not exist " +
                                count("samplers", ctx.model.samplers.size()));
  const tinygltf::Sampler& s = ctx.model.samplers[size_t(index)];
  const std::string self = jsonPath("samplers", size_t(index));
  switch (s.magFilter) {
  case -1: // absent
  case 9729:
    d.magFilter = Filter::Linear;
    break;
  case 9728:
    d.magFilter = Filter::Nearest;
    break;
  default:
    return ctx.error(self + ".magFilter", "unknown filter " + std::to_string(s.magFilter) +
                                              " (expected 9728 NEAREST or 9729 LINEAR)");
  }
  struct Min {
    int value;
    Filter filter;
    MipmapMode mipmap;
    bool mipmaps;
  };
  static const Min kMin[] = {
      {9728, Filter::Nearest, MipmapMode::Nearest, false}, {9729, Filter::Linear, MipmapMode::Nearest, false},
      {9984, Filter::Nearest, MipmapMode::Nearest, true},  {9985, Filter::Linear, MipmapMode::Nearest, true},
      {9986, Filter::Nearest, MipmapMode::Linear, true},   {9987, Filter::Linear, MipmapMode::Linear, true}};
  if (s.minFilter != -1) {
    const Min* m = nullptr;
    for (const Min& k : kMin)
      if (k.value == s.minFilter) m = &k;
    if (m == nullptr)
      return ctx.error(self + ".minFilter", "unknown filter " + std::to_string(s.minFilter) +
                                                " (expected 9728, 9729 or 9984 to 9987)");
    d.minFilter = m->filter;
    d.mipmapMode = m->mipmap;
    if (!m->mipmaps) d.maxLod = kNoMipmapsMaxLod;
  }
  auto u = wrapMode(ctx, s.wrapS, self + ".wrapS");
  RTR_TRY(u);
  auto v = wrapMode(ctx, s.wrapT, self + ".wrapT");
  RTR_TRY(v);
  d.addressU = *u;
  d.addressV = *v;
  return d;
}

Result<TextureSlot> TextureTable::slot(const TextureRef& ref, ColorSpace colorSpace,
                                       const std::string& where) {
  const auto& m = ctx_.model;
  if (ref.index < 0 || size_t(ref.index) >= m.textures.size())
    return ctx_.error(where + ".index", "texture " + std::to_string(ref.index) + " does not exist " +
                                            count("textures", m.textures.size()));
  const tinygltf::Texture& t = m.textures[size_t(ref.index)];
  const std::string self = jsonPath("textures", size_t(ref.index));
  if (t.source < 0)
    return ctx_.error(self, "has no source image (images supplied only by extensions, e.g. "
                            "KHR_texture_basisu or EXT_texture_webp, are not supported)");
  if (size_t(t.source) >= m.images.size())
    return ctx_.error(self + ".source", "image " + std::to_string(t.source) + " does not exist " +
                                            count("images", m.images.size()));
  TextureSlot slot;
  auto sampler = convertSampler(ctx_, t.sampler, self + ".sampler");
  RTR_TRY(sampler);
  slot.sampler = *sampler;
  int texCoord = ref.texCoord;
  RTR_TRY(applyTransform(ctx_, ref, where, slot, texCoord));
  if (texCoord < 0 || texCoord > 1) {
    ctx_.warn(where + ": TEXCOORD_" + std::to_string(texCoord) +
              " is not supported (rtr reads TEXCOORD_0 and TEXCOORD_1), using TEXCOORD_0");
    texCoord = 0;
  }
  slot.texCoord = texCoord;
  auto texture = sceneTexture(t.source, colorSpace);
  RTR_TRY(texture);
  slot.texture = *texture;
  return slot;
}

Result<int> TextureTable::sceneTexture(int image, ColorSpace colorSpace) {
  const auto key = std::make_pair(image, colorSpace);
  if (const auto it = made_.find(key); it != made_.end()) return it->second;
  Texture texture;
  const tinygltf::Image& g = ctx_.model.images[size_t(image)];
  texture.name = !g.name.empty()                       ? g.name
                 : !g.uri.empty() && !isDataUri(g.uri) ? fs::path(decodeUri(g.uri)).filename().string()
                                                       : "image" + std::to_string(image);
  const ColorSpace other = colorSpace == ColorSpace::Srgb ? ColorSpace::Linear : ColorSpace::Srgb;
  if (made_.count({image, other})) texture.name += colorSpace == ColorSpace::Srgb ? " (sRGB)" : " (linear)";
  auto decoded = decode(image, colorSpace);
  RTR_TRY(decoded);
  texture.image = std::move(*decoded);
  texture.mips = MipSource::Image;
  if (auto mips = generateMipsCpu(texture.image, MipFilter::Box); !mips.ok())
    return ctx_.error(jsonPath("images", size_t(image)), mips.error().message);
  made_[key] = int(textures_.size());
  textures_.push_back(std::move(texture));
  return made_[key];
}

Result<TextureImage> TextureTable::decode(int index, ColorSpace colorSpace) {
  const tinygltf::Image& g = ctx_.model.images[size_t(index)];
  const std::string where = jsonPath("images", size_t(index));
  const unsigned char* bytes = nullptr;
  size_t size = 0;
  std::string name;
  // glTF 2.0 §3.8.2: images are PNG or JPEG. tinygltf takes a data: URI's media type as the mimeType.
  if (!g.mimeType.empty() && g.mimeType != "image/png" && g.mimeType != "image/jpeg")
    return ctx_.error(where + (g.bufferView >= 0 ? ".mimeType" : ".uri"),
                      "unsupported image type '" + g.mimeType +
                          "' (glTF images are image/png or image/jpeg)");
  if (g.bufferView >= 0) {
    const auto& m = ctx_.model;
    if (size_t(g.bufferView) >= m.bufferViews.size())
      return ctx_.error(where + ".bufferView", "bufferView " + std::to_string(g.bufferView) +
                                                   " does not exist " +
                                                   count("bufferViews", m.bufferViews.size()));
    const tinygltf::BufferView& v = m.bufferViews[size_t(g.bufferView)];
    const std::string view = jsonPath("bufferViews", size_t(g.bufferView));
    if (v.buffer < 0 || size_t(v.buffer) >= m.buffers.size())
      return ctx_.error(view + ".buffer", "buffer " + std::to_string(v.buffer) + " does not exist " +
                                              count("buffers", m.buffers.size()));
    const size_t bufferSize = m.buffers[size_t(v.buffer)].data.size();
    if (v.byteLength == 0 || v.byteOffset > bufferSize || v.byteLength > bufferSize - v.byteOffset)
      return ctx_.error(view, "byteOffset " + std::to_string(v.byteOffset) + " + byteLength " +
                                  std::to_string(v.byteLength) + " does not fit in buffer " +
                                  std::to_string(v.buffer) + " (" + std::to_string(bufferSize) + " bytes)");
    bytes = m.buffers[size_t(v.buffer)].data.data() + v.byteOffset;
    size = v.byteLength;
    name = "bufferView " + std::to_string(g.bufferView);
  } else if (g.as_is && !g.image.empty()) {
    bytes = g.image.data();
    size = g.image.size();
    name = g.uri.empty() ? "the data: URI" : "'" + g.uri + "'"; // tinygltf keeps no uri for data: URIs
  } else if (!g.uri.empty() && !isDataUri(g.uri)) {
    const std::string path = joinUriPath(fs::path(ctx_.file).parent_path().string(), decodeUri(g.uri));
    std::error_code ec;
    if (!fs::exists(path, ec))
      return ctx_.error(where + ".uri", "image file '" + g.uri + "' not found (looked for " + path + ")");
    return ctx_.error(where + ".uri", "image file '" + g.uri +
                                          "' cannot be read (not a regular file, or larger than " +
                                          std::to_string(kMaxFileBytes) + " bytes)");
  } else {
    return ctx_.error(where, "has no image data");
  }
  auto decoded = loadTextureFromMemory(bytes, size, name, colorSpace, kMaxTextureDimension);
  if (!decoded.ok()) {
    const std::string prefix = name + ": cannot load texture: ";
    std::string why = decoded.error().message;
    if (why.rfind(prefix, 0) == 0) why = why.substr(prefix.size());
    return ctx_.error(where, "cannot decode " + name + ": " + why);
  }
  const size_t texels = size_t(decoded->width) * size_t(decoded->height);
  if (texels > kMaxTextureTexels - texels_)
    return ctx_.error(where, "the textures need more than " + std::to_string(kMaxTextureTexels) +
                                 " texels in total (limit of this importer)");
  texels_ += texels;
  return decoded;
}

} // namespace rtr::scene::gltf
