#pragma once
// Procedural meshes, counter-clockwise seen from outside (right-handed, +Y up), unit normals.
#include "scene/scene.h"

namespace rtr::scene {

Mesh makeCube(float size = 1.0f);                                      // 24 vertices (flat faces)
Mesh makeUvSphere(float radius = 0.5f, int slices = 32, int stacks = 16); // pole/seam duplicated, no degenerates
Mesh makePlane(float sizeX = 1.0f, float sizeZ = 1.0f, int divisions = 1); // in XZ, facing +Y
Mesh makeTorus(float majorRadius = 0.5f, float minorRadius = 0.2f, int majorSegments = 48, int minorSegments = 24);
Mesh makeCylinder(float radius = 0.5f, float height = 1.0f, int slices = 32, bool caps = true); // axis +Y, centred
Mesh makeCone(float radius = 0.5f, float height = 1.0f, int slices = 32, bool cap = true);     // apex +Y, centred

void computeBounds(Mesh& mesh);

} // namespace rtr::scene
