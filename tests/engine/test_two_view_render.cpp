// The two-view-render baseline (StereoRenderer Method::TwoViewRender: each eye forward-rendered
// with the G-buffer's shader in its forward specialization) reproduces the composite of the
// physical two-view reference (D + S of each eye's own G-buffer, specular shaded from that eye).
//
// The two differ only by storage: the reference keeps D and S in the G-buffer's radiance format
// (B10G11R11: 6 mantissa bits for R and G, 5 for B) before they are summed, the baseline rounds
// D + S once to RGBA16F (10 mantissa bits). Rasterisation and shading are the same code. So per
// channel |forward - (D + S)| <= ulp11/10(D) + ulp11/10(S) + ulp16(D + S), bounded by
// (2^-6 or 2^-5 for B) * (D + S) + 2^-11 * (D + S) plus an absolute floor for denormals. One ulp
// (not half) covers a conversion that truncates instead of rounding.
#include "engine_test_util.h"

#include "metrics/metrics.h"
#include "scene/default_scene.h"
#include "stereo/stereo_renderer.h"

#include <cmath>

using namespace luster;
using namespace luster::engine;
using namespace luster::test;

namespace {

constexpr uint32_t kW = 256, kH = 144;

struct Frame {
  std::vector<float> layers[4];  // Layers form: D_L, D_R, S_L, S_R; StereoPair: L, R in [0], [1]
};

bool render(Device& dev, StereoRenderer& r, Method method, const glm::mat4& world, float yfov, OutputForm form,
            Frame& out) {
  StereoSettings s;
  s.form = form;
  std::string err;
  bool ok = false;
  if (dev.submitAndWait([&](VkCommandBuffer cmd) { ok = r.record(cmd, method, world, yfov, s, err); }) < 0.0 || !ok) {
    ADD_FAILURE() << err;
    return false;
  }
  return r.readLayers(out.layers);
}

/// Pixels (of both eyes) where `composite` leaves the bound around D + S of `layers`.
size_t outsideBound(const Frame& composite, const Frame& layers, int eyeOfComposite[2]) {
  size_t bad = 0;
  for (int e = 0; e < 2; ++e) {
    const std::vector<float>& c = composite.layers[eyeOfComposite[e]];
    const std::vector<float>& d = layers.layers[e];
    const std::vector<float>& s = layers.layers[2 + e];
    for (size_t p = 0; p < size_t(kW) * kH; ++p) {
      bool ok = true;
      for (size_t k = 0; k < 3; ++k) {
        const double sum = double(d[p * 4 + k]) + double(s[p * 4 + k]);
        ok = ok && std::abs(double(c[p * 4 + k]) - sum) <= (kB10G11R11Ulp[k] + kRgba16fUlp) * sum + kSmallFloatFloor;
      }
      bad += ok ? 0 : 1;
    }
  }
  return bad;
}

std::vector<metrics::Rgba> sum(const Frame& f, int e) {
  std::vector<metrics::Rgba> out(size_t(kW) * kH);
  for (size_t p = 0; p < out.size(); ++p)
    for (size_t k = 0; k < 4; ++k)
      out[p][k] = k < 3 ? f.layers[e][p * 4 + k] + f.layers[2 + e][p * 4 + k] : f.layers[e][p * 4 + k];
  return out;
}

}  // namespace

TEST(TwoViewRender, EqualsThePhysicalReferenceCompositeWithinStorageRounding) {
  auto dev = makeValidatedDevice();
  ASSERT_TRUE(dev);
  // Without and with the environment (image-based lighting is view dependent too: each eye of
  // both must shade it from its own position).
  for (bool environment : {false, true}) {
    SCOPED_TRACE(environment ? "with the environment" : "point lights only");
    Scene scene = makeDefaultScene();
    scene.environment.enabled = environment;
    const CameraPath path = defaultWalkthrough();
    std::string err;
    auto r = StereoRenderer::create(*dev, scene, kW, kH, err);
    ASSERT_TRUE(r) << err;
    // Frames at the chrome sphere and at the roughness sweep: sharp and broad highlights.
    for (float t : {0.14f, 0.71f}) {
      SCOPED_TRACE("t = " + std::to_string(t));
      const glm::mat4 world = path.at(t).world();
      Frame physical, onSurface, forward;
      ASSERT_TRUE(render(*dev, *r, Method::TwoViewPhysical, world, path.yfov, OutputForm::Layers, physical));
      ASSERT_TRUE(render(*dev, *r, Method::TwoViewOnSurface, world, path.yfov, OutputForm::Layers, onSurface));
      ASSERT_TRUE(render(*dev, *r, Method::TwoViewRender, world, path.yfov, OutputForm::StereoPair, forward));

      int sameEyes[2] = {0, 1}, swappedEyes[2] = {1, 0};
      EXPECT_EQ(outsideBound(forward, physical, sameEyes), 0u);
      // The bound is tight enough to see a wrong shading eye or a wrong camera: specular from the
      // cyclopean eye (on-surface) and the other eye's image both leave it.
      EXPECT_GT(outsideBound(forward, onSurface, sameEyes), 20u);
      EXPECT_GT(outsideBound(forward, physical, swappedEyes), 1000u);

      for (int e = 0; e < 2; ++e) {
        const std::vector<metrics::Rgba> ref = sum(physical, e);
        const metrics::ImageView a{reinterpret_cast<const metrics::Rgba*>(forward.layers[e].data()), kW, kH};
        EXPECT_GE(metrics::psnrSrgb(a, {ref.data(), kW, kH}), 50.0) << "eye " << e;
        EXPECT_EQ(metrics::holePercent(a), 0.0) << "alpha 1 everywhere, sky included";
      }
    }
  }
  expectNoValidationErrors(*dev);
}

TEST(TwoViewRender, RefusesTheLayersForm) {
  auto dev = makeValidatedDevice();
  ASSERT_TRUE(dev);
  {
    const Scene scene = makeDefaultScene();
    std::string err;
    auto r = StereoRenderer::create(*dev, scene, 64, 36, err);
    ASSERT_TRUE(r) << err;
    StereoSettings s;
    s.form = OutputForm::Layers;
    bool ok = true;
    dev->submitAndWait([&](VkCommandBuffer cmd) {
      ok = r->record(cmd, Method::TwoViewRender, defaultWalkthrough().at(0.0f).world(), 1.0f, s, err);
    });
    EXPECT_FALSE(ok);
    EXPECT_NE(err.find("StereoPair"), std::string::npos) << err;
  }
  expectNoValidationErrors(*dev);
}
