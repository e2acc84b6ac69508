// Luster engine: KHR_draco_mesh_compression (see gltf_draco.h).
#include "scene/gltf_draco.h"

#include "scene/draco_decode.h"

namespace luster::engine::gltf_detail {

bool decodeDraco(const tinygltf::Model& model, const tinygltf::Primitive& p, const tinygltf::Value& ext,
                 const std::map<std::string, int>& wanted, DracoGeometry& out, std::string& err) {
  out = DracoGeometry{};
  const std::string what = "KHR_draco_mesh_compression";
  if (!ext.IsObject() || !ext.Has("bufferView") || !ext.Get("bufferView").IsNumber() || !ext.Has("attributes") ||
      !ext.Get("attributes").IsObject()) {
    err = what + " needs a bufferView and an attributes object";
    return false;
  }
  const int viewIndex = ext.Get("bufferView").GetNumberAsInt();
  if (viewIndex < 0 || static_cast<size_t>(viewIndex) >= model.bufferViews.size()) {
    err = what + ": buffer view " + std::to_string(viewIndex) + " does not exist";
    return false;
  }
  const tinygltf::BufferView& view = model.bufferViews[static_cast<size_t>(viewIndex)];
  if (view.buffer < 0 || static_cast<size_t>(view.buffer) >= model.buffers.size() ||
      view.byteOffset > model.buffers[static_cast<size_t>(view.buffer)].data.size() ||
      view.byteLength > model.buffers[static_cast<size_t>(view.buffer)].data.size() - view.byteOffset) {
    err = what + ": buffer view " + std::to_string(viewIndex) + " does not fit its buffer";
    return false;
  }
  const auto* bytes = model.buffers[static_cast<size_t>(view.buffer)].data.data() + view.byteOffset;
  // The attributes the extension names and the caller wants, with their accessors' normalized flag.
  const tinygltf::Value& attributes = ext.Get("attributes");
  std::vector<std::string> semantics;
  std::vector<DracoAttributeRequest> requests;
  for (const std::string& semantic : attributes.Keys()) {
    const auto want = wanted.find(semantic);
    if (want == wanted.end()) continue;
    const tinygltf::Value& id = attributes.Get(semantic);
    if (!id.IsNumber() || id.GetNumberAsInt() < 0) {
      err = what + ": attribute " + semantic + " has no Draco id";
      return false;
    }
    const auto acc = p.attributes.find(semantic);
    const bool normalized = acc != p.attributes.end() && acc->second >= 0 &&
                            static_cast<size_t>(acc->second) < model.accessors.size() &&
                            model.accessors[static_cast<size_t>(acc->second)].normalized;
    semantics.push_back(semantic);
    requests.push_back({static_cast<uint32_t>(id.GetNumberAsInt()), want->second, normalized});
  }
  DracoMeshData mesh;
  std::string e;
  if (!decodeDracoMesh(bytes, view.byteLength, requests, mesh, e)) {
    err = what + ": buffer view " + std::to_string(viewIndex) + ": " + e;
    for (size_t i = 0; i < requests.size(); ++i)  // name the semantic, not only the id
      if (e.find("attribute id " + std::to_string(requests[i].id) + " ") != std::string::npos)
        err += " (" + semantics[i] + ")";
    return false;
  }
  out.points = mesh.points;
  const auto position = p.attributes.find("POSITION");
  if (position != p.attributes.end() && position->second >= 0 &&
      static_cast<size_t>(position->second) < model.accessors.size() &&
      model.accessors[static_cast<size_t>(position->second)].count != out.points) {
    err = what + ": the Draco mesh has " + std::to_string(out.points) + " points, the POSITION accessor " +
          std::to_string(model.accessors[static_cast<size_t>(position->second)].count);
    return false;
  }
  out.indices = std::move(mesh.indices);
  for (size_t i = 0; i < semantics.size(); ++i) out.attributes[semantics[i]] = std::move(mesh.values[i]);
  return true;
}

}  // namespace luster::engine::gltf_detail
