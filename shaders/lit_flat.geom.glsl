#version 450
// Built-in flat shading (note §5.5.1 "per-primitive evaluation ... can be performed by the geometry shader"):
// one evaluation of the shading equation per triangle, at its centre, with the face normal from its
// winding. The three vertices are re-emitted unchanged in order (the geometry shader preserves order, §3.5).
#extension GL_GOOGLE_include_directive : require
#include "lib/shading.glsl"
#include "lib/interface.glsl"

layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;

layout(location = 0) in vec3 vWorldPosition[];
layout(location = 1) in vec3 vNormal[];
layout(location = 2) in vec4 vColor[];
layout(location = 3) in vec4 vUV[];

layout(location = 0) out vec3 gWorldPosition; // the pixel shader reads only gColor in flat mode; these
layout(location = 1) out vec3 gNormal;        // keep the stage interface complete
layout(location = 2) out vec4 gColor;
layout(location = 3) out vec4 gUV; // textured variants: the texture modulates the flat colour per pixel

void main() {
  vec3 p0 = vWorldPosition[0], p1 = vWorldPosition[1], p2 = vWorldPosition[2];
  vec3 faceNormal = normalize(cross(p1 - p0, p2 - p0));
  vec3 center = (p0 + p1 + p2) / 3.0;
  // A mirrored model transform flips the winding, so orient the face normal like the vertex normals.
  if (dot(faceNormal, vNormal[0] + vNormal[1] + vNormal[2]) < 0.0) faceNormal = -faceNormal;
  if (kDoubleSided && dot(faceNormal, viewVector(vec4(frame.eye.xyz, kOrthographic ? 0.0 : 1.0), center)) < 0.0)
    faceNormal = -faceNormal;
  vec4 vertexColor = kVertexColor ? (vColor[0] + vColor[1] + vColor[2]) / 3.0 : vec4(1.0);
  vec4 shaded = kUnlit ? material.baseColor * vertexColor
                       : vec4(shadeAllLights(center, faceNormal, vertexColor.rgb), material.baseColor.a * vertexColor.a);
  for (int i = 0; i < 3; ++i) {
    gWorldPosition = vWorldPosition[i];
    gNormal = faceNormal;
    gColor = shaded;
    if (kTextures != 0) gUV = vUV[i];
    gl_Position = gl_in[i].gl_Position;
    EmitVertex();
  }
  EndPrimitive();
}
