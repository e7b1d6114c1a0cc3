#version 450
// Built-in "lit" pixel shader: per-pixel (Phong) evaluation of the shading equation, or pass-through of the
// colour computed per vertex (Gouraud) or per primitive (flat). Alpha mask mode discards (note §5.7 cutout).
#extension GL_GOOGLE_include_directive : require
#include "lib/shading.glsl"
#include "lib/interface.glsl"

layout(location = 0) in vec3 vWorldPosition;
layout(location = 1) in vec3 vNormal;
layout(location = 2) in vec4 vColor;
layout(location = 3) in vec2 vUv0;
layout(location = 4) flat in uint vObject;

layout(location = 0) out vec4 outColor;

void main() {
  ObjectData o = objects[vObject];
  if ((o.flags.x & RTR_FLAG_ALPHA_MASK) != 0u && vColor.a < o.emissive.w) discard;
  if (kShadingFrequency != 2 || (o.flags.x & RTR_FLAG_UNLIT) != 0u) {
    outColor = vColor;
    return;
  }
  vec3 n = normalize(vNormal);
  if (!gl_FrontFacing) n = -n; // only reached for double-sided materials: single-sided back faces are culled
  outColor = vec4(shadeAllLights(vWorldPosition, n, o, vColor.rgb), vColor.a);
}
