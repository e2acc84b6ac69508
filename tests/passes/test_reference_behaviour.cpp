// Behaviour of the CPU reference (the executable spec) against the properties of the paper's
// section 3 and the contract in luster/passes.h. No GPU.
//
// Tolerances:
//   * kFoldTol = 1e-5 px: wbar is min_i fl(w(x+i) + i); adding the integer i to a float <= 8 rounds
//     to at most 1 ulp at 16 (~1e-6), so x + wbar(x) may "decrease" by rounding alone by < 2e-6.
//   * exact equality where the arithmetic is exact (d = 0 and w = 0 give source = x and
//     a lerp weight t = 0, i.e. the texel itself; sign flips and power-of-two scalings of normals).
//   * 1e-4 px for shifts/sources computed in fp32 from values <= 512 px (~ 6e-5 px is 1 ulp at 512).
#include "synthetic.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace luster::test {
namespace {

constexpr float kFoldTol = 1e-5f;

struct RefRun {
  cpu::Maps maps;
  cpu::StereoResult res;
  cpu::FrameConstants k;
};

RefRun runRef(const cpu::Frame& f, const cpu::Settings& s) {
  RefRun r;
  const char* why = nullptr;
  EXPECT_TRUE(cpu::deriveConstants(s, f.width, r.k, &why)) << (why ? why : "");
  EXPECT_TRUE(cpu::run(f, s, r.maps, r.res, &why)) << (why ? why : "");
  return r;
}

void expectFoldFree(const cpu::Maps& m, const char* what) {
  const int W = int(m.width), H = int(m.height);
  size_t bad = 0;
  for (int y = 0; y < H; ++y) {
    for (int x = 0; x + 1 < W; ++x) {
      const size_t i = size_t(y) * W + x;
      const double l0 = double(x) + m.wbarLeft[i], l1 = double(x + 1) + m.wbarLeft[i + 1];
      const double r0 = double(x) + m.wbarRight[i], r1 = double(x + 1) + m.wbarRight[i + 1];
      if (l1 < l0 - kFoldTol || r1 < r0 - kFoldTol) {
        if (bad++ < 5) {
          ADD_FAILURE() << what << ": fold-over at x=" << x << " y=" << y << " L " << l0 << "->" << l1 << " R " << r0
                        << "->" << r1;
        }
      }
    }
  }
  EXPECT_EQ(bad, 0u) << what;
}

void expectClamped(const cpu::Maps& m, float limit, const char* what) {
  for (size_t i = 0; i < m.w.size(); ++i) {
    ASSERT_LE(m.w[i], limit) << what << " w at " << i;
    ASSERT_GE(m.w[i], 0.0f) << what << " w at " << i;
    ASSERT_LE(std::fabs(m.wbarLeft[i]), limit) << what << " wbar_L at " << i;
    ASSERT_LE(std::fabs(m.wbarRight[i]), limit) << what << " wbar_R at " << i;
    ASSERT_GE(m.wbarLeft[i], 0.0f) << what << " wbar_L points the wrong way at " << i;
    ASSERT_LE(m.wbarRight[i], 0.0f) << what << " wbar_R points the wrong way at " << i;
  }
}

cpu::Settings sceneSettings(uint32_t W, uint32_t H, float proj[16]) {
  projection(0.9f, float(W) / float(H), proj);
  cpu::Settings s = defaultSettings(proj);
  s.stereo.interaxial = 0.3f;
  return s;
}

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

// ---- planar input: shift by exactly w_b ---------------------------------------------------------

TEST(ReferenceBehaviour, PlanarInputIsShiftedByExactlyWb) {
  for (uint32_t ss : {1u, 2u}) {
    for (float wb : {1.5f, 2.0f}) {
      const uint32_t W = 64 * ss, H = 48 * ss;
      float proj[16];
      cpu::Settings s = sceneSettings(W, H, proj);
      s.supersample = ss;
      s.stereo.microdisparity.wb = wb;
      s.stereo.interaxial = 0.0f;  // isolate the microdisparity: the surface itself does not move
      cpu::Frame f = planarFrame(W, H, 3.0f);
      // A linear ramp specular: linear interpolation reproduces it exactly at any sub-pixel shift.
      for (uint32_t y = 0; y < H; ++y) {
        for (uint32_t x = 0; x < W; ++x) {
          const float v = 0.01f * float(x) + 0.001f * float(y);
          f.specular[size_t(y) * W + x] = {v, 2.0f * v, 0.5f, 1.0f};
        }
      }
      const RefRun r = runRef(f, s);
      const float shift = wb * float(ss);
      for (size_t i = 0; i < r.maps.w.size(); ++i) {
        ASSERT_EQ(r.maps.wbarLeft[i], shift) << "wbar_L at " << i;
        ASSERT_EQ(r.maps.wbarRight[i], -shift) << "wbar_R at " << i;
      }
      if (ss != 1) continue;
      for (uint32_t y = 0; y < H; ++y) {
        for (uint32_t x = 0; x < W; ++x) {
          const size_t i = size_t(y) * W + x;
          // Left eye: I_S(x + wb); right eye: I_S(x - wb); away from the clamped borders.
          if (float(x) + shift <= float(W - 1)) {
            const float v = 0.01f * (float(x) + shift) + 0.001f * float(y);
            EXPECT_NEAR(r.res.specularLeft[i][0], v, 1e-5f) << x << "," << y;
            EXPECT_NEAR(r.res.specularLeft[i][1], 2.0f * v, 1e-5f) << x << "," << y;
          }
          if (float(x) - shift >= 0.0f) {
            const float v = 0.01f * (float(x) - shift) + 0.001f * float(y);
            EXPECT_NEAR(r.res.specularRight[i][0], v, 1e-5f) << x << "," << y;
          }
          EXPECT_EQ(r.res.diffuseLeft[i], f.diffuse[i]) << "diffuse must not move (b = 0)";
        }
      }
    }
  }
}

TEST(ReferenceBehaviour, PlanarInputWithIntegerWbIsAnExactTranslationOfAnyPattern) {
  const uint32_t W = 64, H = 48;
  float proj[16];
  cpu::Settings s = sceneSettings(W, H, proj);
  s.stereo.microdisparity.wb = 2.0f;
  const float z = s.stereo.zeroParallaxDistance;  // the plane at the zero-parallax distance: d = 0
  const cpu::Frame f = planarFrame(W, H, z);
  const RefRun r = runRef(f, s);
  for (uint32_t y = 0; y < H; ++y) {
    for (uint32_t x = 2; x + 2 < W; ++x) {
      const size_t i = size_t(y) * W + x;
      for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(r.res.specularLeft[i][size_t(c)], f.specular[i + 2][size_t(c)], 1e-6f) << x << "," << y;
        EXPECT_NEAR(r.res.specularRight[i][size_t(c)], f.specular[i - 2][size_t(c)], 1e-6f) << x << "," << y;
      }
    }
  }
}

