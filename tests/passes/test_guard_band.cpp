// The guard band (DispatchDesc::guardBand): the centre view is G output px wider on each side than
// the eyes, and output pixel o reads input columns s * (o.x + G) + i.
//   * GPU = CPU with G > 0, with the GpuVsCpu tolerances (test_gpu_vs_cpu.cpp says why they hold),
//     the eye-sample planes compared where the library writes them (the eyes' columns).
//   * The G > 0 run is exactly the middle of the G = 0 run on the same wide input (the offset is a
//     pure crop: nothing else may change), so G = 0 and G > 0 cannot drift apart.
//   * The screen edge: a foreground object touching the output's left edge; the left eye's border
//     disocclusion shows the guard band's background with the band, the repeated foreground without.
#include "gpu_fixture.h"
#include "synthetic.h"

#include <cmath>

namespace luster::test {
namespace {

constexpr uint32_t kEyeW = 96, kEyeH = 64, kGuard = 12;

struct Case {
  DibrMode mode;
  SpecularMode specular;
  uint32_t supersample;
};

class GuardBandGpuVsCpu : public GpuTest, public ::testing::WithParamInterface<Case> {};

// The default scene at s * (W + 2G) x s * H, its projection covering the band (same vertical FOV).
cpu::Settings wideSettings(const Case& c, uint32_t guard, cpu::Frame& frame) {
  const uint32_t wi = c.supersample * (kEyeW + 2 * kGuard), hi = c.supersample * kEyeH;
  float proj[16];
  projection(0.9f, float(wi) / float(hi), proj);
  frame = render(defaultScene(), wi, hi, proj);
  cpu::Settings s = defaultSettings(proj);
  s.mode = c.mode;
  s.specular = c.specular;
  s.supersample = c.supersample;
  s.guardBand = guard;
  s.stereo.interaxial = 0.3f;  // large, so that disocclusions reach well into the band at this size
  // Eye-image output px: one constraint inside the band (x < 0), one across the right edge.
  const float shift = float(kGuard - guard);  // the same scene points whatever G is
  s.constraints = {{-5.0f + shift, 20.0f, 1.0f, 0.01f}, {90.0f + shift, 40.0f, -1.5f, 0.005f}};
  return s;
}

TEST_P(GuardBandGpuVsCpu, MapsSourcesAndImagesMatch) {
  const Case c = GetParam();
  cpu::Frame frame;
  const cpu::Settings s = wideSettings(c, kGuard, frame);
  const uint32_t wi = frame.width, hi = frame.height;

  cpu::Maps maps;
  cpu::StereoResult ref;
  const char* why = nullptr;
  ASSERT_TRUE(cpu::run(frame, s, maps, ref, &why)) << why;
  ASSERT_EQ(ref.width, kEyeW);
  engine::GpuFrameResult gpu;
  std::string error;
  ASSERT_EQ(runner().run(frame, s, OutputForm::Layers, OutputEncoding::Linear, 1.0f, true, gpu, error), Result::Success)
      << error;
  ASSERT_EQ(gpu.width, kEyeW);

  const size_t n = size_t(wi) * hi;
  auto plane = [&](DebugPlane p) { return gpu.debug.data() + debugPlaneOffset(p, wi, hi); };
  // Centre-view maps: the whole input, band included (1e-4: same fp32 formulas).
  const std::vector<float>* cpuPlanes[6] = {&maps.wc, &maps.we, &maps.wa, &maps.w, &maps.wbarLeft, &maps.wbarRight};
  const DebugPlane planes[6] = {DebugPlane::Wc, DebugPlane::We,       DebugPlane::Wa,
                                DebugPlane::W,  DebugPlane::WbarLeft, DebugPlane::WbarRight};
  for (int p = 0; p < 6; ++p) {
    float worst = 0.0f;
    for (size_t i = 0; i < n; ++i) worst = std::fmax(worst, std::fabs(plane(planes[p])[i] - (*cpuPlanes[p])[i]));
    EXPECT_LE(worst, 1e-4f) << "plane " << p;
  }
  // Eye samples: only the eyes' input columns [s G, s (G + W)) are written.
  const uint32_t x0 = c.supersample * kGuard, x1 = c.supersample * (kGuard + kEyeW);
  for (int e = 0; e < 2; ++e) {
    const float* g = plane(e == 0 ? DebugPlane::SourceLeft : DebugPlane::SourceRight);
    const std::vector<float>& r = e == 0 ? ref.sourceLeft : ref.sourceRight;
    size_t same = 0, total = 0;
    for (uint32_t y = 0; y < hi; ++y) {
      for (uint32_t x = x0; x < x1; ++x, ++total) same += std::fabs(g[y * wi + x] - r[y * wi + x]) <= 1e-3f ? 1 : 0;
    }
    EXPECT_GE(double(same) / double(total), 0.999) << "eye " << e << ": " << same << " of " << total;
  }
  expectLayersMatchCpu(gpu, ref);
  EXPECT_EQ(gpu.statistics.clampedDisparity, maps.clamped);
  EXPECT_EQ(gpu.statistics.nonFinite, maps.nonFinite);
  const double eyeSamples = double(x1 - x0) * hi;
  EXPECT_NEAR(double(gpu.statistics.holesLeft), double(ref.holesLeft), 1e-3 * eyeSamples + 1.0);
  EXPECT_NEAR(double(gpu.statistics.holesRight), double(ref.holesRight), 1e-3 * eyeSamples + 1.0);
  if (c.mode == DibrMode::Exact) {
    EXPECT_GT(ref.holesLeft, 0u);  // disocclusions to compare (only Exact counts them)
  }
}

// With G > 0 the eyes are exactly columns [G, G + W) of the G = 0 run on the same input: the offset
// is a crop and nothing else (the constraints are given in each run's own eye-image pixels).
TEST_P(GuardBandGpuVsCpu, IsTheMiddleOfTheRunWithoutABand) {
  const Case c = GetParam();
  cpu::Frame frame;
  const cpu::Settings banded = wideSettings(c, kGuard, frame);
  const cpu::Settings whole = wideSettings(c, 0, frame);
  engine::GpuFrameResult a, b;
  std::string error;
  ASSERT_EQ(runner().run(frame, banded, OutputForm::Layers, OutputEncoding::Linear, 1.0f, false, a, error),
            Result::Success)
      << error;
  ASSERT_EQ(runner().run(frame, whole, OutputForm::Layers, OutputEncoding::Linear, 1.0f, false, b, error),
            Result::Success)
      << error;
  ASSERT_EQ(a.width + 2 * kGuard, b.width);
  for (size_t i = 0; i < 4; ++i) {
    size_t differ = 0;
    for (uint32_t y = 0; y < a.height; ++y) {
      for (uint32_t x = 0; x < a.width; ++x) {
        const cpu::Vec4& p = a.outputs[i][y * a.width + x];
        const cpu::Vec4& q = b.outputs[i][y * b.width + x + kGuard];
        differ += (p[0] == q[0] && p[1] == q[1] && p[2] == q[2] && p[3] == q[3]) ? 0 : 1;
      }
    }
    EXPECT_EQ(differ, 0u) << "output " << i;  // same work on the same samples: bit-identical
  }
}

INSTANTIATE_TEST_SUITE_P(Modes, GuardBandGpuVsCpu,
                         ::testing::Values(Case{DibrMode::Exact, SpecularMode::Microdisparity, 1},
                                           Case{DibrMode::Exact, SpecularMode::Microdisparity, 2},
                                           Case{DibrMode::Fast, SpecularMode::OnSurface, 1},
                                           Case{DibrMode::Search, SpecularMode::Microdisparity, 1}),
                         [](const ::testing::TestParamInfo<Case>& i) {
                           const DibrMode m = i.param.mode;
                           return std::string(m == DibrMode::Fast     ? "fast"
                                              : m == DibrMode::Search ? "search"
                                                                      : "exact") +
                                  (i.param.specular == SpecularMode::Microdisparity ? "_micro" : "_onsurface") + "_ss" +
                                  std::to_string(i.param.supersample);
                         });

// ---- The screen edge -------------------------------------------------------------------------

constexpr float kFgZ = 0.8f, kBgZ = 9.0f;            // view distances of the object and the wall
constexpr uint32_t kEdgeW = 96, kEdgeH = 16;         // the eyes
constexpr uint32_t kEdgeGuard = 24, kObjectW = 20;   // the band; the object covers output x in [0, 20)
constexpr cpu::Vec4 kRed{0.9f, 0.1f, 0.1f, 1.0f};    // the object
constexpr cpu::Vec4 kGreen{0.1f, 0.8f, 0.1f, 1.0f};  // the wall in the guard band
constexpr cpu::Vec4 kBlue{0.1f, 0.1f, 0.8f, 1.0f};   // the wall in the eyes' part

// The wide frame: input column x is output x - G. Without a band the same frame cropped to the eyes.
cpu::Frame edgeFrame(uint32_t guard) {
  cpu::Frame f;
  f.width = kEdgeW + 2 * guard;
  f.height = kEdgeH;
  const size_t n = size_t(f.width) * f.height;
  f.depth.resize(n);
  f.normal.assign(n, {0.0f, 0.0f, 1.0f});
  f.diffuse.resize(n);
  f.specular.assign(n, {0.0f, 0.0f, 0.0f, 1.0f});
  for (uint32_t y = 0; y < f.height; ++y) {
    for (uint32_t x = 0; x < f.width; ++x) {
      const int ox = int(x) - int(guard);  // output px of the eye image
      const bool object = ox >= 0 && ox < int(kObjectW);
      const size_t i = size_t(y) * f.width + x;
      f.depth[i] = 0.1f / (object ? kFgZ : kBgZ);  // projection(): reversed-Z infinite, near 0.1
      f.diffuse[i] = object ? kRed : ox < 0 ? kGreen : kBlue;
    }
  }
  return f;
}

cpu::Settings edgeSettings(uint32_t guard) {
  float proj[16];
  // The same vertical FOV whatever G is (narrow: f_px ~ 64 px on these 16 rows); the horizontal one
  // covers the input's width, the band's included.
  projection(0.25f, float(kEdgeW + 2 * guard) / float(kEdgeH), proj);
  cpu::Settings s = defaultSettings(proj);
  s.guardBand = guard;
  s.stereo.interaxial = 0.3f;
  s.specular = SpecularMode::OnSurface;
  return s;
}

bool near(const cpu::Vec4& a, const cpu::Vec4& b) {
  return std::fabs(a[0] - b[0]) < 0.05f && std::fabs(a[1] - b[1]) < 0.05f && std::fabs(a[2] - b[2]) < 0.05f;
}

class GuardBandScreenEdge : public GpuTest {};

TEST_F(GuardBandScreenEdge, LeftEyeBorderShowsTheBandsBackground) {
  const cpu::Settings s = edgeSettings(kEdgeGuard);
  const cpu::Frame frame = edgeFrame(kEdgeGuard);
  // The object's left-eye disparity, output px: f_px * b / 2 * (1/z - 1/z_c), f_px = m[0][0] (W + 2G) / 2.
  const float fpx = s.projection[0] * float(kEdgeW + 2 * kEdgeGuard) * 0.5f;
  const float d = fpx * s.stereo.interaxial * 0.5f * (1.0f / kFgZ - 1.0f / s.stereo.zeroParallaxDistance);
  ASSERT_GT(d, 6.0f);               // a disocclusion several pixels wide at the border
  ASSERT_LT(d + 4.0f, kEdgeGuard);  // which the band covers
  engine::GpuFrameResult gpu;
  std::string error;
  ASSERT_EQ(runner().run(frame, s, OutputForm::Layers, OutputEncoding::Linear, 1.0f, false, gpu, error),
            Result::Success)
      << error;
  cpu::Maps maps;
  cpu::StereoResult ref;
  const char* why = nullptr;
  ASSERT_TRUE(cpu::run(frame, s, maps, ref, &why)) << why;
  const std::vector<cpu::Vec4>& gpuLeft = gpu.outputs.front();  // Layers: diffuse L first
  const std::vector<cpu::Vec4>* lefts[2] = {&gpuLeft, &ref.diffuseLeft};
  for (int k = 0; k < 2; ++k) {
    const std::vector<cpu::Vec4>& left = *lefts[k];
    const char* who = k == 0 ? "GPU" : "CPU";
    for (uint32_t y = 0; y < kEdgeH; ++y) {
      // Beyond 1 px of the silhouette (at x = d): the band's wall, never the object.
      for (uint32_t x = 0; float(x) + 1.0f < d - 1.0f; ++x) {
        EXPECT_TRUE(near(left[y * kEdgeW + x], kGreen))
            << who << " x=" << x << " y=" << y << " r=" << left[y * kEdgeW + x][0];
      }
      // The object where the rig puts it: [d, d + 20) (it would sit G px further right without the offset).
      for (uint32_t x = uint32_t(std::ceil(d)) + 1; float(x) + 1.0f < d + float(kObjectW) - 1.0f; ++x) {
        EXPECT_TRUE(near(left[y * kEdgeW + x], kRed)) << who << " x=" << x << " y=" << y;
      }
    }
  }
}

// The control: without a band (the same frame cropped to the eyes, G = 0) the border disocclusion
// has no background beside it, and the fill repeats the border texel: the object.
TEST_F(GuardBandScreenEdge, WithoutABandTheBorderRepeatsTheObject) {
  const cpu::Settings s = edgeSettings(0);
  const cpu::Frame frame = edgeFrame(0);
  const float fpx = s.projection[0] * float(kEdgeW) * 0.5f;
  const float d = fpx * s.stereo.interaxial * 0.5f * (1.0f / kFgZ - 1.0f / s.stereo.zeroParallaxDistance);
  engine::GpuFrameResult gpu;
  std::string error;
  ASSERT_EQ(runner().run(frame, s, OutputForm::Layers, OutputEncoding::Linear, 1.0f, false, gpu, error),
            Result::Success)
      << error;
  size_t object = 0, total = 0;
  for (uint32_t y = 0; y < kEdgeH; ++y) {
    for (uint32_t x = 0; float(x) + 1.0f < d - 1.0f; ++x, ++total) object += near(gpu.outputs[0][y * kEdgeW + x], kRed);
  }
  EXPECT_GT(total, 0u);
  EXPECT_GT(object, total / 2) << object << " of " << total << " border pixels show the object";
}

}  // namespace
}  // namespace luster::test
