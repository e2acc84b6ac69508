// The glossiness term w_g (roughness input) and the distance fade w_z (docs/passes.md, "Beyond the
// paper"): their shape on the CPU reference, GPU = CPU, and that frames without them keep exactly
// the maps they had before the terms existed. Also the two rules that keep w_c stable over time:
// planes through the view axis are not edge-on, and the normal format's quantisation is not curvature.
#include "gpu_fixture.h"
#include "synthetic.h"

#include <cmath>
#include <cstring>

namespace luster::test {
namespace {

// w of one centre pixel of a fronto-parallel plane (w_c = w_e = w_a = 1) at distance z.
cpu::Maps planeMaps(float z, const cpu::Settings& s, std::vector<float> roughness = {}) {
  cpu::Frame f = planarFrame(16, 8, z);
  f.roughness = std::move(roughness);
  cpu::FrameConstants k;
  const char* why = nullptr;
  EXPECT_TRUE(cpu::deriveConstants(s, f.width, k, &why)) << why;
  cpu::Maps m;
  cpu::computeMaps(f, s, k, m);
  return m;
}

cpu::Settings planeSettings() {
  float proj[16];
  projection(0.9f, 2.0f, proj);
  return defaultSettings(proj);
}

// Bitwise float equality (EXPECT_EQ on floats would also accept -0 == +0; the maps must be the same bits).
bool sameBits(float a, float b) {
  uint32_t ua = 0, ub = 0;
  std::memcpy(&ua, &a, 4);
  std::memcpy(&ub, &b, 4);
  return ua == ub;
}

TEST(GlossTerm, MonotoneNonIncreasingInRoughnessAndPositiveAtOne) {
  const cpu::Settings s = planeSettings();
  // One roughness per pixel, every R8 step 0..255 once (16 x 16 pixels): what the GPU can be given.
  std::vector<float> rough(16 * 8);
  float prev = 2.0f;
  for (int step = 0; step <= 255; ++step) {
    const float r = float(step) / 255.0f;
    std::fill(rough.begin(), rough.end(), r);
    const cpu::Maps m = planeMaps(3.0f, s, rough);
    const size_t c = 4 * 16 + 8;
    EXPECT_LE(m.wg[c], prev) << "w_g rises at roughness " << r;
    EXPECT_FLOAT_EQ(m.w[c], s.stereo.microdisparity.wb * m.wg[c]) << "w = w_b w_g on a plane";
    prev = m.wg[c];
    if (step == 0) {
      EXPECT_EQ(m.wg[c], 1.0f) << "a mirror keeps the full shift";
    }
  }
  // At roughness 1: at least the floor, never 0 (the paper's "blurry highlights" still get some).
  EXPECT_GE(prev, s.stereo.microdisparity.glossFloor);
  EXPECT_GT(prev, 0.0f);
  // Even with floor 0 the curve stays positive at roughness 1.
  cpu::Settings s0 = s;
  s0.stereo.microdisparity.glossFloor = 0.0f;
  EXPECT_GT(planeMaps(3.0f, s0, std::vector<float>(16 * 8, 1.0f)).wg[0], 0.0f);
  // The knee: at r = glossRoughness the term is halfway between 1 and the floor on a 1/sqrt(2) scale.
  const float knee = s.stereo.microdisparity.glossRoughness, fl = s.stereo.microdisparity.glossFloor;
  EXPECT_NEAR(planeMaps(3.0f, s, std::vector<float>(16 * 8, knee)).wg[0], fl + (1.0f - fl) / std::sqrt(2.0f), 1e-6f);
  // Non-finite roughness reads as 1 (most reduced, not 0).
  const float nan = std::nanf("");
  EXPECT_EQ(planeMaps(3.0f, s, std::vector<float>(16 * 8, nan)).wg[0], prev);
}

TEST(DistanceFade, OneNearZeroFarContinuousAndScaleFree) {
  cpu::Settings s = planeSettings();
  s.stereo.microdisparity.distanceFade = true;  // fadeDistance 0: kFadeZeroParallaxMultiple * z_c
  const float zc = s.stereo.zeroParallaxDistance, zf = kFadeZeroParallaxMultiple * zc;
  EXPECT_EQ(planeMaps(0.5f * zc, s).wz[0], 1.0f);
  EXPECT_EQ(planeMaps(0.99f * zf, s).wz[0], 1.0f);
  EXPECT_EQ(planeMaps(2.01f * zf, s).wz[0], 0.0f);
  EXPECT_EQ(planeMaps(100.0f * zf, s).wz[0], 0.0f);
  // Continuous and monotone: 400 steps over [0.8, 2.2] z_f, no step larger than what a smoothstep
  // of slope <= 1.5 / (1/z_f - 1/(2 z_f)) in q allows for that step in q (plus float slack).
  float prev = 1.0f, worstJump = 0.0f;
  for (int i = 0; i <= 400; ++i) {
    const float z = zf * (0.8f + 1.4f * float(i) / 400.0f);
    const float wz = planeMaps(z, s).wz[0];
    EXPECT_LE(wz, prev + 1e-6f) << "w_z rises at z = " << z;
    worstJump = std::max(worstJump, std::fabs(wz - prev));
    prev = wz;
  }
  EXPECT_LT(worstJump, 0.02f) << "a step of 0.0035 z_f moves w_z by at most ~0.011";
  // Scale-free: the scene and the rig scaled by 100 give the same w_z.
  cpu::Settings big = s;
  big.stereo.zeroParallaxDistance *= 100.0f;
  big.stereo.interaxial *= 100.0f;
  for (float z : {1.2f * zf, 1.5f * zf, 1.8f * zf})
    EXPECT_NEAR(planeMaps(100.0f * z, big).wz[0], planeMaps(z, s).wz[0], 1e-4f);
  // An explicit distance wins over the rig's default.
  s.stereo.microdisparity.fadeDistance = 2.0f;
  EXPECT_EQ(planeMaps(1.9f, s).wz[0], 1.0f);
  EXPECT_EQ(planeMaps(4.1f, s).wz[0], 0.0f);
  EXPECT_FLOAT_EQ(planeMaps(3.0f, s).w[0], s.stereo.microdisparity.wb * planeMaps(3.0f, s).wz[0]);
}

TEST(GlossAndFade, SettingsOutOfRangeAreRefusedByTheReference) {
  const cpu::Settings good = planeSettings();
  const std::pair<const char*, void (*)(MicrodisparitySettings&)> cases[] = {
      {"glossRoughness", [](MicrodisparitySettings& m) { m.glossRoughness = 0.0f; }},
      {"glossRoughness", [](MicrodisparitySettings& m) { m.glossRoughness = std::nanf(""); }},
      {"glossFloor", [](MicrodisparitySettings& m) { m.glossFloor = -0.5f; }},
      {"glossFloor", [](MicrodisparitySettings& m) { m.glossFloor = std::nanf(""); }},
      {"fadeDistance", [](MicrodisparitySettings& m) { m.fadeDistance = -1.0f; }},
      {"fadeDistance", [](MicrodisparitySettings& m) { m.fadeDistance = std::nanf(""); }},
  };
  for (const auto& [field, mutate] : cases) {
    cpu::Settings s = good;
    mutate(s.stereo.microdisparity);
    cpu::FrameConstants k;
    const char* why = nullptr;
    EXPECT_FALSE(cpu::deriveConstants(s, 16, k, &why)) << field;
    ASSERT_NE(why, nullptr);
    EXPECT_NE(std::string(why).find(field), std::string::npos) << why;
  }
}

TEST(GlossAndFade, AbsentInputsAndDefaultsKeepTodaysMapsBitForBit) {
  float proj[16];
  projection(0.9f, 1.5f, proj);
  const cpu::Frame frame = render(defaultScene(), 96, 64, proj);
  cpu::Settings s = defaultSettings(proj);
  s.constraints = {{30.0f, 20.0f, 1.0f, 0.01f}};
  cpu::FrameConstants k;
  const char* why = nullptr;
  ASSERT_TRUE(cpu::deriveConstants(s, frame.width, k, &why)) << why;
  cpu::Maps m;
  cpu::computeMaps(frame, s, k, m);
  // Today's w: clamp(w_b w_c w_e w_a, 0, w_max), in that order (the product before the terms existed).
  for (size_t i = 0; i < m.w.size(); ++i) {
    float w = k.wb * m.wc[i] * m.we[i] * m.wa[i];
    w = std::isfinite(w) ? std::min(std::max(w, 0.0f), k.wMax) : 0.0f;
    ASSERT_TRUE(sameBits(m.w[i], w)) << "pixel " << i;
    ASSERT_EQ(m.wg[i], 1.0f);
    ASSERT_EQ(m.wz[i], 1.0f);
  }
  // A roughness input with floor 1 (w_g = 1) and a fade beyond the scene also leave w unchanged.
  cpu::Frame withRough = frame;
  withRough.roughness.assign(frame.depth.size(), 0.5f);
  cpu::Settings s2 = s;
  s2.stereo.microdisparity.glossFloor = 1.0f;
  s2.stereo.microdisparity.distanceFade = true;
  s2.stereo.microdisparity.fadeDistance = 1e6f;
  ASSERT_TRUE(cpu::deriveConstants(s2, frame.width, k, &why)) << why;
  cpu::Maps m2;
  cpu::computeMaps(withRough, s2, k, m2);
  for (size_t i = 0; i < m.w.size(); ++i) ASSERT_TRUE(sameBits(m.w[i], m2.w[i])) << "pixel " << i;
  EXPECT_EQ(m.wbarLeft, m2.wbarLeft);
  EXPECT_EQ(m.wbarRight, m2.wbarRight);
}

TEST(StableCurvature, APlaneThroughTheViewAxisKeepsItsShift) {
  // A corridor wall seen straight down the corridor: n = (1, 0, 0) in view space, n_z = 0. Its
  // slope in each pixel's view-ray frame is -1/u, large near the middle column and at the 1e4
  // clamp where u = 0; it is a plane (the three slopes of every pixel agree), so w_c = 1. A single
  // pixel whose normal is perpendicular to its own view ray, among facing ones, stays edge-on (w_c = 0).
  cpu::Settings s = planeSettings();
  cpu::Frame f = planarFrame(16, 8, 3.0f);
  for (auto& n : f.normal) n = {1.0f, 0.0f, 0.0f};
  cpu::FrameConstants k;
  const char* why = nullptr;
  ASSERT_TRUE(cpu::deriveConstants(s, f.width, k, &why)) << why;
  cpu::Maps m;
  cpu::computeMaps(f, s, k, m);
  for (size_t i = 0; i < m.wc.size(); ++i) EXPECT_EQ(m.wc[i], 1.0f) << i;
  cpu::Frame one = planarFrame(16, 8, 3.0f);
  one.normal[4 * 16 + 8] = edgeOnNormal(s, 16, 8);
  cpu::computeMaps(one, s, k, m);
  EXPECT_EQ(m.wc[4 * 16 + 8], 0.0f) << "an isolated edge-on pixel is a silhouette";
}

TEST(StableCurvature, OneQuantisationStepOfTheNormalIsNotCurvature) {
  // A plane seen at a grazing angle from pixel 8's view ray (n_z = 0.01 in that ray's frame,
  // slope ~100) whose normals step by one quantisation step of R16G16_SNORM octahedral (3e-5 rad):
  // exact slopes differ by (1 + g^2) 3e-5 ~ 0.3 per pixel, ten times c_max. Declared as R16G16_SNORM
  // normals, that is noise: w_c = 1. Declared as exact floats (no noise floor) the same normals read
  // as curvature: w_c = 0.
  cpu::Settings s = planeSettings();
  cpu::Frame f = planarFrame(16, 8, 3.0f);
  const cpu::Vec3 ray = edgeOnNormal(s, 16, 8);  // (cos b, 0, sin b), b = atan(u): the ray frame's angle
  const float a0 = std::atan2(1.0f, 0.01f) - std::atan2(ray[2], ray[0]);
  for (size_t i = 0; i < f.normal.size(); ++i) {
    const float a = a0 + ((i % 16) / 2 % 2 ? 3e-5f : 0.0f);  // pairs of columns, so x - 1 and x + 1 differ
    f.normal[i] = {std::sin(a), 0.0f, std::cos(a)};
  }
  auto wcAt = [&](VkFormat format) {
    s.normalFormat = format;
    cpu::FrameConstants k;
    const char* why = nullptr;
    EXPECT_TRUE(cpu::deriveConstants(s, f.width, k, &why)) << why;
    cpu::Maps m;
    cpu::computeMaps(f, s, k, m);
    return m.wc[4 * 16 + 8];
  };
  EXPECT_EQ(wcAt(VK_FORMAT_R16G16_SNORM), 1.0f);
  EXPECT_EQ(wcAt(VK_FORMAT_R32G32B32A32_SFLOAT), 0.0f);
}

TEST(StableCurvature, ACameraTurnKeepsASpheresCurvatureWeight) {
  // The same sphere (radius 1 at distance 4) on the view axis and after the camera turned by 20
  // degrees (docs/passes.md, "Temporal behaviour"): w_c, measured in each pixel's view-ray frame
  // and per on-axis pixel of view angle, describes the sphere, not where it lies on the screen
  // (measured: 0.144 and 0.143). With the paper's slope against the view axis, per pixel, the
  // turned sphere's mean w_c was 0.207 against 0.166 (+24 %): the tolerance of 5 % tells them apart.
  const uint32_t W = 384, H = 256;
  float proj[16];
  projection(1.2f, float(W) / float(H), proj);
  const cpu::Settings s = defaultSettings(proj);
  auto meanWc = [&](float angle) {
    SyntheticScene sc;
    sc.floor = sc.backWall = false;
    sc.spheres = {{4.0f * std::sin(angle), 0.0f, -4.0f * std::cos(angle), 1.0f, {0.8f, 0.2f, 0.2f}}};
    const cpu::Frame f = render(sc, W, H, proj);
    const std::vector<int> ids = objectIds(sc, W, H, proj);
    cpu::FrameConstants k;
    const char* why = nullptr;
    EXPECT_TRUE(cpu::deriveConstants(s, W, k, &why)) << why;
    cpu::Maps m;
    cpu::computeMaps(f, s, k, m);
    double sum = 0.0;
    size_t n = 0;
    for (size_t i = 0; i < ids.size(); ++i)
      if (ids[i] == 0) sum += m.wc[i], ++n;
    EXPECT_GT(n, 1000u);
    return sum / double(std::max<size_t>(n, 1));
  };
  const double onAxis = meanWc(0.0f), turned = meanWc(0.349f);
  EXPECT_GT(onAxis, 0.1) << "the sphere should keep a shift on its middle";
  EXPECT_NEAR(turned, onAxis, 0.05 * onAxis) << "mean w_c on the view axis " << onAxis << ", turned " << turned;
}

class GlossFadeGpu : public GpuTest {};

// Roughness per pixel: a ramp over x in R8 steps (exact on the GPU's R8_UNORM input).
std::vector<float> roughnessRamp(uint32_t W, uint32_t H) {
  std::vector<float> r(size_t(W) * H);
  for (uint32_t y = 0; y < H; ++y)
    for (uint32_t x = 0; x < W; ++x) r[size_t(y) * W + x] = std::round(255.0f * float(x) / float(W - 1)) / 255.0f;
  return r;
}

TEST_F(GlossFadeGpu, GlossAndFadeMapsMatchTheReference) {
  for (uint32_t ss : {1u, 2u}) {
    SCOPED_TRACE("supersample " + std::to_string(ss));
    const uint32_t W = 96 * ss, H = 64 * ss;
    float proj[16];
    projection(0.9f, float(W) / float(H), proj);
    cpu::Frame frame = render(defaultScene(), W, H, proj);
    frame.roughness = roughnessRamp(W, H);
    cpu::Settings s = defaultSettings(proj);
    s.supersample = ss;
    s.stereo.interaxial = 0.3f;
    s.stereo.microdisparity.distanceFade = true;
    s.stereo.microdisparity.fadeDistance = 4.0f;  // the fade runs over the spheres (z 3..5) and the floor
    cpu::Maps maps;
    cpu::StereoResult ref;
    engine::GpuFrameResult gpu;
    runCpuAndGpu(frame, s, maps, ref, gpu);
    if (HasFatalFailure()) return;
    const size_t n = size_t(W) * H;
    expectDebugPlanesMatch(gpu,
                           {{DebugPlane::Wg, &maps.wg},
                            {DebugPlane::Wz, &maps.wz},
                            {DebugPlane::W, &maps.w},
                            {DebugPlane::WbarLeft, &maps.wbarLeft},
                            {DebugPlane::WbarRight, &maps.wbarRight}},
                           W, H, 1e-4f);
    size_t faded = 0, reduced = 0;
    for (size_t i = 0; i < n; ++i) {
      faded += maps.wz[i] > 0.0f && maps.wz[i] < 1.0f ? 1 : 0;
      reduced += maps.wg[i] < 0.99f ? 1 : 0;
    }
    EXPECT_GT(faded, n / 20) << "the test must exercise the fade ramp";
    EXPECT_GT(reduced, n / 2) << "and the glossiness curve";
  }
}

TEST_F(GlossFadeGpu, WithoutTheInputsTheGpuMapIsTodaysProductExactly) {
  const uint32_t W = 96, H = 64;
  float proj[16];
  projection(0.9f, float(W) / float(H), proj);
  const cpu::Frame frame = render(defaultScene(), W, H, proj);
  cpu::Settings s = defaultSettings(proj);
  s.constraints = {{30.0f, 20.0f, 1.0f, 0.01f}};
  engine::GpuFrameResult gpu;
  std::string error;
  ASSERT_EQ(runner().run(frame, s, OutputForm::Layers, OutputEncoding::Linear, 1.0f, true, gpu, error), Result::Success)
      << error;
  const float wb = s.stereo.microdisparity.wb, wMax = kMaxShiftPx;  // ss = 1: input px = output px
  auto plane = [&](DebugPlane p) { return gpu.debug.data() + debugPlaneOffset(p, W, H); };
  for (size_t i = 0; i < size_t(W) * H; ++i) {
    float w = wb * plane(DebugPlane::Wc)[i] * plane(DebugPlane::We)[i] * plane(DebugPlane::Wa)[i];
    w = std::isfinite(w) ? std::min(std::max(w, 0.0f), wMax) : 0.0f;
    ASSERT_TRUE(sameBits(plane(DebugPlane::W)[i], w)) << "pixel " << i;
    ASSERT_EQ(plane(DebugPlane::Wg)[i], 1.0f);
    ASSERT_EQ(plane(DebugPlane::Wz)[i], 1.0f);
  }
  // With a roughness input whose term is 1 (floor 1), the roughness pipeline gives the same bits.
  cpu::Frame withRough = frame;
  withRough.roughness.assign(frame.depth.size(), 0.5f);
  cpu::Settings s1 = s;
  s1.stereo.microdisparity.glossFloor = 1.0f;
  engine::GpuFrameResult gpu1;
  ASSERT_EQ(runner().run(withRough, s1, OutputForm::Layers, OutputEncoding::Linear, 1.0f, true, gpu1, error),
            Result::Success)
      << error;
  const float* w0 = plane(DebugPlane::W);
  const float* w1 = gpu1.debug.data() + debugPlaneOffset(DebugPlane::W, W, H);
  for (size_t i = 0; i < size_t(W) * H; ++i) ASSERT_TRUE(sameBits(w0[i], w1[i])) << "pixel " << i;
}

}  // namespace
}  // namespace luster::test
