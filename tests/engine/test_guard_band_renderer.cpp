// StereoSettings::guardBandPx on the default scene, under the validation layer:
//   * the widened projection keeps the focal length in pixels: the band-less cyclopean G-buffer is
//     the middle of the banded one (same rays through the same pixel centres);
//   * the eyes away from the screen edges are the band-less eyes (the band only adds content the
//     border disocclusions can use), while the borders differ;
//   * the peers ignore the band (bit for bit), and a band above create()'s maximum is refused.
#include "engine_test_util.h"
#include "stereo_test_util.h"

#include "scene/default_scene.h"
#include "stereo/stereo_renderer.h"

#include <cmath>
#include <cstring>

using namespace luster;
using namespace luster::engine;
using namespace luster::test;

namespace {

constexpr uint32_t kW = 192, kH = 108, kGuard = 16;

bool render(Device& dev, StereoRenderer& r, Method m, uint32_t guard, std::vector<float> out[4]) {
  StereoSettings s;
  s.guardBandPx = guard;
  return renderWalkthroughLayers(dev, r, m, s, out);
}

std::vector<float> readDepth(Device& dev, const Image& depth) {
  std::vector<uint8_t> bytes;
  if (!readbackImage(dev, depth, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, bytes)) return {};
  std::vector<float> d(bytes.size() / 4);
  std::memcpy(d.data(), bytes.data(), d.size() * 4);
  return d;
}

}  // namespace

TEST(GuardBandRenderer, BandLessGBufferIsTheMiddleOfTheBandedOne) {
  auto dev = makeValidatedDevice();
  ASSERT_TRUE(dev);
  {
    std::string err;
    auto r = StereoRenderer::create(*dev, makeDefaultScene(), kW, kH, err, kGuard);
    ASSERT_TRUE(r) << err;
    std::vector<float> banded[4], plain[4];
    ASSERT_TRUE(render(*dev, *r, Method::Performance, kGuard, banded));
    const std::vector<float> wide = readDepth(*dev, r->cyclopean(1, kGuard).depth);
    ASSERT_TRUE(render(*dev, *r, Method::Performance, 0, plain));
    const std::vector<float> narrow = readDepth(*dev, r->cyclopean(1).depth);
    ASSERT_EQ(wide.size(), size_t(kW + 2 * kGuard) * kH);
    ASSERT_EQ(narrow.size(), size_t(kW) * kH);
    // The same rays: depths equal up to fp32 rounding of the scaled matrix (1e-5 relative), except
    // where a triangle edge passes a pixel centre within that rounding (<= 0.5 % of the pixels).
    size_t same = 0;
    for (uint32_t y = 0; y < kH; ++y) {
      for (uint32_t x = 0; x < kW; ++x) {
        const float a = wide[size_t(y) * (kW + 2 * kGuard) + x + kGuard], b = narrow[size_t(y) * kW + x];
        same += std::fabs(a - b) <= 1e-5f * std::fmax(std::fabs(b), 1e-3f) ? 1 : 0;
      }
    }
    EXPECT_GE(double(same), 0.995 * double(kW) * kH) << same << " of " << kW * kH;

    // The eyes: identical (to the same tolerance) away from the borders, different at the left border
    // of the left eye (the band's content instead of the fill).
    const uint32_t margin = 48;  // beyond the default rig's largest |disparity| here plus the scan's reach
    size_t interiorSame = 0, interior = 0, borderDiffer = 0;
    for (uint32_t y = 0; y < kH; ++y) {
      for (uint32_t x = 0; x < kW; ++x) {
        const size_t i = (size_t(y) * kW + x) * 4;
        const bool eq = std::fabs(banded[0][i] - plain[0][i]) <= 2e-3f * std::fmax(1.0f, std::fabs(plain[0][i]));
        if (x >= margin && x + margin < kW) {
          interior++;
          interiorSame += eq ? 1 : 0;
        } else if (x < 4) {
          borderDiffer += eq ? 0 : 1;
        }
      }
    }
    EXPECT_GE(double(interiorSame), 0.995 * double(interior)) << interiorSame << " of " << interior;
    EXPECT_GT(borderDiffer, 0u);  // the band changed what the left border shows
  }
  expectNoValidationErrors(*dev);
}

TEST(GuardBandRenderer, PeersIgnoreTheBandAndTooWideIsRefused) {
  auto dev = makeValidatedDevice();
  ASSERT_TRUE(dev);
  {
    std::string err;
    auto r = StereoRenderer::create(*dev, makeDefaultScene(), kW, kH, err, kGuard);
    ASSERT_TRUE(r) << err;
    std::vector<float> a[4], b[4];
    ASSERT_TRUE(render(*dev, *r, Method::PeerCryEngine, kGuard, a));
    ASSERT_TRUE(render(*dev, *r, Method::PeerCryEngine, 0, b));
    for (int i = 0; i < 4; ++i) EXPECT_EQ(a[i], b[i]) << "layer " << i;

    StereoSettings s;
    s.guardBandPx = kGuard + 8;
    bool ok = true;
    const CameraPath path = defaultWalkthrough();
    dev->submitAndWait([&](VkCommandBuffer cmd) {
      ok = r->record(cmd, Method::Performance, path.at(0.14f).world(), path.yfov, s, err);
    });
    EXPECT_FALSE(ok);
    EXPECT_NE(err.find("guardBandPx"), std::string::npos) << err;
  }
  expectNoValidationErrors(*dev);
}
