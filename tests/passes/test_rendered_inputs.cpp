// GPU against the CPU reference on RENDERED inputs: the cyclopean G-buffer of the default scene
// (and of engine/scene/descriptions/garage-and-spheres.json, webxr-garage + SpecularTest from
// LUSTER_ASSETS_DIR, when present) as the engine renders it, in the
// engine's own formats (D32 reversed-Z depth, R16G16_SNORM octahedral normals, B10G11R11 colour),
// dispatched directly on the G-buffer images. test_gpu_vs_cpu.cpp covers synthetic float inputs;
// this one covers what a real embedding feeds the library: triangle silhouettes, mesh-faceted
// normals, quantised normals and packed-float radiance.
//
// How the CPU reference gets the same inputs. The G-buffer targets are read back and decoded
// to exactly what the sampler returns:
//   * D32_SFLOAT: the float as stored.
//   * B10G11R11_UFLOAT: engine::unpackB10G11R11, exact (every 10/11-bit float is a float).
//   * R16G16_SNORM: e = max(c / 32767, -1) (the Vulkan SNORM rule), then the SAME octahedral decode
//     with the library's luster_decode_octahedral (luster/octahedral.h), which does NOT normalise.
//     engine::decodeToRgba uses the engine's luster_eng_oct_decode, which normalises. The slope
//     n_x / n_z and the test |n_z| >= 1e-4 |n| are scale-invariant, so normalising changes the
//     slope only by rounding (a few ulp); the test RawAndNormalisedDecodeAgree measures this on the
//     rendered normals, and the main test uses the raw decode so that both sides run the same
//     float operations.
// The library writes its layers to R32G32B32A32_SFLOAT outputs of this test (the StereoRenderer
// layers are RGBA16F, whose quantisation alone would cost ~ 60-70 dB and hide 1e-4 map errors
// behind no image error), and its debug maps to a host-visible buffer.
//
// Tolerances (the same as test_gpu_vs_cpu.cpp, and why they hold here):
//   * weights and warp maps: max |diff| <= 1e-4 — same fp32 formulas on the same decoded inputs;
//     the GPU's SNORM conversion and exp/exp2 may differ by an ulp, which moves w_c by
//     ~ ulp(g) / c_max, far below 1e-4 for the slopes where w_c is not clamped to 0 or 1.
//   * source choice identical (|diff| <= 1e-3 px) on >= 99.9 % of eye samples.
//   * images >= 50 dB PSNR on tonemapped sRGB (exposure 1).
//   * zero validation errors (GpuTest fixture).
#include "gpu_fixture.h"
#include "synthetic.h"

#include "gbuffer/gbuffer.h"
#include "io/image_io.h"
#include "scene/default_scene.h"
#include "scene/scene_description.h"
#include "stereo.h"

#include <luster/octahedral.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <map>
#include <sstream>

