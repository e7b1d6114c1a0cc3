#version 450
// Exploded faces, vertex stage: to world space only; the geometry shader does the rest.
#include "lib/shading.glsl"
#include "lib/interface.glsl"
#include "lib/vertex_inputs.glsl"

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;

layout(location = 0) out vec3 vWorldPosition;
layout(location = 1) out vec3 vNormal;

void main() {
  vec4 world = inModel * vec4(inPosition, 1.0);
  vWorldPosition = world.xyz;
  vNormal = rtrWorldNormal(inNormal);
  gl_Position = frame.viewProj * world;
}
