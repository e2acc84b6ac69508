// Luster engine: glTF primitives -> Scene meshes (see gltf_primitives.h).
#include "scene/gltf_primitives.h"

#include "scene/gltf_accessor.h"
#include "scene/gltf_checks.h"
#include "scene/gltf_draco.h"
#include "scene/gltf_loader.h"
#include "scene/mesh_utils.h"

#include <glm/gtc/type_ptr.hpp>

#include <cmath>
#include <string>

namespace luster::engine::gltf_detail {

namespace {

// Reads an optional attribute of `components` floats with the vertex count `n`.
// Non-finite values are let through for the caller to repair (real exporters write NaN
// normals for degenerate faces; sample-building has some).
bool attribute(const tinygltf::Primitive& p, const char* name, int components, size_t n, const LoadCtx& c,
               std::vector<float>& out, bool& present, std::string& err) {
  const auto it = p.attributes.find(name);
  present = it != p.attributes.end();
  if (!present) return true;
  if (!readFloats(c.model, it->second, components, out, err, true)) {
    err = std::string(name) + ": " + err;
    return false;
  }
  if (out.size() != n * static_cast<size_t>(components)) {
    err = std::string(name) + ": accessor " + std::to_string(it->second) + " has " +
          std::to_string(out.size() / components) + " elements, POSITION has " + std::to_string(n);
    return false;
  }
  return true;
}

bool finiteVec(const float* v, int n) {
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(v[i])) return false;
  return true;
}

// Vertices whose normal was missing or broken get the area-weighted normal of their faces.
size_t repairNormals(Mesh& mesh, const std::vector<bool>& bad) {
  std::vector<glm::vec3> acc(mesh.vertices.size(), glm::vec3(0.0f));
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const uint32_t i[3] = {mesh.indices[t], mesh.indices[t + 1], mesh.indices[t + 2]};
    const glm::vec3 g = glm::cross(mesh.vertices[i[1]].position - mesh.vertices[i[0]].position,
                                   mesh.vertices[i[2]].position - mesh.vertices[i[0]].position);
    for (uint32_t k : i)
      if (bad[k]) acc[k] += g;
  }
  size_t n = 0;
  for (size_t v = 0; v < bad.size(); ++v) {
    if (!bad[v]) continue;
    const float len = glm::length(acc[v]);
    mesh.vertices[v].normal = len > 0.0f ? acc[v] / len : glm::vec3(0.0f, 0.0f, 1.0f);
    ++n;
  }
  return n;
}

