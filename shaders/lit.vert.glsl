#version 450
// Built-in "lit" vertex shader: morphing and vertex blending (note §4.4-4.5, by variant), model and view
// transforms (§2.3.1), and per-vertex shading when the material asks for Gouraud (§2.3.2). The model
// transform is a per-instance stream, so an instanced draw (§3.4) and a draw per object (firstInstance =
// object index) read the same records.
// Outputs only what the chosen shading frequency needs (each varying costs setup work per triangle).
#extension GL_GOOGLE_include_directive : require
#include "lib/shading.glsl"
#include "lib/interface.glsl"
#include "lib/vertex_inputs.glsl"

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec4 inColor;
layout(location = 3) in vec2 inUV0;
// TEXCOORD_1 (gfx/vertex.h): read only when kUvSets == 2; other variants get a stride-0 stream here.
layout(location = 13) in vec2 inUV1;

layout(location = 0) out vec3 vWorldPosition; // Phong, flat (the geometry shader needs positions)
layout(location = 1) out vec3 vNormal;        // Phong, flat
layout(location = 2) out vec4 vColor;         // Gouraud: the shaded colour; Phong/flat: the vertex colour
layout(location = 3) out vec4 vUV;            // textured variants: uv0, uv1 (parameter space, note §6.1)

void main() {
  // Morph targets, then vertex blending (note §4.5, §4.4), then the model transform (unskinned variants);
  // every step folds away in the variants that do not use it.
  DeformedVertex v = rtrSkin(rtrMorph(inPosition, inNormal));
  vec4 world = rtrWorldPosition(v.position);
  vec3 n = rtrWorldNormal(v.normal);
  gl_Position = frame.viewProj * world;
  gl_PointSize = 1.0; // point-list topologies read it (the pipeline must not depend on the topology)
  if (kShadingFrequency == 1) {
    vec4 vertexColor = kVertexColor ? inColor : vec4(1.0);
    vColor = kUnlit ? material.baseColor * vertexColor
                    : vec4(shadeAllLights(world.xyz, normalizeOrZero(n), vertexColor.rgb), material.baseColor.a * vertexColor.a);
  } else {
    vNormal = n;
    if (kVertexColor) vColor = inColor;
  }
  // Projector functions and normal mapping need the position per pixel, so textured Gouraud draws pass it.
  if (kShadingFrequency != 1 || kTextures != 0) vWorldPosition = world.xyz;
  // Both UV sets; with one (kUvSets == 1) the second reads as the first, and lib/textures.glsl never looks.
  if (kTextures != 0) vUV = vec4(inUV0, kUvSets == 2 ? inUV1 : inUV0);
}
