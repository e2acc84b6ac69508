// luster-bench: the per-eye error samples of the error pass (errors.cpp) and their summary into
// MethodResult::error (eye and frame means; maxima for the shift maximum).
#include "errors_detail.h"

#include "io/image_io.h"
#include "metrics/metrics.h"
#include "metrics/regions.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace luster::bench {
namespace {

double mean(const std::vector<double>& v) {
  double s = 0;
  int n = 0;
  for (double x : v) {
    if (std::isnan(x)) continue;
    s += x;
    ++n;
  }
  return n ? s / n : std::numeric_limits<double>::quiet_NaN();
}

double maxOf(const std::vector<double>& v) {
  double mx = std::numeric_limits<double>::quiet_NaN();
  for (double x : v) mx = std::isnan(mx) ? x : std::max(mx, x);
  return mx;
}

const char* const kRegions[] = {"edge_band", "disocclusion", "thin", "highlight", "interior"};

}  // namespace

void Layers::buildFromComposites() {
  for (int e = 0; e < 2; ++e) {
    composite[e].resize(size_t(w) * h);
    for (size_t i = 0; i < composite[e].size(); ++i)
      for (size_t c = 0; c < 4; ++c) composite[e][i][c] = data[e][i * 4 + c];
  }
}

void Layers::build() {
  for (int e = 0; e < 2; ++e) {
    composite[e].resize(size_t(w) * h);
    for (size_t i = 0; i < composite[e].size(); ++i) {
      for (int c = 0; c < 3; ++c)
        composite[e][i][size_t(c)] = data[e][i * 4 + size_t(c)] + data[2 + e][i * 4 + size_t(c)];
      composite[e][i][3] = data[e][i * 4 + 3];
    }
  }
}

void Layers::buildDisplay() {
  for (int e = 0; e < 2; ++e) display[e] = metrics::displayImage(comp(e));
}

std::vector<int> spreadFrames(int frames, int count) {
  std::vector<int> f;
  for (int k = 0; k < count && k < frames; ++k) {
    const int i = std::min(frames - 1, int((k + 0.5) * frames / std::min(count, frames)));
    if (f.empty() || f.back() != i) f.push_back(i);
  }
  return f;
}

void addLayerErrors(std::map<std::string, std::vector<double>>& smp, const std::string& prefix, const Layers& l,
                    const Layers& r, int e, bool compositeOnly) {
  const std::string eye = e == 0 ? "left." : "right.";
  const bool aliased = !prefix.empty();
  smp[prefix + "psnr"].push_back(metrics::psnrSrgb(l.comp(e), r.comp(e)));
  smp[prefix + "ssim"].push_back(metrics::ssim(l.comp(e), r.comp(e)));
  if (aliased) {
    smp[eye + "aliased_composite_psnr_db"].push_back(smp[prefix + "psnr"].back());
  } else {
    smp["hole"].push_back(metrics::holePercent(l.comp(e)));
    smp[eye + "composite_psnr_db"].push_back(smp["psnr"].back());
    smp[eye + "composite_ssim"].push_back(smp["ssim"].back());
    smp[eye + "hole_percent"].push_back(smp["hole"].back());
  }
  if (compositeOnly) return;  // the baseline: no separate diffuse/specular layers to compare
  smp[prefix + "diffuse"].push_back(metrics::psnrSrgb(l.view(e), r.view(e)));
  smp[prefix + "specular"].push_back(metrics::psnrSrgb(l.view(2 + e), r.view(2 + e)));
  const metrics::Mask mask = metrics::highlightMask(r.view(2 + e));
  smp[prefix + "highlight"].push_back(metrics::psnrSrgbMasked(l.view(2 + e), r.view(2 + e), mask));
  if (aliased) return;
  smp[eye + "diffuse_psnr_db"].push_back(smp["diffuse"].back());
  smp[eye + "diffuse_ssim"].push_back(metrics::ssim(l.view(e), r.view(e)));
  smp[eye + "specular_psnr_db"].push_back(smp["specular"].back());
  smp[eye + "specular_ssim"].push_back(metrics::ssim(l.view(2 + e), r.view(2 + e)));
  smp[eye + "highlight_psnr_db"].push_back(smp["highlight"].back());
}

