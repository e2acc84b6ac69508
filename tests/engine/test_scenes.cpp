// Every shared glTF scene renders headless through the G-buffer pass with zero validation
// errors and sane targets; on the roughness sweep the specular peak falls as roughness rises.
#include "engine_test_util.h"

#include "scene/scene_description.h"
#include "stereo.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>

using namespace luster::engine;
using namespace luster::test;
namespace fs = std::filesystem;

namespace {

constexpr uint32_t kW = 128, kH = 96;
constexpr float kZNear = 0.05f;

/// The scene file under the shared assets folder, or "" (the test then skips with a reason).
std::string assetPath(const std::string& rel, std::string& why) {
  const fs::path p = fs::path(assetsDir()) / rel;
  if (!fs::exists(p)) {
    why = "shared assets not found (" + p.string() + "); set LUSTER_ASSETS_DIR to the shared/assets folder";
    return "";
  }
  return p.string();
}

glm::vec3 worldFromDepth(const glm::mat4& world, const glm::mat4& proj, uint32_t x, uint32_t y, float depth) {
  const float zDist = kZNear / depth;
  const float nx = (float(x) + 0.5f) / float(kW) * 2.0f - 1.0f, ny = (float(y) + 0.5f) / float(kH) * 2.0f - 1.0f;
  return glm::vec3(world * glm::vec4(nx / proj[0][0] * zDist, ny / proj[1][1] * zDist, -zDist, 1.0f));
}

class EngineScenes : public ::testing::TestWithParam<const char*> {};

}  // namespace

TEST_P(EngineScenes, RendersWithSaneTargets) {
  std::string why;
  const std::string path = assetPath(GetParam(), why);
  if (path.empty()) GTEST_SKIP() << why;
  Scene scene;
  CameraPath walk;
  std::string err;
  ASSERT_TRUE(loadAnyScene(path, scene, walk, err)) << err;
  auto dev = makeValidatedDevice();
  ASSERT_TRUE(dev);
  {
    auto pass = GBufferPass::create(*dev, scene, err);
    ASSERT_TRUE(pass) << err;
    GBufferTargets targets = pass->createTargets(kW, kH);
    const ViewParams view = cyclopeanView(walk, 0.5f, kW, kH, kZNear);
    GBufferImages g;
    ASSERT_TRUE(renderAndRead(*dev, *pass, targets, view, g));
    pass->destroyTargets(targets);

    const glm::mat4 world = glm::inverse(view.view);
    const glm::vec3 eye(world[3]);
    // Depth range from the bounds: nothing nearer than znear, nothing beyond the farthest corner.
    const glm::vec3 lo = scene.boundsMin, hi = scene.boundsMax;
    const float slack = 0.01f * glm::length(hi - lo) + 1e-3f;
    float farthest = 0.0f;
    for (int c = 0; c < 8; ++c)
      farthest = std::max(farthest,
                          glm::length(glm::vec3(c & 1 ? hi.x : lo.x, c & 2 ? hi.y : lo.y, c & 4 ? hi.z : lo.z) - eye));
    int covered = 0, badNormal = 0, badFacing = 0, outside = 0, badRadiance = 0;
    for (uint32_t y = 0; y < kH; ++y)
      for (uint32_t x = 0; x < kW; ++x) {
        const float d = g.depth.at(x, y, 0);
        ASSERT_TRUE(d >= 0.0f && d <= 1.0f) << "depth " << d << " at " << x << "," << y;
        for (const FloatImage* img : {&g.diffuse, &g.specular})
          for (uint32_t c = 0; c < 3; ++c)
            badRadiance += !(std::isfinite(img->at(x, y, c)) && img->at(x, y, c) >= 0.0f);
        if (d == 0.0f) continue;  // sky
        ++covered;
        EXPECT_LE(kZNear / d, farthest + slack) << "farther than the bounds at " << x << "," << y;
        const glm::vec3 p = worldFromDepth(world, view.projection, x, y, d);
        outside += glm::any(glm::lessThan(p, lo - slack)) || glm::any(glm::greaterThan(p, hi + slack));
        const glm::vec3 n(g.normal.at(x, y, 0), g.normal.at(x, y, 1), g.normal.at(x, y, 2));
        badNormal += std::abs(glm::length(n) - 1.0f) > 1e-3f;
        const glm::vec3 pView = glm::vec3(view.view * glm::vec4(p, 1.0f));
        badFacing += glm::dot(n, -glm::normalize(pView)) < -0.02f;
      }
    // Generated walkthroughs frame the whole bounds from 2.2 radii, so objects can be small.
    EXPECT_GT(covered, int(kW * kH / 100)) << "the walkthrough camera sees almost nothing";
    EXPECT_EQ(outside, 0) << "pixels reconstructed outside the scene bounds";
    EXPECT_EQ(badNormal, 0) << "normals that are not unit length";
    EXPECT_EQ(badFacing, 0) << "normals facing away from the camera";
    EXPECT_EQ(badRadiance, 0) << "negative or non-finite radiance";
    std::printf("%s: %zu triangles, %d/%u pixels covered\n", GetParam(), scene.triangleCount(), covered, kW * kH);
  }
  expectNoValidationErrors(*dev);
}

