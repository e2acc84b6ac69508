// luster-passes-bench: the pass library alone on a rendered cyclopean G-buffer.
//
// Renders the cyclopean G-buffer of a walkthrough frame once, then times each library variant's
// dispatch (compute timestamps, DispatchDesc::timestamps) in rotation within one process, several
// repeats per frame, and reports medians, spread and the ratio to the copy floor. No raster work is
// inside the timed interval, so the per-pass split is reliable on lavapipe.
#include "scene/scene_description.h"
#include "stereo/stereo_renderer.h"
#include "vk/device.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <string>
#include <vector>

using namespace luster;
using namespace luster::engine;

namespace {

struct Variant {
  std::string name;
  DibrMode mode;
  uint32_t steps;
  SpecularMode specular;
  uint32_t ss;
  float interaxial;  // < 0: the rig's
  std::vector<double> total, pass[3], cpu;
};

// Process CPU time in ms: on lavapipe the passes run on this process's threads, so this is the work
// itself and barely moves when other processes load the machine (wall time and timestamps do).
double cpuNowMs() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) * 1e3 + double(t.tv_nsec) * 1e-6;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}
double pct(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[size_t(p * double(v.size() - 1) + 0.5)];
}

}  // namespace

int main(int argc, char** argv) {
  std::string scenePath, filter, environmentPath;
  uint32_t width = 1280, height = 720;
  int frames = 3, repeats = 3;
  DevicePreference pref = DevicePreference::Auto;
  const char* usage =
      "usage: luster-passes-bench [--scene F] [--environment F.hdr|F.exr] [--size WxH] [--frames N] [--repeats N] "
      "[--only SUBSTR] "
      "[--device cpu|gpu]\n";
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
  auto renderer = StereoRenderer::create(*dev, scene, width, height, error);
  if (!renderer) {
    std::fprintf(stderr, "luster-passes-bench: %s\n", error.c_str());
    return 1;
  }
  std::vector<Variant> vs = {
      {"copy-floor", DibrMode::CopyFloor, 1, SpecularMode::OnSurface, 1, -1, {}, {}},
      {"fast-on-surface", DibrMode::Fast, 1, SpecularMode::OnSurface, 1, -1, {}, {}},
      {"fast-microdisparity", DibrMode::Fast, 1, SpecularMode::Microdisparity, 1, -1, {}, {}},
      {"search8-microdisparity", DibrMode::Search, 8, SpecularMode::Microdisparity, 1, -1, {}, {}},
      {"exact-on-surface", DibrMode::Exact, 1, SpecularMode::OnSurface, 1, -1, {}, {}},
      {"exact-microdisparity", DibrMode::Exact, 1, SpecularMode::Microdisparity, 1, -1, {}, {}},
      {"exact-microdisparity-b0", DibrMode::Exact, 1, SpecularMode::Microdisparity, 1, 0.0f, {}, {}},
  };
  if (!filter.empty()) {
    std::vector<Variant> keep;
    for (auto& v : vs)
      if (v.name == "copy-floor" || v.name.find(filter) != std::string::npos) keep.push_back(v);
    vs = keep;
  }
  VkQueryPool pool = VK_NULL_HANDLE;
  VkQueryPoolCreateInfo qi{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
  qi.queryType = VK_QUERY_TYPE_TIMESTAMP;
  qi.queryCount = kTimestampCount;
  vkCreateQueryPool(dev->device(), &qi, nullptr, &pool);
  const double period = double(dev->properties().limits.timestampPeriod) * 1e-6;
  const StereoRig rig;
  std::printf("luster-passes-bench: %s, %ux%u, %d frames x %d repeats, device %s, %zu loader warnings\n",
              scenePath.empty() ? "default" : scenePath.c_str(), width, height, frames, repeats, dev->name().c_str(),
              warningCount);
  for (int f = 0; f < frames; ++f) {
    const float t = frames == 1 ? 0.0f : float(f) / float(frames - 1);
    const glm::mat4 world = path.at(t).world();
    const glm::mat4 proj = perspectiveReversedZ(path.yfov, float(width) / float(height), 0.05f);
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
          const Image& l = renderer->layer(i);
          d.outputs[i] = {l.view, l.format, l.width, l.height};
        }
        d.form = OutputForm::StereoPair;
        std::memcpy(d.projection, &proj[0][0], sizeof(d.projection));
        d.stereo.interaxial = v.interaxial < 0 ? rig.interaxial : v.interaxial;
        d.stereo.zeroParallaxDistance = rig.zeroParallaxDistance;
        d.mode = v.mode;
        d.searchSteps = v.steps;
        d.specularMode = v.specular;
        d.timestamps = pool;
        const VariantDesc variant = variantOf(d);
        bool ok = createVariants(renderer->passes(), &variant, 1) == Result::Success;
        const double cpu0 = cpuNowMs();
        dev->submitAndWait([&](VkCommandBuffer cmd) {
          vkCmdResetQueryPool(cmd, pool, 0, kTimestampCount);
          d.commandBuffer = cmd;
          ok = ok && recordDispatch(renderer->passes(), d) == Result::Success;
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
  if (dev->validationErrorCount() > 0) {  // LUSTER_VALIDATION=1 turns the layer on
    std::fprintf(stderr, "luster-passes-bench: %u validation errors, the first: %s\n", dev->validationErrorCount(),
                 dev->validationErrors().empty() ? "" : dev->validationErrors()[0].c_str());
    return 3;
  }
  return 0;
}