bool addShiftStats(engine::Device& dev, engine::StereoRenderer& renderer, const MethodResult& m,
                   const engine::Buffer& debug, std::map<std::string, std::vector<double>>& smp, std::string& error) {
  // Shift each eye actually gets over the highlight pixels of the cyclopean specular layer.
  engine::GBufferTargets& g = renderer.cyclopean(m.spec.settings.supersample, m.spec.settings.guardBandPx);
  std::vector<uint8_t> bytes;
  engine::FloatImage spec;
  if (!readbackImage(dev, g.specular, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, bytes) ||
      !decodeToRgba(g.specular.format, g.width, g.height, bytes, spec, error)) {
    return false;
  }
  const std::vector<metrics::Rgba> sp = metrics::toRgba(spec);
  const metrics::Mask mask = metrics::highlightMask({sp.data(), g.width, g.height});
  const float* planes = static_cast<const float*>(debug.mapped);
  for (int e = 0; e < 2; ++e) {
    const DebugPlane wbar = e == 0 ? DebugPlane::WbarLeft : DebugPlane::WbarRight;
    const metrics::ShiftStats st = metrics::shiftOverMask(planes + debugPlaneOffset(wbar, g.width, g.height), mask,
                                                          g.width, g.height, 1.0 / double(m.spec.settings.supersample));
    smp["shift_mean"].push_back(st.meanAbs);
    smp["shift_max"].push_back(st.maxAbs);
    smp[std::string(e == 0 ? "left." : "right.") + "shift_mean_px"].push_back(st.meanAbs);
    smp[std::string(e == 0 ? "left." : "right.") + "shift_max_px"].push_back(st.maxAbs);
  }
  return true;
}

void writeImages(const std::filesystem::path& dir, const std::string& name, const Layers& l, const Layers& ref) {
  const uint32_t w = l.w, h = l.h;
  engine::FloatImage sbs{w * 2, h, 4, std::vector<float>(size_t(w) * 2 * h * 4)};
  for (uint32_t y = 0; y < h; ++y) {
    for (uint32_t x = 0; x < w; ++x) {
      for (uint32_t e = 0; e < 2; ++e) {
        const metrics::Rgba& c = l.composite[e][size_t(y) * w + x];
        std::copy(c.begin(), c.end(), &sbs.pixels[(size_t(y) * sbs.width + x + e * w) * 4]);
      }
    }
  }
  std::string ignored;  // images are illustrations: a failed write does not fail the benchmark
  engine::writePngTonemapped((dir / (name + "_sbs.png")).string(), sbs, 1.0f, ignored);
  engine::writePngDirect((dir / (name + "_heat_L.png")).string(), metrics::errorHeatMap(l.comp(0), ref.comp(0)),
                         ignored);
}