namespace luster::test {
namespace {

constexpr uint32_t kW = 192, kH = 108;  // output size; ss = 2 renders 384 x 216
constexpr float kZNear = 0.05f;         // as StereoRenderer
constexpr VkFormat kOut = VK_FORMAT_R32G32B32A32_SFLOAT;

enum class SceneId { Default, Garage };

struct Case {
  SceneId scene;
  float t;  // walkthrough time
  DibrMode mode;
  uint32_t steps;
  SpecularMode specular;
  uint32_t supersample;
};

std::string caseName(const Case& c) {
  std::ostringstream s;
  s << (c.scene == SceneId::Default ? "default" : "garage") << "_t" << int(std::lround(c.t * 100.0f)) << "_"
    << (c.mode == DibrMode::Fast     ? "fast"
        : c.mode == DibrMode::Search ? "search"
                                     : "exact")
    << (c.mode == DibrMode::Search ? std::to_string(c.steps) : "")
    << (c.specular == SpecularMode::Microdisparity ? "_micro" : "_onsurface") << "_ss" << c.supersample;
  return s.str();
}

/// Vulkan SNORM to float: max(c / (2^15 - 1), -1).
float snorm16(int16_t c) { return std::max(float(c) / 32767.0f, -1.0f); }

/// The library's decode (luster/octahedral.h): sign(0) = +1, not normalised.
cpu::Vec3 decodeOctahedralRaw(float ex, float ey) {
  cpu::Vec3 n{};
  octahedral::luster_decode_octahedral(ex, ey, n[0], n[1], n[2]);
  return n;
}

/// What the CPU side needs of one rendered G-buffer.
struct Rendered {
  cpu::Frame frame;                          // raw octahedral decode (what the shader computes)
  std::vector<cpu::Vec3> normalsNormalised;  // engine::decodeToRgba (normalised) for comparison
  float projection[16] = {};
  uint32_t sky = 0;  // pixels with depth 0
};

/// The scenes, loaded once per process (CPU data only).
struct LoadedScene {
  bool ok = false;
  bool missingAssets = false;  ///< the only reason a test may skip (a failed load is a failure)
  std::string why;
  engine::Scene scene;
  engine::CameraPath walk;
};

const LoadedScene& loadScene(SceneId id) {
  static std::map<SceneId, LoadedScene> cache;
  auto it = cache.find(id);
  if (it != cache.end()) return it->second;
  LoadedScene& s = cache[id];
  if (id == SceneId::Default) {
    s.ok = engine::loadAnyScene("", s.scene, s.walk, s.why);
  } else {
    // engine/scene/descriptions/garage-and-spheres.json: webxr-garage with SpecularTest's spheres,
    // which needs both glTF files from the shared assets.
    const std::filesystem::path assets(engine::assetsDir());
    for (const char* rel : {"webxr-garage/garage.gltf", "specular-test/SpecularTest.glb"}) {
      if (!std::filesystem::exists(assets / rel)) {
        s.why = "shared assets not found (" + (assets / rel).string() +
                "); set LUSTER_ASSETS_DIR to the shared/assets folder";
        s.missingAssets = true;
        return s;
      }
    }
    const std::string desc = std::string(LUSTER_SOURCE_DIR) + "/engine/scene/descriptions/garage-and-spheres.json";
    s.ok = engine::loadAnyScene(desc, s.scene, s.walk, s.why);
    if (!s.ok) s.why = "loading " + desc + " failed: " + s.why;
  }
  return s;
}

class RenderedInputs : public GpuTest {
 protected:
  static void SetUpTestSuite() {
    GpuTest::SetUpTestSuite();
    if (!device_) return;
    // One pass context per suite for the G-buffer's own formats, float outputs.
    engine::GBufferPass* probe = pass(SceneId::Default);
    if (!probe) return;
    ContextDesc cd;
    cd.physicalDevice = device_->physicalDevice();
    cd.device = device_->device();
    cd.maxInputWidth = 2 * kW;
    cd.maxInputHeight = 2 * kH;
    cd.depthFormat = engine::GBufferPass::kDepthFormat;
    cd.normalFormat = engine::GBufferPass::kNormalFormat;
    cd.normalEncoding = NormalEncoding::Octahedral;
    cd.colorFormat = probe->radianceFormat();
    cd.outputFormat = kOut;
    cd.maxDisparityPx = 128.0f;
    cd.onMessage = [](Result, const char* m, void*) { message_ = m; };
    const Result r = createContext(cd, &context_);
    if (r != Result::Success) {
      contextError_ = std::string("createContext: ") + toString(r) + ": " + message_;
      context_ = nullptr;
    }
  }
  static void TearDownTestSuite() {
    if (device_) vkDeviceWaitIdle(device_->device());
    if (context_) destroyContext(context_);
    context_ = nullptr;
    passes_.clear();
    GpuTest::TearDownTestSuite();
  }

  /// The G-buffer pass of a scene (created once per suite), nullptr when the scene is missing.
  static engine::GBufferPass* pass(SceneId id) {
    auto it = passes_.find(id);
    if (it != passes_.end()) return it->second.get();
    const LoadedScene& s = loadScene(id);
    std::unique_ptr<engine::GBufferPass> p;
    if (s.ok) {
      std::string err;
      p = engine::GBufferPass::create(*device_, s.scene, err);
      if (!p) passError_ = err;
    }
    return (passes_[id] = std::move(p)).get();
  }

