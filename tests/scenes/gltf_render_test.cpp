// glTF files rendered end to end (zero validation messages after every test, see render_fixture.h):
//  - Khronos samples (sharedDir()/gltf-samples; skipped when absent) against reviewed goldens
//    (tests/golden/gltf/, GoldenRule defaults: per-channel |d| <= 2/255 on >= 99.9 % of pixels), on
//    lavapipe only: the goldens are reviewed lavapipe pictures, and tests/cross compares the CPU backend
//    with lavapipe on the same samples;
//  - files generated here whose pixels are known without the renderer: unlit colour = sRGB encode of the
//    factor, alpha MASK / BLEND, back faces, a TRS hierarchy and a placed camera projected by hand; each
//    on both backends (GltfRender.<Test>/vulkan and /cpu), so each is checked against these answers and
//    not only against the other;
//  - `rtr render` on a generated .glb from the command line.
#include "core/image_compare.h"
#include "core/image_io.h"
#include "gltf_generated.h"
#include "render_fixture.h"
#include "scene/animation.h"
#include "support/sanitizer_report.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <glm/trigonometric.hpp>
#include <iterator>
#include <optional>
#include <sys/wait.h>

namespace rtr::test {
namespace {

namespace fs = std::filesystem;
using gltfgen::GltfFile;
using gltfgen::json;
using gltfgen::Rgba8;

// ---------------------------------------------------------------------------------------------------------
// Khronos samples against goldens.

struct SampleView {
  std::string model;
  std::optional<int> camera; // FrameOptions::camera (--camera N); none = the file's first, else framing
  int samples = 1;
  std::string golden; // tests/golden/gltf/<golden>.png
};

void PrintTo(const SampleView& v, std::ostream* os) {
  *os << v.golden;
}

// Pixels whose stored alpha is below 255.
long countTranslucent(const Image& image) {
  long n = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) n += image.u8[image.index(x, y, 3)] != 255;
  return n;
}

// Vulkan only (RenderTest): see the file comment.
class GltfSampleGolden : public RenderTest, public ::testing::WithParamInterface<SampleView> {};

TEST_P(GltfSampleGolden, MatchesGolden) {
  const SampleView& v = GetParam();
  const fs::path file = sharedDir() / "gltf-samples" / v.model / (v.model + ".gltf");
  if (!fs::exists(file)) GTEST_SKIP() << "glTF sample not found: " << file << " (set RTR_SHARED_DIR)";
  auto s = scene::loadScene(file);
  ASSERT_TRUE(s.ok()) << s.error().message;
  if (v.camera) {
    ASSERT_LT(*v.camera, int(s->cameras.size())) << "the golden names a camera the file lacks";
  }
  render::FrameOptions f = smallFrame(v.samples);
  f.camera = v.camera;
  Image image = renderOk(*s, f);
  // glTF 2.0 §3.9.4: with alphaMode OPAQUE "any alpha value is ignored", so a file whose materials are all
  // opaque gives an opaque picture over the opaque clear colour. Checked first, and no golden is compared
  // (or recorded, with RTR_UPDATE_GOLDEN=1) from a picture that fails it.
  bool allOpaque = true;
  for (const auto& m : s->materials) allOpaque &= m.alphaMode == scene::AlphaMode::Opaque;
  if (allOpaque && countTranslucent(image) > 0) {
    const fs::path out = testOutputDir() / "gltf" / (v.golden + ".actual.png");
    fs::create_directories(out.parent_path());
    EXPECT_TRUE(writeImage(out, image).ok());
    FAIL() << countTranslucent(image) << " pixels with alpha < 255 in a picture of opaque materials: " << out;
  }
  EXPECT_TRUE(matchesGolden(image, "gltf/" + v.golden, {}, provenance()));
}

INSTANTIATE_TEST_SUITE_P(Khronos, GltfSampleGolden,
                         ::testing::Values(SampleView{"Triangle", {}, 1, "Triangle"},
                                           SampleView{
                                               "TriangleWithoutIndices", {}, 1, "TriangleWithoutIndices"},
                                           SampleView{"SimpleMeshes", {}, 1, "SimpleMeshes"},
                                           SampleView{"BoxVertexColors", {}, 1, "BoxVertexColors"},
                                           SampleView{"OrientationTest", {}, 1, "OrientationTest"},
                                           SampleView{"OrientationTest", {}, 4, "OrientationTest-msaa4"},
                                           SampleView{"Cameras", 0, 1, "Cameras-camera0"},
                                           SampleView{"Cameras", 1, 1, "Cameras-camera1"}),
                         [](const ::testing::TestParamInfo<SampleView>& info) {
                           std::string name = info.param.golden;
                           for (char& c : name)
                             if (c == '-') c = '_';
                           return name;
                         });

// Cameras.gltf has exactly the two cameras the goldens above show: a perspective one and an orthographic
// one. Both pictures use the target's 16:9 aspect: the perspective camera's aspectRatio 1 is not used, and
// the orthographic one maps xmag = ymag = 1 onto the full width and height (glTF's matrix, r = xmag,
// t = ymag), so its square-ish quad is drawn stretched horizontally by 16:9.
TEST(GltfSampleCameras, EveryCameraHasAGolden) {
  const fs::path file = sharedDir() / "gltf-samples" / "Cameras" / "Cameras.gltf";
  if (!fs::exists(file)) GTEST_SKIP() << "glTF sample not found: " << file << " (set RTR_SHARED_DIR)";
  auto s = scene::loadScene(file);
  ASSERT_TRUE(s.ok()) << s.error().message;
  ASSERT_EQ(s->cameras.size(), 2u);
  EXPECT_EQ(s->cameras[0].projection, scene::ProjectionType::Perspective);
  EXPECT_EQ(s->cameras[1].projection, scene::ProjectionType::Orthographic);
}

// ---------------------------------------------------------------------------------------------------------
// Generated files with answers known independently of the renderer.

constexpr float kYfov = 0.8f;
const glm::vec4 kClear(0.0f, 1.0f, 0.0f, 1.0f); // linear green: stored exactly as (0, 255, 0, 255)
const Rgba8 kBackground = {0, 255, 0, 255};

class GltfRender : public BackendRenderTest {
protected:
  // The test frame with the exact clear colour above.
  static render::FrameOptions frame() {
    render::FrameOptions f = smallFrame();
    f.clear = kClear;
    return f;
  }
  // Loads and renders; a failure is a test failure and gives an empty image. No flatness check: some
  // of these pictures are meant to show nothing but the background.
  Image renderFile(const fs::path& file, const render::FrameOptions& f) const {
    auto s = scene::loadScene(file);
    EXPECT_TRUE(s.ok()) << (s.ok() ? "" : s.error().message);
    if (!s.ok()) return {};
    auto image = renderer().render(*s, f);
    EXPECT_TRUE(image.ok()) << (image.ok() ? "" : image.error().message);
    if (!image.ok()) return {};
    // Kept for a look when a test fails (the last render of the test; testDir() is per test and backend).
    EXPECT_TRUE(writeImage(gltfgen::gltftest::testDir() / "render.png", *image).ok());
    return std::move(*image);
  }
};

RTR_ON_BOTH_BACKENDS(GltfRender);

// A camera at (0, 0, distance) looking down -Z, with no rotation: view space = world - (0, 0, distance).
// aspectRatio 1 is stated on purpose: the renderer always uses the target's aspect (320/180).
void addFrontCamera(GltfFile& g, float distance = 3.0f) {
  g.addCamera({{"type", "perspective"},
               {"perspective", {{"yfov", kYfov}, {"aspectRatio", 1.0}, {"znear", 0.1}, {"zfar", 100.0}}}});
  g.addNode({{"camera", 0}, {"translation", {0.0, 0.0, distance}}});
}

int addQuad(GltfFile& g, const gltfgen::Quad& q, const json& material) {
  return g.addMesh(q.positions, q.indices, g.addMaterial(material));
}

// Pixel positions of world points seen by addFrontCamera(distance).
std::vector<glm::vec2> projectFront(const std::vector<glm::vec3>& world, float distance = 3.0f) {
  std::vector<glm::vec2> out;
  for (const auto& p : world)
    out.push_back(gltfgen::projectPerspective(p - glm::vec3(0, 0, distance), kYfov, 320, 180));
  return out;
}

// KHR_materials_unlit: a quad larger than the view shows its base colour in every pixel, stored as the
// sRGB encode of the linear factor: within 1/255 (the encode's rounding to 8 bits is <= 0.5/255).
TEST_P(GltfRender, UnlitQuadStoresTheEncodedBaseColour) {
  const glm::vec3 c(0.5f, 0.25f, 1.0f);
  GltfFile g;
  addFrontCamera(g);
  g.addNode(
      {{"mesh", addQuad(g, gltfgen::quadXY(-10, -10, 10, 10, 0), gltfgen::unlitMaterial(glm::vec4(c, 1)))}});
  Image image = renderFile(g.write("unlit.gltf"), frame());
  ASSERT_EQ(image.width * image.height, 320 * 180);
  const auto e = gltfgen::colourError(image, c);
  EXPECT_EQ(e.pixels, 320 * 180);
  EXPECT_LE(e.maxError, 1.0) << "expected bytes " << gltfgen::srgbByte(c.r) << ", " << gltfgen::srgbByte(c.g)
                             << ", " << gltfgen::srgbByte(c.b) << "; pixel (0,0) is " << int(image.u8[0])
                             << ", " << int(image.u8[1]) << ", " << int(image.u8[2]);
}

// A node scaled by -1 in x mirrors its mesh: the triangles' winding on screen reverses, and glTF (§3.7.4)
// says the front face follows the determinant, so the renderer flips frontFace for such instances. A
// single-sided quad facing the camera must therefore still be drawn (were the flip missing, it would be
// culled and the frame would be the clear colour), and, the quad being symmetric, exactly as unmirrored.
TEST_P(GltfRender, MirroredNodeKeepsItsFrontFaces) {
  const glm::vec3 c(0.9f, 0.5f, 0.1f);
  Image images[2];
  for (int mirrored = 0; mirrored < 2; ++mirrored) {
    GltfFile g;
    addFrontCamera(g);
    const int mesh =
        addQuad(g, gltfgen::quadXY(-0.5f, -0.5f, 0.5f, 0.5f, 0), gltfgen::unlitMaterial(glm::vec4(c, 1)));
    json node = {{"mesh", mesh}};
    if (mirrored) node["scale"] = {-1.0, 1.0, 1.0};
    g.addNode(node);
    images[mirrored] = renderFile(g.write(mirrored ? "mirrored.gltf" : "plain.gltf"), frame());
  }
  ASSERT_FALSE(images[1].empty());
  const int cx = images[1].width / 2, cy = images[1].height / 2;
  EXPECT_NEAR(images[1].u8[images[1].index(cx, cy, 0)], gltfgen::srgbByte(c.r), 1.0)
      << "the mirrored quad was culled";
  EXPECT_EQ(images[0].u8, images[1].u8) << "mirroring a symmetric quad changes nothing on screen";
}

// glTF animation end to end (note §4.3 slerp, glTF §3.11): a quad whose node is animated — translation
// LINEAR from (-0.6, 0, 0) at 0 s to (0.6, 0.2, 0) at 2 s, rotation LINEAR from identity to 90° about z —
// posed at t = 0.5 s must render exactly like a static node with the transform worked out by hand:
// translation = lerp at 1/4 = (-0.3, 0.05, 0), rotation = slerp at 1/4 = 22.5° about z.
TEST_P(GltfRender, AnimatedNodeAtTimeTRendersLikeTheStaticPose) {
  const glm::vec3 c(0.3f, 0.6f, 0.9f);
  const float s = std::sin(glm::radians(22.5f / 2)), w = std::cos(glm::radians(22.5f / 2));
  Image images[2];
  for (int animated = 0; animated < 2; ++animated) {
    GltfFile g;
    addFrontCamera(g);
    const int mesh =
        addQuad(g, gltfgen::quadXY(-0.4f, -0.25f, 0.4f, 0.25f, 0), gltfgen::unlitMaterial(glm::vec4(c, 1)));
    if (animated) {
      const int node = g.addNode({{"mesh", mesh}});
      g.addAnimation(node, "translation", {0.0f, 2.0f}, {-0.6f, 0.0f, 0.0f, 0.6f, 0.2f, 0.0f});
      const float h = std::sqrt(0.5f);
      g.addAnimation(node, "rotation", {0.0f, 2.0f}, {0, 0, 0, 1, 0, 0, h, h});
    } else {
      g.addNode({{"mesh", mesh}, {"translation", {-0.3, 0.05, 0.0}}, {"rotation", {0.0, 0.0, s, w}}});
    }
    auto scene = scene::loadScene(g.write(animated ? "animated.gltf" : "static.gltf"));
    ASSERT_TRUE(scene.ok()) << scene.error().message;
    ASSERT_TRUE(scene::poseAt(*scene, 0.5f).ok());
    auto image = renderer().render(*scene, frame());
    ASSERT_TRUE(image.ok()) << image.error().message;
    EXPECT_TRUE(
        writeImage(gltfgen::gltftest::testDir() / (animated ? "animated.png" : "static.png"), *image).ok());
    images[animated] = std::move(*image);
  }
  auto stats = compareImages(images[0], images[1], 1.0 / 255);
  ASSERT_TRUE(stats.ok());
  EXPECT_EQ(stats->pixelsOver, 0) << formatDiffStats(*stats);
  long background = 0;
  for (int y = 0; y < images[1].height; ++y)
    for (int x = 0; x < images[1].width; ++x)
      background += gltfgen::isBackground(images[1], x, y, kBackground);
  EXPECT_GT(images[1].width * images[1].height - background, 1000) << "the quad is on screen";
}

// glTF POINTS and LINES (Vulkan point and line lists, note §2.4 "points and lines"), unlit: a size-1 point
// covers the one pixel whose square contains its projection; a width-1 line through a row covers exactly
// that row between its ends. Positions are chosen so no projection is within 0.1 px of a pixel boundary
// (checked here), so the answers do not depend on tie rules.
TEST_P(GltfRender, PointsAndLinesCoverTheirPixels) {
  const glm::vec3 c(0.2f, 1.0f, 0.4f);
  // World units per pixel at the camera's distance 3 (180 px tall frame), to aim at pixel positions.
  const float perPixel = 3.0f * std::tan(kYfov / 2) / 90.0f;
  const auto at = [&](float px, float py) {
    return glm::vec3((px - 160) * perPixel, (90 - py) * perPixel, 0);
  };
  const std::vector<glm::vec3> points = {at(138.5f, 70.5f), at(190.4f, 103.6f), at(165.7f, 52.3f)};
  const std::vector<glm::vec3> line = {at(100.2f, 123.3f), at(220.8f, 123.3f)};
  GltfFile g;
  addFrontCamera(g);
  const int m = g.addMaterial(gltfgen::unlitMaterial(glm::vec4(c, 1)));
  g.addNode({{"mesh", g.addMesh(points, {0, 1, 2}, m, 0)}});
  g.addNode({{"mesh", g.addMesh(line, {0, 1}, m, 1)}});
  Image image = renderFile(g.write("points-lines.gltf"), frame());
  ASSERT_EQ(image.width * image.height, 320 * 180);
  const auto isColour = [&](int x, int y) {
    return std::abs(image.u8[image.index(x, y, 1)] - gltfgen::srgbByte(c.g)) <= 1.0 &&
           std::abs(image.u8[image.index(x, y, 0)] - gltfgen::srgbByte(c.r)) <= 1.0;
  };
  const auto away = [](float v) { return std::abs(v - std::round(v)) >= 0.1f; };
  long covered = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) covered += isColour(x, y);
  long expected = 0;
  for (const glm::vec2& p : projectFront(points)) {
    ASSERT_TRUE(away(p.x) && away(p.y)) << p.x << "," << p.y;
    EXPECT_TRUE(isColour(int(std::floor(p.x)), int(std::floor(p.y)))) << "point at " << p.x << "," << p.y;
    ++expected;
  }
  const auto ends = projectFront(line);
  ASSERT_TRUE(away(ends[0].y)) << ends[0].y;
  const int row = int(std::floor(ends[0].y));
  for (int x = int(std::ceil(ends[0].x)) + 1; x < int(std::floor(ends[1].x)) - 1; ++x) {
    EXPECT_TRUE(isColour(x, row)) << "line pixel " << x << "," << row;
    EXPECT_FALSE(isColour(x, row - 1) || isColour(x, row + 1)) << "a width-1 line covers one row, at x " << x;
  }
  expected += long(std::floor(ends[1].x)) - long(std::floor(ends[0].x)) + 1;
  // Nothing else is drawn: the line's end pixels are the only ones not decided above.
  EXPECT_LE(std::abs(covered - expected), 2) << covered << " coloured pixels, expected about " << expected;
}

