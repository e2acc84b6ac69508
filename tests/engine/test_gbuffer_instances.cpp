// The G-buffer pass on instances that are drawn differently: a mirroring transform (reversed
// winding), a double-sided material seen from behind, and first-person instances in camera space.
#include "gbuffer_test_scene.h"

#include "scene/mesh_utils.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <cstdlib>
#include <vector>

using namespace luster::engine;
using namespace luster::test;
using namespace luster::test::gbuffer_scene;

namespace {

TEST_F(EngineGBuffer, MirroredInstanceRendersItsFrontFaces) {
  const TestCamera cam = makeCamera({0.0f, 1.6f, 4.5f}, {0.0f, 0.8f, 0.0f});
  GBufferImages plain, mirrored;
  ASSERT_TRUE(renderAndRead(*dev, *pass, targets, cam.params(), plain));
  // The same sphere through a mirroring transform (det < 0): its winding is reversed.
  Scene s = scene;
  s.instances[0].transform = glm::scale(s.instances[0].transform, glm::vec3(-1.0f, 1.0f, 1.0f));
  s.instances[0].flipWinding = true;
  std::string err;
  auto pass2 = GBufferPass::create(*dev, s, err);
  ASSERT_TRUE(pass2) << err;
  GBufferTargets t2 = pass2->createTargets(kW, kH);
  ASSERT_TRUE(renderAndRead(*dev, *pass2, t2, cam.params(), mirrored));
  pass2->destroyTargets(t2);
  int differ = 0;
  for (uint32_t y = 0; y < kH; ++y)
    for (uint32_t x = 0; x < kW; ++x)
      differ += std::abs(plain.depth.at(x, y, 0) - mirrored.depth.at(x, y, 0)) > 1e-3f * plain.depth.at(x, y, 0);
  // Back faces would be ~2 m farther over the whole sphere; a few silhouette pixels may differ.
  EXPECT_LT(differ, 40);
}

TEST_F(EngineGBuffer, DoubleSidedFacesCameraFromBelow) {
  // Aimed at a point of the plane away from the sphere, which sits on the plane at the origin.
  const TestCamera below = makeCamera({0.5f, -2.0f, 3.0f}, {2.0f, 0.0f, -2.0f});
  GBufferImages single;
  ASSERT_TRUE(renderAndRead(*dev, *pass, targets, below.params(), single));
  Scene s = scene;
  s.materials[1].doubleSided = true;
  std::string err;
  auto pass2 = GBufferPass::create(*dev, s, err);
  ASSERT_TRUE(pass2) << err;
  GBufferTargets t2 = pass2->createTargets(kW, kH);
  GBufferImages both;
  ASSERT_TRUE(renderAndRead(*dev, *pass2, t2, below.params(), both));
  pass2->destroyTargets(t2);
  const uint32_t x = kW / 2, y = kH / 2;  // looking up at the plane's underside
  EXPECT_EQ(single.depth.at(x, y, 0), 0.0f) << "a single-sided back face must be culled";
  EXPECT_GT(both.depth.at(x, y, 0), 0.0f);
  // The flipped normal faces the camera: world -Y, in view space towards the viewer.
  const glm::vec3 nWorld = glm::mat3(below.world) * rgb(both.normal, x, y);
  EXPECT_NEAR(nWorld.y, -1.0f, 1e-2f);
  EXPECT_GT(both.normal.at(x, y, 2), 0.0f);
}

TEST_F(EngineGBuffer, FirstPersonInstancesFollowTheCameraAndFillTheMask) {
  // A 0.1 m ball held 1 m ahead of the camera (Instance::firstPerson: camera-space transform).
  Scene s = scene;
  Mesh ball = makeUvSphere(0.1f, 32, 16);
  ball.material = s.meshes[size_t(s.instances[0].mesh)].material;
  s.meshes.push_back(ball);
  Instance held;
  held.mesh = int(s.meshes.size()) - 1;
  held.transform = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 0.0f, -1.0f));
  held.firstPerson = true;
  s.instances.push_back(held);
  std::string err;
  auto pass2 = GBufferPass::create(*dev, s, err);
  ASSERT_TRUE(pass2) << err;
  GBufferTargets t2 = pass2->createTargets(kW, kH);
  for (const TestCamera& cam :
       {makeCamera({0.0f, 1.6f, 4.5f}, {0.0f, 0.8f, 0.0f}), makeCamera({2.0f, 1.0f, 3.0f}, {-1.0f, 0.5f, -2.0f})}) {
    // Without the layer the held ball is not drawn: the same depth as the scene without it.
    GBufferImages plain, off, on;
    ASSERT_TRUE(renderAndRead(*dev, *pass, targets, cam.params(), plain));
    ASSERT_TRUE(renderAndRead(*dev, *pass2, t2, cam.params(), off));
    EXPECT_EQ(plain.depth.pixels, off.depth.pixels);
    ViewParams v = cam.params();
    v.firstPerson = true;
    ASSERT_TRUE(renderAndRead(*dev, *pass2, t2, v, on));
    std::vector<uint8_t> mask;
    ASSERT_TRUE(readbackImage(*dev, t2.firstPersonMask, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, mask));
    ASSERT_EQ(mask.size(), size_t(kW) * kH);
    // With it the ball sits at the image centre whatever the camera does, 0.9 m away (reversed-Z:
    // depth = near / distance), and the mask is 1 exactly where it is the front-most surface.
    EXPECT_NEAR(on.depth.at(kW / 2, kH / 2, 0), kZNear / 0.9f, 1e-4f);
    size_t marked = 0, wrong = 0;
    for (uint32_t y = 0; y < kH; ++y)
      for (uint32_t x = 0; x < kW; ++x) {
        const bool onBall = on.depth.at(x, y, 0) > kZNear / 1.1f;  // nearer than 1.1 m: only the ball is
        marked += mask[size_t(y) * kW + x] == 255 ? 1 : 0;
        wrong += (mask[size_t(y) * kW + x] == 255) != onBall ? 1 : 0;
      }
    EXPECT_EQ(wrong, 0u);
    // The ball's disc: a sphere of radius 0.1 at distance 1 subtends tan(asin(0.1)), i.e. a disc of
    // f * 0.1 / sqrt(1 - 0.01) px with f = (kH / 2) / tan(0.45); 5 % for the pixelated outline.
    const double r = (kH / 2.0) / std::tan(0.45) * 0.1 / std::sqrt(1.0 - 0.01);
    EXPECT_NEAR(double(marked), 3.14159 * r * r, 0.05 * 3.14159 * r * r);
  }
  pass2->destroyTargets(t2);
}

}  // namespace
