// Image-based lighting on the device (validation layer on): a mirror sphere against a CPU ray cast
// of the same analytic environment, the background, a rough sphere against the CPU evaluation of
// the device's prefiltered chain and LUT, the LUT against its CPU integral, the white furnace,
// and a scene without an environment shading as before (ambient terms, black sky).
#include "engine_test_util.h"
#include "environment_test_util.h"
#include "test_files.h"

#include "gbuffer/brdf_cpu.h"
#include "gbuffer/environment_gpu.h"
#include "scene/scene_description.h"
#include "stereo.h"

#include <algorithm>
#include <cmath>

using namespace luster::engine;
using namespace luster::test;

namespace {

constexpr uint32_t kW = 160, kH = 120;
constexpr float kZNear = 0.05f;
const glm::vec3 kEye(0.0f, 0.3f, 3.2f);

// B10G11R11 keeps 6 (r, g) and 5 (b) mantissa bits: one ulp is 1.6 % / 3.1 % of the value. The
// rest of each tolerance (0.5 %) covers half-float texels and the device's filtering weights.
const glm::vec3 kRelTolerance(0.021f, 0.021f, 0.036f);

// The mirror test's environment: linear in the direction, so every wrong reflection direction,
// flip or seam shows, while bilinear filtering (0.7 degree texels: O(h^2) = 1e-4) and the blend
// with the roughness-1/6 level that roughness 0.03 reads (lobe ~0.06 rad: 1 - cos = 2e-3 of the
// 0.4 slope) stay far below the target's rounding.
glm::vec3 gradient(const glm::vec3& d) { return glm::vec3(0.5f) + 0.4f * d; }

struct View {
  glm::mat4 world, view, proj;
  ViewParams params() const { return {view, proj, glm::vec3(world[3])}; }
};

View makeView() {
  View v;
  v.world = CameraPose{kEye, glm::vec3(0.0f)}.world();
  v.view = glm::inverse(v.world);
  v.proj = perspectiveReversedZ(0.8f, float(kW) / float(kH), kZNear);
  return v;
}

glm::vec3 pixelRay(const View& c, uint32_t x, uint32_t y) {
  const float nx = (float(x) + 0.5f) / float(kW) * 2.0f - 1.0f, ny = (float(y) + 0.5f) / float(kH) * 2.0f - 1.0f;
  return glm::normalize(glm::vec3(c.world * glm::vec4(nx / c.proj[0][0], ny / c.proj[1][1], -1.0f, 0.0f)));
}

glm::vec3 rgbAt(const FloatImage& img, uint32_t x, uint32_t y) {
  return {img.at(x, y, 0), img.at(x, y, 1), img.at(x, y, 2)};
}

// One shaded sphere pixel as the G-buffer saw it: world position (from depth), its stored normal
// (world space) and the direction to the eye.
struct Sample {
  glm::vec3 n, v;
  float nv;
};

// Sphere pixels away from the silhouette (3x3 all geometry, N.V > 0.2).
template <class F>
int forSpherePixels(const View& c, const GBufferImages& g, F&& f) {
  int count = 0;
  for (uint32_t y = 1; y + 1 < kH; ++y)
    for (uint32_t x = 1; x + 1 < kW; ++x) {
      bool inside = true;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) inside = inside && g.depth.at(x + dx, y + dy, 0) > 0.0f;
      if (!inside) continue;
      const float z = kZNear / g.depth.at(x, y, 0);
      const float nx = (float(x) + 0.5f) / float(kW) * 2.0f - 1.0f, ny = (float(y) + 0.5f) / float(kH) * 2.0f - 1.0f;
      const glm::vec3 p(c.world * glm::vec4(nx / c.proj[0][0] * z, ny / c.proj[1][1] * z, -z, 1.0f));
      Sample s;
      s.n = glm::normalize(glm::transpose(glm::mat3(c.view)) * rgbAt(g.normal, x, y));
      s.v = glm::normalize(glm::vec3(c.world[3]) - p);
      s.nv = glm::dot(s.n, s.v);
      if (s.nv < 0.2f) continue;
      f(x, y, s);
      ++count;
    }
  return count;
}

