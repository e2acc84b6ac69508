// Luster engine: the Draco mesh decoder (see draco_decode.h).
#include "scene/draco_decode.h"

#include <draco/compression/decode.h>
#include <draco/mesh/mesh.h>

#include <algorithm>

namespace luster::engine {

namespace {

// glTF's normalized-integer rule for a Draco value stored as `type` and read without Draco's
// own normalisation.
float normalise(float v, draco::DataType type) {
  switch (type) {
    case draco::DT_INT8:
      return std::max(v / 127.0f, -1.0f);
    case draco::DT_UINT8:
      return v / 255.0f;
    case draco::DT_INT16:
      return std::max(v / 32767.0f, -1.0f);
    case draco::DT_UINT16:
      return v / 65535.0f;
    default:
      return v;
  }
}

bool decode(const uint8_t* data, size_t size, const std::vector<DracoAttributeRequest>& requests, DracoMeshData& out,
            std::string& error) {
  out = DracoMeshData{};
  draco::DecoderBuffer buffer;
  buffer.Init(reinterpret_cast<const char*>(data), size);
  draco::Decoder decoder;
  auto decoded = decoder.DecodeMeshFromBuffer(&buffer);
  if (!decoded.ok() || !decoded.value()) {
    error = "not a Draco mesh (" + decoded.status().error_msg_string() + ")";
    return false;
  }
  const draco::Mesh& mesh = *decoded.value();
  out.points = mesh.num_points();
  out.indices.reserve(size_t(mesh.num_faces()) * 3);
  for (draco::FaceIndex f(0); f < mesh.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) out.indices.push_back(mesh.face(f)[k].value());
  for (const DracoAttributeRequest& r : requests) {
    const draco::PointAttribute* att = mesh.GetAttributeByUniqueId(r.id);
    if (!att) {
      error = "attribute id " + std::to_string(r.id) + " is not in the Draco mesh";
      return false;
    }
    if (r.components < 1 || r.components > 4) {
      error = "attribute id " + std::to_string(r.id) + ": " + std::to_string(r.components) + " components";
      return false;
    }
    const bool normalize = r.normalize && !att->normalized();
    std::vector<float>& values = out.values.emplace_back(out.points * size_t(r.components));
    float v[4] = {0, 0, 0, 0};
    for (draco::PointIndex i(0); i < mesh.num_points(); ++i) {
      if (!att->ConvertValue<float>(att->mapped_index(i), static_cast<int8_t>(r.components), v)) {
        error =
            "attribute id " + std::to_string(r.id) + " cannot be read as " + std::to_string(r.components) + " floats";
        return false;
      }
      for (int k = 0; k < r.components; ++k)
        values[size_t(i.value()) * size_t(r.components) + size_t(k)] =
            normalize ? normalise(v[k], att->data_type()) : v[k];
    }
  }
  return true;
}

}  // namespace

bool decodeDracoMesh(const uint8_t* data, size_t size, const std::vector<DracoAttributeRequest>& requests,
                     DracoMeshData& out, std::string& error) {
  try {
    return decode(data, size, requests, out, error);
  } catch (const std::exception& e) {
    error = std::string("Draco decoding failed: ") + e.what();
  }
  return false;
}

}  // namespace luster::engine
