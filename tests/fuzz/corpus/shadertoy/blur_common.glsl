// Shared by every pass (Shadertoy's Common tab): a 9-tap Gaussian along one axis.
const float kWeights[5] = float[](0.227027, 0.1945946, 0.1216216, 0.054054, 0.016216);

vec3 blur9(sampler2D tex, vec2 fragCoord, vec2 axis, vec2 resolution) {
  vec3 sum = texture(tex, fragCoord / resolution).rgb * kWeights[0];
  for (int i = 1; i < 5; ++i) {
    vec2 d = axis * float(i) * 2.0;
    sum += texture(tex, (fragCoord + d) / resolution).rgb * kWeights[i];
    sum += texture(tex, (fragCoord - d) / resolution).rgb * kWeights[i];
  }
  return sum;
}
