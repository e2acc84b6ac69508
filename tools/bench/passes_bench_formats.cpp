// luster-passes-bench --formats: whole stereo frames with RGBA16F and B10G11R11 layers, in rotation
// in one process (see passes_bench.h).
#include "passes_bench.h"

#include <array>
#include <cstdio>
#include <string>

namespace luster::passes_bench {

using namespace luster::engine;

namespace {

struct FrameMethod {
  const char* name;
  Method method;
  DibrMode mode;
  SpecularMode specular;
};

// The baseline, the raster part of the performance path, the floor and two performance paths.
constexpr std::array<FrameMethod, 5> kMethods = {{
    {"two-view-render", Method::TwoViewRender, DibrMode::Exact, SpecularMode::OnSurface},
    {"one-view-gbuffer", Method::OneViewGBuffer, DibrMode::Exact, SpecularMode::OnSurface},
    {"copy-floor", Method::Performance, DibrMode::CopyFloor, SpecularMode::OnSurface},
    {"dibr-exact-on-surface", Method::Performance, DibrMode::Exact, SpecularMode::OnSurface},
    {"dibr-exact-microdisparity", Method::Performance, DibrMode::Exact, SpecularMode::Microdisparity},
}};
constexpr size_t kBaseline = 0, kMicro = 4;
constexpr VkFormat kFormats[2] = {VK_FORMAT_R16G16B16A16_SFLOAT, VK_FORMAT_B10G11R11_UFLOAT_PACK32};
constexpr const char* kFormatNames[2] = {"rgba16f", "b10g11r11"};

void printSpread(const char* label, const std::vector<double>& v) {
  std::printf("%-52s %7.3f %7.3f %7.3f  (%zu)\n", label, median(v), pct(v, 0.1), pct(v, 0.9), v.size());
}

}  // namespace

bool benchFormats(Device& dev, const Scene& scene, const CameraPath& path, uint32_t width, uint32_t height, int frames,
                  int repeats) {
  std::string error;
  std::unique_ptr<StereoRenderer> renderers[2];
  for (int k = 0; k < 2; ++k) {
    renderers[k] = StereoRenderer::create(dev, scene, width, height, error, 0, kFormats[k]);
    if (!renderers[k]) {
      std::fprintf(stderr, "luster-passes-bench: %s renderer: %s\n", kFormatNames[k], error.c_str());
      return false;
    }
  }
  constexpr size_t kRuns = kMethods.size() * 2;  // (method, format) pairs, index m * 2 + k
  std::vector<double> wall[kRuns], cpu[kRuns];
  std::vector<double> overBaseline[2], smallOverWide[kMethods.size()];  // per round, process CPU time
  for (int f = 0; f < frames; ++f) {
    const float t = frames == 1 ? 0.0f : float(f) / float(frames - 1);
    const glm::mat4 world = path.at(t).world();
    for (int r = 0; r < repeats + 1; ++r) {
      double roundCpu[kRuns] = {};
      for (size_t j = 0; j < kRuns; ++j) {
        const size_t run = (j + size_t(r) * 3 + size_t(f) * 7) % kRuns;  // rotate the order every round
        const FrameMethod& m = kMethods[run / 2];
        StereoSettings s;
        s.form = OutputForm::StereoPair;
        s.mode = m.mode;
        s.specular = m.specular;
        bool ok = false;
        const double cpu0 = cpuNowMs();
        const double ms = dev.submitAndWait(
            [&](VkCommandBuffer cmd) { ok = renderers[run % 2]->record(cmd, m.method, world, path.yfov, s, error); });
        roundCpu[run] = cpuNowMs() - cpu0;
        if (!ok || ms < 0.0) {
          std::fprintf(stderr, "luster-passes-bench: %s (%s): %s\n", m.name, kFormatNames[run % 2], error.c_str());
          return false;
        }
        if (r > 0) {  // the first round compiles and warms
          wall[run].push_back(ms);
          cpu[run].push_back(roundCpu[run]);
        }
      }
      if (r == 0) continue;
      for (int k = 0; k < 2; ++k)
        overBaseline[k].push_back(roundCpu[kMicro * 2 + size_t(k)] / roundCpu[kBaseline * 2 + size_t(k)]);
      for (size_t m = 0; m < kMethods.size(); ++m) smallOverWide[m].push_back(roundCpu[m * 2 + 1] / roundCpu[m * 2]);
    }
  }
  std::printf("whole StereoPair frames, %ux%u, %d frames x %d repeats (ms; wall = submit + wait)\n", width, height,
              frames, repeats);
  std::printf("%-28s %-10s %8s %8s %8s | %8s %8s %8s\n", "method", "layers", "wall", "p10", "p90", "cpu", "p10", "p90");
  for (size_t run = 0; run < kRuns; ++run) {
    std::printf("%-28s %-10s %8.2f %8.2f %8.2f | %8.2f %8.2f %8.2f\n", kMethods[run / 2].name, kFormatNames[run % 2],
                median(wall[run]), pct(wall[run], 0.1), pct(wall[run], 0.9), median(cpu[run]), pct(cpu[run], 0.1),
                pct(cpu[run], 0.9));
  }
  std::printf("%-52s %7s %7s %7s  (pairs)\n", "paired ratios of process CPU time", "median", "p10", "p90");
  for (int k = 0; k < 2; ++k) {
    const std::string label = std::string("exact-microdisparity / two-view-render, ") + kFormatNames[k];
    printSpread(label.c_str(), overBaseline[k]);
  }
  for (size_t m = 0; m < kMethods.size(); ++m) {
    const std::string label = std::string(kMethods[m].name) + ": b10g11r11 / rgba16f";
    printSpread(label.c_str(), smallOverWide[m]);
  }
  if (dev.validationErrorCount() > 0) {
    std::fprintf(stderr, "luster-passes-bench: %u validation errors, the first: %s\n", dev.validationErrorCount(),
                 dev.validationErrors().empty() ? "" : dev.validationErrors()[0].c_str());
    return false;
  }
  return true;
}

}  // namespace luster::passes_bench