// max over channels of |got - want| / (tol * want + abs)
float worstRatio(const glm::vec3& got, const glm::vec3& want, float absTol) {
  float r = 0.0f;
  for (int k = 0; k < 3; ++k) r = std::max(r, std::abs(got[k] - want[k]) / (kRelTolerance[k] * want[k] + absTol));
  return r;
}

class EngineEnvironment : public ValidatedDeviceTest {
 protected:
  // Renders `scene` from the test view; false with a test failure on any error.
  bool render(const Scene& scene, GBufferImages& g) {
    std::string err;
    pass = GBufferPass::create(*dev, scene, err);
    if (!pass) {
      ADD_FAILURE() << err;
      return false;
    }
    GBufferTargets t = pass->createTargets(kW, kH);
    const bool ok = renderAndRead(*dev, *pass, t, view.params(), g);
    pass->destroyTargets(t);
    return ok;
  }
  void TearDown() override {
    pass.reset();
    ValidatedDeviceTest::TearDown();
  }
  View view = makeView();
  std::unique_ptr<GBufferPass> pass;
};

Material metal(const glm::vec3& color, float roughness) {
  Material m;
  m.baseColorFactor = glm::vec4(color, 1.0f);
  m.metallicFactor = 1.0f;
  m.roughnessFactor = roughness;
  return m;
}

}  // namespace

TEST_F(EngineEnvironment, MirrorSphereAndBackgroundMatchRayCasting) {
  const std::string file = (freshTestDir("engine") / "gradient.exr").string();
  ASSERT_TRUE(writeEnvironmentExr(file, 512, gradient));
  GBufferImages g;
  ASSERT_TRUE(render(environmentSphere(metal(glm::vec3(1.0f), 0.0f), file), g));
  float worst = 0.0f;
  const int n = forSpherePixels(view, g, [&](uint32_t x, uint32_t y, const Sample& s) {
    const glm::vec3 r = 2.0f * s.nv * s.n - s.v;  // the ray cast: the mirror direction
    const glm::vec3 got = rgbAt(g.specular, x, y), want = gradient(r);
    worst = std::max(worst, worstRatio(got, want, 2e-3f));
    EXPECT_LT(worstRatio(got, want, 2e-3f), 1.0f)
        << "pixel " << x << "," << y << " got " << got.x << "," << got.y << "," << got.z << " want " << want.x << ","
        << want.y << "," << want.z;
    EXPECT_NEAR(rgbAt(g.diffuse, x, y).x, 0.0f, 1e-6f);  // a metal has no diffuse layer
  });
  EXPECT_GT(n, 2000);
  // The background: where no geometry is (depth 0) the diffuse layer holds the environment in the
  // pixel's direction and the specular layer stays 0.
  float worstSky = 0.0f;
  int sky = 0;
  for (uint32_t y = 0; y < kH; ++y)
    for (uint32_t x = 0; x < kW; ++x) {
      if (g.depth.at(x, y, 0) != 0.0f) continue;
      const glm::vec3 got = rgbAt(g.diffuse, x, y), want = gradient(pixelRay(view, x, y));
      worstSky = std::max(worstSky, worstRatio(got, want, 2e-3f));
      EXPECT_EQ(rgbAt(g.specular, x, y), glm::vec3(0.0f));
      ++sky;
    }
  EXPECT_GT(sky, 5000);
  EXPECT_LT(worstSky, 1.0f);
  std::printf("mirror: %d sphere pixels, worst error %.2f of the tolerance; %d sky pixels, worst %.2f\n", n,
              double(worst), sky, double(worstSky));
}

