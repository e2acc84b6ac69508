// StereoRenderer's B10G11R11 layer format (StereoRenderer::create's layerFormat, luster-bench
// --output-format b10g11r11): every method writes the same image as with the default RGBA16F
// layers, rounded to the smaller format, and alpha reads 1 (the format has none).
//
// The two renderers run the same G-buffer, the same library arithmetic (fp32) and the same raster
// shading; only the final store differs. So per channel |q - h| <= ulp11/10(v) + ulp16(v) for the
// true value v: (2^-6, or 2^-5 for blue) * v + 2^-11 * v, plus an absolute floor for denormals. One
// ulp (not half) covers a conversion that truncates instead of rounding (Vulkan leaves it to the
// implementation). The bound is tight enough to see another frame: the same check against the
// frame a walkthrough step later fails on most pixels.
#include "engine_test_util.h"
#include "stereo_test_util.h"

#include <cmath>

using namespace luster;
using namespace luster::engine;
using namespace luster::test;

namespace {

constexpr uint32_t kW = 192, kH = 108;

struct Frame {
  std::vector<float> layers[4];
};

bool render(Device& dev, StereoRenderer& r, Method method, OutputForm form, SpecularMode specular, float t,
            Frame& out) {
  StereoSettings s;
  s.form = form;
  s.specular = specular;
  return renderWalkthroughLayers(dev, r, method, s, out.layers, t);
}

/// Pixels of layers [0, count) where `small` leaves the rounding bound around `wide`; alphaNotOne
/// counts those whose alpha is not 1.
size_t outsideBound(const Frame& small, const Frame& wide, int count, size_t& alphaNotOne) {
  size_t bad = 0;
  alphaNotOne = 0;
  for (int l = 0; l < count; ++l) {
    for (size_t p = 0; p < size_t(kW) * kH; ++p) {
      bool ok = true;
      for (size_t k = 0; k < 3; ++k) {
        const double q = small.layers[l][p * 4 + k], h = wide.layers[l][p * 4 + k];
        ok = ok && std::abs(q - h) <= (kB10G11R11Ulp[k] + kRgba16fUlp) * std::max(q, h) + kSmallFloatFloor;
      }
      bad += ok ? 0 : 1;
      alphaNotOne += small.layers[l][p * 4 + 3] == 1.0f ? 0 : 1;
    }
  }
  return bad;
}

}  // namespace

TEST(LayerFormat, B10G11R11LayersAreTheRgba16fOnesRounded) {
  auto dev = makeValidatedDevice();
  ASSERT_TRUE(dev);
  {
    const Scene scene = makeDefaultScene();
    std::string err;
    auto wide = StereoRenderer::create(*dev, scene, kW, kH, err);
    ASSERT_TRUE(wide) << err;
    auto small = StereoRenderer::create(*dev, scene, kW, kH, err, 0, VK_FORMAT_B10G11R11_UFLOAT_PACK32);
    ASSERT_TRUE(small) << err;
    EXPECT_EQ(small->layer(0).format, VK_FORMAT_B10G11R11_UFLOAT_PACK32);
    struct Case {
      const char* name;
      Method method;
      OutputForm form;
      SpecularMode specular;
    };
    // The library's dispatch (both forms), the raster baseline, a peer (the engine's own compute
    // shader) and the references (the library's b = 0 dispatch through the scratch outputs). The
    // peer on-surface: with microdisparity it reads the library's warped specular from an
    // intermediate in the layer format, rounded twice (stereo_renderer.h).
    constexpr SpecularMode kMicro = SpecularMode::Microdisparity, kOnSurface = SpecularMode::OnSurface;
    const Case cases[] = {
        {"performance, StereoPair", Method::Performance, OutputForm::StereoPair, kMicro},
        {"performance, Layers", Method::Performance, OutputForm::Layers, kMicro},
        {"two-view-render", Method::TwoViewRender, OutputForm::StereoPair, kMicro},
        {"peer-cryengine, StereoPair", Method::PeerCryEngine, OutputForm::StereoPair, kOnSurface},
        {"two-view-microdisparity, Layers", Method::TwoViewMicrodisparity, OutputForm::Layers, kMicro}};
    for (const Case& c : cases) {
      SCOPED_TRACE(c.name);
      const int count = c.form == OutputForm::Layers ? 4 : 2;
      Frame w, s, later;
      ASSERT_TRUE(render(*dev, *wide, c.method, c.form, c.specular, 0.3f, w));
      ASSERT_TRUE(render(*dev, *small, c.method, c.form, c.specular, 0.3f, s));
      ASSERT_TRUE(render(*dev, *wide, c.method, c.form, c.specular, 0.32f, later));
      size_t alphaNotOne = 0, ignored = 0;
      EXPECT_EQ(outsideBound(s, w, count, alphaNotOne), 0u);
      EXPECT_EQ(alphaNotOne, 0u);
      // A camera step later moves most edges and highlights: the bound must see that.
      EXPECT_GT(outsideBound(s, later, count, ignored), size_t(kW) * kH / 20);
    }
  }
  expectNoValidationErrors(*dev);
}

TEST(LayerFormat, RefusesAFormatTheLayersCannotBe) {
  auto dev = makeValidatedDevice();
  ASSERT_TRUE(dev);
  std::string err;
  auto r = StereoRenderer::create(*dev, makeDefaultScene(), 64, 36, err, 0, VK_FORMAT_R8G8B8A8_UNORM);
  EXPECT_FALSE(r);
  EXPECT_NE(err.find("forwardFormat"), std::string::npos) << err;
  expectNoValidationErrors(*dev);
}