INSTANTIATE_TEST_SUITE_P(Assets, EngineScenes,
                         ::testing::Values("sample-building/subpass_scene_opaque.gltf",
                                           "anisotropy-spheres/AnisotropyStrengthTest.glb",
                                           "specular-test/SpecularTest.glb", "clearcoat-test/ClearCoatTest.glb",
                                           "chess-board/chess-board.nodraco.glb", "chess-board/chess-board.glb",
                                           "depth-of-field-example/DepthOfFieldExample.glb",
                                           "primitives/primitives.gltf", "webxr-garage/garage.gltf"),
                         [](const ::testing::TestParamInfo<const char*>& param) {
                           std::string n = fs::path(param.param).stem().string();
                           for (char& c : n)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });

TEST(EngineScenesSweep, SpecularPeakFallsWithRoughness) {
  std::string why;
  const std::string path = assetPath("anisotropy-spheres/AnisotropyStrengthTest.glb", why);
  if (path.empty()) GTEST_SKIP() << why;
  Scene scene;
  CameraPath walk;
  std::string err;
  ASSERT_TRUE(loadAnyScene(path, scene, walk, err)) << err;
  // Look at the grid face-on from +Z with a headlight, so every sphere shows its highlight.
  const glm::vec3 centre = 0.5f * (scene.boundsMin + scene.boundsMax);
  const float radius = 0.5f * glm::length(scene.boundsMax - scene.boundsMin);
  CameraPose pose;
  pose.position = centre + glm::vec3(0.0f, 0.0f, 2.0f * radius);
  pose.target = centre;
  Light head;
  head.position = pose.position;
  head.intensity = 3.0f * 4.0f * radius * radius;  // ~3 lux at the grid
  scene.lights = {head};
  const uint32_t w = 384, h = 384;  // ~40 px per sphere: enough to catch the sharp highlights
  auto dev = makeValidatedDevice();
  ASSERT_TRUE(dev);
  {
    auto pass = GBufferPass::create(*dev, scene, err);
    ASSERT_TRUE(pass) << err;
    GBufferTargets targets = pass->createTargets(w, h);
    ViewParams view;
    const glm::mat4 world = pose.world();
    view.view = glm::inverse(world);
    view.projection = perspectiveReversedZ(0.6f, 1.0f, kZNear);
    view.shadingEye = pose.position;
    ASSERT_TRUE(dev->submitAndWait([&](VkCommandBuffer cmd) { pass->record(cmd, targets, view); }) >= 0.0);
    std::vector<uint8_t> depthBytes, specBytes;
    FloatImage depth, spec;
    ASSERT_TRUE(readbackImage(*dev, targets.depth, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, depthBytes));
    ASSERT_TRUE(readbackImage(*dev, targets.specular, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, specBytes));
    ASSERT_TRUE(decodeToRgba(targets.depth.format, w, h, depthBytes, depth, err)) << err;
    ASSERT_TRUE(decodeToRgba(targets.specular.format, w, h, specBytes, spec, err)) << err;
    pass->destroyTargets(targets);

    // Each pixel belongs to the instance whose world AABB holds its reconstructed position;
    // the peak specular luminance per material roughness (rounded to 0.01).
    std::map<int, float> peak;  // roughness * 100 -> peak luminance
    for (uint32_t y = 0; y < h; ++y)
      for (uint32_t x = 0; x < w; ++x) {
        const float d = depth.at(x, y, 0);
        if (d == 0.0f) continue;
        const float zDist = kZNear / d;
        const float nx = (float(x) + 0.5f) / float(w) * 2.0f - 1.0f, ny = (float(y) + 0.5f) / float(h) * 2.0f - 1.0f;
        const glm::vec3 p(
            world * glm::vec4(nx / view.projection[0][0] * zDist, ny / view.projection[1][1] * zDist, -zDist, 1.0f));
        for (const Instance& inst : scene.instances) {
          const Mesh& m = scene.meshes[size_t(inst.mesh)];
          const glm::vec3 a(inst.transform * glm::vec4(m.boundsMin, 1.0f)),
              b(inst.transform * glm::vec4(m.boundsMax, 1.0f));
          if (glm::any(glm::lessThan(p, glm::min(a, b) - 1e-3f)) ||
              glm::any(glm::greaterThan(p, glm::max(a, b) + 1e-3f)))
            continue;
          if (m.material < 0) break;
          const Material& mat = scene.materials[size_t(m.material)];
          // Only the metal spheres' factor sweep is comparable. Below roughness 0.1 a point light's
          // highlight (width ~ alpha = roughness^2 rad) is smaller than a pixel and sampling misses it.
          if (mat.metallicRoughnessTexture >= 0 || mat.metallicFactor < 0.5f || mat.roughnessFactor < 0.1f) break;
          const float lum = 0.2126f * spec.at(x, y, 0) + 0.7152f * spec.at(x, y, 1) + 0.0722f * spec.at(x, y, 2);
          float& pk = peak[int(std::lround(mat.roughnessFactor * 100.0f))];
          pk = std::max(pk, lum);
          break;
        }
      }
    ASSERT_GE(peak.size(), 4u) << "expected a sweep of roughness values on the spheres";
    std::string trace;
    float previous = INFINITY;
    int rises = 0;
    for (const auto& [r, pk] : peak) {
      trace += " r=" + std::to_string(r / 100.0) + ":" + std::to_string(pk);
      rises += pk > previous * 1.05f;  // 5 %: B10G11R11 steps and pixel sampling of the peak
      previous = pk;
    }
    std::printf("specular peak by roughness:%s\n", trace.c_str());
    EXPECT_EQ(rises, 0) << trace;
    EXPECT_GT(peak.begin()->second, 4.0f * peak.rbegin()->second) << trace;
  }
  expectNoValidationErrors(*dev);
}
