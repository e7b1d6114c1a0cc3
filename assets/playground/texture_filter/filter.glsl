// Texture filtering side by side: one 64x64 checker image (its dark mark shows the upright top-left
// corner) on four channels. Top row, magnified 3x around the mark: nearest (iChannel0) | linear (iChannel1). Bottom row,
// minified on a receding plane: linear without mips (iChannel1, shimmering moire) | trilinear mipmaps
// (iChannel2). The strip on the far right: clamp-to-edge (iChannel3) stretches the border texels.
vec3 plane(sampler2D tex, vec2 p) {
  // a floor seen in perspective: rows farther up are farther away
  float z = 1.0 / max(0.5 - p.y, 0.02);
  return texture(tex, vec2(p.x * z, z * 2.0 + iTime * 0.5)).rgb;
}

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  vec2 uv = fragCoord / iResolution.xy;
  float strip = 0.9;
  vec3 col;
  if (uv.x > strip) {
    col = texture(iChannel3, vec2((uv.x - strip) * 10.0 * 1.6 - 0.3, uv.y * 1.6 - 0.3)).rgb;
  } else if (uv.y > 0.5) {
    vec2 local = vec2(mod(uv.x, strip * 0.5) / (strip * 0.5), (uv.y - 0.5) * 2.0);
    vec2 tc = local * vec2(iResolution.x * strip * 0.5, iResolution.y * 0.5) / (3.0 * 64.0) + vec2(0.0, 0.55);
    col = uv.x < strip * 0.5 ? texture(iChannel0, tc).rgb : texture(iChannel1, tc).rgb;
  } else {
    vec2 p = vec2((mod(uv.x, strip * 0.5) / (strip * 0.5) - 0.5) * 2.0, uv.y);
    col = uv.x < strip * 0.5 ? plane(iChannel1, p) : plane(iChannel2, p);
  }
  float grid = step(abs(uv.y - 0.5), 0.003) * step(uv.x, strip) + step(abs(uv.x - strip * 0.5), 0.002) +
               step(abs(uv.x - strip), 0.002);
  fragColor = vec4(mix(col, vec3(0.0), min(grid, 1.0)), 1.0);
}
