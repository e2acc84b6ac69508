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
  // An arc of six keys around the front (+Z), 15 degrees above the centre, each at the distance
  // that just fits the box.
  constexpr float kElevation = 15.0f * 0.01745329252f;
  for (int i = 0; i < 6; ++i) {
    const float a = (-60.0f + 24.0f * static_cast<float>(i)) * 0.01745329252f;
    const glm::vec3 dir(std::sin(a) * std::cos(kElevation), std::sin(kElevation), std::cos(a) * std::cos(kElevation));
    CameraPose k;
    k.position = centre + dir * framingDistance(scene.boundsMin, scene.boundsMax, dir, path.yfov);
    k.target = centre;
    path.keys.push_back(k);
  }
  return path;
}

float framingDistance(const glm::vec3& lo, const glm::vec3& hi, const glm::vec3& dir, float yfov) {
  const glm::vec3 centre = 0.5f * (lo + hi);
  const glm::vec3 back = glm::normalize(dir);
  // The frame of CameraPose::world() looking at the centre from centre + back * d.
  glm::vec3 right = glm::cross(-back, glm::vec3(0.0f, 1.0f, 0.0f));
  right = glm::length(right) > 1e-6f ? glm::normalize(right) : glm::vec3(1.0f, 0.0f, 0.0f);
  const glm::vec3 up = glm::cross(right, -back);
  // Corner c lies at view depth d - c.back; it is inside the frame (square, vertical fov, shrunk
  // by kFramingMargin) when |c.right| and |c.up| <= tan(yfov/2) * margin * depth.
  const float t = std::tan(0.5f * yfov) * kFramingMargin;
  const float radius = std::max(0.5f * glm::length(hi - lo), 1e-6f);
  float d = 0.0f;
  for (int c = 0; c < 8; ++c) {
    const glm::vec3 o = glm::vec3(c & 1 ? hi.x : lo.x, c & 2 ? hi.y : lo.y, c & 4 ? hi.z : lo.z) - centre;
    const float along = glm::dot(o, back);
    d = std::max(d, along + std::max(std::abs(glm::dot(o, right)), std::abs(glm::dot(o, up))) / t);
    d = std::max(d, along + 0.05f * radius);  // every corner in front of the camera
  }
  return d;
}

void addLightsFromBounds(Scene& scene, const CameraPose& view) {
  const glm::vec3 centre = 0.5f * (scene.boundsMin + scene.boundsMax);
  const float radius = std::max(0.5f * glm::length(scene.boundsMax - scene.boundsMin), 1e-6f);
  // The camera's frame (towards the camera, right, up); a camera at the centre looks down -Z.
  glm::vec3 toCamera = view.position - view.target;
  toCamera = glm::length(toCamera) > 1e-12f ? glm::normalize(toCamera) : glm::vec3(0.0f, 0.0f, 1.0f);
  const glm::mat4 w = CameraPose{centre + toCamera, centre}.world();
  const glm::vec3 right(w[0]), up(w[1]);
  struct Generated {
    glm::vec3 dir;  // from the centre, camera frame
    float lux;      // irradiance at the centre
  };
  // Key above and to the left of the camera, a weaker fill low on the right, a rim behind.
  const Generated lights[3] = {{glm::normalize(toCamera - 0.6f * right + 0.7f * up), kKeyLux},
                               {glm::normalize(toCamera + 0.9f * right - 0.1f * up), 0.35f * kKeyLux},
                               {glm::normalize(-toCamera + 0.3f * right + 0.9f * up), 0.5f * kKeyLux}};
  for (const Generated& g : lights) {
    Light l;
    l.type = Light::Type::Point;
    // At kLightDistance radii from the centre: outside the bounding sphere, so outside the box.
    const float d = kLightDistance * radius;
    l.position = centre + g.dir * d;
    l.intensity = g.lux * d * d;  // E = I / d^2 at the centre, whatever the scene's units
    scene.lights.push_back(l);
  }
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
    walkthrough = walkthroughFromScene(scene);
    if (scene.lights.empty()) addLightsFromBounds(scene, walkthrough.at(0.5f));
    return true;
  } catch (const std::exception& e) {
    error = pathOrEmpty + ": " + e.what();
  }
  return false;
}

}  // namespace luster::engine
