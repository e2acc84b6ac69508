// The peers as StereoRenderer methods (PeerCryEngine, PeerInsomniac16 with on-surface or
// microdisparity specular) on the default scene, under the validation layer:
//   * with interaxial 0 each reproduces the two-view reference of its highlight model bit for bit
//     (every disparity is 0, so each eye's one fetch is its own texel; the microdisparity variant's
//     b = 0 warp is the reference's own, on the same G-buffer);
//   * with the default rig the StereoPair form is the Layers form's D + S (RGBA16F rounding), and
//     the images are not the centre view (the peers do reproject).
#include "engine_test_util.h"
#include "stereo_test_util.h"

#include "scene/default_scene.h"
#include "stereo/stereo_renderer.h"

#include <cmath>

using namespace luster;
using namespace luster::engine;
using namespace luster::test;

namespace {

constexpr uint32_t kW = 192, kH = 108;

bool render(Device& dev, StereoRenderer& r, Method m, SpecularMode sp, float interaxial, OutputForm form,
            std::vector<float> out[4]) {
  StereoSettings s;
  s.specular = sp;
  s.form = form;
  s.rig.interaxial = interaxial;
  return renderWalkthroughLayers(dev, r, m, s, out);
}

size_t differing(const std::vector<float>& a, const std::vector<float>& b) {
  size_t n = 0;
  for (size_t i = 0; i < a.size(); ++i) n += a[i] == b[i] ? 0 : 1;
  return n;
}

struct Case {
  Method method;
  SpecularMode specular;
  Method reference;
  const char* name;
};
const Case kCases[] = {
    {Method::PeerCryEngine, SpecularMode::OnSurface, Method::TwoViewOnSurface, "cryengine"},
    {Method::PeerCryEngine, SpecularMode::Microdisparity, Method::TwoViewMicrodisparity, "cryengine-micro"},
    {Method::PeerInsomniac16, SpecularMode::OnSurface, Method::TwoViewOnSurface, "insomniac16"},
};

}  // namespace

TEST(PeerMethods, ZeroInteraxialReproducesTheReferenceExactly) {
  auto dev = makeValidatedDevice();
  ASSERT_TRUE(dev);
  {
    std::string err;
    auto r = StereoRenderer::create(*dev, makeDefaultScene(), kW, kH, err);
    ASSERT_TRUE(r) << err;
    for (const Case& c : kCases) {
      SCOPED_TRACE(c.name);
      std::vector<float> peer[4], ref[4];
      ASSERT_TRUE(render(*dev, *r, c.method, c.specular, 0.0f, OutputForm::Layers, peer));
      ASSERT_TRUE(render(*dev, *r, c.reference, c.specular, 0.0f, OutputForm::Layers, ref));
      for (int i = 0; i < 4; ++i) EXPECT_EQ(differing(peer[i], ref[i]), 0u) << "layer " << i;
    }
  }
  expectNoValidationErrors(*dev);
}

TEST(PeerMethods, PairIsTheLayersSumAndTheEyesAreReprojected) {
  auto dev = makeValidatedDevice();
  ASSERT_TRUE(dev);
  {
    std::string err;
    auto r = StereoRenderer::create(*dev, makeDefaultScene(), kW, kH, err);
    ASSERT_TRUE(r) << err;
    const float b = StereoRig{}.interaxial;
    std::vector<float> centre[4];
    ASSERT_TRUE(render(*dev, *r, Method::Identity, SpecularMode::OnSurface, b, OutputForm::Layers, centre));
    for (const Case& c : kCases) {
      SCOPED_TRACE(c.name);
      std::vector<float> layers[4], pair[4];
      ASSERT_TRUE(render(*dev, *r, c.method, c.specular, b, OutputForm::Layers, layers));
      ASSERT_TRUE(render(*dev, *r, c.method, c.specular, b, OutputForm::StereoPair, pair));
      for (int e = 0; e < 2; ++e) {
        size_t bad = 0;
        for (size_t p = 0; p < size_t(kW) * kH; ++p) {
          for (size_t k = 0; k < 3; ++k) {
            // D and S are each rounded to RGBA16F in the layers, D + S once in the pair: within
            // 2^-10 relative of the sum (two half ulps plus one) and a denormal floor.
            const double sum = double(layers[e][p * 4 + k]) + double(layers[2 + e][p * 4 + k]);
            bad += std::abs(double(pair[e][p * 4 + k]) - sum) <= 1.0 / 1024 * sum + 1e-6 ? 0 : 1;
          }
          bad += pair[e][p * 4 + 3] == 1.0f && layers[e][p * 4 + 3] == 1.0f ? 0 : 1;
        }
        EXPECT_EQ(bad, 0u) << "eye " << e;
        // The default rig moves the near objects by several pixels: far from the centre view.
        EXPECT_GT(differing(layers[e], centre[e]), size_t(kW) * kH / 50) << "eye " << e;
      }
    }
  }
  expectNoValidationErrors(*dev);
}
