// Scene tests: the procedural default scene holds what it promises (docs/scenes.md) and its
// walkthrough is smooth and stays inside the room.
#include "scene/default_scene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

using namespace luster::engine;

namespace {

// A mesh is a sphere of radius r when all its vertices are r from its bounds' centre.
bool sphereRadius(const Mesh& m, float& radius) {
  const glm::vec3 c = 0.5f * (m.boundsMin + m.boundsMax);
  radius = glm::length(m.vertices.front().position - c);
  if (radius <= 0.0f || m.vertices.size() < 48 * 24) return false;
  for (const Vertex& v : m.vertices)
    if (std::abs(glm::length(v.position - c) - radius) > 1e-4f * std::max(radius, 1.0f)) return false;
  return true;
}

bool inside(const glm::vec3& p, float margin) {
  using R = DefaultRoom;
  return p.x > R::kMinX + margin && p.x < R::kMaxX - margin && p.y > R::kMinY + margin && p.y < R::kMaxY - margin &&
         p.z > R::kMinZ + margin && p.z < R::kMaxZ - margin;
}

}  // namespace

TEST(SceneDefault, HoldsSpheresPanelRodsAndLights) {
  const Scene s = makeDefaultScene();
  EXPECT_EQ(s.name, "default");
  std::set<int> radiiMm;
  bool glossySphere = false, metalSphere = false;
  for (const Instance& inst : s.instances) {
    const Mesh& m = s.meshes[static_cast<size_t>(inst.mesh)];
    EXPECT_FALSE(inst.flipWinding);
    float r = 0.0f;
    if (!sphereRadius(m, r)) continue;
    radiiMm.insert(static_cast<int>(std::lround(r * 1000.0f)));
    const Material& mat = s.materials[static_cast<size_t>(m.material)];
    glossySphere = glossySphere || mat.roughnessFactor <= 0.1f;
    metalSphere = metalSphere || mat.metallicFactor > 0.5f;
  }
  EXPECT_GE(radiiMm.size(), 3u);
  EXPECT_TRUE(radiiMm.count(80) && radiiMm.count(600)) << "the 8 cm and 60 cm spheres";
  EXPECT_TRUE(glossySphere && metalSphere);

  bool panel = false, rod = false;
  for (const Mesh& m : s.meshes) {
    const glm::vec3 e = m.boundsMax - m.boundsMin;
    const Material& mat = s.materials[static_cast<size_t>(m.material)];
    const float lo = std::min({e.x, e.y, e.z}), hi = std::max({e.x, e.y, e.z});
    const float mid = e.x + e.y + e.z - lo - hi;
    panel = panel || (lo <= 0.03f && mid >= 1.0f && mat.roughnessFactor <= 0.06f);
    rod = rod || (lo <= 0.041f && mid <= 0.041f && hi >= 1.0f && mat.metallicFactor > 0.5f);
  }
  EXPECT_TRUE(panel) << "a large flat near-mirror panel";
  EXPECT_TRUE(rod) << "a thin metal rod";

  ASSERT_GE(s.lights.size(), 3u);
  ASSERT_LE(s.lights.size(), 5u);
  for (const Light& l : s.lights) {
    EXPECT_TRUE(inside(l.position, 0.1f));
    EXPECT_GT(l.intensity, 1.0f);
    EXPECT_LT(l.intensity, 100.0f);
  }
  // The room spans the corridor.
  EXPECT_NEAR(s.boundsMax.z - s.boundsMin.z, 12.2f, 0.3f);
  EXPECT_NEAR(s.boundsMax.y - s.boundsMin.y, 3.2f, 0.3f);
}

TEST(SceneDefault, HoldsAGlossyFirstPersonToolInCameraSpace) {
  // The held tool of the first-person layer: camera-space instances (x right, y up, ahead = -z),
  // in front of the eye at arm's length, with a glossy metal part.
  const Scene s = makeDefaultScene();
  int held = 0;
  bool glossyMetal = false;
  for (const Instance& inst : s.instances) {
    if (!inst.firstPerson) continue;
    ++held;
    const Mesh& m = s.meshes[static_cast<size_t>(inst.mesh)];
    for (int c = 0; c < 8; ++c) {
      const glm::vec3 corner((c & 1) ? m.boundsMax.x : m.boundsMin.x, (c & 2) ? m.boundsMax.y : m.boundsMin.y,
                             (c & 4) ? m.boundsMax.z : m.boundsMin.z);
      const glm::vec3 p = glm::vec3(inst.transform * glm::vec4(corner, 1.0f));
      EXPECT_LT(p.z, -0.3f) << "in front of the eye, beyond the near plane";
      EXPECT_GT(p.z, -0.75f) << "at arm's length";
      EXPECT_LT(std::fabs(p.x), 0.4f);
    }
    const Material& mat = s.materials[static_cast<size_t>(m.material)];
    glossyMetal = glossyMetal || (mat.metallicFactor > 0.5f && mat.roughnessFactor <= 0.15f);
  }
  EXPECT_GE(held, 2);
  EXPECT_TRUE(glossyMetal);
}

TEST(SceneDefault, WalkthroughIsSmoothAndInsideTheRoom) {
  const CameraPath path = defaultWalkthrough();
  ASSERT_GE(path.keys.size(), 6u);
  ASSERT_LE(path.keys.size(), 10u);
  EXPECT_NEAR(path.yfov, 60.0f * 3.14159265f / 180.0f, 1e-4f);
  constexpr int kSteps = 200;
  glm::vec3 prev = path.at(0.0f).position, prevStep(0.0f);
  glm::vec3 prevDir = glm::normalize(path.at(0.0f).target - prev);
  for (int i = 0; i <= kSteps; ++i) {
    const CameraPose p = path.at(static_cast<float>(i) / kSteps);
    EXPECT_TRUE(inside(p.position, 0.3f)) << "step " << i;
    EXPECT_NEAR(p.position.y, 1.6f, 0.05f) << "eye height";
    const glm::vec3 step = p.position - prev;
    // 200 steps over ~9 m: about 5 cm each; a jump would be several times that.
    EXPECT_LT(glm::length(step), 0.15f) << "jump at step " << i;
    if (i > 1) {
      EXPECT_LT(glm::length(step - prevStep), 0.05f) << "kink at step " << i;
    }
    const glm::vec3 dir = glm::normalize(p.target - p.position);
    EXPECT_GT(glm::dot(dir, prevDir), std::cos(0.2f)) << "view direction jumps at step " << i;
    prev = p.position;
    prevStep = step;
    prevDir = dir;
  }
}
