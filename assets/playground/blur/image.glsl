// Vertical pass: Buffer B (iChannel1) blurred along y, shown right of a divider that follows iTime; the
// sharp Buffer A (iChannel0) on the left, for comparison.
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  float split = iResolution.x * (0.5 + 0.25 * sin(iTime * 0.5));
  vec3 sharp = texture(iChannel0, fragCoord / iResolution.xy).rgb;
  vec3 soft = blur9(iChannel1, fragCoord, vec2(0.0, 1.0), iResolution.xy);
  vec3 col = fragCoord.x < split ? sharp : soft;
  col = mix(col, vec3(1.0), step(abs(fragCoord.x - split), 1.0));
  fragColor = vec4(col, 1.0);
}
