// Vertex blending (note §4.4) and morph targets (§4.5) in the vertex stage of both backends, with
// expectations worked out here, independently of the renderer:
// - a skinned mesh whose joint matrices are a translation renders like the unskinned mesh moved by that
//   translation (LBS and DQS; the object's own transforms are ignored, as glTF requires);
// - a tube blended 50/50 between joints rotated ±90° about its axis: LBS collapses the cross-section where
//   the weights are equal (its projected width goes to 0; at weights 3/4, 1/4 it halves), DQS keeps it (the
//   candy-wrapper property of Kavan et al.);
// - a morph target with weight 1, 0.5 and -1 renders like the target shape, the midpoint and the opposite
//   built by hand; three targets with mixed weights (one taken from the mesh's defaults) likewise;
// - morphing comes before skinning;
// - DQS drops a joint's scale (documented), LBS keeps it;
// - bad skin data fails with one line.
// Geometry is chosen so the hand-computed positions are bit-identical to the shaders' (coordinates and
// deltas with few mantissa bits, weights 0, ±1/4, ±1/2, ±3/4, 1; joint matrices with entries 0, ±1 and
// short translations), so images agree to the shading's rounding: at most 1/255 per channel everywhere.
#include "core/image_io.h"
#include "render_fixture.h"
#include "scene/meshes.h"

#include <cmath>
#include <functional>
#include <glm/gtc/matrix_transform.hpp>