  /// Renders the G-buffer at (W_in, H_in) for walkthrough time t, dispatches the library on it in
  /// the same command buffer and reads back both the G-buffer and the library's outputs.
  void renderAndDispatch(const Case& c, const cpu::Settings& s, const LoadedScene& scene, engine::GBufferPass& gp,
                         Rendered& in, engine::GpuFrameResult& gpu) {
    const uint32_t wi = kW * c.supersample, hi = kH * c.supersample, n = wi * hi;
    engine::Device& dev = *device_;
    engine::GBufferTargets targets = gp.createTargets(wi, hi);
    const engine::ViewParams view = engine::cyclopeanView(scene.walk, c.t, wi, hi, kZNear);
    std::memcpy(in.projection, &view.projection[0][0], sizeof(in.projection));

    engine::Image outs[4];
    for (engine::Image& o : outs)
      o = engine::createImage(dev, kW, kH, kOut, VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT);
    engine::Buffer debug = engine::createBuffer(dev, debugMapsSize(wi, hi), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, true);

    DispatchDesc d;
    d.supersample = c.supersample;
    d.depth = {targets.depth.view, targets.depth.format, wi, hi};
    d.normal = {targets.normal.view, targets.normal.format, wi, hi};
    d.diffuse = {targets.diffuse.view, targets.diffuse.format, wi, hi};
    d.specular = {targets.specular.view, targets.specular.format, wi, hi};
    for (int i = 0; i < 4; ++i) d.outputs[i] = {outs[i].view, kOut, kW, kH};
    engine::applyReferenceSettings(s, d);
    d.form = OutputForm::Layers;
    d.encoding = OutputEncoding::Linear;
    d.debugMaps = debug.buffer;

    message_.clear();
    const VariantDesc variant = variantOf(d);
    Result result = createVariants(context_, &variant, 1);
    ASSERT_EQ(result, Result::Success) << message_;
    const double ms = dev.submitAndWait([&](VkCommandBuffer cmd) {
      gp.record(cmd, targets, view);
      for (engine::Image& o : outs) {
        engine::imageBarrier(cmd, o, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_GENERAL,
                             VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_NONE,
                             VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
      }
      d.commandBuffer = cmd;
      result = recordDispatch(context_, d);
      // The outputs are read back next (copies, then the host).
      engine::memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                            VK_PIPELINE_STAGE_2_HOST_BIT | VK_PIPELINE_STAGE_2_COPY_BIT,
                            VK_ACCESS_2_HOST_READ_BIT | VK_ACCESS_2_TRANSFER_READ_BIT);
    });
    ASSERT_EQ(result, Result::Success) << message_;
    ASSERT_GE(ms, 0.0) << "submit failed";

    // Outputs, debug maps, statistics.
    gpu.width = kW;
    gpu.height = kH;
    gpu.outputs.assign(4, {});
    for (int i = 0; i < 4; ++i) {
      std::vector<uint8_t> bytes;
      ASSERT_TRUE(engine::readbackImage(dev, outs[i], VK_IMAGE_LAYOUT_GENERAL, bytes));
      gpu.outputs[size_t(i)].resize(size_t(kW) * kH);
      ASSERT_EQ(bytes.size(), gpu.outputs[size_t(i)].size() * sizeof(cpu::Vec4));
      std::memcpy(gpu.outputs[size_t(i)].data(), bytes.data(), bytes.size());
    }
    gpu.debug.resize(debugMapsSize(wi, hi) / sizeof(float));
    std::memcpy(gpu.debug.data(), debug.mapped, gpu.debug.size() * sizeof(float));
    ASSERT_EQ(readStatistics(context_, &gpu.statistics), Result::Success);

    // The G-buffer as the sampler sees it.
    std::vector<uint8_t> db, nb, cb, sb;
    const VkImageLayout ro = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
    ASSERT_TRUE(
        engine::readbackImage(dev, targets.depth, ro, db) && engine::readbackImage(dev, targets.normal, ro, nb) &&
        engine::readbackImage(dev, targets.diffuse, ro, cb) && engine::readbackImage(dev, targets.specular, ro, sb));
    std::string err;
    engine::FloatImage depth, normal, diffuse, specular;
    ASSERT_TRUE(engine::decodeToRgba(targets.depth.format, wi, hi, db, depth, err)) << err;
    ASSERT_TRUE(engine::decodeToRgba(targets.normal.format, wi, hi, nb, normal, err)) << err;
    ASSERT_TRUE(engine::decodeToRgba(targets.diffuse.format, wi, hi, cb, diffuse, err)) << err;
    ASSERT_TRUE(engine::decodeToRgba(targets.specular.format, wi, hi, sb, specular, err)) << err;
    ASSERT_EQ(nb.size(), size_t(n) * 4);
    cpu::Frame& f = in.frame;
    f.width = wi;
    f.height = hi;
    f.depth.resize(n);
    f.normal.resize(n);
    f.diffuse.resize(n);
    f.specular.resize(n);
    in.normalsNormalised.resize(n);
    in.sky = 0;
    for (uint32_t i = 0; i < n; ++i) {
      f.depth[i] = depth.pixels[size_t(i) * 4];
      in.sky += f.depth[i] == 0.0f ? 1 : 0;
      int16_t e[2];
      std::memcpy(e, nb.data() + size_t(i) * 4, 4);
      f.normal[i] = decodeOctahedralRaw(snorm16(e[0]), snorm16(e[1]));
      in.normalsNormalised[i] = {normal.pixels[size_t(i) * 4], normal.pixels[size_t(i) * 4 + 1],
                                 normal.pixels[size_t(i) * 4 + 2]};
      for (int ch = 0; ch < 4; ++ch) {
        f.diffuse[i][size_t(ch)] = diffuse.pixels[size_t(i) * 4 + size_t(ch)];
        f.specular[i][size_t(ch)] = specular.pixels[size_t(i) * 4 + size_t(ch)];
      }
    }

    for (engine::Image& o : outs) engine::destroyImage(dev, o);
    engine::destroyBuffer(dev, debug);
    gp.destroyTargets(targets);
  }

