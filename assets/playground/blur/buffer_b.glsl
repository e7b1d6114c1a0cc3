// Horizontal pass of the separable blur: Buffer A (iChannel0) blurred along x.
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  fragColor = vec4(blur9(iChannel0, fragCoord, vec2(1.0, 0.0), iResolution.xy), 1.0);
}
