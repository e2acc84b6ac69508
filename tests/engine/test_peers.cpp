// The benchmark's peers (engine/stereo/peer_reproject.h): the GPU passes against the plain C++
// reference (engine/stereo/peer_reference.cpp) on small synthetic G-buffers, and the properties the
// methods have by construction: zero parallax everywhere gives the centre view, the identity method
// is the centre view bit for bit, and CryENGINE's min-depth dilation stretches the foreground into
// the disocclusion beside a step edge (what its publication says instead of hole filling).
//
// Synthetic frames use R32_SFLOAT depth and RGBA32F colours and outputs, so nothing is rounded by
// storage: GPU and CPU run the same float formulas and agree to 1e-4 per channel on every pixel
// (measured differences are float-rounding sized, ~1e-6). The colours ramp by 1/64 per pixel along
// x, so one pixel of difference in a chosen source would be 150 times the tolerance.
#include "engine_test_util.h"

#include "scene/default_scene.h"
#include "stereo/peer_reference.h"
#include "stereo/stereo_renderer.h"

#include <glm/gtc/type_ptr.hpp>

#include <cmath>
#include <cstring>

using namespace luster;
using namespace luster::engine;
using namespace luster::test;

namespace {

constexpr uint32_t kW = 64, kH = 16;
constexpr float kZnear = 0.05f;

// m00 = 1 (yfov = 2 atan(1/4), aspect 4), so f_px = W / 2 = 32 and with b = 0.5 the disparity scale
// is 8 px per unit of 1/z; z_c = 2. Then z = 1 -> d = +4 px, z = 2 -> 0, z = 8 -> -3 px.
struct Rig {
  glm::mat4 proj = perspectiveReversedZ(2.0f * std::atan(0.25f), 4.0f, kZnear);
  StereoParams stereo;
  Rig() {
    stereo.interaxial = 0.5f;
    stereo.zeroParallaxDistance = 2.0f;
  }
};

float depthAt(float z) { return kZnear / z; }

PeerFrame emptyFrame() {
  PeerFrame f;
  f.width = kW;
  f.height = kH;
  const size_t n = size_t(kW) * kH;
  f.depth.assign(n, depthAt(8.0f));
  f.diffuse.assign(n, PeerRgba{});
  for (auto& s : f.specular) s.assign(n, PeerRgba{});
  return f;
}

// Rows with foreground (z = 1), zero-parallax (z = 2) and background (z = 8) spans at row-dependent
// places; colours ramp along x, and the two eyes' specular differ (as per-eye warped specular does).
PeerFrame steppedFrame() {
  PeerFrame f = emptyFrame();
  for (uint32_t y = 0; y < kH; ++y) {
    for (uint32_t x = 0; x < kW; ++x) {
      const size_t i = size_t(y) * kW + x;
      const uint32_t fg0 = 10 + y, fg1 = 22 + y / 2, mid0 = 40 - y / 3, mid1 = 52;
      if (x >= fg0 && x < fg1) f.depth[i] = depthAt(1.0f);
      if (x >= mid0 && x < mid1) f.depth[i] = depthAt(2.0f);
      const float u = float(x) / 64.0f, v = float(y) / 16.0f;
      f.diffuse[i] = {u, v, 0.25f + 0.5f * float(x % 3), 1.0f};
      f.specular[0][i] = {0.5f * u, 0.1f, v, 1.0f};
      f.specular[1][i] = {0.1f, 0.75f * u, 1.0f - v, 1.0f};
    }
  }
  return f;
}

/// Runs the GPU peer passes on `f` and reads the four outputs (or the two composites).
struct GpuPeers {
  Device& dev;
  std::unique_ptr<PeerReprojectPass> pass;
  Image depth, diffuse, specular[2], out[4];

