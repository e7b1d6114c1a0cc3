#pragma once
// Internal to the glTF importer: its limits (docs/gltf.md). Every allocation that grows with a number read
// from the file is charged against them before it is made. The data behind an accessor is already bounded
// by the file size, but accessors may alias one another, or have no buffer view at all (all zeros), so
// counts alone are not trusted.
#include <cstddef>

namespace rtr::scene::gltf {

inline constexpr size_t kMaxFileBytes = size_t(1) << 30;     // one .gltf/.glb/.bin file
inline constexpr size_t kMaxTotalVertices = size_t(1) << 23; // summed over all meshes (~400 MB of Vertex)
inline constexpr size_t kMaxTotalIndices = size_t(1) << 25;  // summed over all meshes (128 MB)
inline constexpr size_t kMaxObjects = size_t(1) << 20;       // node x primitive pairs
inline constexpr int kMaxJsonDepth = 64;                     // glTF itself needs < 10 levels
inline constexpr size_t kMaxMorphTargets = 256;              // per primitive (glTF sets no limit)
// Floats of animation key times and values, and of inverse bind matrices, summed over the file (256 MB).
inline constexpr size_t kMaxAnimationFloats = size_t(1) << 26;

// Running total of one kind of allocation, against one limit.
class Budget {
public:
  explicit Budget(size_t limit) : limit_(limit) {}
  // Takes `count` more, or returns false and takes nothing when the total would exceed the limit.
  bool take(size_t count) {
    if (count > limit_ - used_) return false;
    used_ += count;
    return true;
  }
  size_t used() const { return used_; }
  size_t limit() const { return limit_; }

private:
  size_t limit_, used_ = 0;
};

} // namespace rtr::scene::gltf
