// The automatic stereo rig (engine/stereo/auto_rig.h, rig_controller.h): the pure solution for
// known depth ranges, the measurement of a synthetic depth buffer, the smoother (a step converges
// without overshoot, each frame's change bounded), the budget and flag checks, and end to end on
// the GPU: the default scene scaled by 0.01, 1 and 100 gets the same on-screen parallax.
#include "scene/default_scene.h"
#include "scene/scene_description.h"
#include "stereo/auto_rig.h"
#include "stereo/rig_controller.h"
#include "stereo/stereo_renderer.h"
#include "validated_device.h"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <cstdio>
#include <limits>

using namespace luster::engine;

namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr float kHfov90 = 1.5707963f;  // tan(hfov / 2) = 1: f_px = W / 2

DepthRange range(float nearZ, float subjectZ, float farZ) {
  DepthRange r;
  r.valid = true;
  r.nearZ = r.nearestZ = nearZ;
  r.subjectZ = subjectZ;
  r.farZ = r.farthestZ = farZ;
  return r;
}

}  // namespace

TEST(AutoRig, SolvesKnownRangesExactly) {
  const ComfortBudget budget;  // 2 % crossed, 1 % uncrossed
  // Sky visible: b = min(2 * 0.02 / (1/2 - 1/4), 2 * 0.01 / (1/4 - 0), 0.1 * 4) = min(0.16, 0.08, 0.4).
  RigValues v = solveRig(range(2.0f, 4.0f, kInf), kHfov90, budget);
  EXPECT_NEAR(v.zeroParallax, 4.0f, 1e-6f);
  EXPECT_NEAR(v.interaxial, 0.08f, 1e-6f);
  // Far at 8: both terms are 0.16 (1/4 - 1/8 = 1/8).
  v = solveRig(range(2.0f, 4.0f, 8.0f), kHfov90, budget);
  EXPECT_NEAR(v.interaxial, 0.16f, 1e-6f);
  // No depth at all (one plane): the cap 0.1 z_c.
  v = solveRig(range(5.0f, 5.0f, 5.0f), kHfov90, budget);
  EXPECT_NEAR(v.interaxial, 0.5f, 1e-6f);
  // A subject outside the range is clamped into it (here to the far end: only the crossed term).
  v = solveRig(range(2.0f, 30.0f, 10.0f), kHfov90, budget);
  EXPECT_NEAR(v.zeroParallax, 10.0f, 1e-6f);
  EXPECT_NEAR(v.interaxial, 0.04f / (0.5f - 0.1f), 1e-6f);
  // hfov 60 degrees: t = tan 30 = 0.57735, so b scales by t.
  v = solveRig(range(2.0f, 4.0f, kInf), 1.0471976f, budget);
  EXPECT_NEAR(v.interaxial, 0.08f * 0.57735f, 1e-6f);
}

TEST(AutoRig, TheSolutionMeetsTheBudgetAtTheLimitingEnd) {
  const uint32_t W = 1280;
  const float hfov = 1.1f, f = 0.5f * float(W) / std::tan(0.5f * hfov);
  const ComfortBudget budget{3.0f, 1.5f};
  for (const DepthRange& r : {range(0.4f, 0.6f, 0.9f), range(1.0f, 3.0f, kInf), range(10.0f, 12.0f, 400.0f)}) {
    const RigValues v = solveRig(r, hfov, budget);
    const float crossed = parallaxPx(v, r.nearZ, f) / float(W) * 100.0f;
    const float uncrossed = -parallaxPx(v, r.farZ, f) / float(W) * 100.0f;
    // Both within the budget (float rounding: 1e-4 %), and one of them at it (b is the largest that fits).
    EXPECT_LE(crossed, budget.crossedPercent + 1e-4f);
    EXPECT_LE(uncrossed, budget.uncrossedPercent + 1e-4f);
    EXPECT_TRUE(std::fabs(crossed - budget.crossedPercent) < 1e-4f ||
                std::fabs(uncrossed - budget.uncrossedPercent) < 1e-4f)
        << crossed << " " << uncrossed;
  }
}