// alphaMode MASK, alphaCutoff 0.5: the quad with alpha 0.4 (left) is discarded entirely, the background
// there stays the clear colour byte for byte; the one with alpha 0.6 (right) is drawn with its colour.
TEST_P(GltfRender, AlphaMaskDiscardsBelowTheCutoff) {
  const glm::vec3 c(1.0f, 0.2f, 0.6f);
  const auto left = gltfgen::quadXY(-2.0f, -1.0f, -0.2f, 1.0f, 0),
             right = gltfgen::quadXY(0.2f, -1.0f, 2.0f, 1.0f, 0);
  GltfFile g;
  addFrontCamera(g);
  json faint = gltfgen::unlitMaterial(glm::vec4(c, 0.4f), "MASK"),
       solid = gltfgen::unlitMaterial(glm::vec4(c, 0.6f), "MASK");
  faint["alphaCutoff"] = solid["alphaCutoff"] = 0.5;
  g.addNode({{"mesh", addQuad(g, left, faint)}});
  g.addNode({{"mesh", addQuad(g, right, solid)}});
  Image image = renderFile(g.write("mask.gltf"), frame());
  ASSERT_FALSE(image.empty());
  const auto leftPixels = projectFront(left.positions), rightPixels = projectFront(right.positions);
  const auto r = gltfgen::checkCoverage(image, rightPixels, kBackground);
  EXPECT_GT(r.inside, 5000) << "the drawn quad should cover a good part of the frame";
  EXPECT_EQ(r.insideBackground, 0) << "alpha 0.6 >= cutoff 0.5 must be drawn";
  EXPECT_EQ(r.outsideDrawn, 0) << "alpha 0.4 < cutoff 0.5 must leave the clear colour untouched";
  const auto l = gltfgen::checkCoverage(image, leftPixels, kBackground);
  EXPECT_GT(l.inside, 5000) << "the discarded quad must lie in view, or the test proves nothing";
  EXPECT_EQ(l.insideBackground, l.inside);
  EXPECT_LE(gltfgen::colourError(image, c, rightPixels).maxError, 1.0);
}

