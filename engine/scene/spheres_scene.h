#pragma once
// The benchmark scene spheres-N (shared/bench/spheres.md) as an engine Scene: one UV sphere (r = 0.4,
// 32 slices, 16 stacks) in an N x N grid, one directional light, normalized Blinn-Phong, a camera whose
// frustum just fits the grid vertically. The grid is one Object with N² transforms (one instanced draw);
// the "draws" variant is the same scene rendered with FrameOptions::drawPerObject.
#include "scene/scene.h"

namespace rtr::scene {

// d = ((N-1)/2) / tan(22.5°) + r / sin(22.5°)
float spheresCameraDistance(int n);
Scene makeSpheresScene(int n);

} // namespace rtr::scene
