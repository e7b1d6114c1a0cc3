#version 450
// Built-in "lit" vertex shader: model and view transforms (note §2.3.1), and per-vertex shading when the
// material asks for Gouraud (§2.3.2). gl_InstanceIndex selects the object record, so an instanced draw
// (§3.4) and a draw per object (firstInstance = object index) read the same data.
#extension GL_GOOGLE_include_directive : require
#include "lib/shading.glsl"
#include "lib/interface.glsl"

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec4 inColor;
layout(location = 3) in vec2 inUv0;

layout(location = 0) out vec3 vWorldPosition;
layout(location = 1) out vec3 vNormal;
layout(location = 2) out vec4 vColor; // Phong: base colour; Gouraud/unlit: the shaded colour
layout(location = 3) out vec2 vUv0;
layout(location = 4) flat out uint vObject;

void main() {
  ObjectData o = objects[gl_InstanceIndex];
  vec4 world = o.model * vec4(inPosition, 1.0);
  vWorldPosition = world.xyz;
  vNormal = mat3(o.normalMatrix) * inNormal;
  vUv0 = inUv0;
  vObject = uint(gl_InstanceIndex);
  vec4 base = o.baseColor * inColor;
  if (kShadingFrequency == 1 && (o.flags.x & RTR_FLAG_UNLIT) == 0u)
    vColor = vec4(shadeAllLights(world.xyz, normalize(vNormal), o, base.rgb), base.a);
  else
    vColor = base;
  gl_Position = frame.viewProj * world;
}
