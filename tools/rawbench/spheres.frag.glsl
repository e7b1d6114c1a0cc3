#version 450
// Normalized Blinn-Phong plus ambient, one directional light, linear output (the sRGB target encodes).

layout(location = 0) in vec3 inWorldPos;
layout(location = 1) in vec3 inNormal;

// Fragment-stage part of the push-constant layout: bytes 80..95 eye.
layout(push_constant) uniform FragmentPush {
  layout(offset = 80) vec4 eye;
} pc;

layout(location = 0) out vec4 outColor;

const float kPi = 3.14159265358979;
const vec3 kLightDir = normalize(vec3(1.0, 1.0, 1.0));
const vec3 kLightIrradiance = vec3(1.0);
const vec3 kDiffuse = vec3(0.8, 0.3, 0.2);
const float kSpecular = 0.04;
const float kShininess = 32.0;

void main() {
  vec3 n = normalize(inNormal);
  vec3 v = normalize(pc.eye.xyz - inWorldPos);
  vec3 h = normalize(kLightDir + v);
  float nl = max(dot(n, kLightDir), 0.0);
  float nh = max(dot(n, h), 0.0);
  vec3 brdf = kDiffuse / kPi + (kShininess + 8.0) / (8.0 * kPi) * pow(nh, kShininess) * kSpecular;
  vec3 lo = brdf * kLightIrradiance * nl + 0.03 * kDiffuse;
  outColor = vec4(lo, 1.0);
}
