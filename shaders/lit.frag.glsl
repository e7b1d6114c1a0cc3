#version 450
// Built-in "lit" pixel shader: per-pixel (Phong) evaluation of the shading equation, or pass-through of the
// colour computed per vertex (Gouraud) or per primitive (flat). Alpha mask mode discards (note §5.7 cutout);
// it is a specialization constant because a shader that may discard loses early depth testing.
// Texturing (note §6): the base colour texel (with its projector function and filter) and the detail
// texture scale c_diff; the emissive texture scales the emission, occlusion the ambient term, the normal
// texture perturbs n. Per-vertex and per-primitive colours are modulated by the base colour texel only.
#extension GL_GOOGLE_include_directive : require
#include "lib/shading.glsl"
#include "lib/texturing.glsl"
#include "lib/interface.glsl"
#include "lib/textures.glsl"

layout(location = 0) in vec3 vWorldPosition;
layout(location = 1) in vec3 vNormal;
layout(location = 2) in vec4 vColor;
layout(location = 3) in vec4 vUV;

layout(location = 0) out vec4 outColor;

void main() {
  vec4 texel = rtrHasTexture(kBaseColorSlot) ? rtrBaseColorTexel(vWorldPosition, vUV) : vec4(1.0);
  if (rtrHasTexture(kDetailSlot))
    texel.rgb = rtrApplyDetail(texel.rgb, texture(rtrDetailTexture, rtrSlotUv(kDetailSlot, vUV)).rgb);
  vec4 color;
  if (kShadingFrequency != 2) {
    color = vColor * texel; // already shaded per vertex or per primitive
  } else {
    vec4 vertexColor = (kVertexColor ? vColor : vec4(1.0)) * texel;
    if (kUnlit) {
      color = material.baseColor * vertexColor;
    } else {
      vec3 n = normalizeOrZero(vNormal); // zero where a zero scale collapsed it
      if (kDoubleSided && !gl_FrontFacing) n = -n; // single-sided back faces are culled
      if (rtrHasTexture(kNormalSlot)) {
        vec2 uv = rtrSlotUv(kNormalSlot, vUV);
        vec3 t = texture(rtrNormalTexture, uv).xyz * 2.0 - 1.0;
        t.xy *= textures.slot[kNormalSlot].row1.w;
        n = rtrPerturbNormal(n, dFdx(vWorldPosition), dFdy(vWorldPosition), dFdx(uv), dFdy(uv), t);
      }
      float occlusion = 1.0;
      if (rtrHasTexture(kOcclusionSlot))
        occlusion = 1.0 + textures.slot[kOcclusionSlot].row1.w *
                              (texture(rtrOcclusionTexture, rtrSlotUv(kOcclusionSlot, vUV)).r - 1.0);
      vec3 emission = material.emissive.rgb;
      if (rtrHasTexture(kEmissiveSlot))
        emission *= texture(rtrEmissiveTexture, rtrSlotUv(kEmissiveSlot, vUV)).rgb;
      color = vec4(shadeAllLights(vWorldPosition, n, vertexColor.rgb, occlusion, emission),
                   material.baseColor.a * vertexColor.a);
    }
  }
  if (kAlphaMask && color.a < material.Kd.w) discard;
  outColor = vec4(color.rgb, kAlphaBlend ? color.a : 1.0);
}
