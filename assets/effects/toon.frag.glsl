#version 450
// Cel shading: the diffuse term cos θ_i is quantised into three bands and the specular lobe cos^m θ_h
// into an on/off highlight, for each directional light; ambient as in the lit effect (note §5.5).
#include "lib/shading.glsl"
#include "lib/interface.glsl"

layout(location = 0) in vec3 vWorldPosition;
layout(location = 1) in vec3 vNormal;

layout(location = 0) out vec4 outColor;

void main() {
  vec3 n = normalize(vNormal);
  vec3 v = viewVector(vec4(frame.eye.xyz, kOrthographic ? 0.0 : 1.0), vWorldPosition);
  vec3 Lo = material.Ka.rgb;
  for (int k = 0; k < kLightCount; ++k) {
    vec3 l = lights[k].toLight.xyz;
    float cosThetaI = max(dot(n, l), 0.0);
    float band = cosThetaI > 0.6 ? 1.0 : cosThetaI > 0.2 ? 0.55 : 0.15;
    float cosThetaH = max(dot(n, normalize(l + v)), 0.0);
    float highlight = pow(cosThetaH, material.Ks.w) > 0.5 ? 1.0 : 0.0;
    vec3 cspec = material.Ks.rgb / ((material.Ks.w + 8.0) / (8.0 * RTR_PI)); // undo K_s: the plain c_spec
    Lo += (material.Kd.rgb * band + cspec * highlight) * lights[k].irradiance.rgb;
  }
  // A dark rim where the surface turns away from the viewer: the classic ink outline.
  if (dot(n, v) < 0.25) Lo *= 0.15;
  outColor = vec4(Lo, kAlphaBlend ? material.baseColor.a : 1.0);
}
