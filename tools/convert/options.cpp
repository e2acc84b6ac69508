#include "options.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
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

bool parseFormats(const std::string& text, std::vector<Format>& out, std::string& error) {
  out.clear();
  std::string name;
  std::istringstream list(text);
  while (std::getline(list, name, ',')) {
    size_t k = 0;
    while (k < size_t(Format::Count) && name != kFormatNames[k]) ++k;
    if (k == size_t(Format::Count)) {
      error = "--formats: unknown format '" + name + "' (half-sbs, half-tb, cross, mpo, jps).";
      return false;
    }
    if (std::find(out.begin(), out.end(), Format(k)) != out.end()) {
      error = "--formats names '" + name + "' twice.";
      return false;
    }
    out.push_back(Format(k));
  }
  if (out.empty() || text.back() == ',') {
    error = "--formats needs a comma-separated list (half-sbs, half-tb, cross, mpo, jps), got '" + text + "'.";
    return false;
  }
  return true;
}

}  // namespace

const char* const kFormatNames[size_t(Format::Count)] = {"half-sbs", "half-tb", "cross", "mpo", "jps"};
const char* const kFormatFiles[size_t(Format::Count)] = {"sbs_half.png", "tb_half.png", "cross.png", "stereo.mpo",
                                                         "stereo.jps"};
const char* const kFormatPlayerSuffixes[size_t(Format::Count)] = {"_Half_SBS.png", "_Half_TB.png", "_RL.png",
                                                                  "_MPO.mpo", "_RL.jps"};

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
    else if (a == "--layers")
      ok = path(o.layers);
    else if (a == "--camera-json")
      ok = path(o.cameraJson);
    else if (a == "--report")
      ok = path(o.report);
    else if (a == "--formats")
      ok = value(v) && parseFormats(v, o.formats, error);
    else if (a == "--force")
      o.force = true;
    else if (a == "--player-names")
      o.playerNames = true;
    else if (a == "--sky-depth")
      ok = optNumber(o.skyDepth);
    else if (a == "--batch")
      ok = path(o.batch);
    else if (a == "--out")
      ok = path(o.out);
    else if (a == "--constraints")
      ok = path(o.constraintsFile);
    else if (a == "--make-example")
      ok = path(o.makeExample);
    else if (a == "--mpo-info")
      ok = path(o.mpoInfo);
    else if (a == "--depth-kind") {
      ok = value(v);
      if (ok) {
        if (v == "linear")
          o.depthKind = DepthKind::Linear;
        else if (v == "inverse")
          o.depthKind = DepthKind::Inverse;
        else if (v == "disparity")
          o.depthKind = DepthKind::Disparity;
        else if (v == "metric")
          o.depthKind = DepthKind::Metric;
        else {
          error = "--depth-kind must be linear, inverse, disparity or metric, got '" + v + "'.";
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
    else if (a == "--hfov") {
      ok = number(o.hfovDeg);
      o.hfovSet = true;
    } else if (a == "--wb")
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

  if (!o.makeExample.empty() || !o.mpoInfo.empty()) return true;  // writes the example inputs; nothing else needed

  // Required flags and combinations.
  if (o.out.empty()) {
    error = "missing required flag --out DIR.";
    return false;
  }
  const bool files = !o.diffuse.empty() || !o.specular.empty() || !o.depth.empty() || !o.normals.empty();
  if (!o.batch.empty()) {
    if (files || !o.layers.empty()) {
      error = "--batch cannot be combined with --diffuse, --specular, --depth, --normals or --layers.";
      return false;
    }
  } else if (!o.layers.empty()) {
    if (files) {
      error = "--layers replaces --diffuse, --specular, --depth and --normals: give either.";
      return false;
    }
  } else {
    for (auto [flag, value] : {std::pair<const char*, const std::string*>{"--diffuse", &o.diffuse},
                               {"--specular", &o.specular},
                               {"--depth", &o.depth}}) {
      if (value->empty()) {
        error = std::string("missing required flag ") + flag + " FILE (or use --layers FILE.exr or --batch LIST).";
        return false;
      }
    }
  }
  if (!o.cameraJson.empty() && o.layers.empty() && o.batch.empty()) {
    error = "--camera-json applies only to --layers (or a --batch of multi-layer EXRs).";
    return false;
  }
  if (!o.report.empty() && o.batch.empty()) {
    error = "--report applies only to --batch.";
    return false;
  }
  if (o.force && o.batch.empty()) {
    error = "--force applies only to --batch (a single set is always converted).";
    return false;
  }
  // A multi-layer EXR's depth pass is the renderer's Z: metric (the default there).
  const bool kindSet = std::find(args.begin(), args.end(), "--depth-kind") != args.end();
  if (!o.layers.empty()) {
    if (kindSet && o.depthKind != DepthKind::Metric) {
      error = "--layers reads the renderer's depth pass as metric depth; --depth-kind must be metric there.";
      return false;
    }
    o.depthKind = DepthKind::Metric;
  }
  if (o.skyDepth && o.depthKind != DepthKind::Metric) {
    error = "--sky-depth applies only to --depth-kind metric (and --layers).";
    return false;
  }
  if (o.skyDepth && !(*o.skyDepth > 0.0f)) {
    error = "--sky-depth must be > 0, got " + fmt(*o.skyDepth) + ".";
    return false;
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
  } else if (o.depthKind == DepthKind::Metric) {
    for (auto [flag, set] : {std::pair<const char*, bool>{"--near", bool(o.nearZ)}, {"--far", bool(o.farZ)}}) {
      if (set) {
        error = std::string(flag) + " has no meaning with --depth-kind metric (the file holds the view distances).";
        return false;
      }
    }
  }
  if (o.depthKind != DepthKind::Disparity && o.depthKind != DepthKind::Metric) {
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
  }
  if (o.depthKind != DepthKind::Disparity) {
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

}  // namespace luster::convert
