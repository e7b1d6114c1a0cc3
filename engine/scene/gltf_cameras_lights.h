#pragma once
// Internal to the glTF importer: cameras and KHR_lights_punctual lights placed by their node.
//
// Cameras: perspective (yfov, optional aspectRatio, znear, optional zfar) and orthographic (xmag, ymag ->
// [-xmag, xmag] x [-ymag, ymag], znear, zfar). glTF's "zfar absent" means an infinite far plane; rtr's
// projections are finite, so the far plane is put at znear * kInfiniteFarRatio (depth precision depends on
// the far/near ratio, not on absolute distances). cameraToWorld is the node's world transform with scale
// and any reflection removed (a camera has no scale; glTF cameras look down their local -Z, +Y up).
//
// Lights: "directional" -> DirectionalLight with irradiance = color * intensity (KHR_lights_punctual's
// intensity is in lux) and toLight = the node's world +Z (the light shines down its local -Z). Point and
// spot lights are not supported yet: a warning, and they are left out.
#include "scene/gltf_nodes.h"
#include "scene/scene.h"

namespace rtr::scene::gltf {

inline constexpr float kInfiniteFarRatio = 1.0e5f;

// For a placed node with a camera (node.camera >= 0).
Result<Camera> convertCamera(Context& ctx, const PlacedNode& placed);

// Appends the node's directional light, if it has a KHR_lights_punctual light; warns for other types.
Result<void> convertLight(Context& ctx, const PlacedNode& placed, std::vector<DirectionalLight>& lights);

} // namespace rtr::scene::gltf
