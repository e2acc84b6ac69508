// Luster engine: glTF 2.0 -> Scene (see gltf_loader.h for the rules).
#include "scene/gltf_loader.h"

#include "scene/gltf_accessor.h"
#include "scene/gltf_checks.h"
#include "scene/gltf_files.h"
#include "scene/gltf_materials.h"
#include "scene/gltf_primitives.h"

#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <map>
#include <string>

namespace luster::engine {

using namespace gltf_detail;

const std::vector<std::string>& supportedRequiredGltfExtensions() {
  static const std::vector<std::string> list = {"KHR_lights_punctual",        "KHR_mesh_quantization",
                                                "KHR_texture_transform",      "KHR_materials_emissive_strength",
                                                "KHR_draco_mesh_compression", "KHR_materials_transmission",
                                                "KHR_materials_clearcoat"};
  return list;
}

namespace {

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

bool addLight(LoadCtx& c, const tinygltf::Node& node, const std::string& where, const glm::mat4& world,
              std::string& err) {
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

void addCamera(LoadCtx& c, int ci, const std::string& where, const glm::mat4& world) {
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

bool visitNode(LoadCtx& c, int index, const glm::mat4& parent, int depth, std::string& err) {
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
  dropDracoIndices(bytes, glb, jsonOff, jsonSize);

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

  const auto& supported = supportedRequiredGltfExtensions();
  for (const std::string& used : model.extensionsUsed)
    if (std::find(supported.begin(), supported.end(), used) == supported.end() && warnings)
      warnings->push_back(file + ": optional extension " + used + " is not supported; ignored");
  LoadCtx c{model, out, warnings, {}, {}, {}, {}, 0, 0, 0};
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
  // An empty image with exit code 0 would look like a renderer bug: say why nothing is drawn.
  if (out.triangleCount() == 0) {
    if (c.droppedPrimitives > 0)
      return fail("nothing to draw: no triangles (" + std::to_string(c.droppedPrimitives) +
                  " primitive(s) of points or lines dropped; only TRIANGLES are drawn)");
    return fail("nothing to draw: no triangles (no node of the scene carries a triangle mesh)");
  }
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