TEST_F(EngineEnvironment, RoughSphereMatchesThePrefilteredChain) {
  const float roughness = 0.6f;  // lod 3.6: a trilinear blend of levels 3 and 4
  const glm::vec3 gold(1.0f, 0.78f, 0.34f);
  GBufferImages g;
  ASSERT_TRUE(render(environmentSphere(metal(gold, roughness), ""), g));  // the procedural studio
  const EnvironmentGpu* env = pass->environment();
  ASSERT_NE(env, nullptr);
  std::vector<glm::vec4> level[2], lut;
  const float lod = shader::luster_eng_env_lod(roughness, env->lastLod);
  const uint32_t l0 = uint32_t(std::floor(lod));
  for (uint32_t k = 0; k < 2; ++k) ASSERT_TRUE(readbackEnvironmentLevel(*dev, env->chain, l0 + k, level[k]));
  ASSERT_TRUE(readbackEnvironmentLevel(*dev, env->lut, 0, lut));
  float worst = 0.0f;
  const int n = forSpherePixels(view, g, [&](uint32_t x, uint32_t y, const Sample& s) {
    const glm::vec2 uv = shader::luster_eng_equirect_uv(2.0f * s.nv * s.n - s.v);
    const uint32_t w0 = kPrefilterWidth >> l0;
    const glm::vec3 pre = glm::mix(sampleLevel(level[0], w0, w0 / 2, uv, true),
                                   sampleLevel(level[1], w0 / 2, w0 / 4, uv, true), lod - float(l0));
    const glm::vec3 ab = sampleLevel(lut, kBrdfLutSize, kBrdfLutSize, glm::vec2(s.nv, roughness), false);
    const glm::vec3 want = shader::luster_eng_env_specular(pre, gold, glm::vec2(ab));
    const glm::vec3 got = rgbAt(g.specular, x, y);
    worst = std::max(worst, worstRatio(got, want, 2e-3f));
    EXPECT_LT(worstRatio(got, want, 2e-3f), 1.0f) << "pixel " << x << "," << y;
  });
  EXPECT_GT(n, 2000);
  std::printf("rough: %d sphere pixels, worst error %.2f of the tolerance; prefilter %.1f ms\n", n, double(worst),
              env->prefilterMs);
}

TEST_F(EngineEnvironment, BrdfLutMatchesItsCpuIntegral) {
  GBufferImages g;
  ASSERT_TRUE(render(environmentSphere(metal(glm::vec3(1.0f), 0.5f), ""), g));
  std::vector<glm::vec4> lut;
  ASSERT_TRUE(readbackEnvironmentLevel(*dev, pass->environment()->lut, 0, lut));
  float worst = 0.0f;
  for (uint32_t y = 0; y < kBrdfLutSize; ++y)
    for (uint32_t x = 0; x < kBrdfLutSize; ++x) {
      const glm::vec2 want = shader::luster_eng_brdf_lut((float(x) + 0.5f) / float(kBrdfLutSize),
                                                         (float(y) + 0.5f) / float(kBrdfLutSize), kBrdfLutSamples);
      const glm::vec2 got(lut[size_t(y) * kBrdfLutSize + x]);
      // The same sum on both sides: float reassociation plus one half-float rounding (2^-11).
      worst = std::max({worst, std::abs(got.x - want.x), std::abs(got.y - want.y)});
      ASSERT_NEAR(got.x, want.x, 2e-3f);
      ASSERT_NEAR(got.y, want.y, 2e-3f);
      EXPECT_LE(want.x + want.y, 1.0f + 1e-3f);  // single scattering never adds energy
    }
  std::printf("BRDF LUT: worst difference to the CPU integral %.2e\n", double(worst));
}

TEST_F(EngineEnvironment, WhiteFurnaceReflectsAllOfAUniformEnvironment) {
  const std::string file = (freshTestDir("engine") / "uniform.exr").string();
  ASSERT_TRUE(writeEnvironmentExr(file, 64, [](const glm::vec3&) { return glm::vec3(1.0f); }));
  for (float roughness : {1.0f, 0.5f, 0.0f}) {
    GBufferImages g;
    ASSERT_TRUE(render(environmentSphere(metal(glm::vec3(1.0f), roughness), file), g));
    float lo = 1e9f, hi = 0.0f;
    const int n = forSpherePixels(view, g, [&](uint32_t x, uint32_t y, const Sample&) {
      const glm::vec3 s = rgbAt(g.specular, x, y);
      lo = std::min({lo, s.x, s.y, s.z});
      hi = std::max({hi, s.x, s.y, s.z});
    });
    EXPECT_GT(n, 2000);
    // The bound: within 5 % of 1 (the energy compensation restores what single-scattering
    // GGX loses: up to ~40 % at roughness 1).
    EXPECT_GT(lo, 0.95f) << "roughness " << roughness;
    EXPECT_LT(hi, 1.05f) << "roughness " << roughness;
    std::printf("furnace, roughness %.1f: specular in [%.4f, %.4f]\n", double(roughness), double(lo), double(hi));
  }
  // A white Lambertian diffuse layer gets irradiance pi from the SH: radiance 1.
  Material white;
  white.metallicFactor = 0.0f;
  white.roughnessFactor = 1.0f;
  GBufferImages g;
  ASSERT_TRUE(render(environmentSphere(white, file), g));
  forSpherePixels(view, g, [&](uint32_t x, uint32_t y, const Sample&) {
    EXPECT_NEAR(rgbAt(g.diffuse, x, y).x, 1.0f, 0.02f) << x << "," << y;
  });
}