// glTF 2.0 §3.9.4: OPAQUE ignores alpha ("fully opaque"), and MASK output is "either fully opaque or fully
// transparent". Over an opaque clear colour every pixel of such a picture must therefore store alpha 255,
// whatever baseColorFactor's alpha (0.3 on the opaque quad, 0.6 >= cutoff on the mask quad).
TEST_P(GltfRender, OpaqueAndMaskMaterialsStoreOpaqueAlpha) {
  GltfFile g;
  addFrontCamera(g);
  json mask = gltfgen::unlitMaterial({0.2f, 0.4f, 0.8f, 0.6f}, "MASK");
  mask["alphaCutoff"] = 0.5;
  const auto left = gltfgen::quadXY(-2.0f, -1.0f, -0.2f, 1.0f, 0),
             right = gltfgen::quadXY(0.2f, -1.0f, 2.0f, 1.0f, 0);
  g.addNode({{"mesh", addQuad(g, left, gltfgen::unlitMaterial({0.8f, 0.4f, 0.2f, 0.3f}, "OPAQUE"))}});
  g.addNode({{"mesh", addQuad(g, right, mask)}});
  Image image = renderFile(g.write("opaque-alpha.gltf"), frame());
  ASSERT_FALSE(image.empty());
  EXPECT_GT(gltfgen::checkCoverage(image, projectFront(left.positions), kBackground).inside, 5000);
  const auto at = [&](const std::vector<glm::vec3>& q) {
    const glm::vec2 p = projectFront({0.25f * (q[0] + q[1] + q[2] + q[3])})[0];
    return int(image.u8[image.index(int(p.x), int(p.y), 3)]);
  };
  EXPECT_EQ(countTranslucent(image), 0) << "alpha at the opaque quad's centre " << at(left.positions)
                                        << ", at the mask quad's centre " << at(right.positions);
}

