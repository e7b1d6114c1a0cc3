// Cube maps and 2D arrays from single-layer TextureImages (see cube_map.h for the face table and the
// equirectangular convention).
#include "core/cube_map.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <iterator>
#include <string>

namespace rtr {
namespace {

constexpr int kMaxFaceSize = 16384;

const char* formatName(TexelFormat f) {
  switch (f) {
  case TexelFormat::RGBA8_SRGB:
    return "RGBA8_SRGB";
  case TexelFormat::RGBA8_UNORM:
    return "RGBA8_UNORM";
  case TexelFormat::RGBA16_SFLOAT:
    return "RGBA16_SFLOAT";
  case TexelFormat::RGBA32_SFLOAT:
    break;
  }
  return "RGBA32_SFLOAT";
}

std::string describe(const TextureImage& t) {
  return std::to_string(t.width) + "x" + std::to_string(t.height) + " " + formatName(t.format) + " with " +
         std::to_string(t.levels.size()) + (t.levels.size() == 1 ? " level" : " levels");
}

// Why `t` cannot be one layer of a stack ("" when it can): 2D, one layer, every level the Vulkan size.
std::string layerProblem(const TextureImage& t) {
  if (t.layers != 1 || t.cube) return "has " + std::to_string(t.layers) + " layers (expected a 2D image)";
  if (t.levels.empty() || t.width <= 0 || t.height <= 0) return "has no level 0";
  for (size_t i = 0; i < t.levels.size(); ++i) {
    const MipLevel& l = t.levels[i];
    if (l.width != mipSize(t.width, int(i)) || l.height != mipSize(t.height, int(i)) ||
        l.bytes.size() != size_t(l.width) * size_t(l.height) * size_t(texelBytes(t.format)))
      return "level " + std::to_string(i) + " does not match its size";
  }
  return "";
}

// Names layer i in errors: `where(i)` starts the line ("makeCubeMap: face -Y", "a.png: cube map face -Y"),
// `name(i)` refers to it inside the line ("face -Y").
struct Labels {
  std::function<std::string(int)> where, name;
};

// Concatenates the layers level by level after checking them.
Result<TextureImage> stack(std::vector<TextureImage>& layers, const Labels& label) {
  if (layers.empty()) return makeError(label.where(-1) + ": no layers");
  for (size_t i = 0; i < layers.size(); ++i) {
    if (const std::string p = layerProblem(layers[i]); !p.empty())
      return makeError(label.where(int(i)) + ": " + p);
    const TextureImage& a = layers[0];
    const TextureImage& b = layers[i];
    if (b.width != a.width || b.height != a.height || b.format != a.format ||
        b.levels.size() != a.levels.size())
      return makeError(label.where(int(i)) + ": " + describe(b) + ", but " + label.name(0) + " is " +
                       describe(a));
  }
  TextureImage out;
  out.width = layers[0].width;
  out.height = layers[0].height;
  out.format = layers[0].format;
  out.layers = int(layers.size());
  out.levels.resize(layers[0].levels.size());
  for (size_t l = 0; l < out.levels.size(); ++l) {
    MipLevel& level = out.levels[l];
    level.width = layers[0].levels[l].width;
    level.height = layers[0].levels[l].height;
    for (TextureImage& layer : layers) {
      const std::vector<uint8_t>& src = layer.levels[l].bytes;
      level.bytes.insert(level.bytes.end(), src.begin(), src.end());
    }
  }
  return out;
}

Result<TextureImage> cubeFrom(std::array<TextureImage, kCubeFaces>& faces, const Labels& label) {
  for (int f = 0; f < kCubeFaces; ++f)
    if (faces[size_t(f)].width != faces[size_t(f)].height)
      return makeError(label.where(f) + ": " + std::to_string(faces[size_t(f)].width) + "x" +
                       std::to_string(faces[size_t(f)].height) + " is not square (cube faces are square)");
  std::vector<TextureImage> layers(std::make_move_iterator(faces.begin()),
                                   std::make_move_iterator(faces.end()));
  auto cube = stack(layers, label);
  RTR_TRY(cube);
  cube->cube = true;
  return cube;
}

// Bilinear sample of a linear float RGBA image at (u, v) in [0,1]^2: texel centres at (i + 0.5) / size,
// wrapping in u (longitude), clamping in v (latitude).
void sampleBilinear(const std::vector<float>& img, int w, int h, float u, float v, float* out) {
  const float x = u * float(w) - 0.5f, y = std::clamp(v * float(h) - 0.5f, 0.0f, float(h - 1));
  const int x0 = int(std::floor(x)), y0 = int(std::floor(y));
  const float fx = x - float(x0), fy = y - float(y0);
  const int y1 = std::min(y0 + 1, h - 1);
  auto wrap = [w](int i) { return ((i % w) + w) % w; };
  const int xa = wrap(x0), xb = wrap(x0 + 1);
  for (int c = 0; c < 4; ++c) {
    auto at = [&](int xi, int yi) { return img[(size_t(yi) * size_t(w) + size_t(xi)) * 4 + size_t(c)]; };
    const float top = at(xa, y0) + (at(xb, y0) - at(xa, y0)) * fx;
    const float bottom = at(xa, y1) + (at(xb, y1) - at(xa, y1)) * fx;
    out[c] = top + (bottom - top) * fy;
  }
}

} // namespace

const char* cubeFaceName(int face) {
  static const char* names[kCubeFaces] = {"+X", "-X", "+Y", "-Y", "+Z", "-Z"};
  return face >= 0 && face < kCubeFaces ? names[face] : "?";
}

Result<TextureImage> makeCubeMap(std::array<TextureImage, kCubeFaces> faces) {
  return cubeFrom(faces, {[](int f) { return std::string("makeCubeMap: face ") + cubeFaceName(f); },
                          [](int f) { return std::string("face ") + cubeFaceName(f); }});
}

Result<TextureImage> loadCubeMap(const std::array<std::filesystem::path, kCubeFaces>& paths,
                                 ColorSpace colorSpace, int maxDimension) {
  std::array<TextureImage, kCubeFaces> faces;
  for (int f = 0; f < kCubeFaces; ++f) {
    auto face = loadTexture(paths[size_t(f)], colorSpace, maxDimension);
    RTR_TRY(face);
    faces[size_t(f)] = std::move(*face);
  }
  return cubeFrom(faces,
                  {[&](int f) { return paths[size_t(f)].string() + ": cube map face " + cubeFaceName(f); },
                   [&](int f) {
                     return std::string("face ") + cubeFaceName(f) + " (" + paths[size_t(f)].string() + ")";
                   }});
}

Result<TextureImage> make2DArray(std::vector<TextureImage> layers) {
  return stack(
      layers,
      {[](int i) { return i < 0 ? std::string("make2DArray") : "make2DArray: layer " + std::to_string(i); },
       [](int i) { return "layer " + std::to_string(i); }});
}

glm::vec3 cubeFaceDirection(int face, float s, float t) {
  const float sc = 2.0f * s - 1.0f, tc = 2.0f * t - 1.0f;
  switch (face) {
  case 0:
    return {1.0f, -tc, -sc};
  case 1:
    return {-1.0f, -tc, sc};
  case 2:
    return {sc, 1.0f, tc};
  case 3:
    return {sc, -1.0f, -tc};
  case 4:
    return {sc, -tc, 1.0f};
  default:
    return {-sc, -tc, -1.0f};
  }
}

glm::vec2 equirectUv(const glm::vec3& d) {
  constexpr float kPi = 3.14159265358979323846f;
  const float len = std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
  const float u = 0.5f + std::atan2(d.x, -d.z) / (2.0f * kPi);
  const float v = std::acos(std::clamp(d.y / len, -1.0f, 1.0f)) / kPi;
  return {u, v};
}

Result<TextureImage> equirectToCube(const TextureImage& equirect, int faceSize) {
  if (faceSize < 1 || faceSize > kMaxFaceSize)
    return makeError("equirectToCube: face size " + std::to_string(faceSize) + " is outside 1.." +
                     std::to_string(kMaxFaceSize));
  if (const std::string p = layerProblem(equirect); !p.empty())
    return makeError("equirectToCube: the image " + p);
  const std::vector<float> src = decodeLinear(equirect, 0, 0);
  if (src.empty()) return makeError("equirectToCube: the image's level 0 cannot be read");
  TextureImage cube;
  cube.width = cube.height = faceSize;
  cube.format = equirect.format;
  cube.layers = kCubeFaces;
  cube.cube = true;
  MipLevel level{faceSize, faceSize, {}};
  std::vector<float> face(size_t(faceSize) * size_t(faceSize) * 4);
  for (int f = 0; f < kCubeFaces; ++f) {
    for (int j = 0; j < faceSize; ++j)
      for (int i = 0; i < faceSize; ++i) {
        const glm::vec3 d =
            cubeFaceDirection(f, (float(i) + 0.5f) / float(faceSize), (float(j) + 0.5f) / float(faceSize));
        const glm::vec2 uv = equirectUv(d);
        sampleBilinear(src, equirect.width, equirect.height, uv.x, uv.y,
                       &face[(size_t(j) * size_t(faceSize) + size_t(i)) * 4]);
      }
    const std::vector<uint8_t> bytes = encodeLinear(face, faceSize, faceSize, cube.format);
    level.bytes.insert(level.bytes.end(), bytes.begin(), bytes.end());
  }
  cube.levels.push_back(std::move(level));
  return cube;
}

} // namespace rtr
