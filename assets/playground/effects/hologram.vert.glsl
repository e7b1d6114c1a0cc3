#version 450
// Hologram lattice, vertex stage: world position and the mesh's uv for the grid.
#include "lib/shading.glsl"
#include "lib/interface.glsl"
#include "lib/vertex_inputs.glsl"

layout(location = 0) in vec3 inPosition;
layout(location = 3) in vec2 inUv0;

layout(location = 0) out vec2 vUv;

void main() {
  vUv = inUv0;
  gl_Position = frame.viewProj * (inModel * vec4(inPosition, 1.0));
}
