#pragma once
// The scene as the renderers see it: meshes, materials, objects placed by model transforms (note §2.3.1),
// cameras, directional lights (§5.2) and an ambient term. Both backends consume exactly this.
// Loaders (scene/load.h): parseSceneJson (rtr JSON), importGltf (glTF 2.0), loadScene picks by extension.
#include "core/texture_image.h"
#include "gfx/pipeline_desc.h"
#include "gfx/sampler_desc.h"
#include "gfx/vertex.h"
#include "scene/animation.h"

#include <array>
#include <cstdint>
#include <filesystem>
#include <glm/gtc/type_precision.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <optional>
#include <string>
#include <vector>

namespace rtr::scene {

// Morphing (note §4.5): per-vertex offsets added with a weight, p = p_0 + Σ_k w_k Δp_k.
struct MorphTarget {
  std::vector<glm::vec3> position; // Δp per vertex (empty: the target does not move positions)
  std::vector<glm::vec3> normal;   // Δn per vertex (empty: normals unchanged)
};

struct Mesh {
  std::string name;
  std::vector<gfx::Vertex> vertices;
  std::vector<uint32_t> indices; // empty: non-indexed, vertices taken in order
  gfx::PrimitiveTopology topology = gfx::PrimitiveTopology::TriangleList;
  glm::vec3 boundsMin{0.0f}, boundsMax{0.0f}; // model-space AABB of the vertices (rest pose)
  // Vertex blending (§4.4): per vertex up to four joints (indices into the Skin's joint list) and their
  // weights, summing to 1. Both empty: not skinned.
  std::vector<glm::u16vec4> joints;
  std::vector<glm::vec4> weights;
  std::vector<glm::vec2> uv1; // TEXCOORD_1 per vertex (empty: the mesh has one UV set; uv1 reads as uv0)
  std::vector<MorphTarget> morphTargets;
  std::vector<float> defaultWeights; // one per morph target (glTF mesh.weights), else zeros
};

// Where the shading equation is evaluated (note §2.3.2, §5.5.1).
enum class ShadingFrequency : uint8_t {
  Flat,    // per primitive: the geometry shader shades once per triangle with its face normal
  Gouraud, // per vertex: the vertex shader shades, the rasterizer interpolates the colour
  Phong,   // per pixel: the normal is interpolated and the pixel shader shades (default)
  Count
};

// glTF's alpha modes (note §5.7): opaque, cutout by threshold (discard), or blended with "over"; and
// alpha to coverage (rtr scene files only): the pixel's alpha becomes the fraction of its MSAA samples
// covered, an order-independent cutout with soft edges (at 1 sample it is a threshold at alpha 0.5).
enum class AlphaMode : uint8_t { Opaque, Mask, Blend, Coverage, Count };

// A texture (note §6): texel data with its mip chain. Both backends sample the same bytes, every level.
// How the levels beyond 0 are made: already in `image` (CPU filter, chosen when the texture was read), or
// by vkCmdBlitImage on the Vulkan backend (Gpu; the CPU backend then builds the box-filtered chain itself,
// which tests/vk shows equal to the blit's within 1/255), or none (level 0 only).
enum class MipSource : uint8_t { Image, Gpu, None, Count };

struct Texture {
  std::string name;
  TextureImage image; // layers: 1 (2D), 6 (cube, faces +X -X +Y -Y +Z -Z), n (2D array)
  MipSource mips = MipSource::Image;
  // Summed-area tables (TextureFilter::SummedArea): the value subtracted from every texel before summing
  // (the source's mean, so the partial sums stay small and keep their precision); the filter adds it back.
  glm::vec4 tableOffset{0.0f};
};

// The texture units of the built-in lit effect. BaseColor and Emissive hold sRGB colour data, the others
// linear data (glTF 2.0 §3.9.3). Detail: a second, repeated colour texture modulating the base colour
// (note §6.2.1 "detail textures").
enum class TextureSlotId : uint8_t { BaseColor, Emissive, Occlusion, Normal, Detail, Count };
inline constexpr int kTextureSlots = int(TextureSlotId::Count);

// One texture unit of a material: which texture, how it is sampled, and the corresponder function that
// maps the mesh's parameter space (u, v) to texture space: uv' = transform · (u, v, 1) (note §6.1; glTF's
// KHR_texture_transform maps onto it).
struct TextureSlot {
  int texture = -1;          // index into Scene::textures; -1: unit unused
  gfx::SamplerDesc sampler;  // the defaults are glTF's (linear, trilinear, repeat)
  int texCoord = 0;          // the mesh's UV set (TEXCOORD_n)
  glm::mat3 transform{1.0f}; // affine in the last column: (offset) · rotation · scale
  float scale = 1.0f;        // Normal: normal scale; Occlusion: strength; others unused
  bool operator==(const TextureSlot&) const = default;
};

// Projector functions (note §6.1): how the base colour texture's (u, v) are made. Uv reads the mesh's
// texture coordinates; the others compute them per pixel from the surface position in projector space
// (Material::projectorMatrix · world position).
enum class Projector : uint8_t { Uv, Planar, Spherical, Cylindrical, Cube, Count };

// How the base colour texture is filtered beyond the sampler (note §6.2): the sampler alone (Hardware),
// bicubic from 16 texels in the shader (magnification, §6.2.1), a signed distance field whose 0.5
// contour is the edge (§6.2.1 SDF text), or a summed-area table (the texture is the SAT, §6.2.2).
enum class TextureFilter : uint8_t { Hardware, Bicubic, DistanceField, SummedArea, Count };

struct Material {
  std::string name;
  // Built-in effect name ("lit", "unlit") or an effect file path (resolved, absolute). Effects carry the
  // shaders and the pipeline state; the material's alpha mode and doubleSided adjust blend and cull.
  std::string effect = "lit";
  glm::vec4 baseColor{0.8f, 0.8f, 0.8f, 1.0f}; // c_diff (linear RGB) and alpha
  glm::vec3 specular{0.04f};                   // c_spec (linear RGB)
  float shininess = 32.0f;                     // m in (m+8)/(8π) cos^m θ_h
  glm::vec3 emissive{0.0f};                    // added to L_o
  ShadingFrequency shading = ShadingFrequency::Phong;
  AlphaMode alphaMode = AlphaMode::Opaque;
  float alphaCutoff = 0.5f; // AlphaMode::Mask: fragments with alpha < cutoff are discarded
  bool doubleSided = false; // false: back faces culled
  bool unlit = false;       // KHR_materials_unlit: L_o = base colour
  // Texturing (note §6): base colour texture ⊗ baseColor, emissive texture ⊗ emissive, occlusion scales the
  // ambient term, the normal texture perturbs n in a tangent frame built from the position and uv
  // derivatives, the detail texture modulates the base colour (×2, so a 0.5 grey detail is neutral).
  std::array<TextureSlot, kTextureSlots> textures{};
  Projector projector = Projector::Uv;
  glm::mat4 projectorMatrix{1.0f}; // world -> projector space (Projector other than Uv)
  TextureFilter filter = TextureFilter::Hardware;
  const TextureSlot& slot(TextureSlotId id) const { return textures[size_t(id)]; }
  TextureSlot& slot(TextureSlotId id) { return textures[size_t(id)]; }
};

struct Object {
  std::string name;
  int mesh = -1;     // index into Scene::meshes
  int material = -1; // index into Scene::materials
  // Model transform(s) to world. More than one: the mesh is drawn instanced (note §3.4), one draw call.
  std::vector<glm::mat4> transforms{glm::mat4(1.0f)};
  int node = -1; // index into Scene::nodes: poseAt() sets transforms = {world(node)}
  // Index into Scene::skins: the mesh's vertices are blended by that skin's joint matrices (which are in
  // world space), and the object's own transform is not applied (glTF 2.0 §3.7.3.3).
  int skin = -1;
  SkinningMethod skinning = SkinningMethod::Linear;
  std::vector<float> morphWeights; // current weights, one per morph target of the mesh (poseAt() sets them)
};

enum class ProjectionType : uint8_t { Perspective, Orthographic };

struct Camera {
  std::string name;
  ProjectionType projection = ProjectionType::Perspective;
  float yfov = 0.785398163f;   // perspective: vertical field of view, radians
  std::optional<float> aspect; // perspective: width/height; absent = the target's
  float znear = 0.1f;          // both: distance to the near plane (> 0 for perspective)
  float zfar = 100.0f;         // both: distance to the far plane
  // orthographic: view volume in camera space (x: left..right, y: bottom..top). glTF's xmag/ymag
  // become -xmag..xmag, -ymag..ymag.
  float left = -1.0f, right = 1.0f, bottom = -1.0f, top = 1.0f;
  glm::mat4 cameraToWorld{1.0f}; // camera looks down its -Z, +Y up (right-handed)
};

struct DirectionalLight {
  std::string name;
  glm::vec3 toLight{0.0f, 1.0f, 0.0f}; // l: unit vector pointing TOWARD the light (note §5.2)
  glm::vec3 irradiance{1.0f};          // E_L, linear RGB, measured perpendicular to l
};

struct Scene {
  std::filesystem::path source; // the file it came from (for messages)
  std::vector<Mesh> meshes;
  std::vector<Material> materials;
  std::vector<Object> objects;
  std::vector<Camera> cameras;
  std::vector<DirectionalLight> lights;
  std::vector<Node> nodes; // the transform hierarchy (glTF nodes; JSON objects with a parent)
  std::vector<Skin> skins;
  std::vector<Animation> animations;
  std::vector<Texture> textures;
  glm::vec3 ambient{0.03f};            // ambient term: L_o += ambient ⊗ c_diff
  std::optional<glm::vec4> clearColor; // linear RGBA; absent = the command's --clear or its default
  std::vector<std::string> warnings;   // non-fatal notes from loading (e.g. textures not yet supported)
};

} // namespace rtr::scene
