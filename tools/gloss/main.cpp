// luster-gloss-study: the measurements behind the glossiness term w_g, the distance fade w_z and
// the temporal stability of the highlight shift (docs/passes.md, "Beyond the paper").
//
//   luster-gloss-study highlights [--scene F]...   highlight disparity per roughness: physical
//        two-view reference against the performance path (on-surface, microdisparity, + w_g);
//        writes highlights.csv and gloss_disparity.svg into --out
//   luster-gloss-study temporal [--scene F]        frame-to-frame change of w-bar on smoothly moving
//        surfaces over the walkthrough (mean and 99th percentile, output px)
#include "study.h"

#include "io/image_io.h"
#include "scene/scene_description.h"

#include <algorithm>
#include <cstdio>
#include <cstring>

namespace luster::gloss {

bool openSession(const Options& o, const std::string& scene, Session& s, std::string& error) {
  if (!engine::loadAnyScene(scene, s.scene, s.path, error)) return false;
  if (!o.environment.empty()) engine::setEnvironmentFile(s.scene, o.environment);
  engine::DeviceOptions dopt;
  dopt.preference = o.device;
  s.dev = engine::Device::create(dopt, error);
  if (!s.dev) return false;
  s.renderer = engine::StereoRenderer::create(*s.dev, s.scene, o.width, o.height, error);
  if (!s.renderer) return false;
  s.width = o.width;
  s.height = o.height;
  s.debug = engine::createBuffer(*s.dev, debugMapsSize(o.width, o.height), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, true);
  return true;
}

void closeSession(Session& s) {
  if (s.dev && s.debug.buffer) engine::destroyBuffer(*s.dev, s.debug);
  s.renderer.reset();
  s.dev.reset();
}

bool renderFrame(Session& s, engine::Method method, const engine::StereoSettings& settings, const glm::mat4& world,
                 Frame& out, std::string& error) {
  engine::StereoSettings st = settings;
  st.form = OutputForm::Layers;
  st.supersample = 1;
  st.roughnessTarget = true;  // readCentre reads it back
  const bool perf = method == engine::Method::Performance;
  st.debugMaps = perf ? s.debug.buffer : VK_NULL_HANDLE;
  bool ok = true;
  if (s.dev->submitAndWait(
          [&](VkCommandBuffer cmd) { ok = s.renderer->record(cmd, method, world, s.path.yfov, st, error); }) < 0.0 ||
      !ok) {
    if (error.empty()) error = "submitting the frame failed";
    return false;
  }
  if (!s.renderer->readLayers(out.layers)) {
    error = "reading the layers back failed";
    return false;
  }
  if (perf) {
    const float* m = static_cast<const float*>(s.debug.mapped);
    out.debug.assign(m, m + debugMapsSize(s.width, s.height) / sizeof(float));
  }
  return true;
}

bool readCentre(Session& s, std::vector<float>& depth, std::vector<float>& roughness, std::vector<float>& specularLum,
                std::string& error) {
  engine::GBufferTargets& g = s.renderer->cyclopean(1);
  std::vector<uint8_t> db, rb, sb;
  engine::FloatImage d, sp;
  if (!engine::readbackImage(*s.dev, g.depth, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, db) ||
      !engine::readbackImage(*s.dev, g.roughness, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, rb) ||
      !engine::readbackImage(*s.dev, g.specular, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, sb) ||
      !engine::decodeToRgba(g.depth.format, g.width, g.height, db, d, error) ||
      !engine::decodeToRgba(g.specular.format, g.width, g.height, sb, sp, error)) {
    if (error.empty()) error = "reading the cyclopean G-buffer back failed";
    return false;
  }
  const size_t n = size_t(g.width) * g.height;
  depth.resize(n);
  roughness.resize(n);
  specularLum.resize(n);
  for (size_t i = 0; i < n; ++i) {
    depth[i] = d.pixels[i * 4];
    roughness[i] = float(rb[i]) / 255.0f;
    specularLum[i] = 0.2126f * sp.pixels[i * 4] + 0.7152f * sp.pixels[i * 4 + 1] + 0.0722f * sp.pixels[i * 4 + 2];
  }
  return true;
}

bool writePlanePng(const std::string& path, const Frame& f, DebugPlane plane, uint32_t W, uint32_t H) {
  const size_t n = size_t(W) * H;
  engine::FloatImage img{W, H, 3, std::vector<float>(n * 3)};
  const float* p = f.debug.data() + debugPlaneOffset(plane, W, H);
  for (size_t i = 0; i < n * 3; ++i) img.pixels[i] = std::min(std::max(p[i / 3], 0.0f), 1.0f);
  std::string error;
  return engine::writePngDirect(path, img, error);
}

}  // namespace luster::gloss

namespace {

const char* kHelp =
    "usage: luster-gloss-study highlights|temporal [options]\n"
    "  --scene FILE     scene (repeatable; highlights default: the anisotropy-spheres and clearcoat-test\n"
    "                   assets; temporal default: the built-in scene)\n"
    "  --environment F  equirectangular .hdr/.exr lighting the scenes (default: the procedural studio)\n"
    "  --out DIR        output folder (default out/gloss)\n"
    "  --size WxH       output size per eye (default 640x360)\n"
    "  --frames N       temporal: frames along the walkthrough (default 60, the demo's)\n"
    "  --cmax C         temporal: the curvature cut-off measured (default the library's 0.03)\n"
    "  --t T            highlights: walkthrough time of the measured frame (default 0)\n"
    "  --device cpu|gpu lavapipe or a GPU\n";

}  // namespace

int main(int argc, char** argv) {
  using namespace luster::gloss;
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool hasValue = i + 1 < argc;
    if (a == "--help" || a == "-h") {
      std::fputs(kHelp, stdout);
      return 0;
    } else if ((a == "highlights" || a == "temporal") && o.study.empty()) {
      o.study = a;
    } else if (a == "--scene" && hasValue) {
      o.scenes.emplace_back(argv[++i]);
    } else if (a == "--environment" && hasValue) {
      o.environment = argv[++i];
    } else if (a == "--out" && hasValue) {
      o.out = argv[++i];
    } else if (a == "--size" && hasValue) {
      if (std::sscanf(argv[++i], "%ux%u", &o.width, &o.height) != 2 || o.width < 16 || o.height < 16) {
        std::fprintf(stderr, "luster-gloss-study: --size must be WxH (>= 16x16)\n");
        return 2;
      }
    } else if (a == "--frames" && hasValue) {
      o.frames = std::atoi(argv[++i]);
      if (o.frames < 2) {
        std::fprintf(stderr, "luster-gloss-study: --frames must be >= 2\n");
        return 2;
      }
    } else if (a == "--cmax" && hasValue) {
      o.microdisparity.cmax = float(std::atof(argv[++i]));
    } else if (a == "--t" && hasValue) {
      o.t = float(std::atof(argv[++i]));
    } else if (a == "--device" && hasValue) {
      const std::string v = argv[++i];
      o.device = v == "cpu" ? luster::engine::DevicePreference::Cpu : luster::engine::DevicePreference::Gpu;
    } else {
      std::fprintf(stderr, "luster-gloss-study: unknown or incomplete option '%s' (see --help)\n", a.c_str());
      return 2;
    }
  }
  if (o.study.empty()) {
    std::fputs(kHelp, stderr);
    return 2;
  }
  return o.study == "highlights" ? runHighlights(o) : runTemporal(o);
}