// ---- b = 0 identities ----------------------------------------------------------------------------

const DibrMode kModes[] = {DibrMode::Fast, DibrMode::Search, DibrMode::Exact, DibrMode::CopyFloor};

TEST(ReferenceBehaviour, ZeroInteraxialLeavesDiffuseExactlyTheCentreView) {
  const uint32_t W = 96, H = 64;
  float proj[16];
  cpu::Settings s = sceneSettings(W, H, proj);
  s.stereo.interaxial = 0.0f;
  s.constraints = {{30.0f, 20.0f, 1.0f, 0.01f}};
  const cpu::Frame f = render(defaultScene(), W, H, proj);
  for (DibrMode m : kModes) {
    for (SpecularMode sm : {SpecularMode::OnSurface, SpecularMode::Microdisparity}) {
      s.mode = m;
      s.specular = sm;
      const RefRun r = runRef(f, s);
      for (size_t i = 0; i < f.diffuse.size(); ++i) {
        ASSERT_EQ(r.res.diffuseLeft[i], f.diffuse[i]) << "mode " << int(m) << " at " << i;
        ASSERT_EQ(r.res.diffuseRight[i], f.diffuse[i]) << "mode " << int(m) << " at " << i;
        ASSERT_EQ(r.res.sourceLeft[i], float(i % W)) << "mode " << int(m);
      }
    }
  }
}

TEST(ReferenceBehaviour, ZeroInteraxialAndZeroWbReproduceTheCentreView) {
  const uint32_t W = 96, H = 64;
  float proj[16];
  cpu::Settings s = sceneSettings(W, H, proj);
  s.stereo.interaxial = 0.0f;
  s.stereo.microdisparity.wb = 0.0f;
  s.constraints = {{30.0f, 20.0f, 4.0f, 0.01f}};  // w_a cannot resurrect a zero w_b
  const cpu::Frame f = render(defaultScene(), W, H, proj);
  for (DibrMode m : kModes) {
    for (SpecularMode sm : {SpecularMode::OnSurface, SpecularMode::Microdisparity}) {
      s.mode = m;
      s.specular = sm;
      const RefRun r = runRef(f, s);
      for (size_t i = 0; i < f.diffuse.size(); ++i) {
        ASSERT_EQ(r.res.diffuseLeft[i], f.diffuse[i]) << "mode " << int(m) << " at " << i;
        ASSERT_EQ(r.res.diffuseRight[i], f.diffuse[i]) << "mode " << int(m) << " at " << i;
        ASSERT_EQ(r.res.specularLeft[i], f.specular[i]) << "mode " << int(m) << " at " << i;
        ASSERT_EQ(r.res.specularRight[i], f.specular[i]) << "mode " << int(m) << " at " << i;
      }
    }
  }
}

// ---- disparity of a fronto-parallel plane ---------------------------------------------------------

