#pragma once
// glTF files written by the render tests themselves (flat quads and triangles with unlit materials), and
// the answers they should give, worked out here from the glTF spec's formulas rather than by the renderer:
// camera projection to pixels, the sRGB encode, and which pixels a polygon covers.
// Base64 and .glb framing come from the importer tests' helpers (tests/scene).
#include "../scene/gltf_test_files.h"
#include "core/image.h"

#include <array>
#include <cmath>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <string>
#include <vector>

namespace rtr::test::gltfgen {

using json = nlohmann::json;
namespace gltftest = scene::gltftest;

// A scene under construction: one buffer; each mesh one indexed triangle list with POSITION only (the
// importer then computes flat normals). Nodes are scene roots unless listed as another node's child.
class GltfFile {
public:
  // mode: glTF primitive mode (0 POINTS, 1 LINES, 3 LINE_STRIP, 4 TRIANGLES, 5 TRIANGLE_STRIP, 6 FAN).
  int addMesh(const std::vector<glm::vec3>& positions, const std::vector<uint16_t>& indices, int material,
              int mode = 4);
  int addMaterial(const json& material);
  int addNode(const json& node);
  int addCamera(const json& camera);
  // One animation with one channel: `path` ("translation", "rotation", "scale") of `node`, key `times`,
  // `values` (3 or 4 floats per key), interpolation "LINEAR" / "STEP" / "CUBICSPLINE".
  void addAnimation(int node, const std::string& path, const std::vector<float>& times,
                    const std::vector<float>& values, const std::string& interpolation = "LINEAR");
  json toJson() const;                                        // buffer as a base64 data URI
  std::vector<uint8_t> toGlb() const;                         // buffer in the BIN chunk
  std::filesystem::path write(const std::string& name) const; // into gltftest::testDir(); .gltf or .glb

private:
  json withoutBuffer() const;
  std::vector<uint8_t> bytes_;
  json meshes_ = json::array(), materials_ = json::array(), nodes_ = json::array(), cameras_ = json::array();
  json accessors_ = json::array(), views_ = json::array(), animations_ = json::array();
};

// KHR_materials_unlit: the pixel is the base colour, whatever the lights (so tests know it exactly).
json unlitMaterial(const glm::vec4& color, const std::string& alphaMode = "OPAQUE", bool doubleSided = false);

// The rectangle [x0,x1] x [y0,y1] at height z, as 4 corners and 2 triangles. frontToPlusZ: counter-clockwise
// seen from +Z (glTF's front face), else clockwise (its back faces +Z).
struct Quad {
  std::vector<glm::vec3> positions;
  std::vector<uint16_t> indices;
};
Quad quadXY(float x0, float y0, float x1, float y1, float z, bool frontToPlusZ = true);

// glTF perspective camera (spec 3.10.3: the matrix with a = aspect, y = yfov) followed by Vulkan's viewport
// transform (x right, y DOWN, pixel centres at +0.5): a view-space point (camera looks down -Z) -> pixels.
// The aspect is the target's, W/H, as the renderer always uses it.
glm::vec2 projectPerspective(const glm::vec3& view, float yfov, int width, int height);

// sRGB transfer function (IEC 61966-2-1), linear -> encoded, both in [0, 1].
float srgbEncode(float linear);
// The byte an sRGB target should hold for linear value v (exact encode, then x255).
double srgbByte(float linear);

using Rgba8 = std::array<uint8_t, 4>;

// How far the point p lies inside the convex polygon (pixel coordinates, either winding): the distance to
// the nearest edge line, negative outside.
float insideDistance(const std::vector<glm::vec2>& polygon, const glm::vec2& p);

// Pixels tested against a convex polygon: a pixel whose centre is more than `margin` pixels inside must not
// be the background colour; more than `margin` outside, it must be exactly the background. Pixels within the
// margin of an edge are not judged (the rasterization rules decide those).
struct CoverageCheck {
  long inside = 0, outside = 0; // pixels judged
  long insideBackground = 0;    // inside but background: missing coverage
  long outsideDrawn = 0;        // outside but not background: coverage where none belongs
};
CoverageCheck checkCoverage(const Image& image, const std::vector<glm::vec2>& polygon,
                            const Rgba8& background, float margin = 1.0f);

bool isBackground(const Image& image, int x, int y, const Rgba8& background);

// The largest |stored byte - srgbByte(linear)| over R, G, B, among the pixels whose centres lie more than
// one pixel inside `polygon` (every pixel when it is empty); `pixels` counts them.
struct ColourError {
  double maxError = 0.0; // in bytes (1/255 units)
  long pixels = 0;
};
ColourError colourError(const Image& image, const glm::vec3& linear,
                        const std::vector<glm::vec2>& polygon = {});

} // namespace rtr::test::gltfgen
