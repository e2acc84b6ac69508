// Scene tests: the procedural heavy scene has the cost it promises (docs/scenes.md: >= 500 k
// drawn triangles, >= 8 lights that the G-buffer shades), lights outside every object, a spread of
// glossy materials, and a walkthrough that stays in the hall's aisle; its description loads it.
#include "scene/heavy_scene.h"
#include "scene/scene_description.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <set>

#ifndef LUSTER_SCENE_DESCRIPTIONS_DIR
#error "tests/scene/CMakeLists.txt defines LUSTER_SCENE_DESCRIPTIONS_DIR"
#endif

using namespace luster::engine;
namespace fs = std::filesystem;

namespace {

struct Box {
  glm::vec3 lo{1e30f}, hi{-1e30f};
  bool contains(const glm::vec3& p, float margin) const {
    return glm::all(glm::greaterThan(p, lo - margin)) && glm::all(glm::lessThan(p, hi + margin));
  }
};

// The world AABB of one instance (its mesh's box, transformed corner by corner).
Box worldBox(const Scene& s, const Instance& inst) {
  const Mesh& m = s.meshes[size_t(inst.mesh)];
  Box b;
  for (int c = 0; c < 8; ++c) {
    const glm::vec3 p((c & 1) ? m.boundsMax.x : m.boundsMin.x, (c & 2) ? m.boundsMax.y : m.boundsMin.y,
                      (c & 4) ? m.boundsMax.z : m.boundsMin.z);
    const glm::vec3 w(inst.transform * glm::vec4(p, 1.0f));
    b.lo = glm::min(b.lo, w);
    b.hi = glm::max(b.hi, w);
  }
  return b;
}

}  // namespace

TEST(SceneHeavy, HasGameLikeTriangleAndLightCounts) {
  const auto start = std::chrono::steady_clock::now();
  const Scene s = makeHeavyScene();
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  std::printf("heavy scene: %zu triangles, %zu lights, %zu meshes, %zu instances, built in %.0f ms\n",
              s.triangleCount(), s.lights.size(), s.meshes.size(), s.instances.size(), ms);
  EXPECT_EQ(s.name, "heavy");
  EXPECT_GE(s.triangleCount(), 500000u);
  EXPECT_GE(s.lights.size(), 8u);
  // engine/engine_shared.h LUSTER_ENG_MAX_LIGHTS: the G-buffer shades the first 16, so all count.
  EXPECT_LE(s.lights.size(), 16u);
  for (const Light& l : s.lights) {
    EXPECT_EQ(l.type, Light::Type::Point);
    EXPECT_GT(l.intensity, 0.0f);
  }
  for (const Instance& inst : s.instances) {
    ASSERT_GE(inst.mesh, 0);
    ASSERT_LT(size_t(inst.mesh), s.meshes.size());
    EXPECT_FALSE(inst.flipWinding);
  }
}

TEST(SceneHeavy, LightsAreInsideTheHallAndOutsideEveryObject) {
  const Scene s = makeHeavyScene();
  using H = HeavyHall;
  for (const Light& l : s.lights) {
    const glm::vec3 p = l.position;
    EXPECT_TRUE(p.x > H::kMinX && p.x < H::kMaxX && p.y > H::kMinY && p.y < H::kMaxY && p.z > H::kMinZ &&
                p.z < H::kMaxZ);
    // A light inside (or touching) an object would light only that object's inside.
    for (const Instance& inst : s.instances) EXPECT_FALSE(worldBox(s, inst).contains(p, 0.2f)) << "light at z " << p.z;
  }
}

TEST(SceneHeavy, MaterialsSpanRoughnessAndMetalness) {
  const Scene s = makeHeavyScene();
  std::set<int> used;
  for (const Instance& inst : s.instances) used.insert(s.meshes[size_t(inst.mesh)].material);
  float lo = 1.0f, hi = 0.0f;
  int metals = 0, dielectrics = 0;
  for (int m : used) {
    ASSERT_GE(m, 0);
    const Material& mat = s.materials[size_t(m)];
    lo = std::min(lo, mat.roughnessFactor);
    hi = std::max(hi, mat.roughnessFactor);
    (mat.metallicFactor > 0.5f ? metals : dielectrics) += 1;
  }
  EXPECT_LE(lo, 0.05f);
  EXPECT_GE(hi, 0.7f);
  EXPECT_GE(metals, 5);
  EXPECT_GE(dielectrics, 5);
}

TEST(SceneHeavy, WalkthroughStaysInTheAisleClearOfObjects) {
  const Scene s = makeHeavyScene();
  const CameraPath path = heavyWalkthrough();
  ASSERT_GE(path.keys.size(), 4u);
  // Every instance, the room shell's boxes too (they lie outside the hall's inner faces).
  std::vector<Box> objects;
  for (const Instance& inst : s.instances) objects.push_back(worldBox(s, inst));
  for (int i = 0; i <= 200; ++i) {
    const glm::vec3 p = path.at(float(i) / 200.0f).position;
    EXPECT_GT(p.z, HeavyHall::kMinZ + 1.0f);
    EXPECT_LT(p.z, HeavyHall::kMaxZ);
    // 0.3 m: the near plane (0.05 m) and the eyes' half interaxial never reach an object.
    for (const Box& b : objects) ASSERT_FALSE(b.contains(p, 0.3f)) << "step " << i;
  }
}

TEST(SceneHeavy, DescriptionLoadsTheBuiltinWithItsWalkthrough) {
  Scene s;
  CameraPath p;
  std::string err;
  ASSERT_TRUE(loadAnyScene((fs::path(LUSTER_SCENE_DESCRIPTIONS_DIR) / "heavy.json").string(), s, p, err)) << err;
  EXPECT_EQ(s.triangleCount(), makeHeavyScene().triangleCount());
  EXPECT_EQ(s.lights.size(), makeHeavyScene().lights.size()) << "no lights added from the bounds";
  ASSERT_EQ(p.keys.size(), heavyWalkthrough().keys.size());
  EXPECT_EQ(p.keys[3].position, heavyWalkthrough().keys[3].position);
}
