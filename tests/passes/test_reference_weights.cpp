// Behaviour of the CPU reference against the paper's section 3: the clamp and fold-free warp maps,
// and the weights w_c (curvature), w_e (edges) and w_a (artistic constraints). No GPU. Tolerances:
// reference_behaviour_fixture.h.
#include "reference_behaviour_fixture.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace luster::test::reference_behaviour {
namespace {

// ---- clamp and fold-over -------------------------------------------------------------------------

TEST(ReferenceBehaviour, ShiftNeverExceedsClampEvenWithStrongConstraints) {
  for (uint32_t ss : {1u, 2u}) {
    const uint32_t W = 96 * ss, H = 64 * ss;
    float proj[16];
    cpu::Settings s = sceneSettings(W, H, proj);
    s.supersample = ss;
    s.stereo.microdisparity.wb = kMaxShiftPx;  // the largest legal basic shift
    // Strong boosts (w_a up to 2^16) everywhere and a strong cut in one place.
    s.constraints = {{20.0f, 20.0f, 16.0f, 1e-4f}, {70.0f, 40.0f, 8.0f, 1e-3f}, {48.0f, 10.0f, -16.0f, 0.01f}};
    const RefRun r = runRef(render(defaultScene(), W, H, proj), s);
    const float limit = kMaxShiftPx * float(ss);
    expectClamped(r.maps, limit, ss == 1 ? "ss1" : "ss2");
    // The clamp is actually reached (otherwise this test would prove nothing).
    EXPECT_EQ(*std::max_element(r.maps.w.begin(), r.maps.w.end()), limit);
    EXPECT_GT(*std::max_element(r.maps.wa.begin(), r.maps.wa.end()), 1000.0f);
  }
}

TEST(ReferenceBehaviour, WarpMapsAreFoldFreeOnSceneWithConstraints) {
  for (uint32_t ss : {1u, 2u}) {
    const uint32_t W = 96 * ss, H = 64 * ss;
    float proj[16];
    cpu::Settings s = sceneSettings(W, H, proj);
    s.supersample = ss;
    s.stereo.microdisparity.wb = 2.0f;
    s.constraints = {{30.0f, 20.0f, 1.0f, 0.01f}, {70.0f, 40.0f, -1.5f, 0.005f}, {10.0f, 50.0f, 3.0f, 0.02f}};
    const RefRun r = runRef(render(defaultScene(), W, H, proj), s);
    expectFoldFree(r.maps, "scene");
    expectClamped(r.maps, kMaxShiftPx * float(ss), "scene");
  }
}

TEST(ReferenceBehaviour, WarpMapsAreFoldFreeOnRandomWeightMaps) {
  // Random normals give random curvature (random w_c in [0,1]); random constraints give random w_a;
  // random depth gives random edges. Together: w maps that jump anywhere in [0, wMax].
  std::mt19937 rng(1234);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f), u01(0.0f, 1.0f);
  for (int trial = 0; trial < 6; ++trial) {
    const uint32_t ss = 1 + uint32_t(trial % 2), W = 64 * ss, H = 16 * ss;
    float proj[16];
    cpu::Settings s = sceneSettings(W, H, proj);
    s.supersample = ss;
    s.stereo.microdisparity.wb = 0.5f + 3.5f * u01(rng);
    s.stereo.microdisparity.cmax = 0.05f + 0.5f * u01(rng);
    cpu::Frame f = planarFrame(W, H, 3.0f);
    for (size_t i = 0; i < f.depth.size(); ++i) {
      f.normal[i] = {0.3f * u(rng), 0.3f * u(rng), 1.0f};
      if (u01(rng) < 0.05f) f.depth[i] = 0.1f / (1.0f + 8.0f * u01(rng));
    }
    for (int c = 0; c < 12; ++c) {
      s.constraints.push_back({64.0f * u01(rng), 16.0f * u01(rng), 6.0f * u(rng), 0.001f + 0.1f * u01(rng)});
    }
    const RefRun r = runRef(f, s);
    float lo = 1e9f, hi = 0.0f;
    for (float w : r.maps.w) lo = std::min(lo, w), hi = std::max(hi, w);
    EXPECT_LT(lo, 0.1f) << "trial " << trial << ": w map not varied enough";
    EXPECT_GT(hi, 1.0f) << "trial " << trial << ": w map not varied enough";
    expectFoldFree(r.maps, "random");
    expectClamped(r.maps, kMaxShiftPx * float(ss), "random");
  }
}

// ---- w_c -----------------------------------------------------------------------------------------

