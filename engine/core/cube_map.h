#pragma once
// Cube maps and 2D arrays as TextureImages with several layers (note §6.1 "cube map" projector, §6.2):
// six faces given as images, six files, or one equirectangular (longitude/latitude) image resampled;
// and 2D arrays of equal layers.
//
// Face order and orientation are Vulkan's (spec, "Cube Map Face Selection"): layers +X, -X, +Y, -Y, +Z,
// -Z; for a direction d the major axis picks the face and (sc, tc, ma) are
//   +X: (-dz, -dy, dx)   -X: (+dz, -dy, dx)   +Y: (+dx, +dz, dy)
//   -Y: (+dx, -dz, dy)   +Z: (+dx, -dy, dz)   -Z: (-dx, -dy, dz)
// with s = (sc / |ma| + 1) / 2 along a face's rows (texel column) and t = (tc / |ma| + 1) / 2 down its
// rows (row 0 at t = 0). So the top row of a stored face is towards +Y for the four side faces, towards
// -Z for +Y and towards +Z for -Y; on +X the columns run towards -Z, on +Z towards +X (the table's
// left-handed heritage: seen from the centre of a right-handed world, faces appear mirrored).
//
// Equirectangular convention (stated, since there are several in use): u = 0.5 + atan2(dx, -dz) / 2π,
// v = acos(dy / |d|) / π. The image centre (u, v) = (0.5, 0.5) looks down -Z, u grows towards +X
// (east), the top row (v = 0) is +Y (the north pole), the left/right edge (u = 0 or 1) is +Z; +Y is up.
// Limits: equirectToCube samples bilinearly (in linear light for sRGB images, wrapping in longitude,
// clamping in latitude) at each face texel's centre direction, without prefiltering, so a face much
// smaller than width/4 of the equirect aliases; choose faceSize ≈ equirect width / 4. Every input keeps
// only what its layers share: faces and layers must have the same size, format and level count.
#include "core/result.h"
#include "core/texture_image.h"

#include <array>
#include <filesystem>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <vector>

namespace rtr {

inline constexpr int kCubeFaces = 6;

// "+X", "-X", "+Y", "-Y", "+Z", "-Z" for faces 0..5 ("?" otherwise).
const char* cubeFaceName(int face);

// The six faces (one layer each, +X -X +Y -Y +Z -Z) as one cube map: layers = 6, cube = true, each level's
// bytes the faces' bytes in face order. Faces must be square and share size, format and level count;
// errors name the face ("makeCubeMap: face -Y: ...").
Result<TextureImage> makeCubeMap(std::array<TextureImage, kCubeFaces> faces);

// loadTexture for each face file (same order), then makeCubeMap; errors start with the offending file.
Result<TextureImage> loadCubeMap(const std::array<std::filesystem::path, kCubeFaces>& paths,
                                 ColorSpace colorSpace, int maxDimension = 16384);

// A faceSize x faceSize cube map (one level, the equirect's format) resampled from level 0 of a 2D
// longitude/latitude image (see the convention above). faceSize must be >= 1 and <= 16384.
Result<TextureImage> equirectToCube(const TextureImage& equirect, int faceSize);

// Layers (2D, one layer each, same size, format and level count) as one 2D array texture.
Result<TextureImage> make2DArray(std::vector<TextureImage> layers);

// The direction through face coordinates (s, t) in [0,1]^2 of `face` (the inverse of the table above; not
// normalized: the major axis component is ±1).
glm::vec3 cubeFaceDirection(int face, float s, float t);
// The equirect coordinates (u, v) in [0,1]^2 of direction d (d != 0), per the convention above.
glm::vec2 equirectUv(const glm::vec3& d);

} // namespace rtr
