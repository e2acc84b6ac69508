// Luster engine: composing scenes, generated lights and walkthroughs, and loadAnyScene.
#include "scene/default_scene.h"
#include "scene/gltf_loader.h"
#include "scene/scene_description.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#ifndef LUSTER_DEFAULT_ASSETS_DIR
#define LUSTER_DEFAULT_ASSETS_DIR ""
#endif

namespace luster::engine {

std::string assetsDir() {
  const char* env = std::getenv("LUSTER_ASSETS_DIR");
  if (env && *env) return env;
  return LUSTER_DEFAULT_ASSETS_DIR;
}

void appendScene(Scene& dst, const Scene& src, const glm::mat4& transform) {
  const int meshBase = static_cast<int>(dst.meshes.size());
  const int matBase = static_cast<int>(dst.materials.size());
  const int texBase = static_cast<int>(dst.textures.size());
  for (Mesh m : src.meshes) {
    if (m.material >= 0) m.material += matBase;
    dst.meshes.push_back(std::move(m));
  }
  for (Material m : src.materials) {
    for (int* t : {&m.baseColorTexture, &m.metallicRoughnessTexture, &m.normalTexture})
      if (*t >= 0) *t += texBase;
    dst.materials.push_back(std::move(m));
  }
  dst.textures.insert(dst.textures.end(), src.textures.begin(), src.textures.end());
  for (Instance inst : src.instances) {
    inst.mesh += meshBase;
    inst.transform = transform * inst.transform;
    inst.flipWinding = glm::determinant(glm::mat3(inst.transform)) < 0.0f;
    dst.instances.push_back(inst);
  }
  const glm::mat3 linear(transform);
  for (Light l : src.lights) {
    l.position = glm::vec3(transform * glm::vec4(l.position, 1.0f));
    const glm::vec3 d = linear * l.direction;
    if (glm::length(d) > 1e-12f) l.direction = glm::normalize(d);
    dst.lights.push_back(l);
  }
  for (Camera c : src.cameras) {
    // Keep the camera rigid under a scaled item: only rotation and translation carry over.
    glm::mat4 w = transform * c.world;
    for (int k = 0; k < 3; ++k) {
      const glm::vec3 axis(w[k]);
      if (glm::length(axis) > 1e-12f) w[k] = glm::vec4(glm::normalize(axis), 0.0f);
    }
    c.world = w;
    dst.cameras.push_back(c);
  }
}

CameraPath walkthroughFromScene(const Scene& scene) {
  CameraPath path;
  const glm::vec3 centre = 0.5f * (scene.boundsMin + scene.boundsMax);
  const glm::vec3 ext = scene.boundsMax - scene.boundsMin;
  const float radius = std::max(0.5f * glm::length(ext), 1e-3f);
  if (!scene.cameras.empty()) {
    const Camera& cam = scene.cameras.front();
    const glm::vec3 pos(cam.world[3]), fwd = -glm::vec3(cam.world[2]), right(cam.world[0]);
    const float d = std::max(glm::length(centre - pos), 0.1f * radius);
    const float s = 0.1f * d;  // a small sideways dolly keeps the author's framing
    path.yfov = cam.yfov;
    path.keys = {{pos, pos + fwd * d}, {pos + right * s, pos + right * s + fwd * d}};
    return path;
  }
  path.yfov = 60.0f * 0.01745329252f;
  // At 2.2 radii a 60 degree frustum holds the whole bounding sphere.
  const float dist = 2.2f * radius, h = 0.25f * ext.y;
  for (int i = 0; i < 6; ++i) {
    const float a = (-60.0f + 24.0f * static_cast<float>(i)) * 0.01745329252f;
    CameraPose k;
    k.position = centre + glm::vec3(dist * std::sin(a), h, dist * std::cos(a));
    k.target = centre;
    path.keys.push_back(k);
  }
  return path;
}

void addLightsFromBounds(Scene& scene) {
  const glm::vec3 lo = scene.boundsMin, ext = scene.boundsMax - scene.boundsMin;
  const glm::vec3 centre = lo + 0.5f * ext;
  const glm::vec3 spots[2] = {lo + glm::vec3(0.3f, 0.8f, 0.7f) * ext, lo + glm::vec3(0.7f, 0.8f, 0.3f) * ext};
  for (const glm::vec3& p : spots) {
    Light l;
    l.type = Light::Type::Point;
    l.position = p;
    // E = I / d^2: ~3 lux at the centre from each light, whatever the scene's units.
    const float d = std::max(glm::length(centre - p), 0.5f);
    l.intensity = 3.0f * d * d;
    scene.lights.push_back(l);
  }
}

bool loadAnyScene(const std::string& pathOrEmpty, Scene& scene, CameraPath& walkthrough, std::string& error) {
  try {
    if (pathOrEmpty.empty()) {
      scene = makeDefaultScene();
      walkthrough = defaultWalkthrough();
      return true;
    }
    std::string ext = std::filesystem::path(pathOrEmpty).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (ext == ".json") return loadSceneDescription(pathOrEmpty, scene, &walkthrough, error);
    if (ext != ".gltf" && ext != ".glb") {
      error = pathOrEmpty + ": unknown scene type (expected .gltf, .glb or a .json scene description)";
      return false;
    }
    if (!loadGltf(pathOrEmpty, scene, error)) return false;
    if (scene.lights.empty()) addLightsFromBounds(scene);
    walkthrough = walkthroughFromScene(scene);
    return true;
  } catch (const std::exception& e) {
    error = pathOrEmpty + ": " + e.what();
  }
  return false;
}

}  // namespace luster::engine