TEST(ReferenceBehaviour, CurvatureWeightSmallSphereGetsLessShiftThanLargeSphere) {
  // Paper Fig. 7a: higher curvature (smaller sphere, same distance) -> smaller w_c -> smaller w.
  // At 384 x 256 the large sphere is ~54 px in radius, so |h| ~ 1/54 < c_max = 0.03 on its middle
  // (at 192 x 128 it was ~27 px: |h| > c_max nearly everywhere, mean w 1e-5, and the test compared
  // two nearly empty maps; with w_c in the view ray's frame, per on-axis pixel, it was exactly 0).
  const uint32_t W = 384, H = 256;
  float proj[16];
  cpu::Settings s = sceneSettings(W, H, proj);
  SyntheticScene sc;
  sc.floor = false;
  sc.spheres = {{-0.9f, 0.0f, -4.0f, 0.8f, {0.8f, 0.2f, 0.2f}}, {0.9f, 0.0f, -4.0f, 0.2f, {0.2f, 0.6f, 0.9f}}};
  const cpu::Frame f = render(sc, W, H, proj);
  const std::vector<int> ids = objectIds(sc, W, H, proj);
  const RefRun r = runRef(f, s);
  double sum[2] = {0, 0}, sumC[2] = {0, 0};
  size_t n[2] = {0, 0};
  for (size_t i = 0; i < ids.size(); ++i) {
    if (ids[i] == 0 || ids[i] == 1) {
      sum[ids[i]] += r.maps.w[i];
      sumC[ids[i]] += r.maps.wc[i];
      n[ids[i]]++;
    }
  }
  ASSERT_GT(n[1], 50u);
  ASSERT_GT(n[0], 4 * n[1]);
  const double large = sum[0] / double(n[0]), small = sum[1] / double(n[1]);
  EXPECT_LT(small, large) << "mean w: small sphere " << small << ", large sphere " << large;
  EXPECT_LT(sumC[1] / double(n[1]), sumC[0] / double(n[0])) << "mean w_c";
  EXPECT_GT(large, 0.0);
}

// ---- w_e -----------------------------------------------------------------------------------------

TEST(ReferenceBehaviour, EdgeWeightIsZeroOnSilhouettes) {
  // Spheres floating in front of the back wall (no floor, so every sphere outline is a real
  // depth discontinuity): any pixel whose 4-neighbourhood contains another object is an edge.
  const uint32_t W = 160, H = 120;
  float proj[16];
  cpu::Settings s = sceneSettings(W, H, proj);
  SyntheticScene sc = defaultScene();
  sc.floor = false;
  const cpu::Frame f = render(sc, W, H, proj);
  const std::vector<int> ids = objectIds(sc, W, H, proj);
  const RefRun r = runRef(f, s);
  size_t silhouettes = 0;
  for (uint32_t y = 0; y < H; ++y) {
    for (uint32_t x = 0; x < W; ++x) {
      const size_t i = size_t(y) * W + x;
      const int id = ids[i];
      bool edge = false;
      const int dx[4] = {-1, 1, 0, 0}, dy[4] = {0, 0, -1, 1};
      for (int k = 0; k < 4; ++k) {
        const int xx = int(x) + dx[k], yy = int(y) + dy[k];
        if (xx < 0 || yy < 0 || xx >= int(W) || yy >= int(H)) continue;
        const int other = ids[size_t(yy) * W + size_t(xx)];
        edge |= other != id && (id < kFloorId || other < kFloorId) && id != kSkyId && other != kSkyId;
      }
      if (!edge) continue;
      ++silhouettes;
      EXPECT_EQ(r.maps.we[i], 0.0f) << "silhouette pixel x=" << x << " y=" << y << " id=" << id;
      EXPECT_EQ(r.maps.w[i], 0.0f) << "silhouette pixel x=" << x << " y=" << y;
    }
  }
  EXPECT_GT(silhouettes, 100u);
}

TEST(ReferenceBehaviour, SlantedFloorIsNotAnEdge) {
  // 1/z is affine in screen space on any plane, so its Laplacian vanishes up to rounding
  // (~1e-6 relative, far below the 0.02 threshold).
  const uint32_t W = 160, H = 120;
  float proj[16];
  cpu::Settings s = sceneSettings(W, H, proj);
  const SyntheticScene sc = defaultScene();
  const std::vector<int> ids = objectIds(sc, W, H, proj);
  const RefRun r = runRef(render(sc, W, H, proj), s);
  size_t interior = 0;
  for (uint32_t y = 1; y + 1 < H; ++y) {
    for (uint32_t x = 1; x + 1 < W; ++x) {
      const size_t i = size_t(y) * W + x;
      if (ids[i] != kFloorId || ids[i - 1] != kFloorId || ids[i + 1] != kFloorId || ids[i - W] != kFloorId ||
          ids[i + W] != kFloorId) {
        continue;
      }
      ++interior;
      EXPECT_EQ(r.maps.we[i], 1.0f) << "floor interior x=" << x << " y=" << y;
      // (w_c is not asserted: the floor's view-space normal (0,1,0) has n_z = 0, which the contract
      // classes as "grazing" -> w_c = 0: a horizontal camera gets no microdisparity
      // on floors although their image-space depth slope along a row is 0.)
    }
  }
  EXPECT_GT(interior, 1000u);
}

