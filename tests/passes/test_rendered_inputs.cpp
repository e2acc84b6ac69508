// GPU against the CPU reference on RENDERED inputs: the cyclopean G-buffer of the default scene
// (and of engine/scene/descriptions/garage-and-spheres.json, webxr-garage + SpecularTest from
// LUSTER_ASSETS_DIR, when present) as the engine renders it, in the
// engine's own formats (D32 reversed-Z depth, R16G16_SNORM octahedral normals, B10G11R11 colour),
// dispatched directly on the G-buffer images. test_gpu_vs_cpu.cpp covers synthetic float inputs;
// this one covers what a real embedding feeds the library: triangle silhouettes, mesh-faceted
// normals, quantised normals and packed-float radiance.
//
// The fixture (scenes, G-buffer, dispatch, the CPU side's decode) is in rendered_inputs.{h,cpp}.
//
// Tolerances (the same as test_gpu_vs_cpu.cpp, and why they hold here):
//   * weights and warp maps: max |diff| <= 1e-4 — same fp32 formulas on the same decoded inputs;
//     the GPU's SNORM conversion and exp/exp2 may differ by an ulp, which moves w_c by
//     ~ ulp(g) / c_max, far below 1e-4 for the slopes where w_c is not clamped to 0 or 1.
//   * source choice identical (|diff| <= 1e-3 px) on >= 99.9 % of eye samples.
//   * images >= 50 dB PSNR on tonemapped sRGB (exposure 1).
//   * zero validation errors (GpuTest fixture).
#include "rendered_inputs.h"
#include "synthetic.h"