// Over an unlit opaque quad of colour d, blended unlit quads nearer the camera. In an sRGB target the
// blend runs in linear light: one layer (c, a) gives encode(a c + (1 - a) d); two layers sorted back to
// front give encode(a2 c2 + (1 - a2)(a1 c1 + (1 - a1) d)). Within 2/255: each blend re-reads the 8-bit
// stored value (DESIGN.md, lavapipe facts), adding up to 0.5/255 of rounding per layer. The order of the
// nodes in the file must not matter: opaque objects are drawn first, blended ones sorted far to near.
struct Layer {
  glm::vec3 color;
  float alpha;
  float z;
};

fs::path blendFile(const std::string& name, const glm::vec3& d, const std::vector<Layer>& layers,
                   bool opaqueFirst) {
  GltfFile g;
  addFrontCamera(g);
  const json opaque = {
      {"mesh", addQuad(g, gltfgen::quadXY(-10, -10, 10, 10, 0), gltfgen::unlitMaterial(glm::vec4(d, 1)))}};
  if (opaqueFirst) g.addNode(opaque);
  for (const Layer& l : layers)
    g.addNode({{"mesh", addQuad(g, gltfgen::quadXY(-1, -0.8f, 1, 0.8f, l.z),
                                gltfgen::unlitMaterial(glm::vec4(l.color, l.alpha), "BLEND"))}});
  if (!opaqueFirst) g.addNode(opaque);
  return g.write(name);
}