  explicit GpuPeers(Device& d) : dev(d) {
    std::string err;
    pass = PeerReprojectPass::create(dev, err);
    EXPECT_TRUE(pass) << err;
    const VkImageUsageFlags in = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    depth = createImage(dev, kW, kH, VK_FORMAT_R32_SFLOAT, in);
    diffuse = createImage(dev, kW, kH, VK_FORMAT_R32G32B32A32_SFLOAT, in);
    for (Image& s : specular) s = createImage(dev, kW, kH, VK_FORMAT_R32G32B32A32_SFLOAT, in);
    for (Image& o : out)
      o = createImage(dev, kW, kH, VK_FORMAT_R32G32B32A32_SFLOAT,
                      VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT);
  }
  ~GpuPeers() {
    for (Image* i : {&depth, &diffuse, &specular[0], &specular[1], &out[0], &out[1], &out[2], &out[3]})
      destroyImage(dev, *i);
  }

  bool run(const PeerFrame& f, const Rig& rig, PeerKind kind, bool pair, std::vector<PeerRgba> result[4]) {
    if (!pass) return false;
    if (!uploadImage(dev, depth, f.depth.data(), f.depth.size() * sizeof(float)) ||
        !uploadImage(dev, diffuse, f.diffuse.data(), f.diffuse.size() * sizeof(PeerRgba)) ||
        !uploadImage(dev, specular[0], f.specular[0].data(), f.specular[0].size() * sizeof(PeerRgba)) ||
        !uploadImage(dev, specular[1], f.specular[1].data(), f.specular[1].size() * sizeof(PeerRgba)))
      return false;
    PeerDispatch pd;
    pd.kind = kind;
    pd.stereoPair = pair;
    pd.width = kW;
    pd.height = kH;
    pd.depth = {depth.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    pd.diffuse = {diffuse.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    for (int e = 0; e < 2; ++e) pd.specular[e] = {specular[e].view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    for (int i = 0; i < 4; ++i) pd.outputs[i] = out[i].view;
    std::memcpy(pd.projection, glm::value_ptr(rig.proj), sizeof(pd.projection));
    pd.rig = rig.stereo;
    std::string err;
    bool ok = false;
    const double ms = dev.submitAndWait([&](VkCommandBuffer cmd) {
      for (Image& o : out)
        imageBarrier(cmd, o, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
                     VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
      ok = pass->record(cmd, pd, err);
      for (Image& o : out)
        imageBarrier(cmd, o, VK_IMAGE_LAYOUT_GENERAL, VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                     VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                     VK_ACCESS_2_TRANSFER_READ_BIT);
    });
    EXPECT_TRUE(ok) << err;
    if (ms < 0.0 || !ok) return false;
    for (int i = 0; i < (pair ? 2 : 4); ++i) {
      std::vector<uint8_t> bytes;
      if (!readbackImage(dev, out[i], VK_IMAGE_LAYOUT_GENERAL, bytes)) return false;
      result[i].resize(size_t(kW) * kH);
      std::memcpy(result[i].data(), bytes.data(), result[i].size() * sizeof(PeerRgba));
    }
    return true;
  }
};

double maxDiff(const std::vector<PeerRgba>& a, const std::vector<PeerRgba>& b) {
  double m = 0.0;
  for (size_t i = 0; i < a.size(); ++i)
    for (size_t c = 0; c < 4; ++c) m = std::max(m, double(std::fabs(a[i][c] - b[i][c])));
  return m;
}

PeerConstants constantsOf(const Rig& rig) {
  PeerConstants k;
  std::string err;
  EXPECT_TRUE(derivePeerConstants(glm::value_ptr(rig.proj), DepthConvention::ReversedZ, rig.stereo, 128.0f, kW, k, err))
      << err;
  return k;
}

const PeerKind kKinds[] = {PeerKind::CryEngine, PeerKind::Insomniac16};
const char* name(PeerKind k) { return k == PeerKind::CryEngine ? "cryengine" : "insomniac16"; }

}  // namespace

TEST(Peers, DisparityIsTheLibraryGeometry) {
  // The rig above: d = 8 px * (1/z - 1/2), the analytic values of luster/passes.h.
  const Rig rig;
  const PeerConstants k = constantsOf(rig);
  EXPECT_NEAR(peerDisparity(k, depthAt(1.0f)), 4.0f, 1e-5f);
  EXPECT_NEAR(peerDisparity(k, depthAt(2.0f)), 0.0f, 1e-5f);
  EXPECT_NEAR(peerDisparity(k, depthAt(8.0f)), -3.0f, 1e-5f);
  EXPECT_NEAR(peerDisparity(k, 1.0f), 128.0f, 0.0f) << "the near plane is clamped to maxDisparityPx";
  EXPECT_NEAR(peerDisparity(k, NAN), -4.0f, 1e-5f) << "non-finite depth is the far plane";
}

TEST(Peers, GpuMatchesTheCpuReference) {
  auto dev = makeValidatedDevice();
  ASSERT_TRUE(dev);
  {
    GpuPeers gpu(*dev);
    const Rig rig;
    const PeerConstants k = constantsOf(rig);
    const PeerFrame f = steppedFrame();
    for (PeerKind kind : kKinds) {
      SCOPED_TRACE(name(kind));
      std::vector<PeerRgba> cpu[4], layers[4], pair[4];
      peerReproject(kind, f, k, cpu);
      ASSERT_TRUE(gpu.run(f, rig, kind, false, layers));
      for (int i = 0; i < 4; ++i) EXPECT_LE(maxDiff(layers[i], cpu[i]), 1e-4) << "layer " << i;
      // The pair form writes D + S of the same sources.
      ASSERT_TRUE(gpu.run(f, rig, kind, true, pair));
      for (int e = 0; e < 2; ++e) {
        std::vector<PeerRgba> sum = cpu[e];
        for (size_t p = 0; p < sum.size(); ++p)
          for (size_t c = 0; c < 3; ++c) sum[p][c] += cpu[2 + e][p][c];
        EXPECT_LE(maxDiff(pair[e], sum), 1e-4) << "composite " << e;
      }
      // The reference is not trivially the centre view: the step edges move the image.
      EXPECT_GT(maxDiff(cpu[0], f.diffuse), 0.1);
    }
  }
  expectNoValidationErrors(*dev);
}

TEST(Peers, ZeroParallaxPlaneGivesTheCentreView) {
  // Every pixel at z_c: d = 0 up to the float rounding of depth (|d| < 1e-5 px), so each eye's
  // source is its own pixel and its one fetch returns the centre texel (1e-5 covers the blend weight).
  auto dev = makeValidatedDevice();
  ASSERT_TRUE(dev);
  {
    GpuPeers gpu(*dev);
    const Rig rig;
    PeerFrame f = steppedFrame();
    std::fill(f.depth.begin(), f.depth.end(), depthAt(rig.stereo.zeroParallaxDistance));
    for (PeerKind kind : kKinds) {
      SCOPED_TRACE(name(kind));
      std::vector<PeerRgba> out[4], cpu[4];
      ASSERT_TRUE(gpu.run(f, rig, kind, false, out));
      peerReproject(kind, f, constantsOf(rig), cpu);
      for (int e = 0; e < 2; ++e) {
        EXPECT_LE(maxDiff(out[e], f.diffuse), 1e-5) << "diffuse eye " << e;
        EXPECT_LE(maxDiff(out[2 + e], f.specular[e]), 1e-5) << "specular eye " << e;
        EXPECT_LE(maxDiff(cpu[e], f.diffuse), 1e-5) << "CPU diffuse eye " << e;
      }
    }
  }
  expectNoValidationErrors(*dev);
}

TEST(Peers, CryEngineDilationStretchesTheForegroundIntoTheDisocclusion) {
  // One step edge per row: foreground (red, z = 1, d = +4) for x < 32, background (blue, z = 8,
  // d = -3) beyond. In the right eye (g = -1) the foreground ends at x = 31 - 4 = 27 and the
  // background starts at 32 + 3 = 35: pixels 28..34 are a disocclusion a correct warp fills with
  // background. CryENGINE has no hole filling: its taps at x + {2, 2.64, 4, 4.4} px still see the
  // foreground and take its parallax, so the foreground's colour reaches into the gap.
  auto dev = makeValidatedDevice();
  ASSERT_TRUE(dev);
  {
    GpuPeers gpu(*dev);
    const Rig rig;
    PeerFrame f = emptyFrame();
    for (uint32_t y = 0; y < kH; ++y) {
      for (uint32_t x = 0; x < kW; ++x) {
        const size_t i = size_t(y) * kW + x;
        const bool fg = x < 32;
        f.depth[i] = depthAt(fg ? 1.0f : 8.0f);
        f.diffuse[i] = fg ? PeerRgba{1, 0, 0, 1} : PeerRgba{0, 0, 1, 1};
      }
    }
    std::vector<PeerRgba> out[4];
    ASSERT_TRUE(gpu.run(f, rig, PeerKind::CryEngine, false, out));
    for (uint32_t y = 0; y < kH; ++y) {
      int foreground = 0, intoGap = 0;
      for (uint32_t x = 0; x < kW; ++x) {
        const bool red = out[1][size_t(y) * kW + x][0] == 1.0f && out[1][size_t(y) * kW + x][2] == 0.0f;
        foreground += red ? 1 : 0;
        intoGap += red && x >= 28 && x <= 34 ? 1 : 0;
      }
      // The truth has 28 foreground pixels in this row (x = 0..27).
      EXPECT_GT(foreground, 28) << "row " << y;
      EXPECT_GE(intoGap, 3) << "row " << y << ": the foreground is stretched at least 3 px into the gap";
    }
  }
  expectNoValidationErrors(*dev);
}

TEST(Peers, IdentityMethodIsTheCentreViewExactly) {
  // Method::Identity shows the cyclopean G-buffer's layers to both eyes. B10G11R11 values are
  // exactly representable in RGBA16F (same exponent range, fewer mantissa bits), so the layers
  // equal the G-buffer bit for bit, alpha 1.
  auto dev = makeValidatedDevice();
  ASSERT_TRUE(dev);
  {
    constexpr uint32_t w = 160, h = 90;
    const Scene scene = makeDefaultScene();
    const CameraPath path = defaultWalkthrough();
    std::string err;
    auto r = StereoRenderer::create(*dev, scene, w, h, err);
    ASSERT_TRUE(r) << err;
    StereoSettings s;
    s.form = OutputForm::Layers;
    bool ok = false;
    ASSERT_GE(dev->submitAndWait([&](VkCommandBuffer cmd) {
      ok = r->record(cmd, Method::Identity, path.at(0.3f).world(), path.yfov, s, err);
    }),
              0.0);
    ASSERT_TRUE(ok) << err;
    std::vector<float> layers[4];
    ASSERT_TRUE(r->readLayers(layers));
    GBufferTargets& g = r->cyclopean(1);
    FloatImage centre[2];
    const Image* src[2] = {&g.diffuse, &g.specular};
    for (int l = 0; l < 2; ++l) {
      std::vector<uint8_t> bytes;
      ASSERT_TRUE(readbackImage(*dev, *src[l], VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, bytes));
      ASSERT_TRUE(decodeToRgba(src[l]->format, w, h, bytes, centre[l], err)) << err;
    }
    size_t nonBlack = 0;
    for (int i = 0; i < 4; ++i) {
      const std::vector<float>& c = centre[i / 2].pixels;
      size_t bad = 0;
      for (size_t p = 0; p < size_t(w) * h; ++p) {
        for (size_t ch = 0; ch < 3; ++ch) bad += layers[i][p * 4 + ch] == c[p * 4 + ch] ? 0 : 1;
        bad += layers[i][p * 4 + 3] == 1.0f ? 0 : 1;
        nonBlack += c[p * 4] > 0.0f ? 1 : 0;
      }
      EXPECT_EQ(bad, 0u) << "layer " << i;
    }
    EXPECT_GT(nonBlack, size_t(w) * h) << "the frame shows the scene, not an empty image";
  }
  expectNoValidationErrors(*dev);
}
