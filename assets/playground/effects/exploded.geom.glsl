#version 450
// Exploded faces (note §3.5: a geometry shader sees whole primitives and may emit new ones). Each
// triangle is shrunk about its centre c, p' = c + kShrink (p - c), and moved along its face normal by
// kPush, then emitted with the face normal for flat shading. One triangle in, one out, order kept.
#include "lib/shading.glsl"
#include "lib/interface.glsl"

layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;

layout(location = 0) in vec3 vWorldPosition[];
layout(location = 1) in vec3 vNormal[];

layout(location = 0) out vec3 gWorldPosition;
layout(location = 1) out vec3 gNormal;

const float kShrink = 0.7; // kept fraction of each triangle's size
const float kPush = 0.12;  // world units along the face normal (the default sphere's radius is 0.5)

void main() {
  vec3 p0 = vWorldPosition[0], p1 = vWorldPosition[1], p2 = vWorldPosition[2];
  vec3 n = normalize(cross(p1 - p0, p2 - p0));
  // Orient the face normal like the vertex normals (a mirroring model transform flips the winding).
  if (dot(n, vNormal[0] + vNormal[1] + vNormal[2]) < 0.0) n = -n;
  vec3 c = (p0 + p1 + p2) / 3.0;
  for (int i = 0; i < 3; ++i) {
    vec3 p = c + kShrink * (vWorldPosition[i] - c) + kPush * n;
    gWorldPosition = p;
    gNormal = n;
    gl_Position = frame.viewProj * vec4(p, 1.0);
    EmitVertex();
  }
  EndPrimitive();
}
