// Luster engine: helpers of the procedural scenes (see scene_builder.h).
#include "scene/scene_builder.h"

#include <utility>

namespace luster::engine {

int addMaterial(Scene& scene, const char* name, glm::vec3 color, float metallic, float roughness) {
  Material m;
  m.name = name;
  m.baseColorFactor = glm::vec4(color, 1.0f);
  m.metallicFactor = metallic;
  m.roughnessFactor = roughness;
  scene.materials.push_back(m);
  return int(scene.materials.size()) - 1;
}

void addPointLight(Scene& scene, glm::vec3 position, glm::vec3 color, float intensity) {
  Light light;
  light.type = Light::Type::Point;
  light.position = position;
  light.color = color;
  light.intensity = intensity;
  scene.lights.push_back(light);
}

CameraPath walkthroughPath(std::vector<CameraPose> keys) {
  CameraPath path;
  path.yfov = kWalkthroughYfov;
  path.keys = std::move(keys);
  return path;
}

RoomSlabs roomSlabs(glm::vec3 innerMin, glm::vec3 innerMax, float thickness) {
  const glm::vec3 extent = innerMax - innerMin, mid = 0.5f * (innerMin + innerMax);
  const float t = thickness;
  RoomSlabs r;
  r.floor = {{extent.x + 2 * t, t, extent.z + 2 * t}, {mid.x, innerMin.y - 0.5f * t, mid.z}};
  r.ceiling = {{extent.x + 2 * t, t, extent.z + 2 * t}, {mid.x, innerMax.y + 0.5f * t, mid.z}};
  r.left = {{t, extent.y, extent.z}, {innerMin.x - 0.5f * t, mid.y, mid.z}};
  r.right = {{t, extent.y, extent.z}, {innerMax.x + 0.5f * t, mid.y, mid.z}};
  r.back = {{extent.x, extent.y, t}, {mid.x, mid.y, innerMin.z - 0.5f * t}};
  r.front = {{extent.x, extent.y, t}, {mid.x, mid.y, innerMax.z + 0.5f * t}};
  return r;
}

}  // namespace luster::engine