TEST(AutoRig, IsScaleInvariant) {
  const uint32_t W = 1000;
  const float hfov = 1.2f, f = 0.5f * float(W) / std::tan(0.5f * hfov);
  const RigValues base = solveRig(range(0.3f, 0.45f, 0.6f), hfov, {});
  for (const float k : {0.01f, 100.0f}) {
    const RigValues v = solveRig(range(0.3f * k, 0.45f * k, 0.6f * k), hfov, {});
    EXPECT_NEAR(v.interaxial / k, base.interaxial, 1e-5f * base.interaxial);
    EXPECT_NEAR(v.zeroParallax / k, base.zeroParallax, 1e-5f * base.zeroParallax);
    EXPECT_NEAR(parallaxPx(v, 0.3f * k, f), parallaxPx(base, 0.3f, f), 1e-3f);
  }
}

TEST(AutoRig, MeasuresPercentilesSubjectAndSky) {
  // 100 x 100 samples, depth = znear / z with z = 1 + x / 10 (1 .. 10.9) in every row; the central
  // half (x in 25..74) has its median at x = 50 (z = 6). The sky fills 2 of 100 rows.
  const float znear = 0.01f;
  DepthSamples s;
  s.width = 100;
  s.rows = 100;
  s.depth.resize(100 * 100);
  for (uint32_t y = 0; y < 100; ++y)
    for (uint32_t x = 0; x < 100; ++x) s.depth[y * 100 + x] = y < 2 ? 0.0f : znear / (1.0f + float(x) / 10.0f);
  const DepthRange r = measureDepthRange(s, znear, 1);
  ASSERT_TRUE(r.valid);
  EXPECT_NEAR(r.skyFraction, 0.02f, 1e-6f);
  EXPECT_EQ(r.farZ, kInf);  // more than kSkyFraction (1 %) of sky
  EXPECT_EQ(r.farthestZ, kInf);
  EXPECT_NEAR(r.nearestZ, 1.0f, 1e-5f);
  // The 1 % tails are left out: the x = 0 column is exactly 1 % of the samples, so the near end is
  // the next column (nearest rank of 0.99 over the 9800 samples: index 9701, column x = 1).
  EXPECT_NEAR(r.nearZ, 1.1f, 1e-5f);
  EXPECT_NEAR(r.subjectZ, 6.0f, 0.1f + 1e-5f);  // the median of 50 columns: column 49 or 50
  // Without the sky rows the far end is the 99th percentile: the x = 99 column is the farthest 1 %
  // and is left out (index 100 of 10000: column x = 98).
  for (uint32_t x = 0; x < 200; ++x) s.depth[x] = znear / (1.0f + float(x % 100) / 10.0f);
  const DepthRange noSky = measureDepthRange(s, znear, 1);
  EXPECT_NEAR(noSky.farZ, 10.8f, 1e-4f);
  EXPECT_NEAR(noSky.farthestZ, 10.9f, 1e-4f);
  // All sky: nothing measured.
  std::fill(s.depth.begin(), s.depth.end(), 0.0f);
  EXPECT_FALSE(measureDepthRange(s, znear, 1).valid);
}

