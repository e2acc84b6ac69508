// GPU against the CPU reference on a synthetic frame, for every DIBR mode, both specular modes
// and both supersampling factors. Tolerances (and why they hold):
//   * weights and warp maps: max |diff| <= 1e-4 — both evaluate the same fp32 formulas; exp/exp2
//     differ by a few ulp, far below 1e-4 on values <= 8 px.
//   * source choice: identical (|diff| <= 1e-3 px) on >= 99.9 % of eye samples — ties at exact
//     segment ends may flip with fp32 rounding order, nothing else may.
//   * images: >= 50 dB PSNR on tonemapped sRGB — a flipped tie moves a sample by < 1 px.
#include "gpu_fixture.h"
#include "synthetic.h"

#include <cmath>

namespace luster::test {
namespace {

struct Case {
  DibrMode mode;
  uint32_t steps;
  SpecularMode specular;
  uint32_t supersample;
};

std::string name(const Case& c) {
  const char* m = c.mode == DibrMode::Fast ? "fast" : c.mode == DibrMode::Search ? "search" : "exact";
  return std::string(m) + (c.mode == DibrMode::Search ? std::to_string(c.steps) : "") +
         (c.specular == SpecularMode::Microdisparity ? "-micro" : "-onsurface") + "-ss" + std::to_string(c.supersample);
}

class GpuVsCpu : public GpuTest, public ::testing::WithParamInterface<Case> {};

TEST_P(GpuVsCpu, MapsSourcesAndImagesMatch) {
  const Case c = GetParam();
  const uint32_t W = 96 * c.supersample, H = 64 * c.supersample;
  float proj[16];
  projection(0.9f, float(W) / float(H), proj);
  const cpu::Frame frame = render(defaultScene(), W, H, proj);
  cpu::Settings s = defaultSettings(proj);
  s.mode = c.mode;
  s.searchSteps = c.steps;
  s.specular = c.specular;
  s.supersample = c.supersample;
  s.stereo.interaxial = 0.3f;  // large, so that disocclusions and depth ranges are non-trivial at this size
  s.constraints = {{30.0f, 20.0f, 1.0f, 0.01f}, {70.0f, 40.0f, -1.5f, 0.005f}};

  cpu::Maps maps;
  cpu::StereoResult ref;
  const char* why = nullptr;
  ASSERT_TRUE(cpu::run(frame, s, maps, ref, &why)) << why;

  engine::GpuFrameResult gpu;
  std::string error;
  ASSERT_EQ(runner().run(frame, s, OutputForm::Layers, OutputEncoding::Linear, 1.0f, true, gpu, error), Result::Success)
      << error;

  const size_t n = size_t(W) * H;
  auto plane = [&](uint32_t p) { return gpu.debug.data() + size_t(p) * n; };
  const std::vector<float>* cpuPlanes[6] = {&maps.wc, &maps.we, &maps.wa, &maps.w, &maps.wbarLeft, &maps.wbarRight};
  const char* names[6] = {"w_c", "w_e", "w_a", "w", "wbar_L", "wbar_R"};
  for (uint32_t p = 0; p < 6; ++p) {
    float worst = 0.0f;
    size_t at = 0;
    for (size_t i = 0; i < n; ++i) {
      const float d = std::fabs(plane(p)[i] - (*cpuPlanes[p])[i]);
      if (!(d <= worst)) {
        worst = d;
        at = i;
      }
    }
    EXPECT_LE(worst, 1e-4f) << names[p] << " differs at x=" << at % W << " y=" << at / W << " gpu=" << plane(p)[at]
                            << " cpu=" << (*cpuPlanes[p])[at];
  }
  for (int e = 0; e < 2; ++e) {
    const float* g = plane(uint32_t(e == 0 ? DebugPlane::SourceLeft : DebugPlane::SourceRight));
    const std::vector<float>& r = e == 0 ? ref.sourceLeft : ref.sourceRight;
    size_t same = 0;
    for (size_t i = 0; i < n; ++i) same += std::fabs(g[i] - r[i]) <= 1e-3f ? 1 : 0;
    EXPECT_GE(double(same) / double(n), 0.999)
        << (e == 0 ? "left" : "right") << " source choice agrees on " << same << " of " << n;
  }
  expectLayersMatchCpu(gpu, ref);
  EXPECT_EQ(gpu.statistics.clampedDisparity, maps.clamped);
  EXPECT_EQ(gpu.statistics.nonFinite, maps.nonFinite);
  EXPECT_NEAR(double(gpu.statistics.holesLeft), double(ref.holesLeft), 1e-3 * double(n) + 1.0);
  EXPECT_NEAR(double(gpu.statistics.holesRight), double(ref.holesRight), 1e-3 * double(n) + 1.0);
}

INSTANTIATE_TEST_SUITE_P(Modes, GpuVsCpu,
                         ::testing::Values(Case{DibrMode::Fast, 1, SpecularMode::OnSurface, 1},
                                           Case{DibrMode::Fast, 1, SpecularMode::Microdisparity, 1},
                                           Case{DibrMode::Search, 8, SpecularMode::Microdisparity, 1},
                                           Case{DibrMode::Search, 16, SpecularMode::OnSurface, 1},
                                           Case{DibrMode::Exact, 1, SpecularMode::OnSurface, 1},
                                           Case{DibrMode::Exact, 1, SpecularMode::Microdisparity, 1},
                                           Case{DibrMode::Exact, 1, SpecularMode::Microdisparity, 2},
                                           Case{DibrMode::Search, 8, SpecularMode::Microdisparity, 2},
                                           // 4x4: the box filter of the anti-aliased bench references
                                           Case{DibrMode::Exact, 1, SpecularMode::Microdisparity, 4}),
                         [](const ::testing::TestParamInfo<Case>& i) {
                           std::string s = name(i.param);
                           for (char& ch : s) ch = ch == '-' ? '_' : ch;
                           return s;
                         });

}  // namespace
}  // namespace luster::test