glm::vec3 over(const Layer& l, const glm::vec3& below) {
  return l.alpha * l.color + (1.0f - l.alpha) * below;
}

TEST_P(GltfRender, AlphaBlendIsLinearAndIndependentOfNodeOrder) {
  const glm::vec3 d(0.1f, 0.6f, 0.2f);
  const Layer far{{1.0f, 0.1f, 0.0f}, 0.5f, 0.5f}, near{{0.0f, 0.2f, 1.0f}, 0.6f, 1.0f};
  // Both blended quads span the same x, y; the nearer one projects larger, so every pixel inside the
  // farther one's projection sees all the layers.
  const auto farPixels = projectFront(gltfgen::quadXY(-1, -0.8f, 1, 0.8f, far.z).positions);
  const glm::vec3 oneLayer = over(far, d), twoLayers = over(near, over(far, d)),
                  unsorted = over(far, over(near, d));
  double orderGap = 0.0;
  for (int c = 0; c < 3; ++c)
    orderGap = std::max(orderGap, std::abs(gltfgen::srgbByte(twoLayers[c]) - gltfgen::srgbByte(unsorted[c])));
  ASSERT_GT(orderGap, 10.0) << "the colours must tell the sorted from the unsorted order";
  // Blending the stored (encoded) values instead, as a UNORM target would, must also be told apart.
  double gammaGap = 0.0;
  for (int c = 0; c < 3; ++c) {
    const double encodedBlend =
        far.alpha * gltfgen::srgbByte(far.color[c]) + (1 - far.alpha) * gltfgen::srgbByte(d[c]);
    gammaGap = std::max(gammaGap, std::abs(gltfgen::srgbByte(oneLayer[c]) - encodedBlend));
  }
  ASSERT_GT(gammaGap, 10.0) << "the colours must tell linear from encoded-value blending";

  for (bool opaqueFirst : {true, false}) {
    SCOPED_TRACE(opaqueFirst ? "opaque node first" : "opaque node last");
    Image one = renderFile(blendFile("one.gltf", d, {far}, opaqueFirst), frame());
    ASSERT_FALSE(one.empty());
    const auto e1 = gltfgen::colourError(one, oneLayer, farPixels);
    EXPECT_GT(e1.pixels, 5000);
    EXPECT_LE(e1.maxError, 2.0);
    // Outside the blended quad the opaque colour, untouched.
    EXPECT_LE(
        gltfgen::colourError(one, d, projectFront({{-10, 1.2f, 0}, {10, 1.2f, 0}, {10, 10, 0}, {-10, 10, 0}}))
            .maxError,
        1.0);
    for (bool farFirst : {true, false}) {
      SCOPED_TRACE(farFirst ? "far layer first in the file" : "near layer first in the file");
      const std::vector<Layer> layers =
          farFirst ? std::vector<Layer>{far, near} : std::vector<Layer>{near, far};
      Image two = renderFile(blendFile("two.gltf", d, layers, opaqueFirst), frame());
      ASSERT_FALSE(two.empty());
      const auto e2 = gltfgen::colourError(two, twoLayers, farPixels);
      EXPECT_GT(e2.pixels, 5000);
      EXPECT_LE(e2.maxError, 2.0);
    }
  }
}

