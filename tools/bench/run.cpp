// The benchmark loop. Timing and error measurement are separate passes over the walkthrough:
//   * timing: every frame renders every method in rotation (the start rotates with the frame, so
//     lavapipe's drift hits all methods alike); wall time around submit + wait, plus the pass
//     library's own timestamps; nothing is read back;
//   * errors (errors.cpp): on a few frames spread over the path, the references (1 spp and 4x4
//     anti-aliased) are rendered and read back, then each method is rendered, read back and
//     compared; the anti-aliased references are rendered there only (not in the rotation).
#include "bench.h"

#include "scene/scene_description.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

namespace luster::bench {
namespace {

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
    s.settings.guardBandPx = o.guardBandPx;  // read by the performance path and one-view-gbuffer only
    s.role = role;
    s.isReference = s.role == "reference";
    s.reference = reference;
    list.push_back(s);
    return &list.back();
  };
  add("two-view-physical", engine::Method::TwoViewPhysical, "reference", "");
  add("two-view-on-surface", engine::Method::TwoViewOnSurface, "reference", "");
  add("two-view-microdisparity", engine::Method::TwoViewMicrodisparity, "reference", "");
  // The anti-aliased ground truth (4x4 samples per output pixel, box-filtered): the default
  // reference of every method whose reference is the 1-spp one of the same name.
  for (auto [name, method] : {std::pair{"two-view-physical-aa", engine::Method::TwoViewPhysical},
                              std::pair{"two-view-on-surface-aa", engine::Method::TwoViewOnSurface},
                              std::pair{"two-view-microdisparity-aa", engine::Method::TwoViewMicrodisparity}}) {
    MethodSpec* s = add(name, method, "reference", "");
    s->settings.supersample = 4;
    s->timed = false;
  }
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
        s.settings.guardBandPx = o.guardBandPx;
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

bool planRig(const Options& o, engine::Device& dev, engine::StereoRenderer& renderer, const engine::CameraPath& path,
             Report& report, std::string& error) {
  auto rig = engine::RigController::create(dev, o.width, o.rigOptions.mode, o.rigOptions.budget, o.rig, error);
  if (!rig) return false;
  const float hfov = engine::horizontalFov(path.yfov, o.width, o.height);
  report.rig = o.rigOptions;
  report.nearPlane = renderer.nearPlane();
  report.rigFrames.clear();
  std::vector<double> hostMs;
  for (int f = 0; f < o.frames; ++f) {
    const float t = o.frames == 1 ? 0.0f : float(f) / float(o.frames - 1);
    bool ok = true;
    const double wall = dev.submitAndWait([&](VkCommandBuffer cmd) {
      ok = renderer.record(cmd, engine::Method::OneViewGBuffer, path.at(t).world(), path.yfov, {}, error);
      if (ok) rig->record(cmd, renderer.lastDepth(), renderer.lastFirstPersonMask());
    });
    if (!ok || wall < 0.0) return false;
    const auto start = std::chrono::steady_clock::now();
    if (f == 0) rig->prime(renderer.nearPlane(), hfov);  // frame 0: from its own depth
    const engine::RigValues used = rig->state().values;
    if (f > 0) rig->update(renderer.nearPlane(), hfov);  // frame f's depth measured, for frame f + 1
    hostMs.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    report.rigFrames.push_back(engine::frameRecord(used, rig->state().range, o.width, hfov));
    // The smoother stepped on frame f's depth after `used` was taken: frame f + 1 gets the new value.
  }
  report.rigMeasureMs = stats(hostMs).median;
  std::printf("luster-bench: %s\n", engine::rigSummary(report.rig, report.rigFrames).c_str());
  return true;
}

engine::StereoSettings settingsOfFrame(const Options& o, const Report& report, int f, engine::StereoSettings base,
                                       VkBuffer debug, bool layers) {
  const engine::StereoRig rig = rigOfFrame(o, report, f);
  base.rig.interaxial = rig.interaxial;
  base.rig.zeroParallaxDistance = rig.zeroParallaxDistance;
  base.debugMaps = debug;
  base.form = layers ? OutputForm::Layers : OutputForm::StereoPair;
  return base;
}

engine::StereoRig rigOfFrame(const Options& o, const Report& r, int f) {
  engine::StereoRig rig = o.rig;
  if (f >= 0 && size_t(f) < r.rigFrames.size()) {
    rig.interaxial = r.rigFrames[size_t(f)].rig.interaxial;
    rig.zeroParallaxDistance = r.rigFrames[size_t(f)].rig.zeroParallax;
  }
  return rig;
}

bool run(const Options& o, Report& report, std::string& error) {
  engine::Scene scene;
  engine::CameraPath path;
  std::vector<std::string> warnings;
  if (!engine::loadAnyScene(o.scene, scene, path, error, &warnings)) return false;
  if (!o.environment.empty()) engine::setEnvironmentFile(scene, o.environment);
  const size_t warningCount = engine::printSceneWarnings("luster-bench", warnings);
  engine::DeviceOptions dopt;
  dopt.preference = o.device;
  auto dev = engine::Device::create(dopt, error);
  if (!dev) return false;
  auto renderer = engine::StereoRenderer::create(*dev, scene, o.width, o.height, error, o.guardBandPx, o.outputFormat);
  if (!renderer) return false;

  report.device = dev->name();
  report.scene = o.scene.empty() ? scene.name : o.scene;
  report.width = o.width;
  report.height = o.height;
  report.guardBandPx = o.guardBandPx;
  report.outputFormat = o.outputFormat;
  report.frames = o.frames;
  report.methods.clear();
  for (const MethodSpec& s : methodList(o)) report.methods.push_back({s, {}, {}, {}, {}, {}, {}});
  const size_t n = report.methods.size();
  std::printf("luster-bench: %s (%zu triangles, %zu loader warnings) on %s, %ux%u, %d frames x %zu methods\n",
              report.scene.c_str(), scene.triangleCount(), warningCount, report.device.c_str(), o.width, o.height,
              o.frames, n);

  // Timing renders the composites (StereoPair: what an engine presents); error frames render the
  // four layers so that diffuse and specular can be compared separately.
  if (!planRig(o, *dev, *renderer, path, report, error)) return false;
  auto render = [&](MethodResult& m, int frame, const glm::mat4& world, VkBuffer debug, bool layers) {
    const engine::StereoSettings s = settingsOfFrame(o, report, frame, m.spec.settings, debug, layers);
    bool ok = true;
    const double wall = dev->submitAndWait(
        [&](VkCommandBuffer cmd) { ok = renderer->record(cmd, m.spec.method, world, path.yfov, s, error); });
    return ok && wall >= 0.0 ? wall : -1.0;
  };

  // ---- timing (the methods in the rotation)
  std::vector<size_t> timed;
  for (size_t k = 0; k < n; ++k) {
    if (report.methods[k].spec.timed) timed.push_back(k);
  }
  for (int f = 0; f < o.frames; ++f) {
    const float t = o.frames == 1 ? 0.0f : float(f) / float(o.frames - 1);
    const glm::mat4 world = path.at(t).world();
    for (size_t k = 0; k < timed.size(); ++k) {
      MethodResult& m = report.methods[timed[(k + size_t(f)) % timed.size()]];
      const double wall = render(m, f, world, VK_NULL_HANDLE, false);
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
  if (!measureErrors(o, *dev, *renderer, path, report, error)) return false;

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
    std::vector<double> perFrame;
    for (size_t i = 0; i < exact->frameMs.size() && i < twoViewRender->frameMs.size(); ++i)
      perFrame.push_back(exact->frameMs[i] / twoViewRender->frameMs[i]);
    report.perfOverTwoViewPaired = stats(perFrame);
  }
  if (exact && twoViewMicro)
    report.perfOverTwoViewMicrodisparity = stats(exact->frameMs).median / stats(twoViewMicro->frameMs).median;
  if (exact && floor) report.reprojectOverFloor = stats(exact->passTotalMs).median / stats(floor->passTotalMs).median;
  if (exact && gbuffer) report.passesOverGBuffer = stats(exact->passTotalMs).median / stats(gbuffer->frameMs).median;
  report.exactGainOverCryengineDb = exactGainOverCryengineDb(report);
  report.exactGainOverCryengineEdgeDb = exactGainOverCryengineDb(report, "edge_band");
  return true;
}

}  // namespace luster::bench