void writeGhostCrop(const std::filesystem::path& dir, const std::string& name, int eye, metrics::ImageView image,
                    metrics::ImageView reference, const metrics::Mask& ghosts) {
  std::vector<float> weight(ghosts.size());
  std::vector<metrics::Rgba> marked(image.pixels, image.pixels + image.size());
  for (size_t i = 0; i < ghosts.size(); ++i) {
    weight[i] = ghosts[i] ? 1.0f : 0.0f;
    if (ghosts[i]) marked[i] = {1.0f, 0.0f, 1.0f, 1.0f};
  }
  const uint32_t size = std::min<uint32_t>(64, std::min(image.width, image.height));
  metrics::Window win = metrics::worstWindow(weight, ghosts, image.width, image.height, size);
  // Every window holding the densest cluster ties, and the first found has it at its edge: centre
  // the window on the cluster's centroid instead (inside the image).
  double sx = 0, sy = 0, n = 0;
  for (uint32_t y = win.y; y < win.y + win.height; ++y) {
    for (uint32_t x = win.x; x < win.x + win.width; ++x) {
      if (!ghosts[size_t(y) * image.width + x]) continue;
      sx += x;
      sy += y;
      ++n;
    }
  }
  if (n > 0) {
    auto centred = [](double c, uint32_t extent, uint32_t limit) {
      const double start = std::round(c - 0.5 * double(extent));
      return uint32_t(std::clamp(start, 0.0, double(limit - extent)));
    };
    win.x = centred(sx / n, win.width, image.width);
    win.y = centred(sy / n, win.height, image.height);
  }
  std::string ignored;  // an illustration: a failed write does not fail the benchmark
  engine::writePngDirect((dir / (name + "_ghosts_crop_" + (eye == 0 ? "L" : "R") + ".png")).string(),
                         metrics::cropStrip({marked.data(), image.width, image.height}, reference, win, 4), ignored);
}

void summarize(Samples& samples, const std::map<std::string, std::pair<std::string, std::string>>& refOf,
               Report& report) {
  for (MethodResult& m : report.methods) {
    auto& smp = samples[m.spec.name];
    ErrorSummary& e = m.error;
    const auto it = refOf.find(m.spec.name);
    e.reference = it != refOf.end() ? it->second.first : m.spec.reference;
    e.aliased.reference = it != refOf.end() ? it->second.second : "";
    e.psnr = mean(smp["psnr"]);
    e.ssim = mean(smp["ssim"]);
    e.holePercent = mean(smp["hole"]);
    e.diffusePsnr = mean(smp["diffuse"]);
    e.specularPsnr = mean(smp["specular"]);
    e.highlightPsnr = mean(smp["highlight"]);
    e.physicalPsnr = mean(smp["physical"]);
    e.aliased.psnr = mean(smp["aliased.psnr"]);
    e.aliased.ssim = mean(smp["aliased.ssim"]);
    e.aliased.diffusePsnr = mean(smp["aliased.diffuse"]);
    e.aliased.specularPsnr = mean(smp["aliased.specular"]);
    e.aliased.highlightPsnr = mean(smp["aliased.highlight"]);
    e.shiftMeanPx = mean(smp["shift_mean"]);
    e.shiftMaxPx = maxOf(smp["shift_max"]);
    e.samples = int(smp["psnr"].size());
    e.regionPsnr.clear();
    e.regionPercent.clear();
    if (!smp["ghosts"].empty()) {
      for (const char* r : kRegions) {
        e.regionPsnr.emplace_back(r, mean(smp[std::string("region.") + r]));
        e.regionPercent.emplace_back(r, mean(smp[std::string("percent.") + r]));
      }
    }
    const double nan = std::numeric_limits<double>::quiet_NaN();
    e.ghostsPer1000EdgePx = smp["ghosts"].empty() ? nan : mean(smp["ghosts"]);
    e.temporalPsnr = smp["temporal_psnr"].empty() ? nan : mean(smp["temporal_psnr"]);
    e.temporalUnstable = smp["temporal_unstable"].empty() ? nan : mean(smp["temporal_unstable"]);
    e.temporalHighlightPsnr = smp["temporal_highlight_psnr"].empty() ? nan : mean(smp["temporal_highlight_psnr"]);
    e.temporalHighlightUnstable =
        smp["temporal_highlight_unstable"].empty() ? nan : mean(smp["temporal_highlight_unstable"]);
    for (int eye = 0; eye < 2; ++eye) {
      const std::string prefix = eye == 0 ? "left." : "right.";
      e.perEye[eye].clear();
      for (const auto& [key, values] : smp) {
        if (key.rfind(prefix, 0) != 0) continue;
        const double v = key.find("shift_max") != std::string::npos ? maxOf(values) : mean(values);
        e.perEye[eye].emplace_back(key.substr(prefix.size()), v);
      }
    }
  }
}

}  // namespace luster::bench
