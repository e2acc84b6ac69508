#include "options.h"

#include <nlohmann/json.hpp>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>

namespace luster::convert {

namespace {

bool parseFloat(const std::string& flag, const std::string& text, float& out, std::string& error) {
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(v) ||
      std::fabs(v) > 3.0e38) {
    error = flag + " needs a finite number, got '" + text + "'.";
    return false;
  }
  out = float(v);
  return true;
}

bool parseUint(const std::string& flag, const std::string& text, uint32_t& out, std::string& error) {
  errno = 0;
  char* end = nullptr;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE || v < 0 || v > 1000000) {
    error = flag + " needs a whole number, got '" + text + "'.";
    return false;
  }
  out = uint32_t(v);
  return true;
}

std::string fmt(float v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace

std::string usage() {
  return R"(luster-convert: diffuse + specular layers and a depth map to a stereo pair with
highlight microdisparity (Templin et al. 2012, the 2D-to-3D use case). See docs/convert.md.

Inputs (one set, or --batch):
  --diffuse FILE        diffuse layer: PNG 8/16-bit (sRGB-encoded) or EXR (linear); 1, 3 or 4 channels
  --specular FILE       specular layer, same formats and size as --diffuse
  --depth FILE          depth map, 1 channel: 16-bit (or 8-bit) PNG or EXR
  --normals FILE        optional view-space normals: PNG (n*0.5+0.5) or EXR (signed); 3 or 4 channels.
                        Without it: the constant normal (0,0,1), as in the paper
  --batch LIST          text file, one set per line: diffuse specular depth [normals]; '#' comments
Depth and camera:
  --depth-kind K        linear | inverse | disparity (default linear)
  --near Z --far Z      view-distance range of the depth map (linear, inverse: required there)
  --zero-parallax Z     distance of the screen plane (default 2 / (1/near + 1/far))
  --max-disparity P     largest per-eye shift in the image, px, (0, 512] (default 8)
  --interaxial B        eye separation in the units of near/far (instead of --max-disparity)
  --hfov DEG            horizontal field of view, (0, 180) (default 60)
Microdisparity and reprojection:
  --wb PX               basic highlight shift w_b, output px, [0, 4] (default 1.5)
  --cmax C              curvature cut-off c_max > 0 (default 0.03)
  --edge-threshold T    depth-edge threshold > 0 (default 0.02)
  --constraints FILE    JSON {"constraints": [{"x":..,"y":..,"h":..,"eps":..}]}, output px
  --mode M              fast | search | exact (default exact)
  --steps N             search steps, 1..64 (default 8)
  --cpu                 run the CPU reference instead of the GPU library
Outputs:
  --out DIR             left.exr right.exr left.png right.png sbs.png anaglyph.png
  --dump                also w_c.exr w_e.exr w_a.exr w.exr wbar_L.exr wbar_R.exr hole_L.exr hole_R.exr
  --exposure E          exposure of the PNGs, > 0 (default 1)
  --help                this text
Exit status: 0 success, 1 a set failed (bad input, or the run failed), 2 bad command line.
)";
}

