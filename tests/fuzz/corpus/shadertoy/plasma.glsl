// A classic demoscene plasma: four interfering sine fields mapped through a cosine palette.
vec3 palette(float t) {
  return 0.5 + 0.5 * cos(6.28318 * (t + vec3(0.0, 0.33, 0.67)));
}

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  vec2 p = (2.0 * fragCoord - iResolution.xy) / iResolution.y;
  float t = iTime * 0.6;
  float v = sin(p.x * 3.0 + t);
  v += sin((p.y * 3.0 + t) * 0.5);
  v += sin((p.x * 2.0 + p.y * 2.0 + t) * 0.7);
  vec2 c = p + vec2(0.5 * sin(t * 0.5), 0.5 * cos(t * 0.3));
  v += sin(sqrt(dot(c, c) * 12.0 + 1.0) + t);
  fragColor = vec4(palette(v * 0.25), 1.0);
}
