// The hard-case fixture shared by test_hard_cases_inputs.cpp (degenerate normals, depth and
// colour) and test_hard_cases_geometry.cpp (sky, near geometry, borders, sizes, constraints).
// Hard inputs, on the GPU and the CPU reference: each asserts finite, bounded output (every output
// value finite and within [0, max input radiance of its layer]; alpha in [0, 1]), the documented
// handling, and GPU ~= CPU.
//
// Tolerances:
//   * bounds: + 1e-5 relative slack (a linear filter's weights sum to 1 only to within rounding).
//   * GPU vs CPU: weight and warp planes within 1e-4 (as test_gpu_vs_cpu), images >= 50 dB PSNR
//     on tonemapped sRGB (as test_gpu_vs_cpu), statistics exactly (integer counters of the same
//     per-pixel decisions).
//   * exact equality where the arithmetic is exact: sign flips (IEEE negation is exact and
//     (-a)/(-b) == a/b), power-of-two scalings of normals, w = 0 -> u = source.
#pragma once

#include "gpu_fixture.h"
#include "synthetic.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

namespace luster::test::hard_cases {

inline constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
inline constexpr float kInf = std::numeric_limits<float>::infinity();
inline constexpr uint32_t kWc = 0, kWa = 2, kW = 3, kWbarL = 4, kWbarR = 5;  // debug planes

struct Both {
  cpu::Maps maps;
  cpu::StereoResult ref;
  engine::GpuFrameResult gpu;
  Result result = Result::Success;
  std::string error;
  const float* plane(uint32_t p) const { return gpu.debug.data() + size_t(p) * maps.w.size(); }
};

inline const std::vector<float>& cpuPlane(const cpu::Maps& m, uint32_t p) {
  const std::vector<float>* planes[6] = {&m.wc, &m.we, &m.wa, &m.w, &m.wbarLeft, &m.wbarRight};
  return *planes[p];
}

inline const char* const kPlaneNames[6] = {"w_c", "w_e", "w_a", "w", "wbar_L", "wbar_R"};

inline void expectBounded(const std::vector<cpu::Vec4>& img, float maxValue, const std::string& what) {
  const float hi = maxValue * (1.0f + 1e-5f) + 1e-6f;
  for (size_t i = 0; i < img.size(); ++i) {
    for (int c = 0; c < 3; ++c) {
      const float v = img[i][size_t(c)];
      ASSERT_TRUE(std::isfinite(v)) << what << ": non-finite at " << i << " channel " << c;
      ASSERT_GE(v, 0.0f) << what << " at " << i;
      ASSERT_LE(v, hi) << what << " at " << i;
    }
    ASSERT_TRUE(img[i][3] >= 0.0f && img[i][3] <= 1.0f) << what << ": alpha " << img[i][3] << " at " << i;
  }
}

class HardCases : public GpuTest {
 protected:
  // Runs both implementations (Layers form, debug maps) and checks boundedness and agreement.
  // compareImages / compareMaps: GPU ~= CPU on the images / on the weight planes and statistics
  // (CopyFloor computes no maps on the GPU, so its debug planes are not written).
  Both runBoth(const cpu::Frame& f, const cpu::Settings& s, engine::FrameRunner* r = nullptr,
               bool compareImages = true) {
    const bool compareMaps = s.mode != DibrMode::CopyFloor;
    Both b;
    const char* why = nullptr;
    EXPECT_TRUE(cpu::run(f, s, b.maps, b.ref, &why)) << (why ? why : "");
    b.result = (r ? *r : runner()).run(f, s, OutputForm::Layers, OutputEncoding::Linear, 1.0f, true, b.gpu, b.error);
    EXPECT_EQ(b.result, Result::Success) << b.error;
    if (b.result != Result::Success) return b;
    const float maxD = maxRadiance(f.diffuse), maxS = maxRadiance(f.specular);
    const std::vector<cpu::Vec4>* cpuImg[4] = {&b.ref.diffuseLeft, &b.ref.diffuseRight, &b.ref.specularLeft,
                                               &b.ref.specularRight};
    for (int i = 0; i < 4; ++i) {
      const float m = i < 2 ? maxD : maxS;
      expectBounded(*cpuImg[i], m, "cpu output " + std::to_string(i));
      expectBounded(b.gpu.outputs[size_t(i)], m, "gpu output " + std::to_string(i));
      if (!compareImages) continue;
      const double db = psnrSrgb(b.gpu.outputs[size_t(i)], *cpuImg[i]);
      EXPECT_GE(db, 50.0) << "output " << i << " GPU vs CPU PSNR " << db << " dB";
      if (db < 50.0 && std::getenv("LUSTER_TEST_VERBOSE")) {
        int shown = 0;
        for (size_t j = 0; j < cpuImg[i]->size() && shown < 8; ++j) {
          const cpu::Vec4 &x = (*cpuImg[i])[j], &y = b.gpu.outputs[size_t(i)][j];
          if (std::fabs(x[0] - y[0]) + std::fabs(x[1] - y[1]) + std::fabs(x[2] - y[2]) > 1e-3f) {
            ++shown;
            ADD_FAILURE() << "output " << i << " at " << j << " (x " << j % b.ref.width << " y " << j / b.ref.width
                          << "): cpu " << x[0] << "," << x[1] << "," << x[2] << " gpu " << y[0] << "," << y[1] << ","
                          << y[2];
          }
        }
      }
    }
    if (!compareMaps) return b;
    const size_t n = b.maps.w.size();
    for (uint32_t p = 0; p < 6; ++p) {
      const std::vector<float>& c = cpuPlane(b.maps, p);
      float worst = 0.0f;
      size_t at = 0;
      for (size_t i = 0; i < n; ++i) {
        // w_a is 2^s, up to 65536: compare it relatively.
        const float scale = p == kWa ? std::max(1.0f, std::fabs(c[i])) : 1.0f;
        const float d = std::fabs(b.plane(p)[i] - c[i]) / scale;
        if (!(d <= worst)) worst = d, at = i;
      }
      EXPECT_LE(worst, 1e-4f) << kPlaneNames[p] << " GPU vs CPU at " << at << ": gpu " << b.plane(p)[at] << " cpu "
                              << c[at];
    }
    EXPECT_EQ(b.gpu.statistics.nonFinite, b.maps.nonFinite);
    EXPECT_EQ(b.gpu.statistics.clampedDisparity, b.maps.clamped);
    return b;
  }

  static cpu::Settings settingsFor(uint32_t W, uint32_t H, float proj[16]) {
    projection(0.9f, float(W) / float(H), proj);
    cpu::Settings s = defaultSettings(proj);
    s.stereo.interaxial = 0.3f;
    return s;
  }

  void sceneFrame(uint32_t W, uint32_t H, cpu::Frame& f, cpu::Settings& s) {
    s = settingsFor(W, H, proj_);
    f = render(defaultScene(), W, H, proj_);
  }
  float proj_[16];
};

inline constexpr DibrMode kModes[] = {DibrMode::Fast, DibrMode::Search, DibrMode::Exact};

}  // namespace luster::test::hard_cases