TEST(ReferenceBehaviour, EdgeThresholdIsScaleIndependent) {
  const uint32_t W = 160, H = 120;
  float proj[16];
  cpu::Settings s = sceneSettings(W, H, proj);
  const SyntheticScene sc = defaultScene();
  const RefRun a = runRef(render(sc, W, H, proj), s);
  const RefRun b = runRef(render(scaledScene(sc, 10.0f), W, H, proj), s);
  // Scaling the scene scales 1/z, its Laplacian and the threshold alike; only fp32 rounding of the
  // ray cast could flip a pixel lying exactly at the threshold, so allow at most 0.1 %.
  size_t differ = 0, edges = 0;
  for (size_t i = 0; i < a.maps.we.size(); ++i) {
    differ += a.maps.we[i] != b.maps.we[i] ? 1 : 0;
    edges += a.maps.we[i] == 0.0f ? 1 : 0;
  }
  EXPECT_GT(edges, 200u);
  EXPECT_LE(differ, a.maps.we.size() / 1000) << differ << " of " << a.maps.we.size() << " w_e values differ";
}

// ---- w_a -----------------------------------------------------------------------------------------

TEST(ReferenceBehaviour, ConstraintSignRaisesOrLowersShift) {
  // A fronto-parallel plane: w_c = w_e = 1, so w = w_b * 2^s exactly near p_i.
  const uint32_t W = 96, H = 64;
  float proj[16];
  cpu::Settings s = sceneSettings(W, H, proj);
  s.stereo.microdisparity.wb = 1.0f;
  const cpu::Frame f = planarFrame(W, H, 3.0f);
  const RefRun base = runRef(f, s);
  const float px = 40.5f, py = 30.5f;  // a pixel centre
  const size_t at = size_t(30) * W + 40, far = size_t(5) * W + 90;
  s.constraints = {{px, py, 1.0f, 0.01f}};
  const RefRun up = runRef(f, s);
  s.constraints = {{px, py, -1.0f, 0.01f}};
  const RefRun down = runRef(f, s);
  EXPECT_FLOAT_EQ(base.maps.w[at], 1.0f);
  EXPECT_FLOAT_EQ(up.maps.w[at], 2.0f) << "h = +1 doubles the shift at p_i";
  EXPECT_FLOAT_EQ(down.maps.w[at], 0.5f) << "h = -1 halves the shift at p_i";
  // Within the falloff radius (r^2 eps = 1 at r = 10 px) the effect persists, decays monotonically.
  for (int dx = 1; dx <= 10; ++dx) {
    EXPECT_GT(up.maps.w[at + size_t(dx)], base.maps.w[at + size_t(dx)]) << dx;
    EXPECT_LT(down.maps.w[at + size_t(dx)], base.maps.w[at + size_t(dx)]) << dx;
    EXPECT_LE(up.maps.w[at + size_t(dx)], up.maps.w[at + size_t(dx) - 1]) << dx;
  }
  // Far away (r^2 eps ~ 27) the constraint has no measurable effect.
  EXPECT_NEAR(up.maps.w[far], base.maps.w[far], 1e-6f);
  EXPECT_NEAR(down.maps.w[far], base.maps.w[far], 1e-6f);
  // The warp map follows: wbar_L at p_i raised / lowered too.
  EXPECT_GT(up.maps.wbarLeft[at], base.maps.wbarLeft[at]);
  EXPECT_LT(down.maps.wbarLeft[at], base.maps.wbarLeft[at]);
}

TEST(ReferenceBehaviour, ConstraintPositionsAreInOutputPixels) {
  // With ss = 2 the same output-pixel constraint must act on the same output-space location.
  const uint32_t W = 96, H = 64;
  float proj[16];
  cpu::Settings s = sceneSettings(W, H, proj);
  s.stereo.microdisparity.wb = 1.0f;
  s.constraints = {{40.5f, 30.5f, 1.0f, 0.01f}};
  const RefRun r1 = runRef(planarFrame(W, H, 3.0f), s);
  s.supersample = 2;
  const RefRun r2 = runRef(planarFrame(2 * W, 2 * H, 3.0f), s);
  // Output pixel (40, 30) covers input (80..81, 60..61) whose centres are 0.25 px from (40.5, 30.5).
  const float expected = std::exp2(std::exp(-0.01f * 0.125f));
  EXPECT_NEAR(r2.maps.wa[size_t(60) * 2 * W + 80], expected, 1e-5f);
  EXPECT_FLOAT_EQ(r1.maps.wa[size_t(30) * W + 40], 2.0f);
}

}  // namespace
}  // namespace luster::test::reference_behaviour
