// Scene tests: the scene model's own functions and the shape generators.
#include "scene/mesh_utils.h"
#include "scene/scene.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace luster::engine;

TEST(SceneModel, BoundsFollowInstanceTransforms) {
  Scene s;
  s.meshes.push_back(makeBox(glm::vec3(2.0f)));
  glm::mat4 t(1.0f);
  t[3] = glm::vec4(10, 0, 0, 1);
  s.instances = {{0, glm::mat4(1.0f), false}, {0, t, false}};
  s.updateBounds();
  EXPECT_EQ(s.boundsMin, glm::vec3(-1, -1, -1));
  EXPECT_EQ(s.boundsMax, glm::vec3(11, 1, 1));
  EXPECT_EQ(s.triangleCount(), 24u);  // 12 per box, drawn twice
  Scene empty;
  empty.updateBounds();
  EXPECT_EQ(empty.boundsMin, glm::vec3(0.0f));
}

TEST(SceneModel, PoseLooksAtTargetWithYUp) {
  CameraPose p{{1, 2, 3}, {1, 2, -7}};
  const glm::mat4 w = p.world();
  EXPECT_NEAR(glm::distance(glm::vec3(w[2]), glm::vec3(0, 0, 1)), 0.0f, 1e-6f);  // looks down -Z
  EXPECT_NEAR(glm::distance(glm::vec3(w[1]), glm::vec3(0, 1, 0)), 0.0f, 1e-6f);
  EXPECT_EQ(glm::vec3(w[3]), glm::vec3(1, 2, 3));
  CameraPose q{{0, 0, 0}, {3, 1, -2}};
  const glm::mat4 m = q.world();
  EXPECT_NEAR(glm::dot(-glm::vec3(m[2]), glm::normalize(glm::vec3(3, 1, -2))), 1.0f, 1e-5f);
  EXPECT_NEAR(glm::determinant(glm::mat3(m)), 1.0f, 1e-5f);
  EXPECT_GT(m[1].y, 0.0f);
  CameraPose down{{0, 5, 0}, {0, 0, 0}};  // degenerate up hint: still orthonormal
  EXPECT_NEAR(glm::determinant(glm::mat3(down.world())), 1.0f, 1e-5f);
}

TEST(SceneModel, PathInterpolatesKeysAndClamps) {
  CameraPath path;
  path.keys = {{{0, 0, 0}, {0, 0, -1}}, {{1, 0, 0}, {1, 0, -1}}, {{1, 0, -3}, {2, 0, -4}}, {{4, 1, -3}, {5, 1, -4}}};
  for (size_t i = 0; i < path.keys.size(); ++i) {
    const CameraPose p = path.at(static_cast<float>(i) / 3.0f);
    EXPECT_NEAR(glm::distance(p.position, path.keys[i].position), 0.0f, 1e-4f) << i;
    EXPECT_NEAR(glm::distance(p.target, path.keys[i].target), 0.0f, 1e-4f) << i;
  }
  EXPECT_EQ(path.at(-1.0f).position, path.keys.front().position);
  EXPECT_EQ(path.at(2.0f).position, path.keys.back().position);
  EXPECT_EQ(path.at(NAN).position, path.keys.front().position);
  // Smooth: consecutive samples are close and the step length changes gradually.
  glm::vec3 prev = path.at(0.0f).position;
  for (int i = 1; i <= 300; ++i) {
    const glm::vec3 p = path.at(static_cast<float>(i) / 300.0f).position;
    EXPECT_LT(glm::distance(p, prev), 0.1f);
    prev = p;
  }
  CameraPath one;
  one.keys = {{{1, 2, 3}, {0, 0, 0}}};
  EXPECT_EQ(one.at(0.5f).position, glm::vec3(1, 2, 3));
  EXPECT_EQ(CameraPath{}.at(0.5f).position, glm::vec3(0.0f));
}

