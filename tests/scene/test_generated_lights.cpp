// Scene tests: the lights and the camera generated for a glTF scene that has neither: every
// light outside the bounds (never inside a lone object), the same irradiance and the same
// framing at any scene size.
#include "scene/mesh_utils.h"
#include "scene/scene_description.h"
#include "scene_test_util.h"

#include <cmath>

using namespace luster::engine;

namespace {

// One mesh, scaled by `scale` and moved by `at`: what loading a single-object file gives.
Scene singleObject(const Mesh& mesh, float scale, const glm::vec3& at = glm::vec3(0.0f)) {
  Scene s;
  s.meshes.push_back(mesh);
  glm::mat4 m(scale);
  m[3] = glm::vec4(at, 1.0f);
  s.instances.push_back(Instance{0, m, false});
  s.updateBounds();
  return s;
}

bool insideBox(const glm::vec3& p, const Scene& s) {
  return glm::all(glm::greaterThanEqual(p, s.boundsMin)) && glm::all(glm::lessThanEqual(p, s.boundsMax));
}

}  // namespace

TEST(SceneGeneratedLights, EveryLightLiesOutsideTheBoundsAtAnyScale) {
  const Mesh shapes[] = {makeUvSphere(1.0f), makeBox(glm::vec3(1.0f)), makeBox(glm::vec3(8.0f, 0.2f, 8.0f)),
                         makeBox(glm::vec3(0.3f, 5.0f, 0.3f))};
  for (const Mesh& mesh : shapes)
    for (float scale : {0.01f, 1.0f, 100.0f}) {
      Scene s = singleObject(mesh, scale, glm::vec3(3.0f, -2.0f, 1.0f) * scale);
      const CameraPath path = walkthroughFromScene(s);
      addLightsFromBounds(s, path.at(0.5f));
      ASSERT_EQ(s.lights.size(), 1u);  // one key light: the environment does the fill and the rim
      const glm::vec3 centre = 0.5f * (s.boundsMin + s.boundsMax);
      const float radius = 0.5f * glm::length(s.boundsMax - s.boundsMin);
      for (const Light& l : s.lights) {
        SCOPED_TRACE(::testing::Message() << "scale " << scale << " light at " << l.position.x << "," << l.position.y
                                          << "," << l.position.z);
        EXPECT_FALSE(insideBox(l.position, s)) << "a generated light inside the bounds";
        // Beyond the bounding sphere (so outside the box, with room to spare) ...
        EXPECT_GT(glm::length(l.position - centre), 1.5f * radius);
        // ... and the irradiance it gives the centre does not depend on the scene's size.
        const float lux = l.intensity / glm::dot(l.position - centre, l.position - centre);
        EXPECT_NEAR(lux, kKeyLux, 1e-3f * kKeyLux);
      }
      // The key light (the first) is on the camera's side of the object.
      const glm::vec3 toCamera = path.at(0.5f).position - centre;
      EXPECT_GT(glm::dot(s.lights[0].position - centre, toCamera), 0.0f);
    }
}

TEST(SceneGeneratedLights, FramingFitsEveryVertexAndScalesWithTheScene) {
  const float yfov = 60.0f * 0.01745329252f, t = std::tan(0.5f * yfov);
  const Mesh shapes[] = {makeBox(glm::vec3(1.0f)), makeBox(glm::vec3(8.0f, 0.2f, 8.0f)),
                         makeBox(glm::vec3(0.3f, 5.0f, 0.3f)), makeUvSphere(1.0f)};
  for (const Mesh& mesh : shapes) {
    const Scene unit = singleObject(mesh, 1.0f);
    const CameraPath p1 = walkthroughFromScene(unit);
    ASSERT_EQ(p1.keys.size(), 7u);
    EXPECT_FLOAT_EQ(p1.yfov, yfov);
    for (float scale : {0.01f, 100.0f}) {
      const CameraPath ps = walkthroughFromScene(singleObject(mesh, scale));
      for (size_t k = 0; k < ps.keys.size(); ++k) {
        // Positions scale exactly with the scene (relative 1e-5: float rounding only).
        EXPECT_NEAR(glm::length(ps.keys[k].position - p1.keys[k].position * scale), 0.0f,
                    1e-5f * scale * glm::length(p1.keys[k].position));
      }
    }
    // From every key each vertex projects inside kFramingMargin of a kFramingAspect frame, and at
    // least one touches it (the object fills the frame: no slack left).
    for (const CameraPose& k : p1.keys) {
      const glm::mat4 view = glm::inverse(k.world());
      float widest = 0.0f;
      for (const Vertex& vertex : mesh.vertices) {
        const glm::vec3 v = glm::vec3(view * glm::vec4(vertex.position, 1.0f));
        ASSERT_LT(v.z, 0.0f) << "a vertex behind the camera";
        const float ndc = std::max(std::abs(v.x) / kFramingAspect, std::abs(v.y)) / (-v.z * t);
        EXPECT_LE(ndc, kFramingMargin + 1e-4f);
        widest = std::max(widest, ndc);
      }
      EXPECT_NEAR(widest, kFramingMargin, 1e-3f);
    }
  }
}
