// Cube maps and 2D arrays (core/cube_map.h): the equirect -> cube resampling checked through the Vulkan
// spec's "Cube Map Face Selection" table, written out here independently of the code under test, and an
// equirect built here from the stated longitude/latitude convention; layer stacking and its errors.
#include "core/cube_map.h"
#include "support/paths.h"

#include <OpenImageIO/imageio.h>
#include <array>
#include <cmath>
#include <cstring>
#include <gtest/gtest.h>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using rtr::TexelFormat;
using rtr::TextureImage;

namespace {

constexpr double kPi = 3.14159265358979323846;

struct FaceCoord {
  int face;
  double s, t;
};

// Vulkan spec, Cube Map Face Selection (Table "Cube map face selection and transformations").
FaceCoord specFaceSelection(double x, double y, double z) {
  const double ax = std::fabs(x), ay = std::fabs(y), az = std::fabs(z);
  double sc, tc, ma;
  int face;
  if (ax >= ay && ax >= az) {
    face = x > 0 ? 0 : 1;
    sc = x > 0 ? -z : z;
    tc = -y;
    ma = ax;
  } else if (ay >= az) {
    face = y > 0 ? 2 : 3;
    sc = x;
    tc = y > 0 ? z : -z;
    ma = ay;
  } else {
    face = z > 0 ? 4 : 5;
    sc = z > 0 ? x : -x;
    tc = -y;
    ma = az;
  }
  return {face, 0.5 * (sc / ma + 1.0), 0.5 * (tc / ma + 1.0)};
}

// The smooth colour the test equirect holds at unit direction d.
std::array<double, 3> colourOf(double x, double y, double z) {
  return {0.5 + 0.4 * x, 0.5 + 0.4 * y, 0.5 + 0.4 * z};
}

// A w x h RGBA32 equirect: texel (i, j) holds colourOf(direction of its centre), with the convention of
// cube_map.h: u = (i + 0.5) / w, v = (j + 0.5) / h, polar angle θ = v·π from +Y, longitude φ = (u − 0.5)·2π
// from -Z towards +X: d = (sin θ sin φ, cos θ, −sin θ cos φ).
TextureImage smoothEquirect(int w, int h) {
  TextureImage t;
  t.width = w;
  t.height = h;
  t.format = TexelFormat::RGBA32_SFLOAT;
  std::vector<float> px(size_t(w) * h * 4);
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      const double theta = (j + 0.5) / h * kPi, phi = ((i + 0.5) / w - 0.5) * 2.0 * kPi;
      const auto c =
          colourOf(std::sin(theta) * std::sin(phi), std::cos(theta), -std::sin(theta) * std::cos(phi));
      float* p = &px[(size_t(j) * w + i) * 4];
      p[0] = float(c[0]);
      p[1] = float(c[1]);
      p[2] = float(c[2]);
      p[3] = 1.0f;
    }
  rtr::MipLevel level{w, h, std::vector<uint8_t>(px.size() * 4)};
  std::memcpy(level.bytes.data(), px.data(), level.bytes.size());
  t.levels.push_back(std::move(level));
  return t;
}

const float* cubeTexel(const TextureImage& cube, int face, int i, int j) {
  const size_t n = size_t(cube.width);
  const auto* f = reinterpret_cast<const float*>(cube.levels[0].bytes.data());
  return f + ((size_t(face) * n + size_t(j)) * n + size_t(i)) * 4;
}

TextureImage solid(int w, int h, TexelFormat f, uint8_t value) {
  TextureImage t;
  t.width = w;
  t.height = h;
  t.format = f;
  t.levels.push_back({w, h, std::vector<uint8_t>(size_t(w) * h * size_t(rtr::texelBytes(f)), value)});
  return t;
}

std::array<TextureImage, 6> sixFaces(int n) {
  std::array<TextureImage, 6> faces;
  for (int f = 0; f < 6; ++f) faces[size_t(f)] = solid(n, n, TexelFormat::RGBA8_SRGB, uint8_t(10 * f + 1));
  return faces;
}

void expectOneLineStartingWith(const rtr::Error& e, const std::string& prefix) {
  EXPECT_EQ(e.message.find('\n'), std::string::npos) << e.message;
  EXPECT_EQ(e.message.rfind(prefix, 0), 0u) << e.message;
}

} // namespace

