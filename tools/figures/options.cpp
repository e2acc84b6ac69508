#include "options.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace luster::figures {

namespace {

const char* kHelp =
    "usage: luster-figures [options]\n"
    "  --out DIR            output folder (default out/figures)\n"
    "  --scene FILE         scene description .json or glTF (default: the built-in scene)\n"
    "  --environment FILE   equirectangular .hdr/.exr lighting the scene (default: the procedural studio)\n"
    "  --t T                walkthrough time in [0,1] (default 0.02)\n"
    "  --size WxH           output size per eye (default 640x360)\n"
    "  --device cpu|gpu     lavapipe or a GPU (default: $LUSTER_DEVICE, else a GPU if any)\n"
    "  --interaxial B       eye separation, scene units (default 0.065)\n"
    "  --zero-parallax Z    zero-parallax distance (default 3)\n"
    "  --exposure E         display exposure (default 1)\n"
    "  --constraint X,Y,H,EPS  an artistic constraint in output px (repeatable; replaces the defaults,\n"
    "                       which are placed for the default scene at t = 0.02 and 640x360)\n"
    "  --no-constraints     no artistic constraints (w_a = 1)\n"
    "  --reduce K           box-filter the full-frame images by K (default 2; crops stay full resolution)\n"
    "  --crop NAME=X,Y,W,H  a zoom region in output px; NAME is spheres-small, spheres-large, edge or\n"
    "                       constraints (defaults fit the default scene at t = 0.02 and 640x360)\n";

bool parseFloats(const char* s, float* out, int n) {
  std::string str(s);
  size_t pos = 0;
  for (int i = 0; i < n; ++i) {
    const size_t end = str.find(',', pos);
    if ((i < n - 1) != (end != std::string::npos)) return false;
    const std::string part = str.substr(pos, end == std::string::npos ? std::string::npos : end - pos);
    char* e = nullptr;
    out[i] = std::strtof(part.c_str(), &e);
    if (part.empty() || !e || *e || !std::isfinite(out[i])) return false;
    pos = end + 1;
  }
  return true;
}

}  // namespace

int parseArguments(int argc, char** argv, Options& o) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto fail = [&](const std::string& why) {
      std::fprintf(stderr, "luster-figures: %s\n", why.c_str());
      return 2;
    };
    if (a == "--help" || a == "-h") {
      std::fputs(kHelp, stdout);
      return 0;
    }
    if (a == "--no-constraints") {
      o.constraintsGiven = true;
      continue;
    }
    const char* v = i + 1 < argc ? argv[i + 1] : nullptr;
    if (!v) return fail(a + " needs a value (see --help)");
    ++i;
    float f[4];
    if (a == "--out")
      o.out = v;
    else if (a == "--scene")
      o.scene = v;
    else if (a == "--environment")
      o.environment = v;
    else if (a == "--t") {
      if (!parseFloats(v, f, 1) || f[0] < 0.0f || f[0] > 1.0f) return fail("--t must be in [0,1]");
      o.t = f[0];
    } else if (a == "--size") {
      unsigned w = 0, h = 0;
      if (std::sscanf(v, "%ux%u", &w, &h) != 2 || w < 64 || h < 64 || w > 4096 || h > 4096)
        return fail("--size must be WxH with sides in 64..4096");
      o.width = w, o.height = h;
    } else if (a == "--device") {
      if (!std::strcmp(v, "cpu"))
        o.device = engine::DevicePreference::Cpu;
      else if (!std::strcmp(v, "gpu"))
        o.device = engine::DevicePreference::Gpu;
      else
        return fail("--device must be cpu or gpu");
    } else if (a == "--interaxial" || a == "--zero-parallax" || a == "--exposure") {
      if (!parseFloats(v, f, 1) || f[0] < 0.0f || (a != "--interaxial" && f[0] <= 0.0f))
        return fail(a + " must be a finite number (>= 0; zero-parallax and exposure > 0)");
      (a == "--interaxial" ? o.rig.interaxial : a == "--exposure" ? o.exposure : o.rig.zeroParallaxDistance) = f[0];
    } else if (a == "--reduce") {
      if (!parseFloats(v, f, 1) || f[0] < 1.0f || f[0] > 8.0f || f[0] != std::floor(f[0]))
        return fail("--reduce must be an integer in 1..8");
      o.reduce = int(f[0]);
    } else if (a == "--constraint") {
      if (!parseFloats(v, f, 4) || std::fabs(f[2]) > 16.0f || f[3] <= 0.0f)
        return fail("--constraint must be X,Y,H,EPS with |H| <= 16 and EPS > 0");
      if (!o.constraintsGiven) o.constraints.clear();
      o.constraintsGiven = true;
      o.constraints.push_back({f[0], f[1], f[2], f[3]});
    } else if (a == "--crop") {
      const std::string s(v);
      const size_t eq = s.find('=');
      if (eq == std::string::npos || !parseFloats(s.c_str() + eq + 1, f, 4) || f[2] < 1.0f || f[3] < 1.0f)
        return fail("--crop must be NAME=X,Y,W,H");
      const Rect r{int(f[0]), int(f[1]), int(f[2]), int(f[3])};
      const std::string name = s.substr(0, eq);
      if (name == "spheres-small")
        o.smallSphere = r;
      else if (name == "spheres-large")
        o.largeSphere = r;
      else if (name == "edge")
        o.edge = r;
      else if (name == "constraints")
        o.constraint = r;
      else
        return fail("--crop NAME must be spheres-small, spheres-large, edge or constraints");
    } else {
      return fail("unknown option '" + a + "' (see --help)");
    }
  }
  return -1;
}

void scaleDefaultsToSize(Options& o) {
  const float sx = float(o.width) / 640.0f, sy = float(o.height) / 360.0f;
  if (!o.constraintsGiven) {
    // Placed for the default scene at t = 0.02, 640x360: raise the large red sphere's highlight
    // disparity (h = +1: twice the shift) and lower the mirror panel's (h = -2: a quarter of it,
    // against the cardboard reflection of Fig. 8).
    o.constraints = {{262.0f * sx, 178.0f * sy, 1.0f, 1.0f / (30.0f * 30.0f * sx * sx)},
                     {466.0f * sx, 135.0f * sy, -2.0f, 1.0f / (40.0f * 40.0f * sx * sx)}};
  }
  auto scaled = [&](Rect r) {
    return Rect{int(float(r.x) * sx), int(float(r.y) * sy), std::max(1, int(float(r.w) * sx)),
                std::max(1, int(float(r.h) * sy))};
  };
  o.smallSphere = scaled(o.smallSphere);
  o.largeSphere = scaled(o.largeSphere);
  if (o.edge.w > 0) o.edge = scaled(o.edge);
}

}  // namespace luster::figures