TEST_F(EngineEnvironment, WithoutAnEnvironmentTheShadingIsAsBefore) {
  Scene s = environmentSphere(metal(glm::vec3(0.9f, 0.6f, 0.3f), 0.4f), "");
  s.environment.enabled = false;
  Light key;
  key.position = glm::vec3(2.0f, 3.0f, 3.0f);
  key.intensity = 30.0f;
  s.lights = {key};
  GBufferImages g;
  ASSERT_TRUE(render(s, g));
  EXPECT_EQ(pass->environment(), nullptr);
  float worst = 0.0f;
  forSpherePixels(view, g, [&](uint32_t x, uint32_t y, const Sample& smp) {
    ShadingInput in;
    const float z = kZNear / g.depth.at(x, y, 0);
    const float nx = (float(x) + 0.5f) / float(kW) * 2.0f - 1.0f, ny = (float(y) + 0.5f) / float(kH) * 2.0f - 1.0f;
    in.position = glm::vec3(view.world * glm::vec4(nx / view.proj[0][0] * z, ny / view.proj[1][1] * z, -z, 1.0f));
    in.normal = smp.n;
    in.eye = kEye;
    in.baseColor = glm::vec3(0.9f, 0.6f, 0.3f);
    in.metallic = 1.0f;
    in.roughness = 0.4f;
    const ShadingResult want = shadeCpu(in, s.lights, s.ambient);
    worst = std::max(worst, worstRatio(rgbAt(g.specular, x, y), want.specular, 2e-3f));
  });
  EXPECT_LT(worst, 1.0f);
  for (uint32_t y = 0; y < kH; ++y)  // no background: the sky stays black
    for (uint32_t x = 0; x < kW; ++x)
      if (g.depth.at(x, y, 0) == 0.0f) {
        ASSERT_EQ(rgbAt(g.diffuse, x, y), glm::vec3(0.0f));
      }
}