namespace rtr::test {
namespace {

constexpr float kPi = 3.14159265358979f;
// "At most one level per channel, on every pixel."
const GoldenRule kOneLevel{1.5 / 255, 0.0};

// A (cols x rows)-vertex grid in the XY plane, x and y in [-1, 1], facing +Z; normals fanned outward a
// little so the shading varies across it. Coordinates are multiples of 1/8 (exact in float).
scene::Mesh grid(int cols = 9, int rows = 5) {
  scene::Mesh m;
  m.name = "grid";
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < cols; ++i) {
      gfx::Vertex v;
      v.position = {-1.0f + 2.0f * float(i) / float(cols - 1), -1.0f + 2.0f * float(j) / float(rows - 1),
                    0.0f};
      v.normal = glm::normalize(glm::vec3(0.25f * v.position.x, 0.25f * v.position.y, 1.0f));
      m.vertices.push_back(v);
    }
  for (int j = 0; j + 1 < rows; ++j)
    for (int i = 0; i + 1 < cols; ++i) {
      const uint32_t a = uint32_t(j * cols + i), b = a + 1, c = a + uint32_t(cols), d = c + 1;
      m.indices.insert(m.indices.end(), {a, b, d, a, d, c});
    }
  scene::computeBounds(m);
  return m;
}

// A tube of radius r along x from -1 to 1: `rings` rings of `segments` vertices, radial normals.
scene::Mesh tube(float r, int rings, int segments) {
  scene::Mesh m;
  m.name = "tube";
  for (int i = 0; i < rings; ++i)
    for (int s = 0; s < segments; ++s) {
      const float a = 2.0f * kPi * float(s) / float(segments);
      gfx::Vertex v;
      v.position = {-1.0f + 2.0f * float(i) / float(rings - 1), r * std::cos(a), r * std::sin(a)};
      v.normal = {0.0f, std::cos(a), std::sin(a)};
      m.vertices.push_back(v);
    }
  for (int i = 0; i + 1 < rings; ++i)
    for (int s = 0; s < segments; ++s) {
      const uint32_t a = uint32_t(i * segments + s), b = uint32_t(i * segments + (s + 1) % segments);
      const uint32_t c = a + uint32_t(segments), d = b + uint32_t(segments);
      m.indices.insert(m.indices.end(), {a, b, d, a, d, c});
    }
  scene::computeBounds(m);
  return m;
}

scene::Scene sceneWith(scene::Mesh mesh, const scene::Material& material) {
  scene::Scene s;
  s.meshes.push_back(std::move(mesh));
  s.materials.push_back(material);
  scene::Object o;
  o.name = "subject";
  o.mesh = 0;
  o.material = 0;
  s.objects.push_back(o);
  scene::DirectionalLight l;
  l.toLight = glm::normalize(glm::vec3(0.3f, 0.5f, 1.0f));
  l.irradiance = glm::vec3(2.5f);
  s.lights.push_back(l);
  scene::Camera c; // oblique, so depth (z) changes show in the silhouette as well as in the shading
  c.cameraToWorld =
      glm::inverse(glm::lookAt(glm::vec3(0.9f, 1.1f, 2.8f), glm::vec3(0.0f), glm::vec3(0, 1, 0)));
  s.cameras.push_back(c);
  s.clearColor = glm::vec4(0.1f, 0.0f, 0.1f, 1.0f);
  return s;
}

scene::Material litMaterial() {
  scene::Material m;
  m.baseColor = {0.8f, 0.6f, 0.3f, 1.0f};
  m.specular = glm::vec3(0.3f);
  m.doubleSided = true; // the back of a deformed sheet may face the camera
  return m;
}

glm::mat4 translationMatrix(glm::vec3 t) {
  glm::mat4 m(1.0f);
  m[3] = glm::vec4(t, 1.0f);
  return m;
}

// 90° about z, exactly (entries 0 and ±1), then a translation.
glm::mat4 quarterTurnZThen(glm::vec3 t) {
  glm::mat4 m(0.0f);
  m[0] = {0, 1, 0, 0};
  m[1] = {-1, 0, 0, 0};
  m[2] = {0, 0, 1, 0};
  m[3] = glm::vec4(t, 1.0f);
  return m;
}

class Skinning : public BackendRenderTest {};
RTR_ON_BOTH_BACKENDS(Skinning);

using RenderFn = std::function<Image(const scene::Scene&)>;

void expectSkinnedTranslationEqualsStatic(scene::SkinningMethod method, const RenderFn& render) {
  const glm::vec3 t(0.375f, -0.25f, 0.125f);
  scene::Scene moved = sceneWith(grid(), litMaterial());
  moved.objects[0].transforms = {translationMatrix(t)};
  const Image expected = render(moved);

  // Joints 0 and 1 carry the translation; joint 2 is wild but always has weight 0. Vertices alternate
  // between joints 0 and 1, so the palette index matters.
  scene::Scene skinned = sceneWith(grid(), litMaterial());
  scene::Mesh& mesh = skinned.meshes[0];
  for (size_t v = 0; v < mesh.vertices.size(); ++v) {
    const uint16_t j = uint16_t(v % 2);
    mesh.joints.push_back({j, 2, 2, 2});
    mesh.weights.push_back({1.0f, 0.0f, 0.0f, 0.0f});
  }
  scene::Skin skin;
  skin.name = "two";
  skin.jointMatrices = {translationMatrix(t), translationMatrix(t),
                        glm::scale(glm::rotate(glm::mat4(1.0f), 1.0f, glm::vec3(1, 2, 3)), glm::vec3(3.0f))};
  skinned.skins.push_back(skin);
  skinned.objects[0].skin = 0;
  skinned.objects[0].skinning = method;
  // Ignored for a skinned object (glTF): a far-away transform, twice (instancing: one draw).
  skinned.objects[0].transforms = {translationMatrix({5, 0, 0}), translationMatrix({-5, 0, 0})};
  const Image actual = render(skinned);
  EXPECT_TRUE(
      imagesMatch(expected, actual, method == scene::SkinningMethod::Linear ? "lbs" : "dqs", kOneLevel));
}

TEST_P(Skinning, TranslatedJointsRenderLikeTheStaticMeshTranslated) {
  auto render = [&](const scene::Scene& s) { return renderOk(s, smallFrame()); };
  expectSkinnedTranslationEqualsStatic(scene::SkinningMethod::Linear, render);
  expectSkinnedTranslationEqualsStatic(scene::SkinningMethod::DualQuaternion, render);
}

// The candy wrapper. A tube of radius 0.3 along x, 9 rings at x = -1, -0.75, ..., 1; ring x has weights
// (1 - t, t) on joints rotated +90° and -90° about x, t = (x + 1)/2. Orthographic view from +z at 100 px per
// unit, columns centred on x = c/100 - 1.6, rows on y = 0.9 - (r + 0.5)/100.
// - LBS blends the matrices: (1-t) R(90°) + t R(-90°) = (1 - 2t) R(90°), a rotation scaled by |x|: the
//   cross-section's projected width is 2 · 0.3 · |x| (60 px at x = -1, 30 px at x = -0.5, 0 at x = 0).
// - DQS blends the rotations: the ring turns by 90° (1 - 2t) and keeps its radius: 60 px at every ring.
// The 32-gon is symmetric under 45° turns and has vertices at the top and bottom, so the ring columns'
// extents are exactly ±0.3 · scale (within a pixel). Unlit, because LBS's collapsed ring has no normal.
struct WrapperWidths {
  int end, quarter, centre; // covered pixels in the columns of x = -0.99 (by the end ring), -0.5, 0
};

// Also writes the picture to test-output/skinning/<name>.png for a person to look at.
WrapperWidths measureWrapper(scene::SkinningMethod method, const RenderFn& render, const std::string& name) {
  scene::Material unlit;
  unlit.unlit = true;
  unlit.doubleSided = true;
  unlit.baseColor = {1.0f, 1.0f, 1.0f, 1.0f};
  scene::Scene s = sceneWith(tube(0.3f, 9, 32), unlit);
  scene::Mesh& mesh = s.meshes[0];
  for (const auto& v : mesh.vertices) {
    const float t = (v.position.x + 1.0f) / 2.0f;
    mesh.joints.push_back({0, 1, 0, 0});
    mesh.weights.push_back({1.0f - t, t, 0.0f, 0.0f});
  }
  scene::Skin skin;
  skin.jointMatrices = {glm::rotate(glm::mat4(1.0f), kPi / 2, glm::vec3(1, 0, 0)),
                        glm::rotate(glm::mat4(1.0f), -kPi / 2, glm::vec3(1, 0, 0))};
  s.skins.push_back(skin);
  s.objects[0].skin = 0;
  s.objects[0].skinning = method;
  scene::Camera& c = s.cameras[0];
  c.projection = scene::ProjectionType::Orthographic;
  c.left = -1.605f, c.right = 1.595f, c.bottom = -0.9f, c.top = 0.9f;
  c.cameraToWorld = translationMatrix({0, 0, 5});
  s.clearColor = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
  const Image image = render(s);
  const auto dir = testOutputDir() / "skinning";
  std::filesystem::create_directories(dir);
  EXPECT_TRUE(writeImage(dir / (name + ".png"), image).ok());
  auto width = [&](float x) {
    const int col = int(std::lround((x + 1.6f) * 100.0f));
    int covered = 0;
    for (int y = 0; y < image.height; ++y) covered += image.u8[image.index(col, y, 0)] > 128;
    return covered;
  };
  if (image.width != 320 || image.height != 180) return {-1, -1, -1};
  return {width(-0.99f), width(-0.5f), width(0.0f)};
}

TEST_P(Skinning, LinearBlendCollapsesTheCandyWrapperAndDualQuaternionsKeepIt) {
  auto render = [&](const scene::Scene& s) { return renderOk(s, smallFrame()); };
  const std::string backend = backendName(GetParam());
  const WrapperWidths lbs =
      measureWrapper(scene::SkinningMethod::Linear, render, "candy-wrapper-lbs-" + backend);
  const WrapperWidths dqs =
      measureWrapper(scene::SkinningMethod::DualQuaternion, render, "candy-wrapper-dqs-" + backend);
  // Near the end ring: column 61 (x = -0.99, inside the first segment) rather than the end's own edge
  // column. LBS's width there is 60 · 0.99 = 59.4 px; DQS's ring is turned by 89.1°, not a symmetry of the
  // 32-gon, so its extent is 60 · cos(< π/32) >= 59.7 px.
  EXPECT_NEAR(lbs.end, 60, 2);
  EXPECT_NEAR(dqs.end, 60, 2);
  EXPECT_NEAR(lbs.quarter, 30, 1) << "LBS at weights (3/4, 1/4): the cross-section shrinks to half";
  EXPECT_NEAR(dqs.quarter, 60, 1) << "DQS at weights (3/4, 1/4): turned by 45°, full width";
  EXPECT_LE(lbs.centre, 2) << "LBS at weights (1/2, 1/2): the ring collapses onto the axis";
  EXPECT_NEAR(dqs.centre, 60, 1) << "DQS at weights (1/2, 1/2): unturned, full width";
}

// A morph target on the grid (multiples of 1/16 and 1/64: exact after any weight used here). Interior
// vertices bulge toward the camera and slide sideways; normals tilt with the bulge.
scene::MorphTarget bulge(const scene::Mesh& m, float sx, float sy) {
  scene::MorphTarget t;
  for (const auto& v : m.vertices) {
    const float inside = (std::abs(v.position.x) < 0.9f && std::abs(v.position.y) < 0.9f) ? 1.0f : 0.0f;
    t.position.push_back(inside * glm::vec3(sx * v.position.y, sy * v.position.x, 0.5f));
    t.normal.push_back(inside * glm::vec3(0.25f * v.position.x, -0.25f * v.position.y, 0.0f));
  }
  return t;
}

// The grid moved by Σ w_k targets, built by hand: p = p0 + Σ w_k Δp_k, n = normalize(n0 + Σ w_k Δn_k).
scene::Mesh morphedByHand(const scene::Mesh& base, const std::vector<scene::MorphTarget>& targets,
                          const std::vector<float>& weights) {
  scene::Mesh m = base;
  for (size_t v = 0; v < m.vertices.size(); ++v) {
    glm::vec3 p = base.vertices[v].position, n = base.vertices[v].normal;
    for (size_t k = 0; k < targets.size(); ++k) {
      p += weights[k] * targets[k].position[v];
      n += weights[k] * targets[k].normal[v];
    }
    m.vertices[v].position = p;
    m.vertices[v].normal = glm::normalize(n);
  }
  scene::computeBounds(m);
  return m;
}

TEST_P(Skinning, MorphTargetWeightsOneHalfAndMinusOneRenderLikeTheShapesBuiltByHand) {
  const scene::Mesh base = grid();
  const std::vector<scene::MorphTarget> targets = {bulge(base, 0.125f, 0.0625f)};
  const glm::mat4 model = glm::rotate(glm::mat4(1.0f), 0.4f, glm::vec3(0, 1, 0)); // after the morph
  for (float w : {1.0f, 0.5f, -1.0f}) {
    scene::Scene byHand = sceneWith(morphedByHand(base, targets, {w}), litMaterial());
    byHand.objects[0].transforms = {model};
    const Image expected = renderOk(byHand, smallFrame());
    scene::Scene morphed = sceneWith(base, litMaterial());
    morphed.meshes[0].morphTargets = targets;
    morphed.objects[0].morphWeights = {w};
    morphed.objects[0].transforms = {model};
    const Image actual = renderOk(morphed, smallFrame());
    EXPECT_TRUE(imagesMatch(expected, actual, "weight " + std::to_string(w), kOneLevel));
  }
}

TEST_P(Skinning, ThreeMorphTargetsWithMixedWeightsAndADefault) {
  const scene::Mesh base = grid();
  scene::MorphTarget third; // a shear in y, positions only
  for (const auto& v : base.vertices) third.position.push_back({0.0f, 0.25f * v.position.x, 0.0f});
  std::vector<scene::MorphTarget> targets = {bulge(base, 0.125f, 0.0f), bulge(base, 0.0f, 0.25f), third};
  scene::Scene morphed = sceneWith(base, litMaterial());
  morphed.meshes[0].morphTargets = targets;
  morphed.meshes[0].defaultWeights = {0.0f, 0.0f, 0.75f};
  morphed.objects[0].morphWeights = {0.75f, -0.5f}; // the third weight is the mesh's default
  const Image actual = renderOk(morphed, smallFrame());
  targets[2].normal.assign(base.vertices.size(), glm::vec3(0.0f));
  const Image expected =
      renderOk(sceneWith(morphedByHand(base, targets, {0.75f, -0.5f, 0.75f}), litMaterial()), smallFrame());
  EXPECT_TRUE(imagesMatch(expected, actual, "three targets", kOneLevel));
}

// skin(morph(p)) = M (p + Δ): with a quarter turn in M, the other order (M p + Δ) would put the bulge's
// sideways slide on the other axis. LBS with an exact matrix is exact; DQS turns by a quaternion with
// entries √½, so its positions differ from the matrix's by rounding: a few edge pixels may differ.
TEST_P(Skinning, MorphingComesBeforeSkinning) {
  const scene::Mesh base = grid();
  const std::vector<scene::MorphTarget> targets = {bulge(base, 0.25f, 0.0f)};
  const glm::mat4 joint = quarterTurnZThen({0.25f, 0.125f, 0.0f});
  scene::Scene byHand = sceneWith(morphedByHand(base, targets, {1.0f}), litMaterial());
  byHand.objects[0].transforms = {joint};
  const Image expected = renderOk(byHand, smallFrame());
  for (auto method : {scene::SkinningMethod::Linear, scene::SkinningMethod::DualQuaternion}) {
    scene::Scene s = sceneWith(base, litMaterial());
    scene::Mesh& mesh = s.meshes[0];
    mesh.morphTargets = targets;
    mesh.joints.assign(mesh.vertices.size(), glm::u16vec4(0));
    mesh.weights.assign(mesh.vertices.size(), glm::vec4(1, 0, 0, 0));
    scene::Skin skin;
    skin.jointMatrices = {joint};
    s.skins.push_back(skin);
    s.objects[0].skin = 0;
    s.objects[0].skinning = method;
    s.objects[0].morphWeights = {1.0f};
    const Image actual = renderOk(s, smallFrame());
    const bool lbs = method == scene::SkinningMethod::Linear;
    EXPECT_TRUE(
        imagesMatch(expected, actual, lbs ? "lbs" : "dqs", lbs ? kOneLevel : GoldenRule{2.0 / 255, 0.001}));
  }
}

// The documented limit of DQS: a joint matrix's scale is dropped (dual quaternions are rigid), while LBS
// applies it. Joint = T · S(2): DQS must render like the grid moved by T alone, LBS like the grid under T ·
// S.
TEST_P(Skinning, DualQuaternionsDropJointScaleLinearBlendKeepsIt) {
  const glm::vec3 t(0.25f, -0.125f, -1.0f);
  const glm::mat4 joint = glm::scale(translationMatrix(t), glm::vec3(2.0f));
  for (auto method : {scene::SkinningMethod::Linear, scene::SkinningMethod::DualQuaternion}) {
    const bool lbs = method == scene::SkinningMethod::Linear;
    scene::Scene byHand = sceneWith(grid(), litMaterial());
    byHand.objects[0].transforms = {lbs ? joint : translationMatrix(t)};
    const Image expected = renderOk(byHand, smallFrame());
    scene::Scene s = sceneWith(grid(), litMaterial());
    scene::Mesh& mesh = s.meshes[0];
    mesh.joints.assign(mesh.vertices.size(), glm::u16vec4(0));
    mesh.weights.assign(mesh.vertices.size(), glm::vec4(1, 0, 0, 0));
    scene::Skin skin;
    skin.jointMatrices = {joint};
    s.skins.push_back(skin);
    s.objects[0].skin = 0;
    s.objects[0].skinning = method;
    const Image actual = renderOk(s, smallFrame());
    EXPECT_TRUE(
        imagesMatch(expected, actual, lbs ? "lbs keeps the scale" : "dqs drops the scale", kOneLevel));
  }
}

TEST_P(Skinning, BadSkinDataFailsWithOneLine) {
  scene::Scene s = sceneWith(grid(), litMaterial());
  scene::Mesh& mesh = s.meshes[0];
  mesh.joints.assign(mesh.vertices.size(), glm::u16vec4(0, 3, 0, 0));
  mesh.weights.assign(mesh.vertices.size(), glm::vec4(0.5f, 0.5f, 0, 0));
  scene::Skin skin;
  skin.name = "arm";
  skin.jointMatrices = {glm::mat4(1.0f), glm::mat4(1.0f)};
  s.skins.push_back(skin);
  s.objects[0].skin = 0;
  auto r = renderer().render(s, smallFrame());
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message,
            "object 'subject': mesh 'grid' uses joint 3 but skin 'arm' has 2 joint matrices");

  s.objects[0].skin = 1;
  r = renderer().render(s, smallFrame());
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "object 'subject' names skin 1, which does not exist");

  scene::Scene m = sceneWith(grid(), litMaterial());
  m.meshes[0].morphTargets.push_back({{glm::vec3(0.0f)}, {}});
  r = renderer().render(m, smallFrame());
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(
      r.error().message,
      "object 'subject': mesh 'grid': morph target 0 has 1 position and 0 normal deltas for 45 vertices");
}

} // namespace
} // namespace rtr::test