// For 100 pseudo-random directions d: the cube texel that the spec's face selection picks for d holds the
// equirect's colour at d's longitude/latitude. Tolerance 0.02: a 64-texel face texel's centre lies within
// half a texel diagonal (≈ 0.022 rad) of d, where the colour changes by at most 0.4 × 0.022 ≈ 0.009, plus
// the equirect's own bilinear error (< 0.002 at 512 x 256). A flipped or swapped face axis is off by > 0.1.
TEST(CubeMap, EquirectFacesFollowTheSpecFaceSelection) {
  auto cube = rtr::equirectToCube(smoothEquirect(512, 256), 64);
  ASSERT_TRUE(cube.ok()) << cube.error().message;
  ASSERT_EQ(cube->layers, 6);
  EXPECT_TRUE(cube->cube);
  ASSERT_EQ(cube->levels.size(), 1u);
  ASSERT_EQ(cube->levels[0].bytes.size(), size_t(64) * 64 * 16 * 6);
  uint32_t seed = 12345;
  auto next = [&] {
    seed = seed * 1664525u + 1013904223u;
    return double(seed >> 8) / double(1u << 24) * 2.0 - 1.0;
  };
  int perFace[6] = {};
  for (int k = 0; k < 100; ++k) {
    double x, y, z, len;
    do {
      x = next(), y = next(), z = next();
      len = std::sqrt(x * x + y * y + z * z);
    } while (len < 0.1 || len > 1.0);
    x /= len, y /= len, z /= len;
    const FaceCoord fc = specFaceSelection(x, y, z);
    ++perFace[fc.face];
    const int i = std::min(int(fc.s * 64), 63), j = std::min(int(fc.t * 64), 63);
    const float* got = cubeTexel(*cube, fc.face, i, j);
    const auto want = colourOf(x, y, z);
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(got[c], want[size_t(c)], 0.02) << "direction (" << x << ", " << y << ", " << z << ") face "
                                                 << fc.face << " texel " << i << "," << j << " channel " << c;
    EXPECT_EQ(got[3], 1.0f);
  }
  for (int f = 0; f < 6; ++f) EXPECT_GT(perFace[f], 5) << "face " << f << " barely sampled";
}

// The face centres are the six axis directions (checked without the colour model: the colour's largest
// channel offset points along the face's axis).
TEST(CubeMap, FaceCentresLookAlongTheirAxes) {
  auto cube = rtr::equirectToCube(smoothEquirect(256, 128), 33);
  ASSERT_TRUE(cube.ok()) << cube.error().message;
  const double axes[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (int f = 0; f < 6; ++f) {
    const float* got = cubeTexel(*cube, f, 16, 16);
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(got[c], 0.5 + 0.4 * axes[f][c], 0.01) << "face " << f << " ch " << c;
  }
}

// Bilinear filtering happens in linear light for sRGB images: a 2x1 equirect (black west half, white east
// half) sampled exactly between its two texel centres (direction -Z, the -Z face's centre texel) gives
// linear 0.5, stored as the sRGB code of 0.5 (188), not 128.
TEST(CubeMap, EquirectResamplesSrgbInLinearLight) {
  TextureImage eq;
  eq.width = 2;
  eq.height = 1;
  eq.format = TexelFormat::RGBA8_SRGB;
  eq.levels.push_back({2, 1, {0, 0, 0, 255, 255, 255, 255, 255}});
  auto cube = rtr::equirectToCube(eq, 3);
  ASSERT_TRUE(cube.ok()) << cube.error().message;
  EXPECT_EQ(cube->format, TexelFormat::RGBA8_SRGB);
  const double l = 0.5, encoded = 1.055 * std::pow(l, 1.0 / 2.4) - 0.055; // IEC 61966-2-1
  const int expected = int(std::lround(encoded * 255.0));
  ASSERT_EQ(expected, 188);
  const uint8_t* centre = &cube->levels[0].bytes[((5 * 3 + 1) * 3 + 1) * 4];
  for (int c = 0; c < 3; ++c) EXPECT_EQ(int(centre[c]), expected) << "channel " << c;
  EXPECT_EQ(centre[3], 255);
}

TEST(CubeMap, SixFacesStackInVulkanOrder) {
  auto cube = rtr::makeCubeMap(sixFaces(4));
  ASSERT_TRUE(cube.ok()) << cube.error().message;
  EXPECT_TRUE(cube->cube);
  EXPECT_EQ(cube->layers, 6);
  EXPECT_EQ(cube->width, 4);
  ASSERT_EQ(cube->levels[0].bytes.size(), size_t(4 * 4 * 4 * 6));
  for (int f = 0; f < 6; ++f)
    EXPECT_EQ(cube->levels[0].bytes[size_t(f) * 64 + 5], 10 * f + 1) << "face " << f;
  // Mips afterwards work per face.
  ASSERT_TRUE(rtr::generateMipsCpu(*cube, rtr::MipFilter::Box).ok());
  ASSERT_EQ(cube->levels.size(), 3u);
  for (int f = 0; f < 6; ++f) EXPECT_EQ(cube->levels[2].bytes[size_t(f) * 4], 10 * f + 1) << "face " << f;
}

TEST(CubeMap, ErrorsNameTheFace) {
  {
    auto faces = sixFaces(4);
    faces[3] = solid(4, 2, TexelFormat::RGBA8_SRGB, 0);
    auto r = rtr::makeCubeMap(faces);
    ASSERT_FALSE(r.ok());
    expectOneLineStartingWith(r.error(), "makeCubeMap: face -Y: 4x2 is not square");
  }
  {
    auto faces = sixFaces(4);
    faces[4] = solid(8, 8, TexelFormat::RGBA8_SRGB, 0);
    auto r = rtr::makeCubeMap(faces);
    ASSERT_FALSE(r.ok());
    expectOneLineStartingWith(r.error(),
                              "makeCubeMap: face +Z: 8x8 RGBA8_SRGB with 1 level, but face +X is 4x4");
  }
  {
    auto faces = sixFaces(4);
    faces[1] = solid(4, 4, TexelFormat::RGBA8_UNORM, 0);
    auto r = rtr::makeCubeMap(faces);
    ASSERT_FALSE(r.ok());
    expectOneLineStartingWith(r.error(), "makeCubeMap: face -X: 4x4 RGBA8_UNORM");
  }
  {
    auto faces = sixFaces(4);
    faces[5].levels.clear();
    auto r = rtr::makeCubeMap(faces);
    ASSERT_FALSE(r.ok());
    expectOneLineStartingWith(r.error(), "makeCubeMap: face -Z: has no level 0");
  }
  {
    auto faces = sixFaces(4);
    faces[2].levels[0].bytes.pop_back();
    auto r = rtr::makeCubeMap(faces);
    ASSERT_FALSE(r.ok());
    expectOneLineStartingWith(r.error(), "makeCubeMap: face +Y: level 0 does not match its size");
  }
}

TEST(CubeMap, LoadCubeMapNamesTheFile) {
  const fs::path dir = rtr::test::testOutputDir() / "core-cube-map";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::array<fs::path, 6> paths;
  for (int f = 0; f < 6; ++f) {
    paths[size_t(f)] = dir / ("face" + std::to_string(f) + ".png");
    const int size = f == 2 ? 8 : 4; // +Y is too big
    auto out = OIIO::ImageOutput::create(paths[size_t(f)].string());
    ASSERT_TRUE(out);
    ASSERT_TRUE(out->open(paths[size_t(f)].string(), OIIO::ImageSpec(size, size, 3, OIIO::TypeDesc::UINT8)));
    const std::vector<uint8_t> px(size_t(size) * size * 3, uint8_t(f * 20));
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, px.data()));
    ASSERT_TRUE(out->close());
  }
  auto r = rtr::loadCubeMap(paths, rtr::ColorSpace::Srgb);
  ASSERT_FALSE(r.ok());
  expectOneLineStartingWith(r.error(), paths[2].string() + ": cube map face +Y: 8x8");

  fs::remove(paths[4]);
  auto missing = rtr::loadCubeMap(paths, rtr::ColorSpace::Srgb);
  ASSERT_FALSE(missing.ok());
  expectOneLineStartingWith(missing.error(), paths[4].string() + ": ");

  auto fixed = paths;
  fixed[2] = paths[0];
  fixed[4] = paths[1];
  auto ok = rtr::loadCubeMap(fixed, rtr::ColorSpace::Srgb);
  ASSERT_TRUE(ok.ok()) << ok.error().message;
  EXPECT_EQ(ok->levels[0].bytes[size_t(5) * 64], 100); // face -Z = face5.png, grey 100
}