// KHR_materials_clearcoat: the coat adds a sharp dielectric lobe into the specular layer, from the
// point lights (against the CPU BRDF) and from the environment, and keeps the energy sane.
TEST_F(EngineEnvironment, ClearcoatAddsASharpLobeAndStaysEnergySane) {
  Material red;
  red.baseColorFactor = glm::vec4(0.7f, 0.1f, 0.08f, 1.0f);
  red.metallicFactor = 0.0f;
  red.roughnessFactor = 0.7f;
  Material coated = red;
  coated.clearcoatFactor = 1.0f;
  coated.clearcoatRoughnessFactor = 0.08f;
  Light key;
  key.position = glm::vec3(2.0f, 3.0f, 3.0f);
  key.intensity = 30.0f;
  // Point lights only: the coat matches the CPU BRDF.
  Scene lit = environmentSphere(coated, "");
  lit.environment.enabled = false;
  lit.lights = {key};
  GBufferImages g;
  ASSERT_TRUE(render(lit, g));
  float worst = 0.0f;
  forSpherePixels(view, g, [&](uint32_t x, uint32_t y, const Sample& smp) {
    ShadingInput in;
    const float z = kZNear / g.depth.at(x, y, 0);
    const float nx = (float(x) + 0.5f) / float(kW) * 2.0f - 1.0f, ny = (float(y) + 0.5f) / float(kH) * 2.0f - 1.0f;
    in.position = glm::vec3(view.world * glm::vec4(nx / view.proj[0][0] * z, ny / view.proj[1][1] * z, -z, 1.0f));
    in.normal = smp.n;  // no normal map: the coat's normal is the same
    in.eye = kEye;
    in.baseColor = glm::vec3(red.baseColorFactor);
    in.roughness = red.roughnessFactor;
    in.clearcoat = 1.0f;
    in.clearcoatRoughness = coated.clearcoatRoughnessFactor;
    const ShadingResult want = shadeCpu(in, lit.lights, lit.ambient);
    worst = std::max({worst, worstRatio(rgbAt(g.specular, x, y), want.specular, 2e-3f),
                      worstRatio(rgbAt(g.diffuse, x, y), want.diffuse, 2e-3f)});
  });
  EXPECT_LT(worst, 1.0f);
  // In the studio: more specular with the coat than without, and a brighter peak (a sharp lobe).
  double sum[2] = {0.0, 0.0};
  float peak[2] = {0.0f, 0.0f};
  for (int c = 0; c < 2; ++c) {
    ASSERT_TRUE(render(environmentSphere(c ? coated : red, ""), g));
    forSpherePixels(view, g, [&](uint32_t x, uint32_t y, const Sample&) {
      const glm::vec3 s = rgbAt(g.specular, x, y);
      sum[c] += double(s.x + s.y + s.z);
      peak[c] = std::max(peak[c], s.x);
    });
  }
  EXPECT_GT(sum[1], 1.5 * sum[0]);
  EXPECT_GT(peak[1], 3.0f * peak[0]);
  // Energy: a coated white metal in a uniform environment of 1 stays within 5 % of 1 (what the
  // coat reflects is taken from the base: base (1 - F_c) + coat ~ F_c).
  const std::string file = (freshTestDir("engine") / "uniform.exr").string();
  ASSERT_TRUE(writeEnvironmentExr(file, 64, [](const glm::vec3&) { return glm::vec3(1.0f); }));
  Material white = metal(glm::vec3(1.0f), 0.5f);
  white.clearcoatFactor = 1.0f;
  ASSERT_TRUE(render(environmentSphere(white, file), g));
  float lo = 1e9f, hi = 0.0f;
  forSpherePixels(view, g, [&](uint32_t x, uint32_t y, const Sample&) {
    lo = std::min(lo, rgbAt(g.specular, x, y).x);
    hi = std::max(hi, rgbAt(g.specular, x, y).x);
  });
  EXPECT_GT(lo, 0.95f);
  EXPECT_LT(hi, 1.05f);
  std::printf(
      "clearcoat: lights worst %.2f of the tolerance; studio specular sum x%.2f, peak x%.2f; furnace "
      "[%.4f, %.4f]\n",
      double(worst), sum[1] / sum[0], double(peak[1] / peak[0]), double(lo), double(hi));
}

// Not a test (disabled: no timing in tests): the G-buffer's cost of the environment, A/B in one
// process in rotation on the default scene at 640x360. Run with
// engine_tests --gtest_also_run_disabled_tests --gtest_filter='*EnvironmentCostAB*'.
TEST_F(EngineEnvironment, DISABLED_EnvironmentCostAB) {
  Scene scene[2];
  std::unique_ptr<GBufferPass> passes[2];
  GBufferTargets targets[2];
  CameraPath path;
  std::string err;
  for (int e = 0; e < 2; ++e) {
    ASSERT_TRUE(loadAnyScene("", scene[e], path, err)) << err;
    scene[e].environment.enabled = e == 1;
    passes[e] = GBufferPass::create(*dev, scene[e], err);
    ASSERT_TRUE(passes[e]) << err;
    targets[e] = passes[e]->createTargets(640, 360);
  }
  std::vector<double> ms[2];
  for (int round = 0; round < 24; ++round)
    for (int e = 0; e < 2; ++e) {
      const ViewParams v = cyclopeanView(path, float(round % 8) / 7.0f, 640, 360);
      const double t = dev->submitAndWait([&](VkCommandBuffer cmd) { passes[e]->record(cmd, targets[e], v); });
      if (round >= 4) ms[e].push_back(t);  // the first rounds warm up
    }
  for (auto& m : ms) std::sort(m.begin(), m.end());
  const double off = ms[0][ms[0].size() / 2], on = ms[1][ms[1].size() / 2];
  std::printf("G-buffer 640x360, default scene: median %.2f ms without, %.2f ms with the environment (x%.3f)\n", off,
              on, on / off);
  for (int e = 0; e < 2; ++e) passes[e]->destroyTargets(targets[e]);
}