// Both quads face away from the camera (their counter-clockwise side looks down -Z). The single-sided one
// (left) is culled and leaves the background exactly; the doubleSided one (right) is drawn.
TEST_P(GltfRender, BackFacesAreCulledUnlessDoubleSided) {
  const glm::vec3 c(0.9f, 0.5f, 0.1f);
  const auto left = gltfgen::quadXY(-2.0f, -1.0f, -0.2f, 1.0f, 0, false);
  const auto right = gltfgen::quadXY(0.2f, -1.0f, 2.0f, 1.0f, 0, false);
  GltfFile g;
  addFrontCamera(g);
  g.addNode({{"mesh", addQuad(g, left, gltfgen::unlitMaterial(glm::vec4(c, 1), "OPAQUE", false))}});
  g.addNode({{"mesh", addQuad(g, right, gltfgen::unlitMaterial(glm::vec4(c, 1), "OPAQUE", true))}});
  Image image = renderFile(g.write("sides.gltf"), frame());
  ASSERT_FALSE(image.empty());
  const auto l = gltfgen::checkCoverage(image, projectFront(left.positions), kBackground);
  EXPECT_GT(l.inside, 5000);
  EXPECT_EQ(l.insideBackground, l.inside) << "a single-sided quad seen from behind must not be drawn";
  const auto r = gltfgen::checkCoverage(image, projectFront(right.positions), kBackground);
  EXPECT_GT(r.inside, 5000);
  EXPECT_EQ(r.insideBackground, 0) << "a doubleSided quad seen from behind must be drawn";
  EXPECT_EQ(r.outsideDrawn, 0);
  EXPECT_LE(gltfgen::colourError(image, c, projectFront(right.positions)).maxError, 1.0);
}

