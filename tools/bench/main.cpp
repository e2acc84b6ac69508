// luster-bench: the frame-time benchmark. See docs/benchmark.md.
#include "bench.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>

namespace {

const char* kHelp =
    "usage: luster-bench [options]\n"
    "  --scene FILE        scene description .json or glTF (default: the built-in scene)\n"
    "  --environment FILE  equirectangular .hdr/.exr lighting the scene (default: the procedural studio)\n"
    "  --size WxH          output size per eye (default 1280x720)\n"
    "  --frames N          walkthrough frames, each renders every method (default 10; frame 0 is warm-up)\n"
    "  --error-frames N    frames compared against the references (default 3)\n"
    "  --image-frame N     frame whose stereo images and heat maps are written (default: middle error frame)\n"
    "  --out DIR           output folder (default out/bench): bench.json, bench.csv, speed_vs_error.svg, images/\n"
    "  --device cpu|gpu    lavapipe or a GPU (default: $LUSTER_DEVICE, else a GPU if any)\n"
    "  --rig auto|manual   stereo rig (default auto: zero parallax and interaxial per frame from the depth range\n"
    "                      within the comfort budget, the same for every method of a frame; docs/stereo.md)\n"
    "  --comfort-crossed PCT    auto rig: largest crossed parallax, % of the width (default 2, in (0, 10])\n"
    "  --comfort-uncrossed PCT  auto rig: largest uncrossed parallax, % of the width (default 1, in (0, 10])\n"
    "  --interaxial B      manual rig: eye separation in scene units (default 0.065); implies --rig manual\n"
    "  --zero-parallax Z   manual rig: zero-parallax distance (default 3); implies --rig manual\n"
    "  --guard-band PX     render the centre view PX output pixels wider on each side (same focal length) and\n"
    "                      crop the eyes to its middle: the screen-edge disocclusions get real content\n"
    "                      (performance path and one-view-gbuffer; default 0, at most 512)\n"
    "  --output-format rgba16f|b10g11r11  format of every method's output images, the library's and the\n"
    "                      two-view-render baseline's (default rgba16f; b10g11r11: 4 bytes per pixel, no alpha,\n"
    "                      so the holes column reads 0)\n"
    "  --quick             fewer methods (fast, search8, exact; ss2 only for exact)\n";

bool toInt(const char* s, int lo, int hi, int& out) {
  char* e = nullptr;
  const long v = std::strtol(s, &e, 10);
  if (!e || *e || v < lo || v > hi) return false;
  out = int(v);
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  luster::bench::Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const char* v = i + 1 < argc ? argv[i + 1] : nullptr;
    auto fail = [&](const std::string& why) {
      std::fprintf(stderr, "luster-bench: %s\n", why.c_str());
      return 2;
    };
    if (a == "--help" || a == "-h") {
      std::fputs(kHelp, stdout);
      return 0;
    }
    if (a == "--quick") {
      o.quick = true;
      continue;
    }
    if (!v) return fail(a + " needs a value (see --help)");
    ++i;
    if (a == "--scene")
      o.scene = v;
    else if (a == "--environment")
      o.environment = v;
    else if (a == "--out")
      o.out = v;
    else if (a == "--size") {
      unsigned w = 0, h = 0;
      if (std::sscanf(v, "%ux%u", &w, &h) != 2 || w < 8 || h < 8 || w > 4096 || h > 4096)
        return fail("--size must be WxH with sides in 8..4096");
      o.width = w, o.height = h;
    } else if (a == "--frames") {
      if (!toInt(v, 1, 100000, o.frames)) return fail("--frames must be a positive integer");
    } else if (a == "--error-frames") {
      if (!toInt(v, 1, 1000, o.errorFrames)) return fail("--error-frames must be in 1..1000");
    } else if (a == "--image-frame") {
      if (!toInt(v, 0, 100000, o.imageFrame)) return fail("--image-frame must be a frame index");
    } else if (a == "--device") {
      if (!std::strcmp(v, "cpu"))
        o.device = luster::engine::DevicePreference::Cpu;
      else if (!std::strcmp(v, "gpu"))
        o.device = luster::engine::DevicePreference::Gpu;
      else
        return fail("--device must be cpu or gpu");
    } else if (a == "--interaxial" || a == "--zero-parallax") {
      char* e = nullptr;
      const float f = std::strtof(v, &e);
      if (!e || *e || !std::isfinite(f) || f < 0.0f || (a == "--zero-parallax" && f <= 0.0f))
        return fail(a + " must be a finite number (>= 0; zero-parallax > 0)");
      (a == "--interaxial" ? o.rig.interaxial : o.rig.zeroParallaxDistance) = f;
      o.rigOptions.manualGiven = true;
    } else if (a == "--guard-band") {
      int g = 0;
      if (!toInt(v, 0, int(luster::kMaxGuardBandPx), g)) return fail("--guard-band must be an integer in 0..512");
      o.guardBandPx = uint32_t(g);
    } else if (a == "--output-format") {
      if (!std::strcmp(v, "rgba16f"))
        o.outputFormat = VK_FORMAT_R16G16B16A16_SFLOAT;
      else if (!std::strcmp(v, "b10g11r11"))
        o.outputFormat = VK_FORMAT_B10G11R11_UFLOAT_PACK32;
      else
        return fail("--output-format must be rgba16f or b10g11r11, not '" + std::string(v) + "'");
    } else if (a == "--rig") {
      if (!luster::engine::parseRigMode(v, o.rigOptions.mode))
        return fail("--rig must be auto or manual, not '" + std::string(v) + "'");
      o.rigOptions.modeGiven = true;
    } else if (a == "--comfort-crossed" || a == "--comfort-uncrossed") {
      char* e = nullptr;
      const float f = std::strtof(v, &e);
      if (!e || *e || e == v) return fail(a + " must be a number (percent of the image width), not '" + v + "'");
      (a == "--comfort-crossed" ? o.rigOptions.budget.crossedPercent : o.rigOptions.budget.uncrossedPercent) = f;
      o.rigOptions.budgetGiven = true;
    } else {
      return fail("unknown option '" + a + "' (see --help)");
    }
  }
  std::string rigError;
  if (!luster::engine::resolveRigOptions(o.rigOptions, rigError)) {
    std::fprintf(stderr, "luster-bench: %s\n", rigError.c_str());
    return 2;
  }
  std::error_code ec;
  std::filesystem::create_directories(o.out, ec);
  if (ec) {
    std::fprintf(stderr, "luster-bench: cannot create %s: %s\n", o.out.c_str(), ec.message().c_str());
    return 1;
  }
  luster::bench::Report report;
  std::string error;
  if (!luster::bench::run(o, report, error) || !luster::bench::writeReport(o, report, error)) {
    std::fprintf(stderr, "luster-bench: %s\n", error.c_str());
    return 1;
  }
  std::printf(
      "luster-bench: wrote %s/bench.json; perf/two-view-render %.3f, reproject/floor %.3f, "
      "passes/gbuffer %.3f\n",
      o.out.c_str(), report.perfOverTwoView, report.reprojectOverFloor, report.passesOverGBuffer);
  return 0;
}
