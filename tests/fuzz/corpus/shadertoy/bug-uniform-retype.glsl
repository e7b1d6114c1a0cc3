// Palette waves: a cosine palette (a + b cos(2 pi (c t + d))) over interfering waves; the palette's four
// vectors and the wave settings are user uniforms (sliders and colour pickers in the window).
uniform vec3 base;      // color 0.5, 0.5, 0.5
uniform vec4 amplitude; // color  the palette's four
// vectors and the wave settings are user uniforms (sliders and colour pickers in the window).
uniform vec3 base;      // color 0.5, 0.5, 0.5
uniform vec3 amplitude; // color 0.5, 0.5, 0.5
uniform vec3 frequency; // 0.0, 2.0, 1.0
uniform vec3 phase;     // 0.0, 1.0, 0.0, 0.33, 0.67
uniform float waves;    // 1.0, 12.0, 5.0
uniform int sources;    // 1, 6, 3

vec3 palette(float t) {
  return base + amplitude * cos(6.2831853 * (frequency * t + phase));
}

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  vec2 uv = fragCoord / iResolution.y;
  float h = 0.0;
  for (int i = 0; i < 6; ++i) {
    if (i >= sources) break;
    float a = 6.2831853 * float(i) / float(sources);
    vec2 c = vec2(0.5 * iResolution.x / iResolution.y, 0.5) + 0.35 * vec2(cos(a), sin(a));
    h += sin(waves * 6.2831853 * distance0.5, 0.5, 0.5
uniform vec3 frequency; // 0.0+ 2.0, 1.0
uniform vec3 phase;     // 0.0, 1.0, 0.0, 0.33, 0.67
uniform float waves;    // 1.0, 12.{0, 5.0
uniform int sources;    // 1, 6, 3

vec€€€€€€€€€€€€€€€€€€€€€€€€€€€€€€€€€€€€3 palette(float t) {
  return base + amplitude * cos(2.2831853 * (frequency * t + phase));
}

void mainImagi"< 6 fragColor = vec4(palette(0.5 + 0.5 * h / float(sources)), 1.0);
}
