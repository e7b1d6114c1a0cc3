// Set 1 of the engine interface (gfx/shader_interface.h): one descriptor set per material with the texture
// slots of the built-in lit effect, and the GLSL-only part of its texturing (sampling with implicit
// derivatives). The pure functions are in texturing.glsl, shared with the CPU reference.
// Include after interface.glsl (the k* specialization constants) and texturing.glsl.
#ifndef RTR_TEXTURES_GLSL
#define RTR_TEXTURES_GLSL

layout(set = 1, binding = 0) uniform sampler2D rtrBaseColorTexture;
layout(set = 1, binding = 1) uniform sampler2D rtrEmissiveTexture;
layout(set = 1, binding = 2) uniform sampler2D rtrOcclusionTexture;
layout(set = 1, binding = 3) uniform sampler2D rtrNormalTexture;
layout(set = 1, binding = 4) uniform sampler2D rtrDetailTexture;
layout(set = 1, binding = 5) uniform samplerCube rtrCubeTexture; // base colour, cube-map projector

struct TextureSlotData {
  vec4 row0; // texture matrix row 0; w: UV set
  vec4 row1; // texture matrix row 1; w: scale (normal scale, occlusion strength)
};
layout(set = 1, binding = 6, std140) uniform TextureBlock {
  TextureSlotData slot[5];
  mat4 projector; // world -> projector space
  vec4 size;      // base colour level 0: xy size in texels, zw 1 / size
  vec4 tableOffset; // summed-area table: the mean subtracted from every texel before summing
} textures;

const int kBaseColorSlot = 0, kEmissiveSlot = 1, kOcclusionSlot = 2, kNormalSlot = 3, kDetailSlot = 4;
bool rtrHasTexture(int slot) { return (kTextures & (1 << slot)) != 0; }

// The slot's corresponder: its UV set through its texture matrix. uvs = (uv0, uv1).
vec2 rtrSlotUv(int slot, vec4 uvs) {
  vec2 uv = (kUvSets == 2 && textures.slot[slot].row0.w > 0.5) ? uvs.zw : uvs.xy;
  return rtrTextureTransform(textures.slot[slot].row0, textures.slot[slot].row1, uv);
}

// Base colour (u, v): the mesh's coordinates or a projector function of the world position (note §6.1),
// then the slot's texture matrix.
vec2 rtrBaseColorUv(vec3 worldPosition, vec4 uvs) {
  if (kProjector == 0) return rtrSlotUv(kBaseColorSlot, uvs);
  vec3 p = (textures.projector * vec4(worldPosition, 1.0)).xyz;
  vec2 uv = kProjector == 1 ? rtrPlanarProjector(p) : kProjector == 2 ? rtrSphericalProjector(p)
                                                                      : rtrCylindricalProjector(p);
  return rtrTextureTransform(textures.slot[kBaseColorSlot].row0, textures.slot[kBaseColorSlot].row1, uv);
}

// Bicubic (note §6.2.1): 4x4 texels around the sample, each fetched at its centre through the sampler (so
// the slot's address modes apply, and a linear filter at a texel centre returns the texel), weighted by
// Catmull-Rom. Level 0 only: meant for magnification.
vec4 rtrSampleBicubic(vec2 uv) {
  vec2 x = uv * textures.size.xy - 0.5;
  vec2 i = floor(x);
  vec4 wx = rtrCatmullRomWeights(x.x - i.x), wy = rtrCatmullRomWeights(x.y - i.y);
  vec4 sum = vec4(0.0);
  for (int r = 0; r < 4; ++r) {
    vec4 row = vec4(0.0);
    for (int c = 0; c < 4; ++c)
      row += wx[c] * textureLod(rtrBaseColorTexture, (i + vec2(c - 1, r - 1) + 0.5) * textures.size.zw, 0.0);
    sum += wy[r] * row;
  }
  return sum;
}

// Summed-area table (note §6.2.2): the texture holds the table (level 0, linear filter; see
// core/texture_procedural.h for its layout); the pixel's footprint is the axis-aligned box spanned by the
// uv derivatives, at least one texel wide.
vec4 rtrSampleSummedArea(vec2 uv) {
  vec2 du = abs(dFdx(uv)), dv = abs(dFdy(uv));
  vec2 halfSize = 0.5 * max(vec2(du.x + dv.x, du.y + dv.y) * textures.size.xy, vec2(1.0));
  // The box is clipped to the texture (a table does not repeat): its corners lie in [0, size], and the
  // table value of all texels below a texel-space corner c lives at the centre of texel c - 1 (corner 0
  // reads the sampler's transparent-black border: the empty sum).
  vec2 lo = clamp(uv * textures.size.xy - halfSize, vec2(0.0), textures.size.xy);
  vec2 hi = clamp(uv * textures.size.xy + halfSize, vec2(0.0), textures.size.xy);
  vec4 s11 = textureLod(rtrBaseColorTexture, (hi - 0.5) * textures.size.zw, 0.0);
  vec4 s01 = textureLod(rtrBaseColorTexture, (vec2(lo.x, hi.y) - 0.5) * textures.size.zw, 0.0);
  vec4 s10 = textureLod(rtrBaseColorTexture, (vec2(hi.x, lo.y) - 0.5) * textures.size.zw, 0.0);
  vec4 s00 = textureLod(rtrBaseColorTexture, (lo - 0.5) * textures.size.zw, 0.0);
  float area = max((hi.x - lo.x) * (hi.y - lo.y), 1e-6);
  return rtrSummedAreaMean(s11, s01, s10, s00, area) + textures.tableOffset;
}

// The base colour texel with the material's projector and filter.
vec4 rtrBaseColorTexel(vec3 worldPosition, vec4 uvs) {
  if (kProjector == 4) return texture(rtrCubeTexture, (textures.projector * vec4(worldPosition, 1.0)).xyz);
  vec2 uv = rtrBaseColorUv(worldPosition, uvs);
  if (kTextureFilter == 1) return rtrSampleBicubic(uv);
  if (kTextureFilter == 2) {
    float d = texture(rtrBaseColorTexture, uv).r;
    return vec4(1.0, 1.0, 1.0, rtrDistanceCoverage(d, abs(dFdx(d)) + abs(dFdy(d))));
  }
  if (kTextureFilter == 3) return rtrSampleSummedArea(uv);
  return texture(rtrBaseColorTexture, uv);
}

#endif