namespace {

// Every triangle faces the way its vertex normals do, normals are unit, tangents unit and
// perpendicular to them.
void expectWellFormed(const Mesh& m) {
  ASSERT_FALSE(m.indices.empty());
  for (size_t t = 0; t < m.indices.size(); t += 3) {
    const Vertex& a = m.vertices[m.indices[t]];
    const Vertex& b = m.vertices[m.indices[t + 1]];
    const Vertex& c = m.vertices[m.indices[t + 2]];
    const glm::vec3 g = glm::cross(b.position - a.position, c.position - a.position);
    ASSERT_GT(glm::dot(g, a.normal + b.normal + c.normal), 0.0f) << "triangle " << t / 3;
  }
  for (const Vertex& v : m.vertices) {
    ASSERT_NEAR(glm::length(v.normal), 1.0f, 1e-4f);
    ASSERT_NEAR(glm::length(glm::vec3(v.tangent)), 1.0f, 1e-4f);
    ASSERT_NEAR(glm::dot(glm::vec3(v.tangent), v.normal), 0.0f, 1e-4f);
    ASSERT_TRUE(v.tangent.w == 1.0f || v.tangent.w == -1.0f);
  }
}

}  // namespace

TEST(SceneModel, ShapesHaveOutwardNormalsAndTangents) {
  const Mesh sphere = makeUvSphere(0.5f, 48, 24);
  expectWellFormed(sphere);
  for (const Vertex& v : sphere.vertices) {
    ASSERT_NEAR(glm::length(v.position), 0.5f, 1e-5f);
    ASSERT_GT(glm::dot(v.normal, v.position), 0.0f);
  }
  EXPECT_NEAR(sphere.boundsMax.x, 0.5f, 1e-5f);
  expectWellFormed(makeBox({1, 2, 3}));
  EXPECT_EQ(makeBox({1, 2, 3}).boundsMax, glm::vec3(0.5f, 1.0f, 1.5f));
  const Mesh cyl = makeCylinder(0.02f, 2.0f, 24);
  expectWellFormed(cyl);
  EXPECT_NEAR(cyl.boundsMax.y, 1.0f, 1e-6f);
  EXPECT_NEAR(cyl.boundsMax.x, 0.02f, 1e-6f);
  // Stacks only add rings: the same shape, `stacks` times the side triangles.
  const Mesh column = makeCylinder(0.4f, 6.0f, 32, 12);
  expectWellFormed(column);
  EXPECT_EQ(column.indices.size(), makeCylinder(0.4f, 6.0f, 32).indices.size() + 11u * 32u * 6u);
  EXPECT_NEAR(column.boundsMin.y, -3.0f, 1e-5f);
  for (const Vertex& v : column.vertices) {
    if (std::abs(v.normal.y) < 0.5f) {  // side vertices (caps have axis normals)
      ASSERT_NEAR(glm::length(glm::vec2(v.position.x, v.position.z)), 0.4f, 1e-5f);
    }
  }
}

TEST(SceneModel, TorusIsATubeAroundItsRing) {
  const float major = 0.6f, minor = 0.15f;
  const Mesh t = makeTorus(major, minor, 48, 16);
  expectWellFormed(t);
  EXPECT_EQ(t.indices.size(), 48u * 16u * 6u);
  for (const Vertex& v : t.vertices) {
    // The nearest point of the ring circle, and the normal pointing from it to the vertex.
    const glm::vec2 xz(v.position.x, v.position.z);
    const glm::vec3 ring = glm::vec3(xz.x, 0.0f, xz.y) * (major / glm::length(xz));
    ASSERT_NEAR(glm::distance(v.position, ring), minor, 1e-5f);
    ASSERT_GT(glm::dot(v.normal, v.position - ring), 0.99f * minor);
  }
  EXPECT_NEAR(t.boundsMax.x, major + minor, 1e-5f);
  EXPECT_NEAR(t.boundsMax.y, minor, 1e-5f);
}
