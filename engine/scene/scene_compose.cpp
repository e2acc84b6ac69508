// Luster engine: composing scenes, generated lights and walkthroughs, and loadAnyScene.
#include "scene/default_scene.h"
#include "scene/gltf_loader.h"
#include "scene/scene_description.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>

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
    for (int* t : {&m.baseColorTexture, &m.metallicRoughnessTexture, &m.normalTexture, &m.emissiveTexture,
                   &m.clearcoatTexture, &m.clearcoatRoughnessTexture})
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
  // An arc of seven keys around the front (+Z), 15 degrees above the centre, each framing the
  // scene's vertices as tightly as the frame allows; the middle one (t = 0.5) looks from +Z.
  constexpr float kElevation = 15.0f * 0.01745329252f;
  for (int i = 0; i < 7; ++i) {
    const float a = (-60.0f + 20.0f * static_cast<float>(i)) * 0.01745329252f;
    const glm::vec3 dir(std::sin(a) * std::cos(kElevation), std::sin(kElevation), std::cos(a) * std::cos(kElevation));
    path.keys.push_back(framingPose(scene, dir, path.yfov));
  }
  return path;
}

CameraPose framingPose(const Scene& scene, const glm::vec3& dir, float yfov) {
  const glm::vec3 centre = 0.5f * (scene.boundsMin + scene.boundsMax);
  const glm::vec3 back = glm::normalize(dir);
  // The orientation of CameraPose::world() looking down -back.
  glm::vec3 right = glm::cross(-back, glm::vec3(0.0f, 1.0f, 0.0f));
  right = glm::length(right) > 1e-6f ? glm::normalize(right) : glm::vec3(1.0f, 0.0f, 0.0f);
  const glm::vec3 up = glm::cross(right, -back);
  // With the camera at centre + cx right + cy up + D back, a point p (x, y, z in that frame,
  // relative to the centre) is inside the frame (tx = aspect * ty, ty = tan(yfov / 2), both
  // shrunk by kFramingMargin) when |x - cx| <= tx (D - z) and |y - cy| <= ty (D - z). With
  // A = max(x + tx z), B = max(tx z - x) that is cx + tx D >= A and tx D - cx >= B: the least D
  // is (A + B) / 2tx, at cx = (A - B) / 2; the same for y; D is the larger of the two. This
  // also centres the projection on the frame.
  const float ty = std::tan(0.5f * yfov) * kFramingMargin, tx = ty * kFramingAspect;
  const float lowest = -std::numeric_limits<float>::max();
  float ax = lowest, bx = lowest, ay = lowest, by = lowest, nearest = lowest;
  for (const Instance& inst : scene.instances) {
    if (inst.mesh < 0 || static_cast<size_t>(inst.mesh) >= scene.meshes.size()) continue;
    for (const Vertex& v : scene.meshes[static_cast<size_t>(inst.mesh)].vertices) {
      const glm::vec3 o = glm::vec3(inst.transform * glm::vec4(v.position, 1.0f)) - centre;
      const float x = glm::dot(o, right), y = glm::dot(o, up), z = glm::dot(o, back);
      ax = std::max(ax, x + tx * z), bx = std::max(bx, tx * z - x);
      ay = std::max(ay, y + ty * z), by = std::max(by, ty * z - y);
      nearest = std::max(nearest, z);
    }
  }
  const float radius = std::max(0.5f * glm::length(scene.boundsMax - scene.boundsMin), 1e-6f);
  CameraPose pose;
  if (nearest == lowest) {  // no vertices: the bounding sphere
    pose.position = centre + back * (radius / ty);
    pose.target = centre;
    return pose;
  }
  const float d = std::max({0.5f * (ax + bx) / tx, 0.5f * (ay + by) / ty, nearest + 0.05f * radius});
  const glm::vec3 shift = 0.5f * (ax - bx) * right + 0.5f * (ay - by) * up;
  pose.position = centre + shift + back * d;
  pose.target = centre + shift;
  return pose;
}

void addLightsFromBounds(Scene& scene, const CameraPose& view) {
  const glm::vec3 centre = 0.5f * (scene.boundsMin + scene.boundsMax);
  const float radius = std::max(0.5f * glm::length(scene.boundsMax - scene.boundsMin), 1e-6f);
  // The camera's frame (towards the camera, right, up); a camera at the centre looks down -Z.
  glm::vec3 toCamera = view.position - view.target;
  toCamera = glm::length(toCamera) > 1e-12f ? glm::normalize(toCamera) : glm::vec3(0.0f, 0.0f, 1.0f);
  const glm::mat4 w = CameraPose{centre + toCamera, centre}.world();
  const glm::vec3 right(w[0]), up(w[1]);
  // One key light above and to the left of the camera: the environment (Scene::environment) does
  // the fill and the rim, and gives the gloss.
  const glm::vec3 dir = glm::normalize(toCamera - 0.6f * right + 0.7f * up);
  Light l;
  l.type = Light::Type::Point;
  // At kLightDistance radii from the centre: outside the bounding sphere, so outside the box.
  const float d = kLightDistance * radius;
  l.position = centre + dir * d;
  l.intensity = kKeyLux * d * d;  // E = I / d^2 at the centre, whatever the scene's units
  scene.lights.push_back(l);
}

void setEnvironmentFile(Scene& scene, const std::string& file) {
  scene.environment.enabled = true;
  scene.environment.file = file;
}

size_t printSceneWarnings(const char* program, const std::vector<std::string>& warnings) {
  for (const std::string& w : warnings) std::fprintf(stderr, "%s: warning: %s\n", program, w.c_str());
  return warnings.size();
}

bool loadAnyScene(const std::string& pathOrEmpty, Scene& scene, CameraPath& walkthrough, std::string& error,
                  std::vector<std::string>* warnings) {
  try {
    if (pathOrEmpty.empty()) {
      scene = makeDefaultScene();
      scene.environment.enabled = true;
      walkthrough = defaultWalkthrough();
      return true;
    }
    std::string ext = std::filesystem::path(pathOrEmpty).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (ext == ".json") return loadSceneDescription(pathOrEmpty, scene, &walkthrough, error, warnings);
    if (ext != ".gltf" && ext != ".glb") {
      error = pathOrEmpty + ": unknown scene type (expected .gltf, .glb or a .json scene description)";
      return false;
    }
    if (!loadGltf(pathOrEmpty, scene, error, warnings)) return false;
    scene.environment.enabled = true;
    walkthrough = walkthroughFromScene(scene);
    if (scene.lights.empty()) addLightsFromBounds(scene, walkthrough.at(0.5f));
    return true;
  } catch (const std::exception& e) {
    error = pathOrEmpty + ": " + e.what();
  }
  return false;
}

}  // namespace luster::engine