TEST(CubeMap, EquirectErrors) {
  const TextureImage eq = smoothEquirect(8, 4);
  for (int bad : {0, -3, 20000}) {
    auto r = rtr::equirectToCube(eq, bad);
    ASSERT_FALSE(r.ok()) << bad;
    expectOneLineStartingWith(r.error(), "equirectToCube: face size " + std::to_string(bad));
  }
  auto empty = rtr::equirectToCube(TextureImage{}, 4);
  ASSERT_FALSE(empty.ok());
  expectOneLineStartingWith(empty.error(), "equirectToCube: the image has no level 0");
  auto cube = rtr::equirectToCube(eq, 2);
  ASSERT_TRUE(cube.ok());
  auto again = rtr::equirectToCube(*cube, 2);
  ASSERT_FALSE(again.ok());
  expectOneLineStartingWith(again.error(), "equirectToCube: the image has 6 layers");
}

TEST(TextureArray, LayersStackAndMismatchesAreNamed) {
  std::vector<TextureImage> layers;
  for (int i = 0; i < 3; ++i) layers.push_back(solid(5, 3, TexelFormat::RGBA8_UNORM, uint8_t(i + 7)));
  auto array = rtr::make2DArray(layers);
  ASSERT_TRUE(array.ok()) << array.error().message;
  EXPECT_EQ(array->layers, 3);
  EXPECT_FALSE(array->cube);
  ASSERT_EQ(array->levels[0].bytes.size(), size_t(5 * 3 * 4 * 3));
  for (int i = 0; i < 3; ++i) EXPECT_EQ(array->levels[0].bytes[size_t(i) * 60 + 1], i + 7);

  layers[2] = solid(5, 4, TexelFormat::RGBA8_UNORM, 0);
  auto bad = rtr::make2DArray(layers);
  ASSERT_FALSE(bad.ok());
  expectOneLineStartingWith(bad.error(),
                            "make2DArray: layer 2: 5x4 RGBA8_UNORM with 1 level, but layer 0 is 5x3");
  auto none = rtr::make2DArray({});
  ASSERT_FALSE(none.ok());
  expectOneLineStartingWith(none.error(), "make2DArray: no layers");
}
