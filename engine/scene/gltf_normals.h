#pragma once
// Internal to the glTF importer: normals for primitives that have no NORMAL attribute.
//
// glTF 2.0 §3.7.2.1: "When normals are not specified, client implementations MUST calculate flat normals."
// So every triangle gets its face normal n = normalize((p1 - p0) x (p2 - p0)) (counter-clockwise front):
//  - a non-indexed triangle list: each vertex belongs to one triangle and simply takes its face normal;
//  - otherwise (indexed, or strip/fan): the primitive becomes an indexed triangle list, and a vertex shared
//    by triangles whose face normals differ is duplicated, one copy per distinct normal, so sharing is kept
//    where the surface is planar (a flat quad stays 4 vertices) and flat shading is exact everywhere.
// Degenerate (zero-area) triangles have no normal; a vertex used only by them keeps (0, 0, 1).
#include "scene/gltf_context.h"
#include "scene/scene.h"

namespace rtr::scene::gltf {

// `mesh.topology` must be TriangleList, TriangleStrip or TriangleFan. Charges added vertices/indices.
// Copies are appended after the original vertices; `copiedFrom`, when given, receives the original of
// each copy in order (so per-vertex data kept beside Mesh::vertices can follow).
Result<void> makeFlatNormals(Context& ctx, Mesh& mesh, const std::string& where,
                             std::vector<uint32_t>* copiedFrom = nullptr);

} // namespace rtr::scene::gltf
