#version 450
// Exploded faces, pixel stage: normalized Blinn-Phong with the face normal from the geometry shader
// (note §5.5); a shard seen from behind (its inside, through the gaps) is shaded with the flipped normal
// and darkened, so inside and outside read apart.
#include "lib/shading.glsl"
#include "lib/interface.glsl"

layout(location = 0) in vec3 gWorldPosition;
layout(location = 1) in vec3 gNormal;

layout(location = 0) out vec4 outColor;

void main() {
  vec3 n = normalize(gNormal);
  if (!gl_FrontFacing) n = -n;
  vec3 Lo = shadeAllLights(gWorldPosition, n, vec3(1.0));
  if (!gl_FrontFacing) Lo *= vec3(0.35, 0.4, 0.6);
  outColor = vec4(Lo, 1.0);
}
