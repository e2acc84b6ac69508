// Behaviour of the CPU reference against the paper's section 3 and luster/passes.h: planar input
// is shifted by exactly w_b, b = 0 reproduces the centre view, a fronto-parallel plane shifts by the
// documented disparity, and the error falls from fast to search to exact. No GPU. Tolerances:
// reference_behaviour_fixture.h.
#include "reference_behaviour_fixture.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace luster::test::reference_behaviour {
namespace {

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

// Runs the reference on `f` in every DIBR mode with either specular mode and calls
// `check(result, mode)` on each run; stops at the first fatal failure (as an ASSERT in one loop would).
template <class Check>
void forEveryMode(const cpu::Frame& f, cpu::Settings s, const Check& check) {
  for (DibrMode m : kModes) {
    for (SpecularMode sm : {SpecularMode::OnSurface, SpecularMode::Microdisparity}) {
      s.mode = m;
      s.specular = sm;
      check(runRef(f, s), m);
      if (::testing::Test::HasFatalFailure()) return;
    }
  }
}

TEST(ReferenceBehaviour, ZeroInteraxialLeavesDiffuseExactlyTheCentreView) {
  const uint32_t W = 96, H = 64;
  float proj[16];
  cpu::Settings s = sceneSettings(W, H, proj);
  s.stereo.interaxial = 0.0f;
  s.constraints = {{30.0f, 20.0f, 1.0f, 0.01f}};
  const cpu::Frame f = render(defaultScene(), W, H, proj);
  forEveryMode(f, s, [&](const RefRun& r, DibrMode m) {
    for (size_t i = 0; i < f.diffuse.size(); ++i) {
      ASSERT_EQ(r.res.diffuseLeft[i], f.diffuse[i]) << "mode " << int(m) << " at " << i;
      ASSERT_EQ(r.res.diffuseRight[i], f.diffuse[i]) << "mode " << int(m) << " at " << i;
      ASSERT_EQ(r.res.sourceLeft[i], float(i % W)) << "mode " << int(m);
    }
  });
}

TEST(ReferenceBehaviour, ZeroInteraxialAndZeroWbReproduceTheCentreView) {
  const uint32_t W = 96, H = 64;
  float proj[16];
  cpu::Settings s = sceneSettings(W, H, proj);
  s.stereo.interaxial = 0.0f;
  s.stereo.microdisparity.wb = 0.0f;
  s.constraints = {{30.0f, 20.0f, 4.0f, 0.01f}};  // w_a cannot resurrect a zero w_b
  const cpu::Frame f = render(defaultScene(), W, H, proj);
  forEveryMode(f, s, [&](const RefRun& r, DibrMode m) {
    for (size_t i = 0; i < f.diffuse.size(); ++i) {
      ASSERT_EQ(r.res.diffuseLeft[i], f.diffuse[i]) << "mode " << int(m) << " at " << i;
      ASSERT_EQ(r.res.diffuseRight[i], f.diffuse[i]) << "mode " << int(m) << " at " << i;
      ASSERT_EQ(r.res.specularLeft[i], f.specular[i]) << "mode " << int(m) << " at " << i;
      ASSERT_EQ(r.res.specularRight[i], f.specular[i]) << "mode " << int(m) << " at " << i;
    }
  });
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
}  // namespace luster::test::reference_behaviour
