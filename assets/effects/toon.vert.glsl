#version 450
// Example effect (note §3.8): a cel-shaded material written against the engine interface.
// The interface (frame block, lights, objects, the material push constants and the specialization
// constants) comes from the embedded shader library, so an effect needs no set-up code of its own.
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
  gl_PointSize = 1.0;
}
