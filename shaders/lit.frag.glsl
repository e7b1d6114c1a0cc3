#version 450
// Built-in "lit" pixel shader: per-pixel (Phong) evaluation of the shading equation, or pass-through of the
// colour computed per vertex (Gouraud) or per primitive (flat). Alpha mask mode discards (note §5.7 cutout);
// it is a specialization constant because a shader that may discard loses early depth testing.
#extension GL_GOOGLE_include_directive : require
#include "lib/shading.glsl"
#include "lib/interface.glsl"

layout(location = 0) in vec3 vWorldPosition;
layout(location = 1) in vec3 vNormal;
layout(location = 2) in vec4 vColor;

layout(location = 0) out vec4 outColor;

void main() {
  vec4 color;
  if (kShadingFrequency != 2) {
    color = vColor; // already shaded per vertex or per primitive
  } else {
    vec4 vertexColor = kVertexColor ? vColor : vec4(1.0);
    if (kUnlit) {
      color = material.baseColor * vertexColor;
    } else {
      vec3 n = normalize(vNormal);
      if (kDoubleSided && !gl_FrontFacing) n = -n; // single-sided back faces are culled
      color = vec4(shadeAllLights(vWorldPosition, n, vertexColor.rgb), material.baseColor.a * vertexColor.a);
    }
  }
  if (kAlphaMask && color.a < material.Kd.w) discard;
  outColor = vec4(color.rgb, kAlphaBlend ? color.a : 1.0);
}