// Rotation by `degrees` about +Z, written out: (x, y) -> (x cos - y sin, x sin + y cos).
glm::vec3 rotateZ(const glm::vec3& p, float degrees) {
  const float a = glm::radians(degrees);
  return {p.x * std::cos(a) - p.y * std::sin(a), p.x * std::sin(a) + p.y * std::cos(a), p.z};
}

// glTF quaternion (x, y, z, w) for a rotation by `degrees` about +Z.
json quatZ(float degrees) {
  const float h = glm::radians(degrees) * 0.5f;
  return {0.0, 0.0, std::sin(h), std::cos(h)};
}

// A parent node (T, R, S) with a child node (T, R, S) holding the triangle (0,0,0), (1,0,0), (0,1,0).
// glTF: local = T R S, world = parent world x local, so a vertex p lands at
// Tp + Rp(Sp (Tc + Rc(Sc p))). Every pixel more than a pixel inside that projected triangle is drawn and
// every pixel more than a pixel outside it is background.
TEST_P(GltfRender, ChildTriangleLandsAtTheComposedTrsTransform) {
  const glm::vec3 tp(0.5f, -0.25f, -1.0f), sp(1.5f, 1.0f, 1.0f), tc(0.25f, 0.1f, 0.0f), sc(0.8f);
  const float rp = 90.0f, rc = 30.0f;
  GltfFile g;
  addFrontCamera(g);
  const int mesh = g.addMesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {0, 1, 2},
                             g.addMaterial(gltfgen::unlitMaterial({0.9f, 0.9f, 0.2f, 1.0f})));
  const int child = g.addNode({{"mesh", mesh},
                               {"translation", {tc.x, tc.y, tc.z}},
                               {"rotation", quatZ(rc)},
                               {"scale", {sc.x, sc.y, sc.z}}});
  g.addNode({{"children", {child}},
             {"translation", {tp.x, tp.y, tp.z}},
             {"rotation", quatZ(rp)},
             {"scale", {sp.x, sp.y, sp.z}}});
  Image image = renderFile(g.write("hierarchy.gltf"), frame());
  ASSERT_FALSE(image.empty());
  std::vector<glm::vec3> world;
  for (glm::vec3 p : {glm::vec3(0, 0, 0), glm::vec3(1, 0, 0), glm::vec3(0, 1, 0)})
    world.push_back(tp + rotateZ(sp * (tc + rotateZ(sc * p, rc)), rp));
  const auto r = gltfgen::checkCoverage(image, projectFront(world), kBackground);
  EXPECT_GT(r.inside, 1000) << "the expected triangle should be a fair size in the frame";
  EXPECT_EQ(r.insideBackground, 0);
  EXPECT_EQ(r.outsideDrawn, 0);
}

// A camera node placed at t and turned by theta about +Y (quaternion (0, sin theta/2, 0, cos theta/2)): a
// world point p is at R^T (p - t) in view space, R^T the rotation by -theta about +Y,
// (x, y, z) -> (x cos - z sin, y, x sin + z cos). camera 0 shows exactly that view, the default (the
// file's first camera) is the same picture, and camera 5 (or 1, or -1) of this one-camera file is an
// error with one line naming the index, not a crash.
TEST_P(GltfRender, PlacedCameraAndOutOfRangeCameraIndex) {
  const glm::vec3 t(1.0f, 0.5f, 4.0f);
  const float theta = glm::radians(15.0f);
  GltfFile g;
  g.addCamera({{"type", "perspective"},
               {"perspective", {{"yfov", kYfov}, {"aspectRatio", 1.0}, {"znear", 0.1}, {"zfar", 100.0}}}});
  g.addNode({{"camera", 0},
             {"translation", {t.x, t.y, t.z}},
             {"rotation", {0.0, std::sin(theta / 2), 0.0, std::cos(theta / 2)}}});
  const auto quad = gltfgen::quadXY(-0.8f, -0.6f, 0.6f, 0.7f, 0.0f);
  g.addNode({{"mesh", addQuad(g, quad, gltfgen::unlitMaterial({0.2f, 0.3f, 0.9f, 1.0f}))}});
  const fs::path file = g.write("camera.gltf");

  render::FrameOptions f = frame();
  f.camera = 0;
  Image image = renderFile(file, f);
  ASSERT_FALSE(image.empty());
  std::vector<glm::vec2> expected;
  for (const glm::vec3& p : quad.positions) {
    const glm::vec3 d = p - t;
    const glm::vec3 view(d.x * std::cos(theta) - d.z * std::sin(theta), d.y,
                         d.x * std::sin(theta) + d.z * std::cos(theta));
    expected.push_back(gltfgen::projectPerspective(view, kYfov, 320, 180));
  }
  const auto r = gltfgen::checkCoverage(image, expected, kBackground);
  EXPECT_GT(r.inside, 3000);
  EXPECT_EQ(r.insideBackground, 0);
  EXPECT_EQ(r.outsideDrawn, 0);

  Image byDefault = renderFile(file, frame());
  EXPECT_EQ(byDefault.u8, image.u8) << "without a camera index the file's first camera is used";

  auto s = scene::loadScene(file);
  ASSERT_TRUE(s.ok()) << s.error().message;
  for (int bad : {5, 1, -1}) {
    f.camera = bad;
    auto out = renderer().render(*s, f);
    ASSERT_FALSE(out.ok()) << "camera " << bad << " of a one-camera file must be refused";
    EXPECT_EQ(out.error().message.find('\n'), std::string::npos) << out.error().message;
    EXPECT_NE(out.error().message.find(std::to_string(bad)), std::string::npos) << out.error().message;
  }
}

