// Luster engine (internal to the glTF loader): materials and textures.
#pragma once

#include "scene/scene.h"

#include <tiny_gltf.h>

#include <string>
#include <vector>

namespace luster::engine::gltf_detail {

/// Appends every glTF material to scene.materials (so glTF material i is scene material i)
/// and the textures they use to scene.textures: each (image, colour space) pair decoded once
/// to RGBA8, base colour as sRGB. Out-of-range texture/image indices and unsupported image
/// layouts are errors naming the material and slot; images that failed to load are warnings.
bool convertMaterials(const tinygltf::Model& model, Scene& scene, std::vector<std::string>* warnings, std::string& err);

}  // namespace luster::engine::gltf_detail
