// The G-buffer tests' analytic scene and camera (see gbuffer_test_scene.h).
#include "gbuffer_test_scene.h"

#include "stereo.h"

#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

namespace luster::test::gbuffer_scene {

namespace {

/// Appends a triangle wound counter-clockwise as seen from the side `outward` points to.
void addTriangle(Mesh& m, uint32_t a, uint32_t b, uint32_t c, const glm::vec3& outward) {
  const glm::vec3 n =
      glm::cross(m.vertices[b].position - m.vertices[a].position, m.vertices[c].position - m.vertices[a].position);
  if (glm::dot(n, outward) >= 0.0f)
    m.indices.insert(m.indices.end(), {a, b, c});
  else
    m.indices.insert(m.indices.end(), {a, c, b});
}

Mesh makeSphere(int segments, int rings) {
  Mesh m;
  for (int r = 0; r <= rings; ++r) {
    const float theta = glm::pi<float>() * float(r) / float(rings);
    for (int s = 0; s <= segments; ++s) {
      const float phi = glm::two_pi<float>() * float(s) / float(segments);
      Vertex v;
      v.normal = glm::vec3(std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi));
      v.position = v.normal * kSphereRadius;
      v.uv = glm::vec2(float(s) / float(segments), float(r) / float(rings));
      m.vertices.push_back(v);
    }
  }
  for (int r = 0; r < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      const uint32_t a = uint32_t(r * (segments + 1) + s), b = a + 1, c = a + uint32_t(segments + 1), d = c + 1;
      const glm::vec3 out = m.vertices[a].normal + m.vertices[d].normal;
      if (r != 0) addTriangle(m, a, c, b, out);  // skip the degenerate pole triangles
      if (r != rings - 1) addTriangle(m, b, c, d, out);
    }
  m.boundsMin = glm::vec3(-kSphereRadius);
  m.boundsMax = glm::vec3(kSphereRadius);
  return m;
}

Mesh makePlane() {
  Mesh m;
  const float h = kPlaneHalf;
  for (glm::vec2 p : {glm::vec2(-h, -h), glm::vec2(h, -h), glm::vec2(h, h), glm::vec2(-h, h)}) {
    Vertex v;
    v.position = glm::vec3(p.x, 0.0f, p.y);
    v.normal = glm::vec3(0, 1, 0);
    m.vertices.push_back(v);
  }
  addTriangle(m, 0, 1, 2, glm::vec3(0, 1, 0));
  addTriangle(m, 0, 2, 3, glm::vec3(0, 1, 0));
  m.boundsMin = glm::vec3(-h, 0, -h);
  m.boundsMax = glm::vec3(h, 0, h);
  return m;
}

}  // namespace

Scene makeScene() {
  Scene s;
  s.name = "sphere-on-plane";
  s.meshes = {makeSphere(64, 32), makePlane()};
  s.meshes[0].material = 0;
  s.meshes[1].material = 1;
  Material red;
  red.baseColorFactor = glm::vec4(0.8f, 0.3f, 0.2f, 1.0f);
  red.metallicFactor = 0.0f;
  red.roughnessFactor = 0.35f;
  Material grey;
  grey.baseColorFactor = glm::vec4(0.5f, 0.5f, 0.5f, 1.0f);
  grey.metallicFactor = 0.2f;
  grey.roughnessFactor = 0.7f;
  s.materials = {red, grey};
  Instance sphere;
  sphere.mesh = 0;
  sphere.transform = glm::translate(glm::mat4(1.0f), kSphereCentre);
  Instance plane;
  plane.mesh = 1;
  s.instances = {sphere, plane};
  Light point;
  point.type = Light::Type::Point;
  point.position = glm::vec3(2.0f, 4.0f, 3.0f);
  point.intensity = 40.0f;
  point.range = 20.0f;
  Light sun;
  sun.type = Light::Type::Directional;
  sun.direction = glm::normalize(glm::vec3(-0.5f, -1.0f, -0.3f));
  sun.color = glm::vec3(1.0f, 0.9f, 0.8f);
  sun.intensity = 1.5f;
  s.lights = {point, sun};
  s.ambient = glm::vec3(0.03f);
  s.updateBounds();
  return s;
}

TestCamera makeCamera(const glm::vec3& position, const glm::vec3& target) {
  TestCamera c;
  CameraPose pose;
  pose.position = position;
  pose.target = target;
  c.world = pose.world();
  c.view = glm::inverse(c.world);
  c.proj = perspectiveReversedZ(0.9f, float(kW) / float(kH), kZNear);
  return c;
}

glm::vec3 rgb(const FloatImage& img, uint32_t x, uint32_t y) {
  return {img.at(x, y, 0), img.at(x, y, 1), img.at(x, y, 2)};
}

}  // namespace luster::test::gbuffer_scene
