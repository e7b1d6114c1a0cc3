// Shows Buffer A (iChannel0): live cells white, their fading trail in teal.
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  vec4 s = texelFetch(iChannel0, ivec2(fragCoord), 0);
  vec3 trail = vec3(0.05, 0.35, 0.4) * s.g;
  fragColor = vec4(mix(trail + vec3(0.02, 0.02, 0.05), vec3(1.0, 0.95, 0.8), s.r), 1.0);
}
