// luster-demo: walks through a scene in stereo. Headless for now (--headless): renders the
// walkthrough offscreen with luster::passes and writes the stereo images and frame times.
#include "options.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace luster::demo {

const char* kHelp =
    "usage: luster-demo --headless [options]\n"
    "  --headless              render without a window (the interactive viewer is not built yet)\n"
    "  --frames N              frames along the walkthrough (default 60)\n"
    "  --out DIR               output folder (default luster-out): per frame anaglyph + side-by-side PNG,\n"
    "                          last frame left/right PNG + EXR, frametimes.json, summary.txt\n"
    "  --scene FILE            .gltf, .glb or scene description .json (default: the built-in scene)\n"
    "  --size WxH              output size per eye (default 1280x720)\n"
    "  --dump DIR              write the last frame's inputs (depth, normal, diffuse, specular) and maps\n"
    "                          (w_c, w_e, w_a, w, wbar_L, wbar_R, hole_L, hole_R) as float EXR\n"
    "  --device cpu|gpu        lavapipe or a GPU (default: $LUSTER_DEVICE, else a GPU if any)\n"
    "  --method M              perf (default) | two-view-physical | two-view-on-surface | two-view-microdisparity\n"
    "  --mode fast|search|exact  DIBR mode of the performance path (default exact)\n"
    "  --steps N               search steps (default 8)\n"
    "  --specular on-surface|microdisparity  (default microdisparity)\n"
    "  --supersample 1|2       render the cyclopean view at 2x2 and filter in the pass (default 1)\n"
    "  --interaxial B          eye separation, scene units (default 0.065)\n"
    "  --zero-parallax Z       zero-parallax distance, scene units (default 3)\n"
    "  --wb PX --cmax C --edge-threshold T   microdisparity settings (defaults 1.5, 0.03, 0.02)\n"
    "  --exposure X            linear scale before tonemapping the PNGs (default 1)\n"
    "  --png-every N           per-frame PNGs only every N frames (default 1)\n"
    "  --help                  this text\n"
    "Environment: LUSTER_VALIDATION=1 enables the Khronos validation layer.\n";

namespace {

bool parseFloat(const char* v, float& out) {
  char* end = nullptr;
  out = std::strtof(v, &end);
  return end && *end == '\0' && end != v;
}

}  // namespace

bool parseOptions(int argc, char** argv, Options& o, std::string& error) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const char* v = nullptr;
    auto value = [&]() {
      if (i + 1 >= argc) {
        error = a + " needs a value.";
        return false;
      }
      v = argv[++i];
      return true;
    };
    auto number = [&](float& out, float lo, float hi) {
      if (!value()) return false;
      if (!parseFloat(v, out) || !(out >= lo && out <= hi)) {
        error = a + " must be a number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], not '" + v + "'.";
        return false;
      }
      return true;
    };
    float f = 0;
    if (a == "--help" || a == "-h") {
      error.clear();
      return false;
    } else if (a == "--headless") {
      o.headless = true;
    } else if (a == "--frames" || a == "--steps" || a == "--supersample" || a == "--png-every") {
      if (!number(f, 1, a == "--frames" ? 100000 : a == "--steps" ? 64 : a == "--supersample" ? 2 : 1000)) return false;
      const int n = int(f);
      if (a == "--frames") o.frames = n;
      if (a == "--steps") o.stereo.searchSteps = uint32_t(n);
      if (a == "--supersample") o.stereo.supersample = uint32_t(n);
      if (a == "--png-every") o.pngEvery = n;
    } else if (a == "--out" || a == "--scene" || a == "--dump") {
      if (!value()) return false;
      (a == "--out" ? o.out : a == "--scene" ? o.scene : o.dump) = v;
    } else if (a == "--size") {
      if (!value()) return false;
      unsigned w = 0, h = 0;
      if (std::sscanf(v, "%ux%u", &w, &h) != 2 || w < 8 || h < 8 || w > 8192 || h > 8192) {
        error = "--size must be WxH with each side in 8..8192, not '" + std::string(v) + "'.";
        return false;
      }
      o.width = w;
      o.height = h;
    } else if (a == "--device") {
      if (!value()) return false;
      if (std::strcmp(v, "cpu") == 0) o.device = engine::DevicePreference::Cpu;
      else if (std::strcmp(v, "gpu") == 0) o.device = engine::DevicePreference::Gpu;
      else return error = "--device must be cpu or gpu, not '" + std::string(v) + "'.", false;
    } else if (a == "--method") {
      if (!value()) return false;
      const std::string m = v;
      if (m == "perf") o.method = engine::Method::Performance;
      else if (m == "two-view-physical") o.method = engine::Method::TwoViewPhysical;
      else if (m == "two-view-on-surface") o.method = engine::Method::TwoViewOnSurface;
      else if (m == "two-view-microdisparity") o.method = engine::Method::TwoViewMicrodisparity;
      else return error = "--method must be perf, two-view-physical, two-view-on-surface or two-view-microdisparity.", false;
    } else if (a == "--mode") {
      if (!value()) return false;
      const std::string m = v;
      if (m == "fast") o.stereo.mode = DibrMode::Fast;
      else if (m == "search") o.stereo.mode = DibrMode::Search;
      else if (m == "exact") o.stereo.mode = DibrMode::Exact;
      else return error = "--mode must be fast, search or exact, not '" + m + "'.", false;
    } else if (a == "--specular") {
      if (!value()) return false;
      const std::string m = v;
      if (m == "on-surface") o.stereo.specular = SpecularMode::OnSurface;
      else if (m == "microdisparity") o.stereo.specular = SpecularMode::Microdisparity;
      else return error = "--specular must be on-surface or microdisparity, not '" + m + "'.", false;
    } else if (a == "--interaxial") {
      if (!number(o.stereo.rig.interaxial, 0.0f, 1e6f)) return false;
    } else if (a == "--zero-parallax") {
      if (!number(o.stereo.rig.zeroParallaxDistance, 1e-6f, 1e9f)) return false;
    } else if (a == "--wb") {
      if (!number(o.stereo.microdisparity.wb, 0.0f, kMaxShiftPx)) return false;
    } else if (a == "--cmax") {
      if (!number(o.stereo.microdisparity.cmax, 1e-6f, 1e6f)) return false;
    } else if (a == "--edge-threshold") {
      if (!number(o.stereo.microdisparity.edgeThreshold, 1e-6f, 1e6f)) return false;
    } else if (a == "--exposure") {
      if (!number(o.exposure, 1e-6f, 1e6f)) return false;
    } else {
      error = "unknown option '" + a + "' (see --help).";
      return false;
    }
  }
  if (!o.headless) {
    error = "the interactive viewer is not available yet: pass --headless.";
    return false;
  }
  return true;
}

}  // namespace luster::demo

int main(int argc, char** argv) {
  luster::demo::Options o;
  std::string error;
  if (!luster::demo::parseOptions(argc, argv, o, error)) {
    if (error.empty()) {
      std::fputs(luster::demo::kHelp, stdout);
      return 0;
    }
    std::fprintf(stderr, "luster-demo: %s\n", error.c_str());
    return 2;
  }
  return luster::demo::runHeadless(o);
}
