// Hard inputs: sky, near geometry, image borders, sizes, zero w_b, many constraints (the fixture, its tolerances and
// their reasons: hard_cases_fixture.h).
#include "hard_cases_fixture.h"

#include <cmath>

namespace luster::test {
namespace {

using namespace hard_cases;

TEST_F(HardCases, SkyAtTheFarPlane) {
  const uint32_t W = 96, H = 64;
  float proj[16];
  cpu::Settings s = settingsFor(W, H, proj);
  SyntheticScene sc = defaultScene();
  sc.backWall = false;  // the upper part of the image is sky: depth 0 (reversed-Z far), normal 0
  const cpu::Frame f = render(sc, W, H, proj);
  const std::vector<int> ids = objectIds(sc, W, H, proj);
  ASSERT_GT(std::count(ids.begin(), ids.end(), kSkyId), 500);
  for (DibrMode m : kModes) {
    s.mode = m;
    const Both b = runBoth(f, s);
    const float farD = -float(double(proj[0]) * W / 2.0 * s.stereo.interaxial / 2.0 / s.stereo.zeroParallaxDistance);
    for (size_t i = 0; i < ids.size(); ++i) {
      if (ids[i] != kSkyId) continue;
      ASSERT_NEAR(b.maps.disparity[i], farD, 1e-4f) << i;
      ASSERT_EQ(b.plane(kW)[i], 0.0f) << "sky (normal 0) gets no microdisparity";
    }
    EXPECT_EQ(b.maps.clamped, 0u);
  }
}

TEST_F(HardCases, NearGeometryBeyondSearchRangeIsClampedAndCounted) {
  for (uint32_t ss : {1u, 2u}) {
    const uint32_t W = 96 * ss, H = 64 * ss;
    float proj[16];
    cpu::Settings s = settingsFor(W, H, proj);
    s.supersample = ss;
    s.stereo.interaxial = 1.0f;
    cpu::Frame f = render(defaultScene(), W, H, proj);
    // A block at the near plane (z = 0.1): d = f_px * b / 2 * (10 - 1/3) ~ 230 * ss px > 128 * ss.
    uint32_t count = 0;
    for (uint32_t y = 10 * ss; y < 30 * ss; ++y) {
      for (uint32_t x = 30 * ss; x < 60 * ss; ++x) {
        f.depth[size_t(y) * W + x] = 1.0f;
        f.normal[size_t(y) * W + x] = {0.0f, 0.0f, 1.0f};
        ++count;
      }
    }
    cpu::FrameConstants k;
    const char* why = nullptr;
    ASSERT_TRUE(cpu::deriveConstants(s, W, k, &why));
    ASSERT_GT(k.dispScale * (10.0f - k.qZeroParallax), 128.0f * float(ss)) << "the block must exceed the range";
    for (DibrMode m : kModes) {
      s.mode = m;
      const Both b = runBoth(f, s);
      EXPECT_EQ(b.maps.clamped, count) << "ss " << ss;
      EXPECT_EQ(b.gpu.statistics.clampedDisparity, count) << "ss " << ss;
      EXPECT_FLOAT_EQ(*std::max_element(b.maps.disparity.begin(), b.maps.disparity.end()), 128.0f * float(ss));
    }
  }
}

TEST_F(HardCases, DepthStepAtTheImageBorder) {
  cpu::Frame f;
  cpu::Settings s;
  sceneFrame(96, 64, f, s);
  const uint32_t W = f.width, H = f.height;
  for (uint32_t y = 0; y < H; ++y) {
    for (uint32_t x : {0u, 1u, W - 2, W - 1}) f.depth[size_t(y) * W + x] = 0.1f / 0.8f;  // near columns
  }
  for (uint32_t x = 0; x < W; ++x) f.depth[size_t(H - 1) * W + x] = 0.1f / 0.8f;  // near bottom row
  for (DibrMode m : kModes) {
    s.mode = m;
    const Both b = runBoth(f, s);
    EXPECT_EQ(b.maps.we[size_t(10) * W + 1], 0.0f) << "the step next to the border is an edge";
  }
}

TEST_F(HardCases, TinyAndOddSizes) {
  struct Size {
    uint32_t w, h, ss;
  };
  for (const Size sz : {Size{1, 1, 1}, Size{3, 5, 1}, Size{17, 9, 1}, Size{2, 2, 2}, Size{6, 10, 2}, Size{34, 18, 2}}) {
    float proj[16];
    cpu::Settings s = settingsFor(sz.w, sz.h, proj);
    s.supersample = sz.ss;
    const cpu::Frame f = render(defaultScene(), sz.w, sz.h, proj);
    for (DibrMode m : kModes) {
      s.mode = m;
      SCOPED_TRACE(std::to_string(sz.w) + "x" + std::to_string(sz.h) + " ss" + std::to_string(sz.ss) + " mode " +
                   std::to_string(int(m)));
      const Both b = runBoth(f, s);
      EXPECT_EQ(b.gpu.width, sz.w / sz.ss);
      EXPECT_EQ(b.gpu.height, sz.h / sz.ss);
    }
  }
}

TEST_F(HardCases, Width8192) {
  std::string error;
  auto wide = engine::FrameRunner::create(*device_, 8192, 16, 128.0f, error);
  ASSERT_TRUE(wide) << error;
  const uint32_t W = 8192, H = 8;
  float proj[16];
  cpu::Settings s = settingsFor(W, H, proj);
  const cpu::Frame f = render(defaultScene(), W, H, proj);
  const Both b = runBoth(f, s, wide.get());
  EXPECT_EQ(b.gpu.width, W);
}

TEST_F(HardCases, ZeroWbShiftsNothing) {
  cpu::Frame f;
  cpu::Settings s;
  sceneFrame(96, 64, f, s);
  s.stereo.microdisparity.wb = 0.0f;
  s.constraints = {{30.0f, 20.0f, 16.0f, 1e-3f}};  // 0 * 2^16 is still 0
  cpu::Settings onSurface = s;
  onSurface.specular = SpecularMode::OnSurface;
  for (DibrMode m : kModes) {
    s.mode = onSurface.mode = m;
    const Both b = runBoth(f, s);
    engine::GpuFrameResult flat;
    std::string error;
    ASSERT_EQ(runner().run(f, onSurface, OutputForm::Layers, OutputEncoding::Linear, 1.0f, false, flat, error),
              Result::Success);
    cpu::Maps maps;
    cpu::StereoResult refFlat;
    const char* why = nullptr;
    ASSERT_TRUE(cpu::run(f, onSurface, maps, refFlat, &why));
    for (size_t i = 0; i < b.maps.w.size(); ++i) {
      ASSERT_EQ(b.plane(kWbarL)[i], 0.0f);
      ASSERT_EQ(b.plane(kWbarR)[i], 0.0f);
      ASSERT_EQ(b.maps.wbarLeft[i], 0.0f);
    }
    for (size_t i = 0; i < flat.outputs[2].size(); ++i) {
      ASSERT_EQ(b.gpu.outputs[2][i], flat.outputs[2][i]) << i;
      ASSERT_EQ(b.gpu.outputs[3][i], flat.outputs[3][i]) << i;
      ASSERT_EQ(b.ref.specularLeft[i], refFlat.specularLeft[i]) << i;
      ASSERT_EQ(b.ref.specularRight[i], refFlat.specularRight[i]) << i;
    }
  }
}

TEST_F(HardCases, ManyConstraints) {
  cpu::Frame f;
  cpu::Settings s;
  sceneFrame(96, 64, f, s);
  for (uint32_t count : {64u, 200u, kMaxConstraints}) {
    s.constraints.clear();
    for (uint32_t i = 0; i < count; ++i) {
      s.constraints.push_back({float(i * 37 % 96) + 0.5f, float(i * 53 % 64) + 0.5f,
                               (i % 2 ? 1.0f : -1.0f) * (0.1f + 0.02f * float(i % 7)), 0.002f + 0.001f * float(i % 5)});
    }
    SCOPED_TRACE(count);
    const Both b = runBoth(f, s);
    // The last constraint really is used (not truncated at 64 or any block size).
    cpu::Settings less = s;
    less.constraints.pop_back();
    cpu::Maps m2;
    cpu::StereoResult r2;
    const char* why = nullptr;
    ASSERT_TRUE(cpu::run(f, less, m2, r2, &why));
    const Constraint& last = s.constraints.back();
    const size_t at = size_t(last.y) * 96 + size_t(last.x);
    EXPECT_NE(b.plane(kWa)[at], m2.wa[at]) << "the GPU ignores constraint " << count - 1;
  }
}

}  // namespace
}  // namespace luster::test