bool parseOptions(const std::vector<std::string>& args, Options& o, std::string& error) {
  o = Options{};
  bool stepsSet = false;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&](std::string& v) {
      if (i + 1 >= args.size() || args[i + 1].rfind("--", 0) == 0) {
        error = a + " needs a value.";
        return false;
      }
      v = args[++i];
      return true;
    };
    std::string v;
    auto number = [&](float& dst) { return value(v) && parseFloat(a, v, dst, error); };
    auto optNumber = [&](std::optional<float>& dst) {
      float f = 0.0f;
      if (!number(f)) return false;
      dst = f;
      return true;
    };
    auto path = [&](std::string& dst) {
      if (!value(dst)) return false;
      if (dst.empty()) {
        error = a + " needs a file name, got an empty string.";
        return false;
      }
      return true;
    };
    bool ok = true;
    if (a == "--help" || a == "-h") {
      o.help = true;
      return true;
    } else if (a == "--diffuse")
      ok = path(o.diffuse);
    else if (a == "--specular")
      ok = path(o.specular);
    else if (a == "--depth")
      ok = path(o.depth);
    else if (a == "--normals")
      ok = path(o.normals);
    else if (a == "--batch")
      ok = path(o.batch);
    else if (a == "--out")
      ok = path(o.out);
    else if (a == "--constraints")
      ok = path(o.constraintsFile);
    else if (a == "--make-example")
      ok = path(o.makeExample);
    else if (a == "--depth-kind") {
      ok = value(v);
      if (ok) {
        if (v == "linear")
          o.depthKind = DepthKind::Linear;
        else if (v == "inverse")
          o.depthKind = DepthKind::Inverse;
        else if (v == "disparity")
          o.depthKind = DepthKind::Disparity;
        else {
          error = "--depth-kind must be linear, inverse or disparity, got '" + v + "'.";
          return false;
        }
      }
    } else if (a == "--mode") {
      ok = value(v);
      if (ok) {
        if (v == "fast")
          o.mode = DibrMode::Fast;
        else if (v == "search")
          o.mode = DibrMode::Search;
        else if (v == "exact")
          o.mode = DibrMode::Exact;
        else {
          error = "--mode must be fast, search or exact, got '" + v + "'.";
          return false;
        }
      }
    } else if (a == "--steps") {
      ok = value(v) && parseUint(a, v, o.steps, error);
      stepsSet = true;
    } else if (a == "--near")
      ok = optNumber(o.nearZ);
    else if (a == "--far")
      ok = optNumber(o.farZ);
    else if (a == "--zero-parallax")
      ok = optNumber(o.zeroParallax);
    else if (a == "--max-disparity")
      ok = optNumber(o.maxDisparity);
    else if (a == "--interaxial")
      ok = optNumber(o.interaxial);
    else if (a == "--hfov")
      ok = number(o.hfovDeg);
    else if (a == "--wb")
      ok = number(o.wb);
    else if (a == "--cmax")
      ok = number(o.cmax);
    else if (a == "--edge-threshold")
      ok = number(o.edgeThreshold);
    else if (a == "--exposure")
      ok = number(o.exposure);
    else if (a == "--cpu")
      o.cpu = true;
    else if (a == "--dump")
      o.dump = true;
    else if (a == "--dump-previews")
      o.dumpPreviews = true;
    else {
      error = "unknown flag '" + a + "' (see --help).";
      return false;
    }
    if (!ok) return false;
  }

  if (!o.makeExample.empty()) return true;  // writes the example inputs; nothing else needed

  // Required flags and combinations.
  if (o.out.empty()) {
    error = "missing required flag --out DIR.";
    return false;
  }
  if (!o.batch.empty()) {
    if (!o.diffuse.empty() || !o.specular.empty() || !o.depth.empty() || !o.normals.empty()) {
      error = "--batch cannot be combined with --diffuse, --specular, --depth or --normals.";
      return false;
    }
  } else {
    for (auto [flag, value] : {std::pair<const char*, const std::string*>{"--diffuse", &o.diffuse},
                               {"--specular", &o.specular},
                               {"--depth", &o.depth}}) {
      if (value->empty()) {
        error = std::string("missing required flag ") + flag + " FILE (or use --batch LIST).";
        return false;
      }
    }
  }
  if (o.maxDisparity && o.interaxial) {
    error = "--max-disparity and --interaxial are alternatives: give one.";
    return false;
  }
  if (o.depthKind == DepthKind::Disparity) {
    for (auto [flag, set] : {std::pair<const char*, bool>{"--near", bool(o.nearZ)},
                             {"--far", bool(o.farZ)},
                             {"--zero-parallax", bool(o.zeroParallax)},
                             {"--max-disparity", bool(o.maxDisparity)},
                             {"--interaxial", bool(o.interaxial)}}) {
      if (set) {
        error = std::string(flag) + " has no meaning with --depth-kind disparity (the file holds the disparities).";
        return false;
      }
    }
  } else {
    if (!o.nearZ || !o.farZ) {
      error = std::string("missing required flag ") + (o.nearZ ? "--far" : "--near") +
              " (needed by --depth-kind linear and inverse).";
      return false;
    }
    if (!(*o.nearZ > 0.0f)) {
      error = "--near must be > 0, got " + fmt(*o.nearZ) + ".";
      return false;
    }
    if (!(*o.farZ > *o.nearZ)) {
      error = "--far must be > --near (" + fmt(*o.nearZ) + "), got " + fmt(*o.farZ) + ".";
      return false;
    }
    if (o.zeroParallax && !(*o.zeroParallax > 0.0f)) {
      error = "--zero-parallax must be > 0, got " + fmt(*o.zeroParallax) + ".";
      return false;
    }
    if (o.maxDisparity && !(*o.maxDisparity > 0.0f && *o.maxDisparity <= kMaxDisparityPx)) {
      error = "--max-disparity must be in (0, 512] px, got " + fmt(*o.maxDisparity) + ".";
      return false;
    }
    if (o.interaxial && !(*o.interaxial >= 0.0f)) {
      error = "--interaxial must be >= 0, got " + fmt(*o.interaxial) + ".";
      return false;
    }
  }
  if (!(o.hfovDeg > 0.0f && o.hfovDeg < 180.0f)) {
    error = "--hfov must be in (0, 180) degrees, got " + fmt(o.hfovDeg) + ".";
    return false;
  }
  if (!(o.wb >= 0.0f && o.wb <= kMaxShiftPx)) {
    error = "--wb must be in [0, 4] px, got " + fmt(o.wb) + ".";
    return false;
  }
  if (!(o.cmax > 0.0f)) {
    error = "--cmax must be > 0, got " + fmt(o.cmax) + ".";
    return false;
  }
  if (!(o.edgeThreshold > 0.0f)) {
    error = "--edge-threshold must be > 0, got " + fmt(o.edgeThreshold) + ".";
    return false;
  }
  if (!(o.exposure > 0.0f)) {
    error = "--exposure must be > 0, got " + fmt(o.exposure) + ".";
    return false;
  }
  if (o.steps < 1 || o.steps > 64) {
    error = "--steps must be in 1..64, got " + std::to_string(o.steps) + ".";
    return false;
  }
  if (stepsSet && o.mode != DibrMode::Search) {
    error = "--steps applies only to --mode search.";
    return false;
  }
  return true;
}

