// Luster engine: the Draco mesh decoder behind KHR_draco_mesh_compression, in a shared library of
// its own (luster_draco) with a plain-types interface.
//
// Why a library of its own: Debian's libdraco is built with its glTF transcoder and bundles its
// own copies of tinygltf and stb_image (other versions, other class layouts). Linked into the
// loader, they interpose on libtinygltf's and libstb's symbols and corrupt the loader's tinygltf
// objects. luster_draco links libdraco.a privately and exports nothing but decodeDracoMesh, so
// the bundled copies stay inside it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#if defined(__GNUC__)
#define LUSTER_DRACO_API __attribute__((visibility("default")))
#else
#define LUSTER_DRACO_API
#endif

namespace luster::engine {

/// One attribute to read from a Draco mesh: its Draco unique id and how many float components
/// to produce per point (missing components read as 0).
struct DracoAttributeRequest {
  uint32_t id = 0;
  int components = 3;
  bool normalize = false;  ///< apply glTF's normalized-integer rule where Draco did not
};

/// The decoded mesh: values[i] holds points * requests[i].components floats.
struct DracoMeshData {
  size_t points = 0;
  std::vector<uint32_t> indices;  ///< triangle list, every index < points
  std::vector<std::vector<float>> values;
};

/// Decodes `size` bytes of Draco mesh data. False with `error` (e.g. "not a Draco mesh (…)",
/// "attribute id 7 is not in the Draco mesh") on anything it cannot decode; never throws.
LUSTER_DRACO_API bool decodeDracoMesh(const uint8_t* data, size_t size,
                                      const std::vector<DracoAttributeRequest>& requests, DracoMeshData& out,
                                      std::string& error);

}  // namespace luster::engine
