// Luster engine: glTF 2.0 -> Scene (see gltf_loader.h for the rules).
#include "scene/gltf_loader.h"

#include "scene/gltf_accessor.h"
#include "scene/gltf_checks.h"
#include "scene/gltf_files.h"
#include "scene/gltf_materials.h"
#include "scene/mesh_utils.h"

#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <map>
#include <string>

namespace luster::engine {

using namespace gltf_detail;

const std::vector<std::string>& supportedRequiredGltfExtensions() {
  static const std::vector<std::string> list = {"KHR_lights_punctual", "KHR_mesh_quantization"};
  return list;
}

namespace {

struct Ctx {
  const tinygltf::Model& model;
  Scene& scene;
  std::vector<std::string>* warnings;
  std::vector<std::vector<int>> meshPrims;  // glTF mesh -> scene meshes, filled on first use
  std::vector<bool> meshDone;
  std::vector<bool> nodeSeen;
  std::map<std::string, bool> warnedOnce;
  size_t triangles = 0, drawn = 0;

  void warn(const std::string& w) {
    if (warnings) warnings->push_back(w);
  }
  void warnOnce(const std::string& key, const std::string& w) {
    if (!warnedOnce[key]) warn(w);
    warnedOnce[key] = true;
  }
};

// Reads an optional attribute of `components` floats with the vertex count `n`.
// Non-finite values are let through for the caller to repair (real exporters write NaN
// normals for degenerate faces; sample-building has some).
bool attribute(const tinygltf::Primitive& p, const char* name, int components, size_t n, const Ctx& c,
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
bool convertPrimitive(Ctx& c, const tinygltf::Primitive& p, const std::string& where, Mesh& mesh, bool& skipped,
                      std::string& err) {
  skipped = false;
  const int mode = p.mode < 0 ? TINYGLTF_MODE_TRIANGLES : p.mode;
  if (mode != TINYGLTF_MODE_TRIANGLES) {
    c.warn(where + ": mode " + std::to_string(mode) + " is not TRIANGLES; skipped");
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
  std::vector<float> pos, nrm, tan, uv;
  bool hasN = false, hasT = false, hasUv = false;
  std::string e;
  if (!readFloats(c.model, p.attributes.at("POSITION"), 3, pos, e)) {
    err = where + " POSITION: " + e;
    return false;
  }
  const size_t n = pos.size() / 3;
  if (!attribute(p, "NORMAL", 3, n, c, nrm, hasN, e) || !attribute(p, "TANGENT", 4, n, c, tan, hasT, e) ||
      !attribute(p, "TEXCOORD_0", 2, n, c, uv, hasUv, e)) {
    err = where + " " + e;
    return false;
  }
  if (p.indices >= 0) {
    if (!readIndices(c.model, p.indices, mesh.indices, e)) {
      err = where + " indices: " + e;
      return false;
    }
    for (size_t i = 0; i < mesh.indices.size(); ++i) {
      if (mesh.indices[i] >= n) {
        err = where + " indices (accessor " + std::to_string(p.indices) + "): index " + std::to_string(i) + " = " +
              std::to_string(mesh.indices[i]) + " >= vertex count " + std::to_string(n);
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
  }
  if (hasN) {
    if (const size_t fixed = repairNormals(mesh, badNormal); fixed > 0)
      c.warn(where + ": " + std::to_string(fixed) + " zero or non-finite normals replaced by face normals");
  }
  if (badTangent) c.warn(where + ": non-finite tangents; all tangents regenerated");
  if (badUv) c.warn(where + ": " + std::to_string(badUv) + " non-finite TEXCOORD_0 values set to 0");
  mesh.material = p.material;
  if (!hasN) generateFlatNormals(mesh);
  if (!hasT || badTangent) generateTangents(mesh);
  computeMeshBounds(mesh);
  return true;
}

bool convertMesh(Ctx& c, int index, std::string& err) {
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

bool localTransform(const tinygltf::Node& n, glm::mat4& m, std::string& err) {
  if (!finiteAll(n.matrix) || !finiteAll(n.translation) || !finiteAll(n.rotation) || !finiteAll(n.scale)) {
    err = "has a non-finite transform";
    return false;
  }
  if (!n.matrix.empty()) {
    if (n.matrix.size() != 16) {
      err = "matrix has " + std::to_string(n.matrix.size()) + " elements, not 16";
      return false;
    }
    for (int k = 0; k < 16; ++k)
      m[k / 4][k % 4] = static_cast<float>(n.matrix[static_cast<size_t>(k)]);  // column-major
    return true;
  }
  if ((!n.translation.empty() && n.translation.size() != 3) || (!n.rotation.empty() && n.rotation.size() != 4) ||
      (!n.scale.empty() && n.scale.size() != 3)) {
    err = "translation/rotation/scale has the wrong number of elements";
    return false;
  }
  glm::vec3 t(0.0f), s(1.0f);
  glm::quat q(1.0f, 0.0f, 0.0f, 0.0f);
  if (!n.translation.empty()) t = glm::vec3(n.translation[0], n.translation[1], n.translation[2]);
  if (!n.scale.empty()) s = glm::vec3(n.scale[0], n.scale[1], n.scale[2]);
  if (!n.rotation.empty()) {  // glTF stores x, y, z, w; glm's constructor takes w first
    q = glm::quat(static_cast<float>(n.rotation[3]), static_cast<float>(n.rotation[0]),
                  static_cast<float>(n.rotation[1]), static_cast<float>(n.rotation[2]));
    const float len = glm::length(q);
    q = len > 1e-12f ? q / len : glm::quat(1.0f, 0.0f, 0.0f, 0.0f);
  }
  glm::mat4 T(1.0f), S(1.0f);
  T[3] = glm::vec4(t, 1.0f);
  S[0][0] = s.x, S[1][1] = s.y, S[2][2] = s.z;
  m = T * glm::mat4_cast(q) * S;
  return true;
}

bool addLight(Ctx& c, const tinygltf::Node& node, const std::string& where, const glm::mat4& world, std::string& err) {
  const auto ext = node.extensions.find("KHR_lights_punctual");
  if (ext == node.extensions.end() || !ext->second.Has("light")) return true;
  const tinygltf::Value& v = ext->second.Get("light");
  const int li = v.IsNumber() ? v.GetNumberAsInt() : -1;
  if (li < 0 || static_cast<size_t>(li) >= c.model.lights.size()) {
    err = where + ": KHR_lights_punctual light " + std::to_string(li) + " does not exist";
    return false;
  }
  const tinygltf::Light& g = c.model.lights[static_cast<size_t>(li)];
  Light l;
  if (g.type == "point")
    l.type = Light::Type::Point;
  else if (g.type == "spot")
    l.type = Light::Type::Spot;
  else if (g.type == "directional")
    l.type = Light::Type::Directional;
  else {
    c.warn(where + ": light type '" + g.type + "' is unknown; ignored");
    return true;
  }
  if ((!g.color.empty() && g.color.size() != 3) || !finiteAll(g.color) || !std::isfinite(g.intensity) ||
      g.intensity < 0.0 || !std::isfinite(g.range) || g.range < 0.0) {
    err = where + ": light " + std::to_string(li) + " has an invalid color, intensity or range";
    return false;
  }
  if (g.color.size() == 3) l.color = glm::vec3(g.color[0], g.color[1], g.color[2]);
  l.intensity = static_cast<float>(g.intensity);
  l.range = static_cast<float>(g.range);
  l.position = glm::vec3(world[3]);
  const glm::vec3 d = glm::mat3(world) * glm::vec3(0.0f, 0.0f, -1.0f);  // lights point down local -Z
  l.direction = glm::length(d) > 1e-12f ? glm::normalize(d) : glm::vec3(0.0f, 0.0f, -1.0f);
  // Spec: 0 <= inner < outer <= pi/2; out-of-range cones are clamped, not refused.
  l.outerConeAngle = glm::clamp(static_cast<float>(g.spot.outerConeAngle), 1e-4f, 1.5707963f);
  l.innerConeAngle = glm::clamp(static_cast<float>(g.spot.innerConeAngle), 0.0f, l.outerConeAngle * 0.9999f);
  c.scene.lights.push_back(l);
  return true;
}

void addCamera(Ctx& c, int ci, const std::string& where, const glm::mat4& world) {
  const tinygltf::Camera& g = c.model.cameras[static_cast<size_t>(ci)];
  if (g.type != "perspective") {
    c.warn(where + ": camera " + std::to_string(ci) + " is " + g.type + "; only perspective cameras are used");
    return;
  }
  Camera cam;
  cam.name = g.name;
  const auto& p = g.perspective;
  if (std::isfinite(p.yfov) && p.yfov > 1e-3 && p.yfov < 3.1) cam.yfov = static_cast<float>(p.yfov);
  if (std::isfinite(p.znear) && p.znear > 0.0) cam.znear = static_cast<float>(p.znear);
  if (std::isfinite(p.zfar) && p.zfar > cam.znear) cam.zfar = static_cast<float>(p.zfar);
  // A camera node may carry scale; the camera-to-world matrix must stay rigid.
  glm::vec3 x = glm::vec3(world[0]), y = glm::vec3(world[1]);
  x = glm::length(x) > 1e-12f ? glm::normalize(x) : glm::vec3(1, 0, 0);
  y = y - x * glm::dot(x, y);
  y = glm::length(y) > 1e-12f ? glm::normalize(y) : glm::vec3(0, 1, 0);
  cam.world = glm::mat4(glm::vec4(x, 0), glm::vec4(y, 0), glm::vec4(glm::cross(x, y), 0), world[3]);
  c.scene.cameras.push_back(cam);
}

bool visitNode(Ctx& c, int index, const glm::mat4& parent, int depth, std::string& err) {
  if (index < 0 || static_cast<size_t>(index) >= c.model.nodes.size()) {
    err = "node " + std::to_string(index) + " does not exist";
    return false;
  }
  const tinygltf::Node& node = c.model.nodes[static_cast<size_t>(index)];
  const std::string where = label("node", index, node.name);
  if (depth > GltfLimits::kMaxNodeDepth) {
    err = where + ": node nesting is deeper than " + std::to_string(GltfLimits::kMaxNodeDepth) + " (limit)";
    return false;
  }
  if (c.nodeSeen[static_cast<size_t>(index)]) {
    err = where + " is reached twice (a cycle or a node with two parents)";
    return false;
  }
  c.nodeSeen[static_cast<size_t>(index)] = true;
  glm::mat4 local(1.0f);
  if (!localTransform(node, local, err)) {
    err = where + ": " + err;
    return false;
  }
  const glm::mat4 world = parent * local;
  if (node.skin >= 0) c.warnOnce("skin", where + ": skinning is ignored (bind pose drawn)");
  if (node.mesh >= 0) {
    if (static_cast<size_t>(node.mesh) >= c.model.meshes.size()) {
      err = where + ": mesh " + std::to_string(node.mesh) + " does not exist";
      return false;
    }
    if (!convertMesh(c, node.mesh, err)) return false;
    const bool flip = glm::determinant(glm::mat3(world)) < 0.0f;  // mirrored: front faces turn CW
    for (int m : c.meshPrims[static_cast<size_t>(node.mesh)]) {
      c.scene.instances.push_back(Instance{m, world, flip});
      c.drawn += c.scene.meshes[static_cast<size_t>(m)].indices.size() / 3;
    }
    if (c.drawn > GltfLimits::kMaxDrawnTriangles) {
      err = where + ": more than " + std::to_string(GltfLimits::kMaxDrawnTriangles) + " triangles drawn (limit)";
      return false;
    }
  }
  if (node.camera >= 0) {
    if (static_cast<size_t>(node.camera) >= c.model.cameras.size()) {
      err = where + ": camera " + std::to_string(node.camera) + " does not exist";
      return false;
    }
    addCamera(c, node.camera, where, world);
  }
  if (!addLight(c, node, where, world, err)) return false;
  for (int child : node.children)
    if (!visitNode(c, child, world, depth + 1, err)) return false;
  return true;
}

std::string joinLines(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  for (char& ch : s)
    if (ch == '\n') ch = ';';
  return s;
}

bool loadImpl(const std::string& path, Scene& out, std::string& error, std::vector<std::string>* warnings) {
  namespace fs = std::filesystem;
  const std::string file = fs::path(path).filename().string();
  auto fail = [&](const std::string& what) {
    error = file + ": " + what;
    return false;
  };
  out = Scene{};
  std::vector<unsigned char> bytes;
  std::string e;
  if (!readFileLimited(path, bytes, e)) return fail(e);
  std::string ext = fs::path(path).extension().string();
  for (char& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  const bool glb = ext == ".glb" || (bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0);
  size_t jsonOff = 0, jsonSize = bytes.size();
  if (glb && !checkGlbContainer(bytes, jsonOff, jsonSize, e)) return fail(e);
  if (!precheckJson(reinterpret_cast<const char*>(bytes.data()) + jsonOff, jsonSize, supportedRequiredGltfExtensions(),
                    e))
    return fail(e);

  Sandbox sandbox;
  std::error_code ec;
  sandbox.root = fs::absolute(path, ec).lexically_normal().parent_path().string();
  while (sandbox.root.size() > 1 && sandbox.root.back() == '/') sandbox.root.pop_back();
  tinygltf::TinyGLTF loader;
  loader.SetFsCallbacks(sandboxCallbacks(sandbox));
  loader.SetImageLoader(&limitedImageLoader, nullptr);
  tinygltf::Model model;
  std::string terr, twarn;
  const unsigned int len = static_cast<unsigned int>(bytes.size());
  const bool ok = glb ? loader.LoadBinaryFromMemory(&model, &terr, &twarn, bytes.data(), len, sandbox.root)
                      : loader.LoadASCIIFromString(&model, &terr, &twarn, reinterpret_cast<const char*>(bytes.data()),
                                                   len, sandbox.root);
  // A URI outside the folder is refused even where tinygltf only warns (images).
  if (!sandbox.violation.empty()) return fail(sandbox.violation);
  if (!ok) return fail(joinLines(terr.empty() ? "tinygltf could not parse the file" : terr));
  if (warnings && !twarn.empty()) warnings->push_back(file + ": " + joinLines(twarn));
  if (model.nodes.size() > GltfLimits::kMaxNodes)
    return fail(std::to_string(model.nodes.size()) + " nodes, over the limit of " +
                std::to_string(GltfLimits::kMaxNodes));

  Ctx c{model, out, warnings, {}, {}, {}, {}, 0, 0};
  c.meshPrims.resize(model.meshes.size());
  c.meshDone.assign(model.meshes.size(), false);
  c.nodeSeen.assign(model.nodes.size(), false);
  if (!convertMaterials(model, out, warnings, e)) return fail(e);

  std::vector<int> roots;
  if (model.defaultScene >= static_cast<int>(model.scenes.size()))
    return fail("default scene " + std::to_string(model.defaultScene) + " does not exist");
  if (!model.scenes.empty()) {
    roots = model.scenes[static_cast<size_t>(std::max(model.defaultScene, 0))].nodes;
  } else {
    // No scene at all: draw every node that is nobody's child.
    std::vector<bool> isChild(model.nodes.size(), false);
    for (const auto& n : model.nodes)
      for (int ch : n.children)
        if (ch >= 0 && static_cast<size_t>(ch) < isChild.size()) isChild[static_cast<size_t>(ch)] = true;
    for (size_t i = 0; i < model.nodes.size(); ++i)
      if (!isChild[i]) roots.push_back(static_cast<int>(i));
  }
  for (int r : roots)
    if (!visitNode(c, r, glm::mat4(1.0f), 0, e)) return fail(e);
  out.name = fs::path(path).stem().string();
  out.updateBounds();
  return true;
}

}  // namespace

bool loadGltf(const std::string& path, Scene& out, std::string& error, std::vector<std::string>* warnings) {
  try {
    return loadImpl(path, out, error, warnings);
  } catch (const std::bad_alloc&) {
    error = std::filesystem::path(path).filename().string() + ": out of memory";
  } catch (const std::exception& ex) {
    error = std::filesystem::path(path).filename().string() + ": " + ex.what();
  } catch (...) {
    error = std::filesystem::path(path).filename().string() + ": unknown error";
  }
  return false;
}

}  // namespace luster::engine