bool loadConstraints(const std::string& path, std::vector<Constraint>& out, std::string& error) {
  out.clear();
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error = "Could not open the constraints file " + path + ".";
    return false;
  }
  nlohmann::json j;
  try {
    in >> j;
  } catch (const std::exception& e) {
    error = "The constraints file " + path + " is not valid JSON: " + e.what();
    return false;
  }
  if (!j.is_object() || !j.contains("constraints") || !j["constraints"].is_array()) {
    error = "The constraints file " + path + " must hold {\"constraints\": [ ... ]}.";
    return false;
  }
  const auto& list = j["constraints"];
  if (list.size() > kMaxConstraints) {
    error = "The constraints file " + path + " holds " + std::to_string(list.size()) + " constraints; at most " +
            std::to_string(kMaxConstraints) + " are allowed.";
    return false;
  }
  for (size_t i = 0; i < list.size(); ++i) {
    const auto& c = list[i];
    const std::string where = path + ": constraint " + std::to_string(i);
    if (!c.is_object()) {
      error = where + " is not an object.";
      return false;
    }
    for (const auto& item : c.items()) {
      if (item.key() != "x" && item.key() != "y" && item.key() != "h" && item.key() != "eps") {
        error = where + " has an unknown key '" + item.key() + "' (x, y, h, eps).";
        return false;
      }
    }
    Constraint k;
    auto get = [&](const char* key, float& dst, bool required) {
      if (!c.contains(key)) {
        if (required) error = where + " lacks \"" + key + "\".";
        return !required;
      }
      if (!c[key].is_number() || !std::isfinite(c[key].get<double>())) {
        error = where + ": \"" + key + "\" must be a finite number.";
        return false;
      }
      const double v = c[key].get<double>();
      if (std::fabs(v) > double(std::numeric_limits<float>::max())) {  // would become +-Inf as a float
        error = where + ": \"" + key + "\" must be a finite number within float range.";
        return false;
      }
      dst = float(v);
      return true;
    };
    if (!get("x", k.x, true) || !get("y", k.y, true) || !get("h", k.strength, true) || !get("eps", k.falloff, false))
      return false;
    if (std::fabs(k.strength) > luster::kMaxConstraintStrength) {
      error = where + ": \"h\" must be in [-16, 16], got " + fmt(k.strength) + ".";
      return false;
    }
    if (!(k.falloff > 0.0f)) {
      error = where + ": \"eps\" must be > 0, got " + fmt(k.falloff) + ".";
      return false;
    }
    out.push_back(k);
  }
  return true;
}

}  // namespace luster::convert