TEST(AutoRig, LeavesTheFirstPersonLayerOutOfTheMeasurement) {
  // A world at z = 5 everywhere with a held tool at z = 0.3 over the lower-right quarter: with the
  // tool's pixels excluded the range is the world's alone (the layer has a rig of its own), and
  // the excluded pixels count neither as geometry nor as sky.
  const float znear = 0.01f;
  DepthSamples s;
  s.width = 64;
  s.rows = 64;
  s.depth.assign(64 * 64, znear / 5.0f);
  s.excluded.assign(64 * 64, 0);
  for (uint32_t y = 32; y < 64; ++y)
    for (uint32_t x = 32; x < 64; ++x) s.depth[y * 64 + x] = znear / 0.3f, s.excluded[y * 64 + x] = 1;
  const DepthRange r = measureDepthRange(s, znear, 1);
  ASSERT_TRUE(r.valid);
  EXPECT_NEAR(r.nearestZ, 5.0f, 1e-4f);
  EXPECT_NEAR(r.nearZ, 5.0f, 1e-4f);
  EXPECT_EQ(r.skyFraction, 0.0f);
  // Without the mask the tool is the near end, which is what the exclusion prevents.
  s.excluded.clear();
  EXPECT_NEAR(measureDepthRange(s, znear, 1).nearZ, 0.3f, 1e-5f);
  // Everything excluded: nothing measured (the rig stays).
  s.excluded.assign(64 * 64, 1);
  EXPECT_FALSE(measureDepthRange(s, znear, 1).valid);
}

TEST(AutoRig, ASteadyApproachKeepsTheBudgetOnTheFrameTheRigIsUsedIn) {
  // The rig measured on frame k is used on frame k + 1. Approaching steadily (1 / z_near growing by
  // the same step each frame), the smoother continues the trend one frame, so the parallax of frame
  // k + 1's own near end stays within the crossed budget (1e-3 % of the width: float rounding). The
  // same approach without the trend (the fit for the measured frame alone) would exceed it.
  const float hfov = 1.2f, W = 1000.0f, f = 0.5f * W / std::tan(0.5f * hfov);
  const ComfortBudget budget;
  RigSmoother sm;
  auto rangeAt = [](int k) { return range(1.0f / (0.2f + 0.02f * float(k)), 3.0f, 8.0f); };
  sm.step(rangeAt(0), hfov, budget);
  sm.step(rangeAt(1), hfov, budget);
  float withoutTrend = 0.0f;
  for (int k = 2; k < 30; ++k) {
    const RigValues used = sm.step(rangeAt(k), hfov, budget);  // measured on k, used on k + 1
    const float crossed = parallaxPx(used, rangeAt(k + 1).nearZ, f) / W * 100.0f;
    EXPECT_LE(crossed, budget.crossedPercent + 1e-3f) << "frame " << k + 1;
    const RigValues plain{fitInteraxial(rangeAt(k), used.zeroParallax, hfov, budget), used.zeroParallax};
    withoutTrend = std::max(withoutTrend, parallaxPx(plain, rangeAt(k + 1).nearZ, f) / W * 100.0f);
  }
  EXPECT_GT(withoutTrend, budget.crossedPercent + 0.01f) << "the approach must be steep enough to need the trend";
}

