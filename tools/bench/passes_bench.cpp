// luster-passes-bench: the pass library alone on a rendered cyclopean G-buffer.
//
// Renders the cyclopean G-buffer of a walkthrough frame once, then times each library variant's
// dispatch (compute timestamps, DispatchDesc::timestamps) in rotation within one process, several
// repeats per frame, and reports medians, spread and the ratio to the copy floor. No raster work is
// inside the timed interval, so the per-pass split is reliable on lavapipe.
// The *-depth variants run the same dispatch on a second context that declares the per-eye depth
// outputs (ContextDesc::depthOutputFormat): their ratio to the plain variant is the output's cost.
// The *-b10g11r11 variants write B10G11R11 outputs, the *-px1 variants run `prepare` one pixel per
// invocation (ContextDesc::preparePixelsPerInvocation = 1, what GPUs get), each on a context of its own.
#include "passes_bench.h"

#include "scene/scene_description.h"
#include "stereo/stereo_renderer.h"
#include "vk/device.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <initializer_list>
#include <string>
#include <vector>

using namespace luster;
using namespace luster::engine;
using namespace luster::passes_bench;

namespace {

struct Variant {
  std::string name;
  DibrMode mode;
  uint32_t steps;
  SpecularMode specular;
  uint32_t ss;
  float interaxial;  // < 0: the rig's
  bool firstPerson;  // the first-person layer on (a held-tool mask, DispatchDesc::firstPerson's defaults)
  std::vector<double> total, pass[3], cpu;
  bool statistics = true;  // false: on a second context made with ContextDesc::statistics = false
  bool depth = false;      // writes the per-eye depth outputs (a context that declares them)
  bool b10g11r11 = false;  // writes B10G11R11 outputs (a context that declares them): the stores' cost
  bool px1 = false;        // prepare one pixel per invocation (ContextDesc::preparePixelsPerInvocation = 1)
};

// A context for the renderer's G-buffer and layer formats (read off its targets), inputs up to
// twice the output size (the supersampled variants).
ContextDesc rendererContextDesc(const Device& dev, StereoRenderer& renderer, uint32_t width, uint32_t height) {
  const GBufferTargets& g = renderer.cyclopean(1);
  ContextDesc cd;
  cd.physicalDevice = dev.physicalDevice();
  cd.device = dev.device();
  cd.maxInputWidth = 2 * width;
  cd.maxInputHeight = 2 * height;
  cd.depthFormat = g.depth.format;
  cd.normalFormat = g.normal.format;
  cd.colorFormat = g.diffuse.format;
  cd.outputFormat = renderer.layer(0).format;
  return cd;
}

// A context of the bench's own, destroyed with its owner (after the last submitAndWait: the device
// is idle by then).
struct OwnedContext {
  Context* ctx = nullptr;
  OwnedContext() = default;
  OwnedContext(const OwnedContext&) = delete;
  OwnedContext& operator=(const OwnedContext&) = delete;
  ~OwnedContext() { destroyContext(ctx); }
};

// Creates `out` from `cd`; false (message naming `what` printed) on failure.
bool makeContext(const ContextDesc& cd, const char* what, OwnedContext& out) {
  if (createContext(cd, &out.ctx) == Result::Success) return true;
  std::fprintf(stderr, "luster-passes-bench: creating the %s context failed\n", what);
  return false;
}

// A pair of W x H storage images of `format` (one per eye), moved to GENERAL for compute writes.
void makeStorageImages(Device& dev, uint32_t width, uint32_t height, VkFormat format, Image (&out)[2]) {
  for (Image& im : out) im = createImage(dev, width, height, format, VK_IMAGE_USAGE_STORAGE_BIT);
  dev.submitAndWait([&](VkCommandBuffer cmd) {
    for (Image& im : out)
      imageBarrier(cmd, im, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_2_NONE,
                   VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
  });
}

}  // namespace

int main(int argc, char** argv) {
  std::string scenePath, filter, environmentPath;
  uint32_t width = 1280, height = 720;
  int frames = 3, repeats = 3;
  bool gbufferOnly = false, formats = false;
  DevicePreference pref = DevicePreference::Auto;
  const char* usage =
      "usage: luster-passes-bench [--scene F] [--environment F.hdr|F.exr] [--size WxH] [--frames N] [--repeats N] "
      "[--only SUBSTR] [--device cpu|gpu] [--gbuffer] [--formats]\n"
      "  --gbuffer  time the cyclopean G-buffer instead, with and without its roughness target, in rotation\n"
      "  --formats  time whole stereo frames instead (two-view-render, one-view-gbuffer, copy-floor, exact\n"
      "             on-surface, exact + microdisparity), RGBA16F and B10G11R11 layers, all in rotation\n";
  auto fail = [&](const std::string& why) {
    std::fprintf(stderr, "luster-passes-bench: %s\n%s", why.c_str(), usage);
    return 2;
  };
  auto count = [](const std::string& v, int& out) {
    char* end = nullptr;
    const long n = std::strtol(v.c_str(), &end, 10);
    if (!end || *end || n < 1 || n > 1000) return false;
    out = int(n);
    return true;
  };
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      std::fputs(usage, stdout);
      return 0;
    }
    if (a == "--gbuffer" || a == "--formats") {
      (a == "--gbuffer" ? gbufferOnly : formats) = true;
      continue;
    }
    if (i + 1 >= argc) return fail(a + " needs a value");
    const std::string v = argv[++i];
    if (a == "--scene") {
      scenePath = v;
    } else if (a == "--environment") {
      environmentPath = v;
    } else if (a == "--size") {
      unsigned w = 0, h = 0;
      char extra = 0;
      if (std::sscanf(v.c_str(), "%ux%u%c", &w, &h, &extra) != 2 || w < 8 || h < 8 || w > 4096 || h > 4096)
        return fail("--size must be WxH with sides in 8..4096");
      width = w;
      height = h;
    } else if (a == "--frames") {
      if (!count(v, frames)) return fail("--frames must be an integer in 1..1000");
    } else if (a == "--repeats") {
      if (!count(v, repeats)) return fail("--repeats must be an integer in 1..1000");
    } else if (a == "--only") {
      filter = v;
    } else if (a == "--device") {
      if (v != "cpu" && v != "gpu") return fail("--device must be cpu or gpu");
      pref = v == "cpu" ? DevicePreference::Cpu : DevicePreference::Gpu;
    } else {
      return fail("unknown option '" + a + "'");
    }
  }
  std::string error;
  Scene scene;
  CameraPath path;
  std::vector<std::string> warnings;
  if (!loadAnyScene(scenePath, scene, path, error, &warnings)) {
    std::fprintf(stderr, "luster-passes-bench: %s\n", error.c_str());
    return 1;
  }
  if (!environmentPath.empty()) setEnvironmentFile(scene, environmentPath);
  const size_t warningCount = printSceneWarnings("luster-passes-bench", warnings);
  DeviceOptions dopt;
  dopt.preference = pref;
  auto dev = Device::create(dopt, error);
  if (!dev) {
    std::fprintf(stderr, "luster-passes-bench: %s\n", error.c_str());
    return 1;
  }
  if (formats) {
    std::printf("luster-passes-bench --formats: %s, device %s, %zu loader warnings\n",
                scenePath.empty() ? "default" : scenePath.c_str(), dev->name().c_str(), warningCount);
    return benchFormats(*dev, scene, path, width, height, frames, repeats) ? 0 : 1;
  }
  auto renderer = StereoRenderer::create(*dev, scene, width, height, error);
  if (!renderer) {
    std::fprintf(stderr, "luster-passes-bench: %s\n", error.c_str());
    return 1;
  }
  if (gbufferOnly) return benchGBuffer(*dev, *renderer, path, frames, repeats) ? 0 : 1;
  std::vector<Variant> vs = {
      {"copy-floor", DibrMode::CopyFloor, 1, SpecularMode::OnSurface, 1, -1, false, {}, {}},
      {"fast-on-surface", DibrMode::Fast, 1, SpecularMode::OnSurface, 1, -1, false, {}, {}},
      {"fast-microdisparity", DibrMode::Fast, 1, SpecularMode::Microdisparity, 1, -1, false, {}, {}},
      {"search8-microdisparity", DibrMode::Search, 8, SpecularMode::Microdisparity, 1, -1, false, {}, {}},
      {"exact-on-surface", DibrMode::Exact, 1, SpecularMode::OnSurface, 1, -1, false, {}, {}},
      {"exact-microdisparity", DibrMode::Exact, 1, SpecularMode::Microdisparity, 1, -1, false, {}, {}},
      {"exact-microdisparity-b0", DibrMode::Exact, 1, SpecularMode::Microdisparity, 1, 0.0f, false, {}, {}},
      {"exact-microdisparity-fp", DibrMode::Exact, 1, SpecularMode::Microdisparity, 1, -1, true, {}, {}},
      {"exact-microdisparity-nostats",
       DibrMode::Exact,
       1,
       SpecularMode::Microdisparity,
       1,
       -1,
       false,
       {},
       {},
       {},
       false},
      {"exact-microdisparity-depth", DibrMode::Exact, 1, SpecularMode::Microdisparity, 1, -1, false, {}, {}},
  };
  vs.back().depth = true;
  // Copies of some variants, renamed with a suffix and run on another context (`flag`).
  auto addCopies = [&vs](std::initializer_list<const char*> names, const char* suffix, bool Variant::*flag) {
    for (const char* name : names) {
      for (const Variant& v : std::vector<Variant>(vs)) {
        if (v.name != name) continue;
        vs.push_back(v);
        vs.back().name += suffix;
        vs.back().*flag = true;
      }
    }
  };
  addCopies({"copy-floor", "fast-on-surface", "exact-on-surface", "exact-microdisparity"}, "-b10g11r11",
            &Variant::b10g11r11);
  // The GPUs' prepare layout (8 x 8 invocations of one pixel each): against the default run, the
  // layout's cost on this device.
  addCopies({"fast-on-surface", "exact-on-surface", "exact-microdisparity"}, "-px1", &Variant::px1);
  if (!filter.empty()) {
    std::vector<Variant> keep;
    for (auto& v : vs)
      if (v.name == "copy-floor" || v.name.find(filter) != std::string::npos) keep.push_back(v);
    vs = keep;
  }
  // The variants without statistics run on a context of their own (the counters are a context choice).
  OwnedContext noStats;
  ContextDesc noStatsDesc = rendererContextDesc(*dev, *renderer, width, height);
  noStatsDesc.statistics = false;
  if (!makeContext(noStatsDesc, "statistics-off", noStats)) return 1;
  // The depth-output context: the renderer's formats (read off its targets) plus the R32F outputs.
  OwnedContext depthCtx;
  ContextDesc depthDesc = rendererContextDesc(*dev, *renderer, width, height);
  depthDesc.roughnessFormat = renderer->cyclopean(1).roughness.format;
  depthDesc.depthOutputFormat = VK_FORMAT_R32_SFLOAT;
  if (!makeContext(depthDesc, "depth-output", depthCtx)) return 1;
  Image depthOut[2];
  makeStorageImages(*dev, width, height, VK_FORMAT_R32_SFLOAT, depthOut);
  // The B10G11R11-output context: the renderer's formats, 4-byte outputs (the `-b10g11r11` variants).
  OwnedContext b10g11r11Ctx;
  ContextDesc b10g11r11Desc = rendererContextDesc(*dev, *renderer, width, height);
  b10g11r11Desc.outputFormat = VK_FORMAT_B10G11R11_UFLOAT_PACK32;
  if (!makeContext(b10g11r11Desc, "B10G11R11-output", b10g11r11Ctx)) return 1;
  Image b10g11r11Out[2];
  makeStorageImages(*dev, width, height, VK_FORMAT_B10G11R11_UFLOAT_PACK32, b10g11r11Out);
  // The one-pixel prepare layout's context: the renderer's formats and, like the renderer's own, its
  // depth outputs when the scene needs them.
  OwnedContext px1Ctx;
  ContextDesc px1Desc = rendererContextDesc(*dev, *renderer, width, height);
  px1Desc.preparePixelsPerInvocation = 1;
  if (renderer->eyeDepth(0)) px1Desc.depthOutputFormat = VK_FORMAT_R32_SFLOAT;
  if (!makeContext(px1Desc, "one-pixel prepare", px1Ctx)) return 1;
  VkQueryPool pool = VK_NULL_HANDLE;
  VkQueryPoolCreateInfo qi{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
  qi.queryType = VK_QUERY_TYPE_TIMESTAMP;
  qi.queryCount = kTimestampCount;
  vkCreateQueryPool(dev->device(), &qi, nullptr, &pool);
  const double period = double(dev->properties().limits.timestampPeriod) * 1e-6;
  const StereoRig rig;
  // The first-person variant's mask: a held tool's footprint, the lower right of the image (a
  // fixed R8 mask over the scene's own depth, so the layer's cost is timed on the real G-buffer).
  Image fpMask = createImage(*dev, width, height, VK_FORMAT_R8_UNORM,
                             VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT);
  {
    std::vector<uint8_t> bytes(size_t(width) * height, 0);
    for (uint32_t y = height * 11 / 20; y < height; ++y)
      for (uint32_t x = width * 3 / 5; x < width * 17 / 20; ++x) bytes[size_t(y) * width + x] = 255;
    if (!uploadImage(*dev, fpMask, bytes.data(), bytes.size())) {
      std::fprintf(stderr, "luster-passes-bench: uploading the first-person mask failed\n");
      return 1;
    }
  }
  std::printf("luster-passes-bench: %s, %ux%u, %d frames x %d repeats, device %s, %zu loader warnings\n",
              scenePath.empty() ? "default" : scenePath.c_str(), width, height, frames, repeats, dev->name().c_str(),
              warningCount);
  for (int f = 0; f < frames; ++f) {
    const float t = frames == 1 ? 0.0f : float(f) / float(frames - 1);
    const glm::mat4 world = path.at(t).world();
    const glm::mat4 proj = renderer->projection(path.yfov);  // the projection the G-buffer was rendered with
    for (uint32_t ss : {1u, 2u}) {
      bool need = false;
      for (auto& v : vs) need |= v.ss == ss;
      if (!need) continue;
      StereoSettings s;
      s.rig = rig;
      s.supersample = ss;
      s.form = OutputForm::StereoPair;
      dev->submitAndWait(
          [&](VkCommandBuffer cmd) { renderer->record(cmd, Method::Performance, world, path.yfov, s, error); });
      // How much a per-tile skip of the specular warp could save: tiles with no visible specular.
      for (const float threshold : {1.0f / 2048.0f, 1.0f / 256.0f, 1.0f / 32.0f}) {
        double alone = 0.0, withNeighbours = 0.0;
        if (ss == 1 && flatTiles(*dev, renderer->cyclopean(1), threshold, alone, withNeighbours))
          std::printf("frame %d: tiles whose specular is flat to %.5f: %.1f %% (with both neighbours %.1f %%)\n", f,
                      double(threshold), alone * 100.0, withNeighbours * 100.0);
      }
    }
    for (int r = 0; r < repeats + 1; ++r) {
      for (size_t k = 0; k < vs.size(); ++k) {
        Variant& v = vs[(k + size_t(f * 7 + r)) % vs.size()];
        GBufferTargets& g = renderer->cyclopean(v.ss);
        DispatchDesc d;
        d.depth = {g.depth.view, g.depth.format, g.width, g.height};
        d.normal = {g.normal.view, g.normal.format, g.width, g.height};
        d.diffuse = {g.diffuse.view, g.diffuse.format, g.width, g.height};
        d.specular = {g.specular.view, g.specular.format, g.width, g.height};
        d.supersample = v.ss;
        for (int i = 0; i < 2; ++i) {
          const Image& l = v.b10g11r11 ? b10g11r11Out[i] : renderer->layer(i);
          d.outputs[i] = {l.view, l.format, l.width, l.height};
        }
        d.form = OutputForm::StereoPair;
        std::memcpy(d.projection, &proj[0][0], sizeof(d.projection));
        d.stereo.interaxial = v.interaxial < 0 ? rig.interaxial : v.interaxial;
        d.stereo.zeroParallaxDistance = rig.zeroParallaxDistance;
        d.mode = v.mode;
        d.searchSteps = v.steps;
        d.specularMode = v.specular;
        if (v.firstPerson) d.firstPersonMask = {fpMask.view, fpMask.format, g.width, g.height};
        d.timestamps = pool;
        Context* ctx = v.b10g11r11 ? b10g11r11Ctx.ctx
                       : v.px1     ? px1Ctx.ctx
                       : v.depth   ? depthCtx.ctx
                                   : (v.statistics ? renderer->passes() : noStats.ctx);
        // The depth variant writes its own images; a scene with transparent draws makes the
        // renderer's context declare depth outputs too (then every variant writes them, except the
        // statistics-off one, whose context declares none).
        for (int e = 0; e < 2; ++e) {
          const Image* z = v.depth ? &depthOut[e] : (v.statistics && !v.b10g11r11 ? renderer->eyeDepth(e) : nullptr);
          if (z) d.depthOutputs[e] = {z->view, z->format, z->width, z->height};
        }
        const VariantDesc variant = variantOf(d);
        bool ok = createVariants(ctx, &variant, 1) == Result::Success;
        const double cpu0 = cpuNowMs();
        dev->submitAndWait([&](VkCommandBuffer cmd) {
          vkCmdResetQueryPool(cmd, pool, 0, kTimestampCount);
          d.commandBuffer = cmd;
          ok = ok && recordDispatch(ctx, d) == Result::Success;
        });
        const double cpuMs = cpuNowMs() - cpu0;
        if (!ok) {
          std::fprintf(stderr, "luster-passes-bench: recordDispatch failed for %s\n", v.name.c_str());
          return 1;
        }
        uint64_t q[kTimestampCount] = {};
        vkGetQueryPoolResults(dev->device(), pool, 0, kTimestampCount, sizeof(q), q, sizeof(uint64_t),
                              VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT);
        if (r == 0) continue;  // first round compiles/warms
        v.total.push_back(double(q[kTimestampCount - 1] - q[0]) * period);
        v.cpu.push_back(cpuMs);
        for (int p = 0; p < 3; ++p) v.pass[p].push_back(double(q[p + 1] - q[p]) * period);
      }
    }
  }
  const double floorMs = median(vs[0].total), floorCpu = median(vs[0].cpu);
  std::printf("%-26s %8s %8s %8s | %6s %6s %6s %6s | %8s %6s\n", "variant", "gpu ms", "p10", "p90", "total", "prep",
              "warp+t", "repro", "cpu ms", "cpu/fl");
  for (auto& v : vs) {
    std::printf("%-26s %8.2f %8.2f %8.2f | %6.2f %6.2f %6.2f %6.2f | %8.2f %6.2f\n", v.name.c_str(), median(v.total),
                pct(v.total, 0.1), pct(v.total, 0.9), median(v.total) / floorMs, median(v.pass[0]) / floorMs,
                median(v.pass[1]) / floorMs, median(v.pass[2]) / floorMs, median(v.cpu), median(v.cpu) / floorCpu);
  }
  vkDestroyQueryPool(dev->device(), pool, nullptr);
  vkDeviceWaitIdle(dev->device());
  for (Image& im : depthOut) destroyImage(*dev, im);
  for (Image& im : b10g11r11Out) destroyImage(*dev, im);
  destroyImage(*dev, fpMask);
  if (dev->validationErrorCount() > 0) {  // LUSTER_VALIDATION=1 turns the layer on
    std::fprintf(stderr, "luster-passes-bench: %u validation errors, the first: %s\n", dev->validationErrorCount(),
                 dev->validationErrors().empty() ? "" : dev->validationErrors()[0].c_str());
    return 3;
  }
  return 0;
}