  static cpu::Settings settingsFor(const Case& c, const float proj[16]) {
    cpu::Settings s = defaultSettings(proj);
    s.mode = c.mode;
    s.searchSteps = c.steps;
    s.specular = c.specular;
    s.supersample = c.supersample;
    // Larger than a human interaxial (0.065 m) so that, at 192 px, disparities of several pixels,
    // disocclusions and wide tile ranges occur; the zero-parallax plane in the middle of the room.
    s.stereo.interaxial = 0.25f;
    s.stereo.zeroParallaxDistance = 3.0f;
    // c_max 0.1 instead of the paper's 0.03 (per output px): at 192 px a sphere needs a radius of
    // more than 1 / c_max px for 0 < w_c < 1, so with 0.03 w_c is 0 or 1 almost everywhere and
    // its comparison would be one of 0s and 1s. 0.1 gives partial w_c on spheres > 10 px across.
    s.stereo.microdisparity.cmax = 0.1f;
    // One raising and one lowering constraint (output px), so w_a is exercised away from 1.
    s.constraints = {{0.3f * kW, 0.55f * kH, 1.0f, 2e-3f}, {0.72f * kW, 0.5f * kH, -1.5f, 1.5e-3f}};
    s.normalFormat = engine::GBufferPass::kNormalFormat;  // the curvature noise floor of the G-buffer's normals
    return s;
  }

  static Context* context_;
  static std::string contextError_, passError_, message_;
  static std::map<SceneId, std::unique_ptr<engine::GBufferPass>> passes_;
};

Context* RenderedInputs::context_ = nullptr;
std::string RenderedInputs::contextError_, RenderedInputs::passError_, RenderedInputs::message_;
std::map<SceneId, std::unique_ptr<engine::GBufferPass>> RenderedInputs::passes_;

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
