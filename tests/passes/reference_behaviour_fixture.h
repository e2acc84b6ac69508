// The helpers shared by the CPU reference's behaviour tests (test_reference_weights.cpp: clamp,
// fold-over and the weights w_c, w_e, w_a; test_reference_geometry.cpp: planar input, b = 0,
// fronto-parallel disparity, the modes' accuracy), which check the executable spec against the
// properties of the paper's section 3 and the contract in luster/passes.h. No GPU.
//
// Tolerances:
//   * kFoldTol = 1e-5 px: wbar is min_i fl(w(x+i) + i); adding the integer i to a float <= 8 rounds
//     to at most 1 ulp at 16 (~1e-6), so x + wbar(x) may "decrease" by rounding alone by < 2e-6.
//   * exact equality where the arithmetic is exact (d = 0 and w = 0 give source = x and
//     a lerp weight t = 0, i.e. the texel itself; sign flips and power-of-two scalings of normals).
//   * 1e-4 px for shifts/sources computed in fp32 from values <= 512 px (~ 6e-5 px is 1 ulp at 512).
#pragma once

#include "synthetic.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <cstdint>

namespace luster::test::reference_behaviour {

inline constexpr float kFoldTol = 1e-5f;

struct RefRun {
  cpu::Maps maps;
  cpu::StereoResult res;
  cpu::FrameConstants k;
};

inline RefRun runRef(const cpu::Frame& f, const cpu::Settings& s) {
  RefRun r;
  const char* why = nullptr;
  EXPECT_TRUE(cpu::deriveConstants(s, f.width, r.k, &why)) << (why ? why : "");
  EXPECT_TRUE(cpu::run(f, s, r.maps, r.res, &why)) << (why ? why : "");
  return r;
}

inline void expectFoldFree(const cpu::Maps& m, const char* what) {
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

inline void expectClamped(const cpu::Maps& m, float limit, const char* what) {
  for (size_t i = 0; i < m.w.size(); ++i) {
    ASSERT_LE(m.w[i], limit) << what << " w at " << i;
    ASSERT_GE(m.w[i], 0.0f) << what << " w at " << i;
    ASSERT_LE(std::fabs(m.wbarLeft[i]), limit) << what << " wbar_L at " << i;
    ASSERT_LE(std::fabs(m.wbarRight[i]), limit) << what << " wbar_R at " << i;
    ASSERT_GE(m.wbarLeft[i], 0.0f) << what << " wbar_L points the wrong way at " << i;
    ASSERT_LE(m.wbarRight[i], 0.0f) << what << " wbar_R points the wrong way at " << i;
  }
}

inline cpu::Settings sceneSettings(uint32_t W, uint32_t H, float proj[16]) {
  projection(0.9f, float(W) / float(H), proj);
  cpu::Settings s = defaultSettings(proj);
  s.stereo.interaxial = 0.3f;
  return s;
}

}  // namespace luster::test::reference_behaviour
