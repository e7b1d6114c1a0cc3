#pragma once
// Procedural meshes, counter-clockwise seen from outside (right-handed, +Y up), unit normals.
#include "scene/scene.h"

namespace rtr::scene {

Mesh makeCube(float size = 1.0f); // 24 vertices (flat faces)
Mesh makeUvSphere(float radius = 0.5f, int slices = 32,
                  int stacks = 16); // pole/seam duplicated, no degenerates
Mesh makePlane(float sizeX = 1.0f, float sizeZ = 1.0f, int divisions = 1); // in XZ, facing +Y
Mesh makeTorus(float majorRadius = 0.5f, float minorRadius = 0.2f, int majorSegments = 48,
               int minorSegments = 24);
// Axis +Y, centred; `stacks` rings of quads along the height (more rings let a skinned cylinder bend
// smoothly).
Mesh makeCylinder(float radius = 0.5f, float height = 1.0f, int slices = 32, bool caps = true,
                  int stacks = 1);
Mesh makeCone(float radius = 0.5f, float height = 1.0f, int slices = 32, bool cap = true); // apex +Y, centred

void computeBounds(Mesh& mesh);

// Vertex blending weights (note §4.4) for a mesh along +Y between its bounds: `bones` (>= 1) equal bones
// stacked from boundsMin.y to boundsMax.y, bone k centred at c_k. Each vertex is blended between the two
// bones whose centres bracket its height, linearly (weight of bone k+1 = (y - c_k) / bone length); below
// the first centre or above the last it follows that bone alone. Sets Mesh::joints and Mesh::weights.
void addAxisBones(Mesh& mesh, int bones);

// A morph target (note §4.5) that moves every vertex onto another shape by central projection from the
// origin: p -> the point of the shape on the ray through p (vertices at the origin stay). Normals: the
// sphere's own; for the cube, those of the moved triangles (area-weighted, welded across seams), which shade
// the faces flat and the edges the triangles cut across as narrow bevels. Works for any star-shaped mesh
// around the origin; the more vertices, the sharper the cube's edges.
enum class MorphShape : uint8_t { Sphere, Cube };
void addProjectedMorphTarget(Mesh& mesh, MorphShape shape, float size); // size: sphere radius, cube edge

} // namespace rtr::scene