#include "io/image_io.h"
#include "stereo.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace luster::test {
namespace {

using namespace rendered;

class RenderedVsCpu : public RenderedInputs, public ::testing::WithParamInterface<Case> {};

TEST_P(RenderedVsCpu, MapsSourcesAndImagesMatch) {
  const Case c = GetParam();
  const LoadedScene& scene = loadScene(c.scene);
  if (scene.missingAssets) GTEST_SKIP() << scene.why;
  ASSERT_TRUE(scene.ok) << scene.why;
  ASSERT_TRUE(context_ != nullptr) << contextError_ << passError_;
  engine::GBufferPass* gp = pass(c.scene);
  ASSERT_TRUE(gp != nullptr) << passError_;

  // The projection depends only on the size's aspect (identical for ss 1 and 2).
  const glm::mat4 p = engine::perspectiveReversedZ(scene.walk.yfov, float(kW) / float(kH), kZNear);
  const cpu::Settings s = settingsFor(c, &p[0][0]);
  Rendered in;
  engine::GpuFrameResult gpu;
  ASSERT_NO_FATAL_FAILURE(renderAndDispatch(c, s, scene, *gp, in, gpu));
  ASSERT_EQ(0, std::memcmp(in.projection, s.projection, sizeof(in.projection)))
      << "cyclopeanView's projection is not perspectiveReversedZ(yfov, aspect, znear)";
  const uint32_t W = in.frame.width, H = in.frame.height;
  const size_t n = size_t(W) * H;
  ASSERT_LT(in.sky, n / 2) << "the camera at t=" << c.t << " sees mostly sky";

  cpu::Maps maps;
  cpu::StereoResult ref;
  const char* why = nullptr;
  ASSERT_TRUE(cpu::run(in.frame, s, maps, ref, &why)) << why;

  // The frame must exercise the weights: some curved pixels get 0 < w_c < 1 and some edges w_e = 0.
  size_t partialWc = 0, edges = 0;
  for (size_t i = 0; i < n; ++i) {
    partialWc += maps.wc[i] > 0.0f && maps.wc[i] < 1.0f ? 1 : 0;
    edges += maps.we[i] == 0.0f ? 1 : 0;
  }
  const size_t outputPixels = size_t(kW) * kH;
  EXPECT_GT(partialWc, outputPixels / 1000) << "no curved surfaces in view";
  EXPECT_GT(edges, outputPixels / 1000) << "no depth edges in view";

  auto plane = [&](uint32_t k) { return gpu.debug.data() + size_t(k) * n; };
  const std::vector<float>* cpuPlanes[6] = {&maps.wc, &maps.we, &maps.wa, &maps.w, &maps.wbarLeft, &maps.wbarRight};
  const char* names[6] = {"w_c", "w_e", "w_a", "w", "wbar_L", "wbar_R"};
  for (uint32_t k = 0; k < 6; ++k) {
    float worst = 0.0f;
    size_t at = 0, over = 0;
    for (size_t i = 0; i < n; ++i) {
      const float dlt = std::fabs(plane(k)[i] - (*cpuPlanes[k])[i]);
      over += dlt <= 1e-4f ? 0 : 1;
      if (!(dlt <= worst)) {
        worst = dlt;
        at = i;
      }
    }
    const cpu::Vec3& nv = in.frame.normal[at];
    RecordProperty(std::string(names[k]) + "_max_abs_diff", std::to_string(worst));
    EXPECT_LE(worst, 1e-4f) << names[k] << " differs on " << over << " of " << n << " pixels; worst at x=" << at % W
                            << " y=" << at / W << " gpu=" << plane(k)[at] << " cpu=" << (*cpuPlanes[k])[at]
                            << " (depth " << in.frame.depth[at] << ", decoded normal " << nv[0] << "," << nv[1] << ","
                            << nv[2] << ")";
  }
  for (int e = 0; e < 2; ++e) {
    const float* g = plane(uint32_t(e == 0 ? DebugPlane::SourceLeft : DebugPlane::SourceRight));
    const std::vector<float>& r = e == 0 ? ref.sourceLeft : ref.sourceRight;
    size_t same = 0, firstAt = n;
    for (size_t i = 0; i < n; ++i) {
      const bool ok = std::fabs(g[i] - r[i]) <= 1e-3f;
      same += ok ? 1 : 0;
      if (!ok && firstAt == n) firstAt = i;
    }
    RecordProperty(std::string(e == 0 ? "left" : "right") + "_source_agree", std::to_string(double(same) / double(n)));
    EXPECT_GE(double(same) / double(n), 0.999)
        << (e == 0 ? "left" : "right") << " source choice agrees on " << same << " of " << n
        << "; first difference at x=" << firstAt % W << " y=" << firstAt / W
        << " gpu=" << (firstAt < n ? g[firstAt] : 0.0f) << " cpu=" << (firstAt < n ? r[firstAt] : 0.0f);
  }
  const std::vector<cpu::Vec4>* cpuImages[4] = {&ref.diffuseLeft, &ref.diffuseRight, &ref.specularLeft,
                                                &ref.specularRight};
  const char* outNames[4] = {"diffuse L", "diffuse R", "specular L", "specular R"};
  for (int i = 0; i < 4; ++i) {
    const double db = psnrSrgb(gpu.outputs[size_t(i)], *cpuImages[i]);
    EXPECT_GE(db, 50.0) << outNames[i] << " PSNR " << db << " dB";
    RecordProperty("psnr_output" + std::to_string(i), std::to_string(db));
  }
  EXPECT_EQ(gpu.statistics.clampedDisparity, maps.clamped);
  EXPECT_EQ(gpu.statistics.nonFinite, maps.nonFinite);
  EXPECT_NEAR(double(gpu.statistics.holesLeft), double(ref.holesLeft), 1e-3 * double(n) + 1.0);
  EXPECT_NEAR(double(gpu.statistics.holesRight), double(ref.holesRight), 1e-3 * double(n) + 1.0);
}

std::vector<Case> allCases() {
  std::vector<Case> v;
  const struct {
    SceneId id;
    float t;
  } shots[] = {
      {SceneId::Default, 0.30f}, {SceneId::Default, 0.65f}, {SceneId::Garage, 0.10f}, {SceneId::Garage, 0.70f}};
  for (const auto& shot : shots) {
    for (SpecularMode sp : {SpecularMode::OnSurface, SpecularMode::Microdisparity}) {
      v.push_back({shot.id, shot.t, DibrMode::Fast, 1, sp, 1});
      v.push_back({shot.id, shot.t, DibrMode::Search, 8, sp, 1});
      v.push_back({shot.id, shot.t, DibrMode::Exact, 1, sp, 1});
      v.push_back({shot.id, shot.t, DibrMode::Exact, 1, sp, 2});
    }
  }
  return v;
}

INSTANTIATE_TEST_SUITE_P(Scenes, RenderedVsCpu, ::testing::ValuesIn(allCases()),
                         [](const ::testing::TestParamInfo<Case>& i) { return caseName(i.param); });

// engine::decodeToRgba normalises the octahedral normal; the shader does not. Both give the same
// weights: the slope n_x / n_z is scale-invariant, so the two decodes differ only by rounding.
TEST_F(RenderedInputs, RawAndNormalisedDecodeAgree) {
  const LoadedScene& scene = loadScene(SceneId::Default);
  ASSERT_TRUE(scene.ok) << scene.why;
  ASSERT_TRUE(context_ != nullptr) << contextError_ << passError_;
  const Case c{SceneId::Default, 0.30f, DibrMode::Exact, 1, SpecularMode::Microdisparity, 1};
  const glm::mat4 p = engine::perspectiveReversedZ(scene.walk.yfov, float(kW) / float(kH), kZNear);
  const cpu::Settings s = settingsFor(c, &p[0][0]);
  Rendered in;
  engine::GpuFrameResult gpu;
  ASSERT_NO_FATAL_FAILURE(renderAndDispatch(c, s, scene, *pass(SceneId::Default), in, gpu));
  cpu::FrameConstants k;
  const char* why = nullptr;
  ASSERT_TRUE(cpu::deriveConstants(s, in.frame.width, k, &why)) << why;
  cpu::Frame normalised = in.frame;
  normalised.normal = in.normalsNormalised;
  cpu::Maps raw, unit;
  cpu::computeMaps(in.frame, s, k, raw);
  cpu::computeMaps(normalised, s, k, unit);
  // The GPU decodes the raw normals too: its w_c and w must match the normalised decode as well.
  const size_t n = raw.w.size();
  ASSERT_GE(gpu.debug.size(), size_t(DebugPlane::W) * n + n);
  const float* gpuWc = gpu.debug.data() + debugPlaneOffset(DebugPlane::Wc, in.frame.width, in.frame.height);
  const float* gpuW = gpu.debug.data() + debugPlaneOffset(DebugPlane::W, in.frame.width, in.frame.height);
  float worstWc = 0.0f, worstW = 0.0f, worstLen = 0.0f, worstGpuWc = 0.0f, worstGpuW = 0.0f;
  for (size_t i = 0; i < n; ++i) {
    worstWc = std::max(worstWc, std::fabs(raw.wc[i] - unit.wc[i]));
    worstW = std::max(worstW, std::fabs(raw.w[i] - unit.w[i]));
    worstGpuWc = std::max(worstGpuWc, std::fabs(gpuWc[i] - unit.wc[i]));
    worstGpuW = std::max(worstGpuW, std::fabs(gpuW[i] - unit.w[i]));
    const cpu::Vec3& a = in.frame.normal[i];
    const float len = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    worstLen = std::max(worstLen, std::fabs(1.0f - len));
  }
  EXPECT_GT(worstLen, 1e-3f) << "the raw decode should not be unit length (else this test proves nothing)";
  EXPECT_LE(worstWc, 1e-4f) << "w_c from raw vs normalised normals";
  EXPECT_LE(worstW, 1e-4f) << "w from raw vs normalised normals";
  EXPECT_LE(worstGpuWc, 1e-4f) << "GPU w_c vs the CPU's on normalised normals";
  EXPECT_LE(worstGpuW, 1e-4f) << "GPU w vs the CPU's on normalised normals";
  RecordProperty("worst_wc_diff", std::to_string(worstWc));
  RecordProperty("worst_w_diff", std::to_string(worstW));
}

}  // namespace
}  // namespace luster::test
