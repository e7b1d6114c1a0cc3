#version 450
// Hologram lattice, pixel stage: grid lines of the uv (kCells cells around, kCells/2 down), everything
// else discarded (note §3.6). The colour is the material's base colour times its alpha (the additive
// blend's weight, §5.7) and scan lines that depend on the pixel row alone, so the front and the back
// lattice write the same value wherever they meet and the stencil's "first fragment only" is exact.
#include "lib/shading.glsl"
#include "lib/interface.glsl"

layout(location = 0) in vec2 vUv;

layout(location = 0) out vec4 outColor;

const float kCells = 24.0;
const float kLine = 0.1; // line width as a fraction of a cell

void main() {
  vec2 cell = fract(vUv * vec2(kCells, kCells * 0.5));
  vec2 distance = min(cell, 1.0 - cell); // to the nearest grid line, in cells
  if (min(distance.x, distance.y) > 0.5 * kLine) discard;
  float scan = 0.75 + 0.25 * step(0.5, fract(gl_FragCoord.y / 4.0)); // 2 rows bright, 2 rows dim
  outColor = vec4(material.baseColor.rgb * scan, material.baseColor.a);
}
