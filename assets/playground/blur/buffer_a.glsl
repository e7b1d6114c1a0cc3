// The scene to blur: moving coloured discs over stripes.
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  vec2 uv = fragCoord / iResolution.y;
  vec3 col = vec3(0.1) + 0.15 * step(0.5, fract(uv.x * 6.0));
  for (int i = 0; i < 4; ++i) {
    float fi = float(i);
    vec2 c = vec2(0.3 + 0.4 * fi + 0.1 * sin(iTime + fi), 0.5 + 0.25 * cos(iTime * 0.7 + fi * 2.0));
    vec3 tint = 0.5 + 0.5 * cos(vec3(0.0, 2.0, 4.0) + fi * 1.7);
    col = mix(col, tint, smoothstep(0.13, 0.12, length(uv - c)));
  }
  fragColor = vec4(col, 1.0);
}
