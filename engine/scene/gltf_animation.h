#pragma once
// Internal to the glTF importer: animations (glTF 2.0 §3.11) -> Scene::animations, in file order.
//
// Samplers: `input` a SCALAR FLOAT accessor of key times, finite, >= 0 and strictly increasing;
// `interpolation` LINEAR (default), STEP or CUBICSPLINE; `output` read for the property its channels
// animate: translation and scale VEC3 FLOAT, rotation VEC4 FLOAT or normalized (U)BYTE/(U)SHORT (key
// values of non-zero length), weights SCALAR of the same types, one per morph target per key; one element
// (weights: one per target) per key, three for CUBICSPLINE (in-tangent, value, out-tangent). A sampler
// used for two properties of different shapes is an error; a sampler no channel uses is kept empty.
// Channels: an existing sampler, an existing node (a node outside the shown scene: the channel is dropped
// with a warning), a path of translation, rotation, scale or weights; a node with a `matrix` cannot be
// animated (only its weights), weights need the node's mesh to have morph targets, and no two channels
// of one animation may drive the same property of the same node.
// Animation::start / end: the first and last key time over the samplers its channels use.
#include "scene/gltf_nodes.h"

#include <vector>

namespace rtr::scene::gltf {

Result<std::vector<Animation>> convertAnimations(Context& ctx, const NodeTree& tree);

} // namespace rtr::scene::gltf