TEST(AutoRig, SmootherConvergesWithoutOvershootAndBoundedSteps) {
  const float hfov = 1.2f, W = 1000.0f, f = 0.5f * W / std::tan(0.5f * hfov);
  const ComfortBudget budget;
  const DepthRange a = range(1.0f, 2.0f, 6.0f);
  for (const float k : {10.0f, 0.1f}) {  // the scene steps 10x farther (b may grow) or nearer (b must shrink)
    SCOPED_TRACE("step x" + std::to_string(k));
    const DepthRange b = range(1.0f * k, 2.0f * k, 6.0f * k);
    const RigValues goal = solveRig(b, hfov, budget);
    RigSmoother sm;
    RigValues prev = sm.step(a, hfov, budget);
    int frames = 0;
    for (; frames < 200; ++frames) {
      const RigValues v = sm.step(b, hfov, budget);
      const float dB = std::log(v.interaxial / prev.interaxial), dZ = std::log(v.zeroParallax / prev.zeroParallax);
      // z_c: monotone towards the goal, at most 10 % a frame, no overshoot.
      EXPECT_LE(std::fabs(dZ), sm.maxLogStep + 1e-5f);
      EXPECT_GE(dZ * std::log(k), -1e-6f);
      EXPECT_LE(std::log(v.zeroParallax / goal.zeroParallax) * std::log(k), 1e-5f);
      // b: grows at most 10 % a frame; whatever it does, the frame's parallax stays in the budget.
      EXPECT_LE(dB, sm.maxLogStep + 1e-5f);
      EXPECT_LE(parallaxPx(v, b.nearZ, f) / W * 100.0f, budget.crossedPercent + 1e-4f);
      EXPECT_LE(-parallaxPx(v, b.farZ, f) / W * 100.0f, budget.uncrossedPercent + 1e-4f);
      prev = v;
      if (std::fabs(std::log(v.interaxial / goal.interaxial)) < 0.01f &&
          std::fabs(std::log(v.zeroParallax / goal.zeroParallax)) < 0.01f)
        break;
    }
    // Within 1 % of the goal in a bounded number of frames: ln 10 / ln 1.1 = 24 rate-limited
    // frames, then the exponential tail (rate 0.25: ~ 16 frames from 100 % to 1 %).
    EXPECT_LT(frames, 60);
  }
  // A constant range stays put (no pumping on a still frame).
  RigSmoother still;
  const RigValues first = still.step(a, hfov, budget);
  for (int i = 0; i < 10; ++i) {
    const RigValues v = still.step(a, hfov, budget);
    EXPECT_NEAR(v.interaxial, first.interaxial, 1e-6f * first.interaxial);
    EXPECT_NEAR(v.zeroParallax, first.zeroParallax, 1e-6f * first.zeroParallax);
  }
}

TEST(AutoRig, BudgetsAndFlagsAreChecked) {
  EXPECT_TRUE(validateBudget({}).empty());
  EXPECT_TRUE(validateBudget({10.0f, 0.01f}).empty());
  for (const ComfortBudget bad : {ComfortBudget{0.0f, 1.0f}, ComfortBudget{-1.0f, 1.0f}, ComfortBudget{10.5f, 1.0f},
                                  ComfortBudget{2.0f, std::nanf("")}, ComfortBudget{2.0f, kInf}}) {
    const std::string e = validateBudget(bad);
    EXPECT_NE(e.find("comfort budget"), std::string::npos) << e;
  }
  EXPECT_NE(validateBudget({12.0f, 1.0f}).find("--comfort-crossed"), std::string::npos);
  EXPECT_NE(validateBudget({2.0f, 0.0f}).find("--comfort-uncrossed"), std::string::npos);

  std::string error;
  RigOptions o;
  EXPECT_TRUE(resolveRigOptions(o, error));
  EXPECT_EQ(o.mode, RigMode::Auto);  // the default
  o.manualGiven = true;              // --interaxial or --zero-parallax
  EXPECT_TRUE(resolveRigOptions(o, error));
  EXPECT_EQ(o.mode, RigMode::Manual);
  o = {};
  o.manualGiven = true, o.modeGiven = true, o.mode = RigMode::Auto;  // --interaxial 0.1 --rig auto
  EXPECT_FALSE(resolveRigOptions(o, error));
  EXPECT_NE(error.find("--rig auto"), std::string::npos) << error;
  o = {};
  o.modeGiven = true, o.mode = RigMode::Manual, o.budgetGiven = true;  // --rig manual --comfort-crossed 3
  EXPECT_FALSE(resolveRigOptions(o, error));
  o = {};
  o.budgetGiven = true, o.budget.uncrossedPercent = 11.0f;
  EXPECT_FALSE(resolveRigOptions(o, error));
  EXPECT_NE(error.find("--comfort-uncrossed"), std::string::npos) << error;
  RigMode m = RigMode::Auto;
  EXPECT_TRUE(parseRigMode("manual", m));
  EXPECT_EQ(m, RigMode::Manual);
  EXPECT_FALSE(parseRigMode("Auto", m));
}

