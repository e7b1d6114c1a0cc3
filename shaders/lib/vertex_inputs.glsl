// Per-instance inputs of the engine's vertex shaders (GLSL, vertex stage only). The model transform and
// the normal matrix arrive as an instance-rate vertex stream (gfx/vertex.h): the input assembler performs
// the instancing (note §3.4). Vertex attributes (locations 0..3) are declared by each shader itself, so
// it fetches only what it reads.
#ifndef RTR_VERTEX_INPUTS_GLSL
#define RTR_VERTEX_INPUTS_GLSL

layout(location = 4) in mat4 inModel;        // model -> world (note §2.3.1), locations 4..7
layout(location = 8) in mat3 inNormalMatrix; // (M^-1)^T of the upper 3x3 (note §4.1.7), locations 8..10

// The world-space normal direction (not normalized). When every instance of the draw has a rotation with
// uniform scale, the normal matrix is the upper 3x3 itself up to scale (the cheap case of §4.1.7), and
// the pixel shader normalizes anyway.
vec3 rtrWorldNormal(vec3 n) { return kNormalMatrix ? inNormalMatrix * n : mat3(inModel) * n; }

#endif
