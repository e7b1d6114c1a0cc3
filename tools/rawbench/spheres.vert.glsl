#version 450
// Benchmark scene spheres-N (/work/shared/bench/spheres.md). Compiled twice: with INSTANCED the offset o_k
// is a per-instance attribute (binding 1), without it the draw-per-sphere variant pushes it (bytes 64..79).

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
#ifdef INSTANCED
layout(location = 2) in vec3 inOffset;
#endif

// Vertex-stage part of the push-constant layout: bytes 0..63 viewProj, 64..79 offset.
layout(push_constant) uniform VertexPush {
  mat4 viewProj;
  vec4 offset;
} pc;

layout(location = 0) out vec3 outWorldPos;
layout(location = 1) out vec3 outNormal;

void main() {
#ifdef INSTANCED
  vec3 o = inOffset;
#else
  vec3 o = pc.offset.xyz;
#endif
  vec3 world = inPosition + o;
  outWorldPos = world;
  outNormal = inNormal;
  gl_Position = pc.viewProj * vec4(world, 1.0);
}