// End to end on the GPU: the default scene and its walkthrough scaled by k. The depth buffer
// (znear / z) differs only by the near plane's factor, so the rig must scale by k and the parallax
// in pixels agree within 1 % (the bound; measured: 1e-6, float rounding).
TEST(AutoRig, ScaledScenesGetTheSameParallax) {
  auto dev = luster::test::makeValidatedDevice();
  ASSERT_TRUE(dev);
  constexpr uint32_t W = 160, H = 90;
  const Scene base = makeDefaultScene();
  const CameraPath basePath = defaultWalkthrough();
  const float hfov = horizontalFov(basePath.yfov, W, H);
  RigFrameRecord ref;
  for (const float k : {1.0f, 0.01f, 100.0f}) {
    SCOPED_TRACE("scale " + std::to_string(k));
    Scene scene;
    appendScene(scene, base, glm::scale(glm::mat4(1.0f), glm::vec3(k)));
    scene.updateBounds();
    CameraPath path = basePath;
    for (CameraPose& p : path.keys) p.position *= k, p.target *= k;
    // The near plane: 1/200 of the diagonal, at most 0.05 (the default scene, 13 units across, and
    // its 100x copy keep 0.05); the 0.01 copy gets one in proportion, in front of all it shows.
    const float diagonal = glm::length(scene.boundsMax - scene.boundsMin);
    EXPECT_FLOAT_EQ(scene.nearPlane(), std::min(kMaxNearPlane, kNearPlaneOfDiagonal * diagonal));
    std::string error;
    auto renderer = StereoRenderer::create(*dev, scene, W, H, error);
    ASSERT_TRUE(renderer) << error;
    auto rig = RigController::create(*dev, W, RigMode::Auto, {}, {}, error);
    ASSERT_TRUE(rig) << error;
    bool ok = true;
    dev->submitAndWait([&](VkCommandBuffer cmd) {
      ok = renderer->record(cmd, Method::OneViewGBuffer, path.at(0.3f).world(), path.yfov, {}, error);
      rig->record(cmd, renderer->lastDepth());
    });
    ASSERT_TRUE(ok) << error;
    ASSERT_TRUE(rig->prime(renderer->nearPlane(), hfov));
    const RigFrameRecord r = frameRecord(rig->state().values, rig->state().range, W, hfov);
    EXPECT_GT(r.range.nearestZ, 2.0f * renderer->nearPlane()) << "the near plane is not clear of the geometry";
    std::printf("scale %g: b / k %.7g, z_c / k %.7g, crossed %.6f %%, uncrossed %.6f %%\n", double(k),
                double(r.rig.interaxial / k), double(r.rig.zeroParallax / k), double(r.crossedPercent),
                double(r.uncrossedPercent));
    if (k == 1.0f) {
      ref = r;
      // The largest b within the budget: one end is at its limit (the cap 0.1 z_c does not bind here).
      EXPECT_TRUE(std::fabs(r.crossedPercent - 2.0f) < 1e-3f || std::fabs(r.uncrossedPercent - 1.0f) < 1e-3f)
          << r.crossedPercent << " " << r.uncrossedPercent;
      continue;
    }
    EXPECT_NEAR(r.rig.interaxial / k, ref.rig.interaxial, 0.01f * ref.rig.interaxial);
    EXPECT_NEAR(r.rig.zeroParallax / k, ref.rig.zeroParallax, 0.01f * ref.rig.zeroParallax);
    EXPECT_NEAR(r.crossedPercent, ref.crossedPercent, 0.01f * ref.crossedPercent);
    EXPECT_NEAR(r.uncrossedPercent, ref.uncrossedPercent, 0.01f * std::max(ref.uncrossedPercent, 0.01f));
    EXPECT_NEAR(r.maxCrossedPercent, ref.maxCrossedPercent, 0.01f * ref.maxCrossedPercent);
  }
  luster::test::expectNoValidationErrors(*dev);
}