// ---------------------------------------------------------------------------------------------------------
// `rtr render` as a user runs it, on a generated .glb (binary container: JSON chunk + BIN chunk), with
// --backend vulkan and --backend cpu (GltfRenderCli.<Test>/vulkan, /cpu).

struct CliRun {
  int exitCode = -1;
  std::string err;
};

// Runs the built CLI ($RTR_CLI, else buildDir()/rtr) with stdout and stderr captured in `dir`.
CliRun runRtr(const fs::path& dir, const std::vector<std::string>& args) {
  const char* env = std::getenv("RTR_CLI");
  const fs::path cli = env && *env ? fs::path(env) : buildDir() / "rtr";
  if (!fs::exists(cli)) {
    ADD_FAILURE() << cli << " not found: build the rtr target";
    return {};
  }
  auto quote = [](const std::string& a) {
    std::string q = "'";
    for (char c : a) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
  };
  std::string cmd = quote(cli.string());
  for (const auto& a : args) cmd += " " + quote(a);
  cmd += " </dev/null >" + quote((dir / "out.txt").string()) + " 2>" + quote((dir / "err.txt").string());
  const int status = std::system(cmd.c_str());
  CliRun r;
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128;
  std::ifstream in(dir / "err.txt");
  r.err.assign(std::istreambuf_iterator<char>(in), {});
  expectNoSanitizerReport(r.err, "rtr render");
  return r;
}

fs::path unlitQuadGlb(const glm::vec3& c) {
  GltfFile g;
  addFrontCamera(g);
  g.addNode(
      {{"mesh", addQuad(g, gltfgen::quadXY(-10, -10, 10, 10, 0), gltfgen::unlitMaterial(glm::vec4(c, 1)))}});
  return g.write("quad.glb");
}

class GltfRenderCli : public ::testing::TestWithParam<render::Backend> {
protected:
  // runRtr with `--backend <this test's backend>` appended.
  CliRun run(const fs::path& dir, std::vector<std::string> args) const {
    args.insert(args.end(), {"--backend", backendName(GetParam())});
    return runRtr(dir, args);
  }
};

RTR_ON_BOTH_BACKENDS(GltfRenderCli);

// --validate, --camera 0 and an odd size: exit 0, nothing on stderr, and the PNG holds the unlit colour.
TEST_P(GltfRenderCli, RendersAGlbUnderValidation) {
  const glm::vec3 c(0.7f, 0.3f, 0.05f);
  const fs::path glb = unlitQuadGlb(c), png = glb.parent_path() / "quad.png";
  CliRun r = run(glb.parent_path(), {"render", glb.string(), "-o", png.string(), "--width", "64", "--height",
                                     "40", "--camera", "0", "--validate"});
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  auto image = readImage(png);
  ASSERT_TRUE(image.ok()) << image.error().message;
  EXPECT_EQ(image->width, 64);
  EXPECT_EQ(image->height, 40);
  const auto e = gltfgen::colourError(*image, c);
  EXPECT_EQ(e.pixels, 64 * 40);
  EXPECT_LE(e.maxError, 1.0);
}

// A camera the file does not have: exit 2 (bad input), one stderr line naming it, no output file.
TEST_P(GltfRenderCli, MissingCameraIsOneLineAndNoFile) {
  const fs::path glb = unlitQuadGlb({0.5f, 0.5f, 0.5f}), png = glb.parent_path() / "quad.png";
  CliRun r = run(glb.parent_path(), {"render", glb.string(), "-o", png.string(), "--width", "64", "--height",
                                     "40", "--camera", "5", "--validate"});
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find("camera 5"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(png));
}

} // namespace
} // namespace rtr::test
