// The benchmark loop. Timing and error measurement are separate passes over the walkthrough:
//   * timing: every frame renders every method in rotation (the start rotates with the frame, so
//     lavapipe's drift hits all methods alike); wall time around submit + wait, plus the pass
//     library's own timestamps; nothing is read back;
//   * errors: on a few frames spread over the path, the three references are rendered and read
//     back, then each performance-path method is rendered, read back and compared; the
//     two-view-render baseline (composite only) against two-view-physical, whose composite it
//     must reproduce; one-view-gbuffer has no images and is not compared.
#include "bench.h"

#include "io/image_io.h"
#include "metrics/metrics.h"
#include "scene/scene_description.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>

namespace fs = std::filesystem;

namespace luster::bench {
namespace {

using metrics::ImageView;
using metrics::Rgba;

const char* modeName(DibrMode m, uint32_t steps, std::string& buf) {
  switch (m) {
    case DibrMode::Fast:
      return "fast";
    case DibrMode::Search:
      return (buf = "search" + std::to_string(steps)).c_str();
    case DibrMode::Exact:
      return "exact";
    case DibrMode::CopyFloor:
      return "copy-floor";
  }
  return "?";
}

struct Layers {
  std::vector<float> data[4];  // diffuse L, diffuse R, specular L, specular R (RGBA)
  std::vector<Rgba> composite[2];
  uint32_t w = 0, h = 0;
  ImageView view(int i) const { return {reinterpret_cast<const Rgba*>(data[i].data()), w, h}; }
  ImageView comp(int e) const { return {composite[e].data(), w, h}; }
  /// StereoPair readback (data[0], data[1] are the composites L and R): no separate layers.
  void buildFromComposites() {
    for (int e = 0; e < 2; ++e) {
      composite[e].resize(size_t(w) * h);
      for (size_t i = 0; i < composite[e].size(); ++i)
        for (size_t c = 0; c < 4; ++c) composite[e][i][c] = data[e][i * 4 + c];
    }
  }
  void build() {
    for (int e = 0; e < 2; ++e) {
      composite[e].resize(size_t(w) * h);
      for (size_t i = 0; i < composite[e].size(); ++i) {
        for (int c = 0; c < 3; ++c)
          composite[e][i][size_t(c)] = data[e][i * 4 + size_t(c)] + data[2 + e][i * 4 + size_t(c)];
        composite[e][i][3] = data[e][i * 4 + 3];
      }
    }
  }
};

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

std::vector<int> spreadFrames(int frames, int count) {
  std::vector<int> f;
  for (int k = 0; k < count && k < frames; ++k) {
    const int i = std::min(frames - 1, int((k + 0.5) * frames / std::min(count, frames)));
    if (f.empty() || f.back() != i) f.push_back(i);
  }
  return f;
}

}  // namespace

Stats stats(std::vector<double> v) {
  Stats s;
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  auto at = [&](double p) {
    const double pos = p * double(v.size() - 1);
    const size_t lo = size_t(pos), hi = std::min(lo + 1, v.size() - 1);
    return v[lo] + (v[hi] - v[lo]) * (pos - double(lo));
  };
  s.median = at(0.5);
  s.p10 = at(0.1);
  s.p90 = at(0.9);
  return s;
}

std::vector<MethodSpec> methodList(const Options& o) {
  std::vector<MethodSpec> list;
  auto add = [&](const char* name, engine::Method m, const char* role, const char* reference) {
    MethodSpec s;
    s.name = name;
    s.method = m;
    s.settings.rig = o.rig;
    s.role = role;
    s.isReference = s.role == "reference";
    s.reference = reference;
    list.push_back(s);
    return &list.back();
  };
  add("two-view-physical", engine::Method::TwoViewPhysical, "reference", "");
  add("two-view-on-surface", engine::Method::TwoViewOnSurface, "reference", "");
  add("two-view-microdisparity", engine::Method::TwoViewMicrodisparity, "reference", "");
  add("two-view-render", engine::Method::TwoViewRender, "baseline", "two-view-physical");
  add("one-view-gbuffer", engine::Method::OneViewGBuffer, "component", "");
  {
    MethodSpec* s = add("copy-floor", engine::Method::Performance, "floor", "two-view-on-surface");
    s->settings.mode = DibrMode::CopyFloor;
    s->settings.specular = SpecularMode::OnSurface;
  }
  addPeerMethods(o, list);
  struct ModeStep {
    DibrMode mode;
    uint32_t steps;
  };
  std::vector<ModeStep> modes = {
      {DibrMode::Fast, 1}, {DibrMode::Search, 4}, {DibrMode::Search, 8}, {DibrMode::Search, 16}, {DibrMode::Exact, 1}};
  if (o.quick) modes = {{DibrMode::Fast, 1}, {DibrMode::Search, 8}, {DibrMode::Exact, 1}};
  for (const ModeStep& m : modes) {
    for (SpecularMode sp : {SpecularMode::OnSurface, SpecularMode::Microdisparity}) {
      for (uint32_t ss : {1u, 2u}) {
        if (o.quick && ss == 2 && m.mode != DibrMode::Exact) continue;
        MethodSpec s;
        std::string buf;
        s.name = std::string("dibr-") + modeName(m.mode, m.steps, buf) +
                 (sp == SpecularMode::OnSurface ? "-on-surface" : "-microdisparity") + (ss == 2 ? "-ss2" : "");
        s.settings.rig = o.rig;
        s.settings.mode = m.mode;
        s.settings.searchSteps = m.steps;
        s.settings.specular = sp;
        s.settings.supersample = ss;
        s.reference = sp == SpecularMode::OnSurface ? "two-view-on-surface" : "two-view-microdisparity";
        list.push_back(s);
      }
    }
  }
  return list;
}

bool run(const Options& o, Report& report, std::string& error) {
  engine::Scene scene;
  engine::CameraPath path;
  std::vector<std::string> warnings;
  if (!engine::loadAnyScene(o.scene, scene, path, error, &warnings)) return false;
  const size_t warningCount = engine::printSceneWarnings("luster-bench", warnings);
  engine::DeviceOptions dopt;
  dopt.preference = o.device;
  auto dev = engine::Device::create(dopt, error);
  if (!dev) return false;
  auto renderer = engine::StereoRenderer::create(*dev, scene, o.width, o.height, error);
  if (!renderer) return false;

  report.device = dev->name();
  report.scene = o.scene.empty() ? scene.name : o.scene;
  report.width = o.width;
  report.height = o.height;
  report.frames = o.frames;
  report.methods.clear();
  for (const MethodSpec& s : methodList(o)) report.methods.push_back({s, {}, {}, {}, {}, {}, {}});
  const size_t n = report.methods.size();
  std::printf("luster-bench: %s (%zu triangles, %zu loader warnings) on %s, %ux%u, %d frames x %zu methods\n",
              report.scene.c_str(), scene.triangleCount(), warningCount, report.device.c_str(), o.width, o.height,
              o.frames, n);

  // Timing renders the composites (StereoPair: what an engine presents); error frames render the
  // four layers so that diffuse and specular can be compared separately.
  auto render = [&](MethodResult& m, const glm::mat4& world, VkBuffer debug, bool layers) {
    engine::StereoSettings s = m.spec.settings;
    s.debugMaps = debug;
    s.form = layers ? OutputForm::Layers : OutputForm::StereoPair;
    bool ok = true;
    const double wall = dev->submitAndWait(
        [&](VkCommandBuffer cmd) { ok = renderer->record(cmd, m.spec.method, world, path.yfov, s, error); });
    return ok && wall >= 0.0 ? wall : -1.0;
  };

  // ---- timing
  for (int f = 0; f < o.frames; ++f) {
    const float t = o.frames == 1 ? 0.0f : float(f) / float(o.frames - 1);
    const glm::mat4 world = path.at(t).world();
    for (size_t k = 0; k < n; ++k) {
      MethodResult& m = report.methods[(k + size_t(f)) % n];
      const double wall = render(m, world, VK_NULL_HANDLE, false);
      if (wall < 0.0) return false;
      if (f == 0 && o.frames > 1) continue;  // the first frame compiles pipelines: not timed
      m.frameMs.push_back(wall);
      engine::PassTimes pt;
      if (renderer->passTimes(pt)) {
        m.prepareMs.push_back(pt.prepare);
        m.warpTilesMs.push_back(pt.warpTiles);
        m.reprojectMs.push_back(pt.reproject);
        m.passTotalMs.push_back(pt.total);
      }
      std::printf("\r  timing frame %d/%d  %-36s %8.2f ms", f + 1, o.frames, m.spec.name.c_str(), wall);
      std::fflush(stdout);
    }
  }
  std::printf("\n");

  // ---- errors
  const std::vector<int> errorFrames = spreadFrames(o.frames, o.errorFrames);
  const int imageFrame = o.imageFrame >= 0 ? o.imageFrame : errorFrames[errorFrames.size() / 2];
  engine::Buffer debug =
      createBuffer(*dev, debugMapsSize(2 * o.width, 2 * o.height), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, true);
  std::map<std::string, std::map<std::string, std::vector<double>>> samples;
  fs::create_directories(fs::path(o.out) / "images");
  for (int f : errorFrames) {
    const float t = o.frames == 1 ? 0.0f : float(f) / float(o.frames - 1);
    const glm::mat4 world = path.at(t).world();
    std::map<std::string, Layers> refs;
    auto readInto = [&](Layers& l) {
      l.w = o.width;
      l.h = o.height;
      if (!renderer->readLayers(l.data)) return false;
      l.build();
      return true;
    };
    for (MethodResult& m : report.methods) {
      if (!m.spec.isReference) continue;
      if (render(m, world, VK_NULL_HANDLE, true) < 0.0 || !readInto(refs[m.spec.name])) return false;
    }
    for (MethodResult& m : report.methods) {
      if (m.spec.role == "component") continue;
      std::printf("\r  errors frame %d  %-36s", f, m.spec.name.c_str());
      std::fflush(stdout);
      Layers own;
      const Layers* l = nullptr;
      const bool baseline = m.spec.role == "baseline";
      const bool micro = !m.spec.isReference && !baseline && m.spec.settings.specular == SpecularMode::Microdisparity;
      if (m.spec.isReference) {
        l = &refs[m.spec.name];  // compared with itself: the metrics' identity check
      } else if (baseline) {
        // The baseline writes only the composite pair (render(..., false): StereoPair form).
        own.w = o.width;
        own.h = o.height;
        if (render(m, world, VK_NULL_HANDLE, false) < 0.0 || !renderer->readLayers(own.data)) return false;
        own.buildFromComposites();
        l = &own;
      } else {
        if (render(m, world, micro ? debug.buffer : VK_NULL_HANDLE, true) < 0.0 || !readInto(own)) return false;
        l = &own;
      }
      const Layers& r = refs[m.spec.isReference ? m.spec.name : m.spec.reference];
      const Layers& phys = refs["two-view-physical"];
      auto& smp = samples[m.spec.name];
      for (int e = 0; e < 2; ++e) {
        if (baseline) {
          // Composite only: there are no separate diffuse/specular layers to compare.
          smp["psnr"].push_back(metrics::psnrSrgb(l->comp(e), r.comp(e)));
          smp["ssim"].push_back(metrics::ssim(l->comp(e), r.comp(e)));
          smp["hole"].push_back(metrics::holePercent(l->comp(e)));
          smp["physical"].push_back(metrics::psnrSrgb(l->comp(e), phys.comp(e)));
          const std::string eye = e == 0 ? "left." : "right.";
          smp[eye + "composite_psnr_db"].push_back(smp["psnr"].back());
          smp[eye + "composite_ssim"].push_back(smp["ssim"].back());
          smp[eye + "hole_percent"].push_back(smp["hole"].back());
          continue;
        }
        smp["psnr"].push_back(metrics::psnrSrgb(l->comp(e), r.comp(e)));
        smp["ssim"].push_back(metrics::ssim(l->comp(e), r.comp(e)));
        smp["hole"].push_back(metrics::holePercent(l->comp(e)));
        smp["diffuse"].push_back(metrics::psnrSrgb(l->view(e), r.view(e)));
        smp["specular"].push_back(metrics::psnrSrgb(l->view(2 + e), r.view(2 + e)));
        const metrics::Mask mask = metrics::highlightMask(r.view(2 + e));
        smp["highlight"].push_back(metrics::psnrSrgbMasked(l->view(2 + e), r.view(2 + e), mask));
        smp["physical"].push_back(metrics::psnrSrgb(l->comp(e), phys.comp(e)));
        // Per eye and per layer (the headline numbers above are eye means).
        const std::string eye = e == 0 ? "left." : "right.";
        smp[eye + "composite_psnr_db"].push_back(smp["psnr"].back());
        smp[eye + "composite_ssim"].push_back(smp["ssim"].back());
        smp[eye + "diffuse_psnr_db"].push_back(smp["diffuse"].back());
        smp[eye + "diffuse_ssim"].push_back(metrics::ssim(l->view(e), r.view(e)));
        smp[eye + "specular_psnr_db"].push_back(smp["specular"].back());
        smp[eye + "specular_ssim"].push_back(metrics::ssim(l->view(2 + e), r.view(2 + e)));
        smp[eye + "highlight_psnr_db"].push_back(smp["highlight"].back());
        smp[eye + "hole_percent"].push_back(smp["hole"].back());
      }
      if (micro) {
        // Shift each eye actually gets over the highlight pixels of the cyclopean specular layer.
        engine::GBufferTargets& g = renderer->cyclopean(m.spec.settings.supersample);
        std::vector<uint8_t> bytes;
        engine::FloatImage spec;
        if (!readbackImage(*dev, g.specular, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, bytes) ||
            !decodeToRgba(g.specular.format, g.width, g.height, bytes, spec, error)) {
          return false;
        }
        const std::vector<Rgba> sp = metrics::toRgba(spec);
        const metrics::Mask mask = metrics::highlightMask({sp.data(), g.width, g.height});
        const float* planes = static_cast<const float*>(debug.mapped);
        for (int e = 0; e < 2; ++e) {
          const DebugPlane wbar = e == 0 ? DebugPlane::WbarLeft : DebugPlane::WbarRight;
          const metrics::ShiftStats st =
              metrics::shiftOverMask(planes + debugPlaneOffset(wbar, g.width, g.height), mask, g.width, g.height,
                                     1.0 / double(m.spec.settings.supersample));
          smp["shift_mean"].push_back(st.meanAbs);
          smp["shift_max"].push_back(st.maxAbs);
          smp[std::string(e == 0 ? "left." : "right.") + "shift_mean_px"].push_back(st.meanAbs);
          smp[std::string(e == 0 ? "left." : "right.") + "shift_max_px"].push_back(st.maxAbs);
        }
      }
      if (f == imageFrame) {
        const fs::path dir = fs::path(o.out) / "images";
        engine::FloatImage sbs{o.width * 2, o.height, 4, std::vector<float>(size_t(o.width) * 2 * o.height * 4)};
        for (uint32_t y = 0; y < o.height; ++y) {
          for (uint32_t x = 0; x < o.width; ++x) {
            for (int e = 0; e < 2; ++e) {
              const Rgba& c = l->composite[e][size_t(y) * o.width + x];
              std::copy(c.begin(), c.end(), &sbs.pixels[(size_t(y) * sbs.width + x + e * o.width) * 4]);
            }
          }
        }
        std::string ignored;
        engine::writePngTonemapped((dir / (m.spec.name + "_sbs.png")).string(), sbs, 1.0f, ignored);
        engine::writePngDirect((dir / (m.spec.name + "_heat_L.png")).string(),
                               metrics::errorHeatMap(l->comp(0), r.comp(0)), ignored);
      }
    }
  }
  std::printf("\n");
  destroyBuffer(*dev, debug);

  for (MethodResult& m : report.methods) {
    auto& smp = samples[m.spec.name];
    ErrorSummary& e = m.error;
    e.reference = m.spec.isReference ? m.spec.name : m.spec.reference;
    e.psnr = mean(smp["psnr"]);
    e.ssim = mean(smp["ssim"]);
    e.holePercent = mean(smp["hole"]);
    e.diffusePsnr = mean(smp["diffuse"]);
    e.specularPsnr = mean(smp["specular"]);
    e.highlightPsnr = mean(smp["highlight"]);
    e.physicalPsnr = mean(smp["physical"]);
    e.shiftMeanPx = mean(smp["shift_mean"]);
    double mx = std::numeric_limits<double>::quiet_NaN();
    for (double v : smp["shift_max"]) mx = std::isnan(mx) ? v : std::max(mx, v);
    e.shiftMaxPx = mx;
    e.samples = int(smp["psnr"].size());
    for (int eye = 0; eye < 2; ++eye) {
      const std::string prefix = eye == 0 ? "left." : "right.";
      for (const auto& [key, values] : smp) {
        if (key.rfind(prefix, 0) != 0) continue;
        double v = mean(values);
        if (key.find("shift_max") != std::string::npos) {
          v = std::numeric_limits<double>::quiet_NaN();
          for (double x : values) v = std::isnan(v) ? x : std::max(v, x);
        }
        e.perEye[eye].emplace_back(key.substr(prefix.size()), v);
      }
    }
  }
  auto find = [&](const std::string& name) -> const MethodResult* {
    for (const MethodResult& m : report.methods) {
      if (m.spec.name == name) return &m;
    }
    return nullptr;
  };
  const MethodResult* exact = find("dibr-exact-microdisparity");
  const MethodResult* twoViewRender = find("two-view-render");
  const MethodResult* twoViewMicro = find("two-view-microdisparity");
  const MethodResult* floor = find("copy-floor");
  const MethodResult* gbuffer = find("one-view-gbuffer");
  if (exact && twoViewRender) {
    report.perfOverTwoViewRender = stats(exact->frameMs).median / stats(twoViewRender->frameMs).median;
    report.perfOverTwoView = report.perfOverTwoViewRender;
  }
  if (exact && twoViewMicro)
    report.perfOverTwoViewMicrodisparity = stats(exact->frameMs).median / stats(twoViewMicro->frameMs).median;
  if (exact && floor) report.reprojectOverFloor = stats(exact->passTotalMs).median / stats(floor->passTotalMs).median;
  if (exact && gbuffer) report.passesOverGBuffer = stats(exact->passTotalMs).median / stats(gbuffer->frameMs).median;
  report.exactGainOverCryengineDb = exactGainOverCryengineDb(report);
  return true;
}

}  // namespace luster::bench
