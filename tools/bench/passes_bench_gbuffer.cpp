// luster-passes-bench: the G-buffer's own measurements (see passes_bench.h).
#include "passes_bench.h"

#include "io/image_io.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <ctime>
#include <string>

namespace luster::passes_bench {

using namespace luster::engine;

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

// The cyclopean G-buffer alone (Method::OneViewGBuffer), lean (no roughness target) and with the
// roughness target, in rotation; process CPU time (the raster runs on this process's threads).
bool benchGBuffer(Device& dev, StereoRenderer& renderer, const CameraPath& path, int frames, int repeats) {
  std::vector<double> ms[2], ratio;  // ratio: with / without, per adjacent pair (same frame)
  std::string error;
  bool ok = true;
  for (int f = 0; f < frames && ok; ++f) {
    const float t = frames == 1 ? 0.0f : float(f) / float(frames - 1);
    const glm::mat4 world = path.at(t).world();
    for (int r = 0; r < repeats + 1 && ok; ++r) {
      double pair[2] = {};
      for (int j = 0; j < 2 && ok; ++j) {
        const int k = (j + r + f) % 2;  // alternate which one goes first
        StereoSettings s;
        s.roughnessTarget = k == 1;
        bool recorded = false;
        const double cpu0 = cpuNowMs();
        const double wall = dev.submitAndWait([&](VkCommandBuffer cmd) {
          recorded = renderer.record(cmd, Method::OneViewGBuffer, world, path.yfov, s, error);
        });
        pair[k] = cpuNowMs() - cpu0;
        ok = recorded && wall >= 0.0;
      }
      if (r == 0) continue;  // the first round compiles/warms
      for (int k = 0; k < 2; ++k) ms[k].push_back(pair[k]);
      ratio.push_back(pair[1] / pair[0]);
    }
  }
  if (!ok) {
    std::fprintf(stderr, "luster-passes-bench: the G-buffer frame failed: %s\n", error.c_str());
    return false;
  }
  const char* names[2] = {"gbuffer-lean", "gbuffer-roughness"};
  std::printf("%-26s %8s %8s %8s\n", "variant", "cpu ms", "p10", "p90");
  for (int k = 0; k < 2; ++k)
    std::printf("%-26s %8.2f %8.2f %8.2f\n", names[k], median(ms[k]), pct(ms[k], 0.1), pct(ms[k], 0.9));
  std::printf("roughness / lean, paired: median %.3f, p10 %.3f, p90 %.3f (%zu pairs)\n", median(ratio), pct(ratio, 0.1),
              pct(ratio, 0.9), ratio.size());
  return true;
}

// Fractions of 8x8 tiles of the cyclopean specular layer whose specular is flat to within
// `threshold` (linear radiance; per channel max - min): the tile alone, and with its left and right
// neighbours. There a per-tile skip of the specular warp (w-bar reaches at most 4 px) could change
// the specular by at most the threshold.
bool flatTiles(Device& dev, const GBufferTargets& g, float threshold, double& alone, double& withNeighbours) {
  std::vector<uint8_t> bytes;
  FloatImage img;
  std::string error;
  if (!readbackImage(dev, g.specular, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, bytes) ||
      !decodeToRgba(g.specular.format, g.width, g.height, bytes, img, error))
    return false;
  const uint32_t tx = (g.width + 7) / 8, ty = (g.height + 7) / 8;
  std::vector<std::array<float, 6>> mm(size_t(tx) * ty, {1e30f, 1e30f, 1e30f, -1e30f, -1e30f, -1e30f});
  for (uint32_t y = 0; y < g.height; ++y)
    for (uint32_t x = 0; x < g.width; ++x)
      for (size_t c = 0; c < 3; ++c) {
        auto& m = mm[size_t(y / 8) * tx + x / 8];
        const float v = img.pixels[(size_t(y) * g.width + x) * 4 + c];
        m[c] = std::min(m[c], v);
        m[c + 3] = std::max(m[c + 3], v);
      }
  size_t n1 = 0, n3 = 0;
  for (uint32_t j = 0; j < ty; ++j)
    for (uint32_t i = 0; i < tx; ++i) {
      float own = 0.0f, window = 0.0f;
      for (size_t c = 0; c < 3; ++c) {
        float lo = 1e30f, hi = -1e30f;
        for (uint32_t k = i > 0 ? i - 1 : 0; k <= std::min(i + 1, tx - 1); ++k) {
          lo = std::min(lo, mm[size_t(j) * tx + k][c]);
          hi = std::max(hi, mm[size_t(j) * tx + k][c + 3]);
        }
        own = std::max(own, mm[size_t(j) * tx + i][c + 3] - mm[size_t(j) * tx + i][c]);
        window = std::max(window, hi - lo);
      }
      n1 += own < threshold ? 1u : 0u;
      n3 += window < threshold ? 1u : 0u;
    }
  alone = double(n1) / double(mm.size());
  withNeighbours = double(n3) / double(mm.size());
  return true;
}

}  // namespace luster::passes_bench
