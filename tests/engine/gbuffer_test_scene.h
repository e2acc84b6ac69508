// The G-buffer tests' analytic scene (a sphere on a plane, two lights), their camera and fixture:
// shared by test_gbuffer.cpp (ray casting, the CPU BRDF, the lean variant) and
// test_gbuffer_instances.cpp (mirrored, double-sided and first-person instances).
#pragma once

#include "engine_test_util.h"

#include "gbuffer/gbuffer.h"
#include "scene/scene.h"

#include <glm/glm.hpp>

#include <memory>
#include <string>

namespace luster::test::gbuffer_scene {

using namespace luster::engine;

constexpr uint32_t kW = 160, kH = 120;  // G-buffer size
constexpr float kZNear = 0.05f;
const glm::vec3 kSphereCentre(0.0f, 1.0f, 0.0f);
constexpr float kSphereRadius = 1.0f;
constexpr float kPlaneHalf = 6.0f;

/// The sphere (radius kSphereRadius at kSphereCentre, 64 x 32 segments, red dielectric) on the
/// square plane y = 0 of half-side kPlaneHalf (grey), a point light and a sun.
Scene makeScene();

/// A camera's world (camera to world), view and projection matrices.
struct TestCamera {
  glm::mat4 world, view, proj;
  ViewParams params() const { return {view, proj, glm::vec3(world[3])}; }
};

/// A camera at `position` looking at `target`, yfov 0.9 rad, kW x kH, near plane kZNear.
TestCamera makeCamera(const glm::vec3& position, const glm::vec3& target);

/// The RGB of pixel (x, y).
glm::vec3 rgb(const FloatImage& img, uint32_t x, uint32_t y);

/// The suite's fixture: the analytic scene's G-buffer pass and kW x kH targets, made per test.
class EngineGBuffer : public ValidatedDeviceTest {
 protected:
  void SetUp() override {
    ValidatedDeviceTest::SetUp();
    if (HasFatalFailure()) return;
    scene = makeScene();
    std::string err;
    pass = GBufferPass::create(*dev, scene, err);
    ASSERT_TRUE(pass) << err;
    targets = pass->createTargets(kW, kH);
    ASSERT_TRUE(targets.depth.image && targets.specular.image);
  }
  void TearDown() override {
    if (pass) pass->destroyTargets(targets);
    pass.reset();
    ValidatedDeviceTest::TearDown();
  }
  Scene scene;
  std::unique_ptr<GBufferPass> pass;
  GBufferTargets targets;
};

}  // namespace luster::test::gbuffer_scene
