#pragma once
// Internal to the glTF importer: file -> tinygltf::Model. Reads the file itself (size-capped), splits and
// checks a .glb container (tinygltf 2.7 does not check that the BIN chunk's 8-byte header fits), runs the
// preflight checks (gltf_preflight.h), then tinygltf with our own file-system callbacks (regular files
// only, size-capped) and an image callback that keeps the encoded bytes of data: URI and external-file
// images undecoded in Image::image (Image::as_is = true; gltf_texture.cpp decodes them with OpenImageIO).
// tinygltf 2.7 hands image callbacks bytes of buffer views it has not bounds-checked, so those are not
// read here; gltf_texture.cpp reads the view itself. An external image file that cannot be read leaves
// Image::image empty with Image::uri set (tinygltf only warns). tinygltf's own errors become one line
// after the file name.
#include "core/result.h"

#include <filesystem>
#include <string>
#include <tiny_gltf.h>
#include <vector>

namespace rtr::scene::gltf {

struct LoadedModel {
  tinygltf::Model model;
  std::vector<std::string> warnings; // tinygltf's warnings, each "file: ..."
};

Result<LoadedModel> loadModel(const std::filesystem::path& path);

} // namespace rtr::scene::gltf
