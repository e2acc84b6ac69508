// The fixture of the GPU-against-CPU tests on rendered inputs (see rendered_inputs.h).
#include "rendered_inputs.h"

#include "synthetic.h"

#include "io/image_io.h"
#include "scene/default_scene.h"
#include "scene/scene_description.h"
#include "stereo.h"

#include <luster/octahedral.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <sstream>

namespace luster::test::rendered {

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

float snorm16(int16_t c) { return std::max(float(c) / 32767.0f, -1.0f); }

cpu::Vec3 decodeOctahedralRaw(float ex, float ey) {
  cpu::Vec3 n{};
  octahedral::luster_decode_octahedral(ex, ey, n[0], n[1], n[2]);
  return n;
}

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

void RenderedInputs::SetUpTestSuite() {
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

void RenderedInputs::TearDownTestSuite() {
  if (device_) vkDeviceWaitIdle(device_->device());
  if (context_) destroyContext(context_);
  context_ = nullptr;
  passes_.clear();
  GpuTest::TearDownTestSuite();
}

engine::GBufferPass* RenderedInputs::pass(SceneId id) {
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

void RenderedInputs::renderAndDispatch(const Case& c, const cpu::Settings& s, const LoadedScene& scene,
                                       engine::GBufferPass& gp, Rendered& in, engine::GpuFrameResult& gpu) {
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
  ASSERT_TRUE(engine::readbackImage(dev, targets.depth, ro, db) && engine::readbackImage(dev, targets.normal, ro, nb) &&
              engine::readbackImage(dev, targets.diffuse, ro, cb) &&
              engine::readbackImage(dev, targets.specular, ro, sb));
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

cpu::Settings RenderedInputs::settingsFor(const Case& c, const float proj[16]) {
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

Context* RenderedInputs::context_ = nullptr;
std::string RenderedInputs::contextError_, RenderedInputs::passError_, RenderedInputs::message_;
std::map<SceneId, std::unique_ptr<engine::GBufferPass>> RenderedInputs::passes_;

}  // namespace luster::test::rendered