// One primitive -> one Mesh. skipped = true for primitives that are not triangle lists.
bool convertPrimitive(LoadCtx& c, const tinygltf::Primitive& p, const std::string& where, Mesh& mesh, bool& skipped,
                      std::string& err) {
  skipped = false;
  const int mode = p.mode < 0 ? TINYGLTF_MODE_TRIANGLES : p.mode;
  if (mode != TINYGLTF_MODE_TRIANGLES) {
    static const char* const kModes[] = {"POINTS",    "LINES",          "LINE_LOOP",   "LINE_STRIP",
                                         "TRIANGLES", "TRIANGLE_STRIP", "TRIANGLE_FAN"};
    const std::string name = mode >= 0 && mode <= 6 ? kModes[mode] : "mode " + std::to_string(mode);
    c.warn(where + ": " + name + " primitive dropped (only TRIANGLES are drawn)");
    ++c.droppedPrimitives;
    skipped = true;
    return true;
  }
  if (p.attributes.find("POSITION") == p.attributes.end()) {
    err = where + ": has no POSITION attribute";
    return false;
  }
  if (p.material < -1 || p.material >= static_cast<int>(c.model.materials.size())) {
    err = where + ": material " + std::to_string(p.material) + " does not exist";
    return false;
  }
  if (!p.targets.empty()) c.warnOnce("morph", where + ": morph targets are ignored (base shape drawn)");
  std::vector<float> pos, nrm, tan, uv, uv1;
  bool hasN = false, hasT = false, hasUv = false, hasUv1 = false;
  std::string e;
  // KHR_draco_mesh_compression: the attributes it names and the indices come from the Draco
  // buffer; any other attribute from its accessor as usual.
  DracoGeometry draco;
  const auto dracoExt = p.extensions.find("KHR_draco_mesh_compression");
  const bool isDraco = dracoExt != p.extensions.end();
  if (isDraco &&
      !decodeDraco(c.model, p, dracoExt->second,
                   {{"POSITION", 3}, {"NORMAL", 3}, {"TANGENT", 4}, {"TEXCOORD_0", 2}, {"TEXCOORD_1", 2}}, draco, e)) {
    err = where + ": " + e;
    return false;
  }
  auto fromDraco = [&](const char* name, std::vector<float>& out, bool& present) {
    const auto it = draco.attributes.find(name);
    if (it == draco.attributes.end()) return false;
    out = std::move(it->second);
    present = true;
    return true;
  };
  bool hasPos = true;
  if (!fromDraco("POSITION", pos, hasPos) && !readFloats(c.model, p.attributes.at("POSITION"), 3, pos, e)) {
    err = where + " POSITION: " + e;
    return false;
  }
  const size_t n = pos.size() / 3;
  auto read = [&](const char* name, int components, std::vector<float>& out, bool& present) {
    return fromDraco(name, out, present) || attribute(p, name, components, n, c, out, present, e);
  };
  if (!read("NORMAL", 3, nrm, hasN) || !read("TANGENT", 4, tan, hasT) || !read("TEXCOORD_0", 2, uv, hasUv) ||
      !read("TEXCOORD_1", 2, uv1, hasUv1)) {
    err = where + " " + e;
    return false;
  }
  if (isDraco || p.indices >= 0) {
    if (isDraco) {
      mesh.indices = std::move(draco.indices);
    } else if (!readIndices(c.model, p.indices, mesh.indices, e)) {
      err = where + " indices: " + e;
      return false;
    }
    for (size_t i = 0; i < mesh.indices.size(); ++i) {
      if (mesh.indices[i] >= n) {
        err = where + " indices (" + (isDraco ? std::string("Draco") : "accessor " + std::to_string(p.indices)) +
              "): index " + std::to_string(i) + " = " + std::to_string(mesh.indices[i]) + " >= vertex count " +
              std::to_string(n);
        return false;
      }
    }
  } else {
    mesh.indices.resize(n);  // non-indexed: vertices taken in order
    for (size_t i = 0; i < n; ++i) mesh.indices[i] = static_cast<uint32_t>(i);
  }
  if (mesh.indices.size() % 3 != 0) {
    c.warn(where + ": index count " + std::to_string(mesh.indices.size()) +
           " is not a multiple of 3; the rest is dropped");
    mesh.indices.resize(mesh.indices.size() / 3 * 3);
  }
  c.triangles += mesh.indices.size() / 3;
  if (c.triangles > GltfLimits::kMaxTriangles) {
    err = where + ": the file has more than " + std::to_string(GltfLimits::kMaxTriangles) + " triangles (limit)";
    return false;
  }
  mesh.vertices.resize(n);
  std::vector<bool> badNormal(hasN ? n : 0, false);
  bool badTangent = false;
  size_t badUv = 0;
  for (size_t v = 0; v < n; ++v) {
    Vertex& x = mesh.vertices[v];
    x.position = glm::make_vec3(&pos[v * 3]);
    if (hasN) {
      const glm::vec3 nn = glm::make_vec3(&nrm[v * 3]);
      const float len = glm::length(nn);
      badNormal[v] = !finiteVec(&nrm[v * 3], 3) || !(len > 1e-12f);
      if (!badNormal[v]) x.normal = nn / len;
    }
    if (hasT) {
      const glm::vec3 t = glm::make_vec3(&tan[v * 4]);
      const float len = glm::length(t);
      badTangent = badTangent || !finiteVec(&tan[v * 4], 4) || !(len > 1e-12f);
      x.tangent = glm::vec4(t / len, tan[v * 4 + 3] < 0.0f ? -1.0f : 1.0f);
    }
    if (hasUv && finiteVec(&uv[v * 2], 2))
      x.uv = glm::make_vec2(&uv[v * 2]);
    else if (hasUv)
      ++badUv;
    if (hasUv1 && finiteVec(&uv1[v * 2], 2))
      x.uv1 = glm::make_vec2(&uv1[v * 2]);
    else if (hasUv1)
      ++badUv;
  }
  if (hasN) {
    if (const size_t fixed = repairNormals(mesh, badNormal); fixed > 0)
      c.warn(where + ": " + std::to_string(fixed) + " zero or non-finite normals replaced by face normals");
  }
  if (badTangent) c.warn(where + ": non-finite tangents; all tangents regenerated");
  if (badUv) c.warn(where + ": " + std::to_string(badUv) + " non-finite TEXCOORD_0/1 values set to 0");
  mesh.material = p.material;
  if (!hasN) generateFlatNormals(mesh);
  if (!hasT || badTangent) generateTangents(mesh);
  computeMeshBounds(mesh);
  return true;
}

}  // namespace

bool convertMesh(LoadCtx& c, int index, std::string& err) {
  const size_t i = static_cast<size_t>(index);
  if (c.meshDone[i]) return true;
  c.meshDone[i] = true;
  const tinygltf::Mesh& gm = c.model.meshes[i];
  for (size_t p = 0; p < gm.primitives.size(); ++p) {
    const std::string where = label("mesh", index, gm.name) + " primitive " + std::to_string(p);
    Mesh mesh;
    bool skipped = false;
    if (!convertPrimitive(c, gm.primitives[p], where, mesh, skipped, err)) return false;
    if (skipped || mesh.indices.empty()) continue;
    c.meshPrims[i].push_back(static_cast<int>(c.scene.meshes.size()));
    c.scene.meshes.push_back(std::move(mesh));
  }
  return true;
}

}  // namespace luster::engine::gltf_detail
