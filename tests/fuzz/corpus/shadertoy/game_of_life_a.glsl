// Conway's Game of Life in Buffer A, which reads itself on iChannel0 (last frame's cells, the directory
// default). Frame 0 seeds a reproducible random soup; the mouse (held) paints live cells.
float hash(vec2 p) {
  p = fract(p * vec2(443.897, 441.423));
  p += dot(p, p.yx + 19.19);
  return fract((p.x + p.y) * p.x);
}

float cell(vec2 fragCoord, vec2 offset) {
  return texelFetch(iChannel0, ivec2(mod(fragCoord + offset, iResolution.xy)), 0).r;
}

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  if (iFrame == 0) {
    fragColor = vec4(step(0.62, hash(floor(fragCoord))), 0.0, 0.0, 1.0);
    return;
  }
  float n = 0.0;
  for (int y = -1; y <= 1; ++y)
    for (int x = -1; x <= 1; ++x)
      if (x != 0 || y != 0) n += cell(fragCoord, vec2(x, y));
  float alive = cell(fragCoord, vec2(0.0));
  float next = (n == 3.0 || (alive > 0.5 && n == 2.0)) ? 1.0 : 0.0;
  if (iMouse.z > 0.0 && length(fragCoord - iMouse.xy) < 6.0) next = 1.0;
  // green: a slowly fading trail of where cells have lived
  float trail = max(texelFetch(iChannel0, ivec2(fragCoord), 0).g * 0.96, next);
  fragColor = vec4(next, trail, 0.0, 1.0);
}
