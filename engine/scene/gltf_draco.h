// Luster engine (internal to the glTF loader): KHR_draco_mesh_compression, read from the glTF
// and decoded by luster_draco (draco_decode.h, Google's Draco from Debian's libdraco-dev).
#pragma once

#include <tiny_gltf.h>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace luster::engine::gltf_detail {

/// A primitive's Draco-compressed geometry, decoded: the attributes the extension names
/// (semantic -> `components` floats per point, with the accessor's `normalized` rule applied)
/// and the triangle list (every index < points).
struct DracoGeometry {
  size_t points = 0;
  std::map<std::string, std::vector<float>> attributes;
  std::vector<uint32_t> indices;
};

/// Decodes the KHR_draco_mesh_compression extension `ext` of primitive `p`: its bufferView is
/// decoded as a Draco mesh and each attribute in its `attributes` map (semantic -> Draco unique
/// id) whose semantic is in `wanted` (semantic -> component count) is read. False with `err`
/// naming the buffer view or the attribute on a malformed extension, an undecodable buffer, an
/// attribute id Draco does not have, or a point count different from the accessor's count.
bool decodeDraco(const tinygltf::Model& model, const tinygltf::Primitive& p, const tinygltf::Value& ext,
                 const std::map<std::string, int>& wanted, DracoGeometry& out, std::string& err);

}  // namespace luster::engine::gltf_detail