TEST(ReferenceBehaviour, FrontoParallelPlaneShiftsByTheDocumentedDisparity) {
  for (uint32_t ss : {1u, 2u}) {
    for (float z : {1.5f, 3.0f, 7.0f}) {
      for (DibrMode m : {DibrMode::Exact, DibrMode::Search, DibrMode::Fast}) {
        const uint32_t W = 96 * ss, H = 16 * ss, Wout = 96;
        float proj[16];
        cpu::Settings s = sceneSettings(W, H, proj);
        s.supersample = ss;
        s.mode = m;
        const cpu::Frame f = planarFrame(W, H, z);
        const RefRun r = runRef(f, s);
        const double fpx = double(proj[0]) * Wout / 2.0;  // output px
        const double dOut = fpx * s.stereo.interaxial / 2.0 * (1.0 / z - 1.0 / s.stereo.zeroParallaxDistance);
        const float d = float(dOut * ss);  // input px
        for (size_t i = 0; i < r.maps.disparity.size(); ++i) {
          ASSERT_NEAR(r.maps.disparity[i], d, 1e-4f * std::max(1.0f, std::fabs(d)));
        }
        for (uint32_t y = 0; y < H; ++y) {
          for (uint32_t x = 0; x < W; ++x) {
            const size_t i = size_t(y) * W + x;
            const float sl = float(x) - d, sr = float(x) + d;
            if (sl >= 0.0f && sl <= float(W - 1)) {
              ASSERT_NEAR(r.res.sourceLeft[i], sl, 1e-3f) << "mode " << int(m) << " z " << z << " x " << x;
            }
            if (sr >= 0.0f && sr <= float(W - 1)) {
              ASSERT_NEAR(r.res.sourceRight[i], sr, 1e-3f) << "mode " << int(m) << " z " << z << " x " << x;
            }
          }
        }
      }
    }
  }
}

// ---- accuracy curve: fast >= search >= exact against a forward splat ----------------------------

// Brute force: forward-project every centre pixel's segment [a, a+1] into the left eye, keep the
// front-most (largest d) cover of each eye sample. The ground truth the gather modes approximate.
std::vector<float> forwardSplatSourcesLeft(const cpu::Maps& m) {
  const int W = int(m.width), H = int(m.height);
  std::vector<float> src(size_t(W) * H, -1.0f), best(size_t(W) * H, -1e30f);
  for (int y = 0; y < H; ++y) {
    for (int a = 0; a + 1 < W; ++a) {
      const float d0 = m.disparity[size_t(y) * W + a], d1 = m.disparity[size_t(y) * W + a + 1];
      const float f0 = float(a) + d0, f1 = float(a + 1) + d1;
      // Splat a span [e0, e1] of eye positions whose source runs linearly from s0 to s1 with
      // disparity from dd0 to dd1; the nearest (largest d) wins.
      auto splat = [&](float e0, float e1, float s0, float s1, float dd0, float dd1) {
        for (int x = int(std::ceil(e0)); x <= int(std::floor(e1)); ++x) {
          if (x < 0 || x >= W) continue;
          const float t = e1 > e0 ? (float(x) - e0) / (e1 - e0) : 0.0f;
          const float dd = dd0 + (dd1 - dd0) * t;
          float& b = best[size_t(y) * W + x];
          if (dd > b) {
            b = dd;
            src[size_t(y) * W + x] = s0 + (s1 - s0) * t;
          }
        }
      };
      if (std::fabs(d1 - d0) < 1.0f) {
        splat(f0, f1, float(a), float(a + 1), d0, d1);  // a surface between the two samples
      } else {
        // A discontinuity: each sample keeps the half pixel of its own footprint at its own d.
        splat(f0, f0 + 0.5f, float(a), float(a) + 0.5f, d0, d0);
        splat(f1 - 0.5f, f1, float(a + 1) - 0.5f, float(a + 1), d1, d1);
      }
    }
  }
  return src;
}

TEST(ReferenceBehaviour, ErrorFallsFromFastToSearchToExact) {
  const uint32_t W = 160, H = 96;
  float proj[16];
  cpu::Settings s = sceneSettings(W, H, proj);
  const cpu::Frame f = render(defaultScene(), W, H, proj);
  double err[3] = {0, 0, 0};
  const DibrMode modes[3] = {DibrMode::Fast, DibrMode::Search, DibrMode::Exact};
  for (int k = 0; k < 3; ++k) {
    s.mode = modes[k];
    s.searchSteps = 8;
    const RefRun r = runRef(f, s);
    const std::vector<float> truth = forwardSplatSourcesLeft(r.maps);
    size_t n = 0;
    for (size_t i = 0; i < truth.size(); ++i) {
      if (truth[i] < 0.0f) continue;  // a disocclusion: no ground truth
      err[k] += std::fabs(double(r.res.sourceLeft[i]) - double(truth[i]));
      ++n;
    }
    ASSERT_GT(n, truth.size() / 2) << "the forward splat covers too few eye samples to compare";
    err[k] /= double(n);
  }
  EXPECT_GE(err[0], err[1]) << "fast " << err[0] << " search " << err[1];
  EXPECT_GE(err[1], err[2]) << "search " << err[1] << " exact " << err[2];
  EXPECT_LT(err[2], 1e-3) << "exact should match the forward splat (mean |error| in px)";
}

}  // namespace
}  // namespace luster::test
