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
  if (!o.environment.empty()) engine::setEnvironmentFile(scene, o.environment);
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
