#pragma once
// Internal to the glTF importer (scene/gltf_*.cpp): the state one import shares between its steps — the
// tinygltf model, the file name every message starts with, warnings, and the memory budget that keeps a
// hostile file from making us allocate without bound. Not a public header.
#include "core/result.h"
#include "scene/gltf_limits.h"

#include <cstddef>
#include <string>
#include <tiny_gltf.h>
#include <vector>

namespace rtr::scene::gltf {

class Context {
public:
  Context(const tinygltf::Model& model, std::string file) : model(model), file(std::move(file)) {}

  const tinygltf::Model& model;
  const std::string file; // as printed at the start of every message
  std::vector<std::string> warnings;

  // "file: $.meshes[0].primitives[1]: message"
  Error error(const std::string& where, const std::string& message) const {
    return makeError(file + ": " + where + ": " + message);
  }
  void warn(const std::string& message) { warnings.push_back(file + ": " + message); }

  Result<void> chargeVertices(size_t count, const std::string& where) {
    return charge(vertices_, count, "vertices", where);
  }
  Result<void> chargeIndices(size_t count, const std::string& where) {
    return charge(indices_, count, "indices", where);
  }
  Result<void> chargeObjects(size_t count, const std::string& where) {
    return charge(objects_, count, "objects", where);
  }
  // Animation keys (times and values) and inverse bind matrices, in floats.
  Result<void> chargeAnimationFloats(size_t count, const std::string& where) {
    return charge(animation_, count, "animation and skin numbers", where);
  }

private:
  Result<void> charge(Budget& budget, size_t count, const char* what, const std::string& where) {
    if (!budget.take(count))
      return error(where, "the scene needs more than " + std::to_string(budget.limit()) + " " + what +
                              " in total (limit of this importer)");
    return {};
  }
  Budget vertices_{kMaxTotalVertices}, indices_{kMaxTotalIndices}, objects_{kMaxObjects};
  Budget animation_{kMaxAnimationFloats};
};

// "$.meshes[3]"
inline std::string jsonPath(const char* array, size_t index) {
  return std::string("$.") + array + "[" + std::to_string(index) + "]";
}

} // namespace rtr::scene::gltf
