// Tunable rings: concentric rings whose count, speed, thickness and colours are user uniforms. Each
// loose uniform becomes a slider or colour picker in the window (hint after the declaration: a range and
// default, or "color"); the values survive every save of this file.
uniform float rings;      // 1.0, 40.0, 12.0
uniform float speed;      // 0.0, 4.0, 1.0
uniform float thickness;  // 0.05, 0.95, 0.35
uniform float softness;   // 0.0, 0.2, 0.03
uniform vec3 inner;       // color 1.0, 0.55, 0.15
uniform vec3 outer;       // color 0.1, 0.25, 0.9
uniform vec3 background;  // color 0.03, 0.03, 0.05
uniform bool wobble;      // 1

const float PI = 3.14159265;

// Distance from the centre, in units of the shorter side, optionally wobbled by the angle.
float radius(vec2 p, float t) {
  float r = length(p);
  if (wobble) {
    float a = atan(p.y, p.x);
    r += 0.03 * sin(5.0 * a + 2.0 * t) * smoothstep(0.0, 0.3, r);
  }
  return r;
}

// 1 inside a ring, 0 between rings, with soft edges.
float ringMask(float r, float t) {
  float phase = fract(r * rings - t * speed);
  float halfWidth = 0.5 * thickness;
  float d = abs(phase - 0.5) - halfWidth;
  return 1.0 - smoothstep(-softness, softness, d);
}

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  vec2 p = (2.0 * fragCoord - iResolution.xy) / min(iResolution.x, iResolution.y);
  float t = iTime;
  float r = radius(p, t);
  float m = ringMask(r, t);

  // Colour runs from inner to outer across the disc; the rings fade out past the unit circle.
  vec3 ringColor = mix(inner, outer, clamp(r, 0.0, 1.0));
  float fade = 1.0 - smoothstep(0.9, 1.3, r);
  vec3 col = mix(background, ringColor, m * fade);

  // A faint glow around the centre.
  col += inner * 0.15 * exp(-8.0 * r * r);
  fragColor = vec4(col, 1.0);
}
