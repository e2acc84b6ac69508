#include "inputs.h"

#include "layers.h"
#include "stereo.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <tuple>

namespace luster::convert {

namespace {

std::string fmt(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string sizeText(uint64_t w, uint64_t h) { return std::to_string(w) + "x" + std::to_string(h); }

/// Warnings for a rig no viewer would want (the numbers are still valid for the library).
void warnAbsurdRig(uint32_t W, uint32_t H, const Camera& cam, std::vector<std::string>& warnings) {
  if (W < 16 || H < 16)
    warnings.push_back("the image is only " + sizeText(W, H) +
                       " px: too small for a stereo pair to mean anything (the focal length is " + fmt(cam.fPx) +
                       " px, so the derived interaxial is " + fmt(cam.interaxial) + ")");
  if (cam.interaxial > cam.zeroParallax)
    warnings.push_back("the derived interaxial " + fmt(cam.interaxial) + " is larger than the zero-parallax distance " +
                       fmt(cam.zeroParallax) +
                       " (a rig wider than its screen is far: extreme hyperstereo); check --max-disparity, "
                       "--interaxial and the depth range");
}

bool buildSet(const Options& o, const std::vector<Constraint>& constraints, const InputSet& set, float hfovDeg,
              const LoadedImage& diffuse, const LoadedImage& specular, const LoadedImage& depth,
              const LoadedImage& normals, PreparedSet& out, std::string& error);

}  // namespace

std::vector<std::string> InputSet::files() const {
  std::vector<std::string> f;
  for (const std::string* p : {&diffuse, &specular, &depth, &normals, &layers})
    if (!p->empty()) f.push_back(*p);
  return f;
}

bool prepareSet(const Options& o, const std::vector<Constraint>& constraints, const InputSet& set, PreparedSet& out,
                std::string& error) {
  LoadedImage diffuse, specular, depth, normals;
  InputSet names = set;  // for messages: a multi-layer EXR's passes are named after the file
  float hfovDeg = o.hfovDeg;
  const bool metric = o.depthKind == DepthKind::Metric || !set.layers.empty();
  if (!set.layers.empty()) {
    if (o.depthKind != DepthKind::Metric) {
      error = "--layers " + set.layers + ": a renderer's depth pass is metric; add --depth-kind metric.";
      return false;
    }
    if (!loadLayerSet(o, set.layers, diffuse, specular, depth, normals, hfovDeg, out.warnings, error)) return false;
    names = {set.layers + " (diffuse passes)", set.layers + " (glossy passes)", set.layers + " (depth pass)",
             normals.image.pixels.empty() ? std::string() : set.layers + " (Normal pass)", set.layers};
  } else {
    if (!readImageFile("diffuse", set.diffuse, diffuse, error)) return false;
    if (!readImageFile("specular", set.specular, specular, error)) return false;
    if (!readImageFile("depth", set.depth, depth, error, metric)) return false;
    if (!set.normals.empty() && !readImageFile("normals", set.normals, normals, error)) return false;
  }
  return buildSet(o, constraints, names, hfovDeg, diffuse, specular, depth, normals, out, error);
}

namespace {

bool buildSet(const Options& o, const std::vector<Constraint>& constraints, const InputSet& set, float hfovDeg,
              const LoadedImage& diffuse, const LoadedImage& specular, const LoadedImage& depth,
              const LoadedImage& normals, PreparedSet& out, std::string& error) {
  // Channel layouts.
  for (auto [role, path, im] :
       {std::tuple<const char*, const std::string*, const LoadedImage*>{"diffuse", &set.diffuse, &diffuse},
        {"specular", &set.specular, &specular}}) {
    const uint32_t c = im->image.channels;
    if (c != 1 && c != 3 && c != 4) {
      error = std::string(role) + " " + *path + " has " + std::to_string(c) +
              " channels; a colour layer needs 1 (grey), 3 (RGB) or 4 (RGBA, alpha ignored).";
      return false;
    }
  }
  if (depth.image.channels != 1) {
    error = "depth " + set.depth + " has " + std::to_string(depth.image.channels) +
            " channels; a depth map needs exactly 1 (grey PNG, or an EXR with one channel).";
    return false;
  }
  if (!set.normals.empty() && normals.image.channels != 3 && normals.image.channels != 4) {
    error = "normals " + set.normals + " has " + std::to_string(normals.image.channels) +
            " channels; a normal map needs 3 (XYZ) or 4 (XYZ + ignored alpha).";
    return false;
  }
  // Sizes.
  const uint32_t W = diffuse.image.width, H = diffuse.image.height;
  for (auto [role, path, im] :
       {std::tuple<const char*, const std::string*, const LoadedImage*>{"specular", &set.specular, &specular},
        {"depth", &set.depth, &depth},
        {"normals", &set.normals, &normals}}) {
    if (std::string(role) == "normals" && set.normals.empty()) continue;
    if (im->image.width != W || im->image.height != H) {
      error = std::string(role) + " " + *path + " is " + sizeText(im->image.width, im->image.height) + " but diffuse " +
              set.diffuse + " is " + sizeText(W, H) + ": all inputs must have the same size.";
      return false;
    }
  }
  const size_t n = size_t(W) * H;

  // Depth values.
  const DepthKind kind = o.depthKind;
  if (kind == DepthKind::Disparity && depth.png) {
    error =
        "depth " + set.depth + ": --depth-kind disparity needs a float EXR (signed disparities in pixels), not a PNG.";
    return false;
  }
  const float sky = o.skyDepth ? *o.skyDepth : kDefaultSkyDepth;
  double zMin = INFINITY, zMax = 0.0;  // metric: the range of the non-sky pixels
  for (size_t i = 0; i < n; ++i) {
    const float v = depth.image.pixels[i];
    bool bad = false;
    const char* why = "";
    if (kind == DepthKind::Disparity) {
      bad = std::fabs(v) > kMaxDisparityPx;
      why = ", outside the disparity limit [-512, 512] px.";
    } else if (kind == DepthKind::Metric) {
      bad = !(v > 0.0f);
      why = ", not a positive view distance (metric depth is the view-space z in scene units, > 0).";
      if (!bad && v < sky) {
        zMin = std::min(zMin, double(v));
        zMax = std::max(zMax, double(v));
      }
    } else {
      bad = v < 0.0f || v > 1.0f;
      why = ", outside [0, 1] (linear and inverse depth maps hold values in [0, 1]).";
    }
    if (bad) {
      error = "depth " + set.depth + ": pixel (" + std::to_string(i % W) + ", " + std::to_string(i / W) + ") is " +
              fmt(v) + why;
      return false;
    }
  }
  if (kind == DepthKind::Metric && !(zMax > 0.0)) {
    error = "depth " + set.depth + ": every pixel is sky (at or beyond --sky-depth " + fmt(sky) +
            "); there is nothing to give depth to.";
    return false;
  }

  // Camera: reversed-Z infinite perspective with the given horizontal field of view.
  Camera cam;
  cam.hfovRad = hfovDeg * 3.14159265358979323846f / 180.0f;
  const float aspect = float(W) / float(H);
  const float yfov = 2.0f * std::atan(std::tan(0.5f * cam.hfovRad) / aspect);
  std::vector<double> q(n);  // 1/z per pixel
  if (kind == DepthKind::Disparity) {
    double maxAbs = 0.0;
    for (size_t i = 0; i < n; ++i) maxAbs = std::max(maxAbs, double(std::fabs(depth.image.pixels[i])));
    cam.znear = 0.5f;
    cam.zeroParallax = 1.0f;
    cam.maxAbsDisparityPx = float(maxAbs);
    const double k = 2.0 * std::max(maxAbs, 1.0);  // f_px * b / 2: q = 1 + d / k lies in [0.5, 1.5]
    for (size_t i = 0; i < n; ++i) q[i] = 1.0 + double(depth.image.pixels[i]) / k;
    const glm::mat4 m = engine::perspectiveReversedZ(yfov, aspect, cam.znear);
    cam.fPx = m[0][0] * float(W) * 0.5f;
    cam.interaxial = float(2.0 * k / double(cam.fPx));
    std::memcpy(out.settings.projection, &m[0][0], sizeof(out.settings.projection));
  } else {
    // Metric: znear is the nearest pixel (so the library's depth znear / z stays in [0, 1]) and
    // the sky (q = 0) sits at infinity, where reversed-Z puts it.
    const double zn = kind == DepthKind::Metric ? zMin : double(*o.nearZ);
    const double zf = kind == DepthKind::Metric ? std::max(zMax, zMin * (1.0 + 1e-6)) : double(*o.farZ);
    for (size_t i = 0; i < n; ++i) {
      const double v = depth.image.pixels[i];
      if (kind == DepthKind::Metric) {
        const bool isSky = v >= double(sky);
        cam.skyPixels += isSky ? 1 : 0;
        q[i] = isSky ? 0.0 : 1.0 / v;
      } else {
        q[i] = kind == DepthKind::Linear ? 1.0 / (zn + v * (zf - zn)) : 1.0 / zf + v * (1.0 / zn - 1.0 / zf);
      }
    }
    cam.znear = float(zn);
    cam.zeroParallax = o.zeroParallax ? *o.zeroParallax : float(2.0 / (1.0 / zn + 1.0 / zf));
    const glm::mat4 m = engine::perspectiveReversedZ(yfov, aspect, cam.znear);
    cam.fPx = m[0][0] * float(W) * 0.5f;
    std::memcpy(out.settings.projection, &m[0][0], sizeof(out.settings.projection));
    const double qc = 1.0 / double(cam.zeroParallax);
    double maxAbs = 0.0;
    for (size_t i = 0; i < n; ++i) maxAbs = std::max(maxAbs, std::fabs(q[i] - qc));
    if (o.interaxial) {
      cam.interaxial = *o.interaxial;
      cam.maxAbsDisparityPx = float(double(cam.fPx) * 0.5 * double(cam.interaxial) * maxAbs);
      if (cam.maxAbsDisparityPx > kMaxDisparityPx) {
        error = "--interaxial " + fmt(cam.interaxial) + " gives a largest disparity of " + fmt(cam.maxAbsDisparityPx) +
                " px in " + set.depth + ", over the 512 px limit; lower it or use --max-disparity.";
        return false;
      }
    } else {
      const double P = o.maxDisparity ? *o.maxDisparity : kDefaultMaxDisparity;
      // An image entirely at the zero-parallax distance: scale by the [near, far] range instead.
      const double span = maxAbs > 1e-12 ? maxAbs : std::max(std::fabs(1.0 / zn - qc), std::fabs(1.0 / zf - qc));
      cam.interaxial = float(2.0 * P / (double(cam.fPx) * span));
      cam.maxAbsDisparityPx = maxAbs > 1e-12 ? float(P) : 0.0f;
    }
  }
  warnAbsurdRig(W, H, cam, out.warnings);

  cpu::Frame& f = out.frame;
  f = cpu::Frame{};
  f.width = W;
  f.height = H;
  f.depth.resize(n);
  f.normal.resize(n);
  f.diffuse.resize(n);
  f.specular.resize(n);
  for (size_t i = 0; i < n; ++i) f.depth[i] = float(double(cam.znear) * q[i]);  // reversed-Z: znear / z
  auto colour = [&](const LoadedImage& im, std::vector<cpu::Vec4>& dst) {
    const uint32_t c = im.image.channels;
    for (size_t i = 0; i < n; ++i) {
      const float* p = im.image.pixels.data() + i * c;
      cpu::Vec4 v{p[0], c == 1 ? p[0] : p[1], c == 1 ? p[0] : p[2], 1.0f};
      if (im.png)
        for (int k = 0; k < 3; ++k) v[size_t(k)] = srgbDecode(v[size_t(k)]);
      dst[i] = v;
    }
  };
  colour(diffuse, f.diffuse);
  colour(specular, f.specular);
  if (set.normals.empty()) {
    std::fill(f.normal.begin(), f.normal.end(), cpu::Vec3{0.0f, 0.0f, 1.0f});
  } else {
    const uint32_t c = normals.image.channels;
    for (size_t i = 0; i < n; ++i) {
      const float* p = normals.image.pixels.data() + i * c;
      f.normal[i] = normals.png ? cpu::Vec3{p[0] * 2.0f - 1.0f, p[1] * 2.0f - 1.0f, p[2] * 2.0f - 1.0f}
                                : cpu::Vec3{p[0], p[1], p[2]};
    }
  }

  cpu::Settings& s = out.settings;
  s.supersample = 1;
  s.depthConvention = DepthConvention::ReversedZ;
  s.stereo.interaxial = cam.interaxial;
  s.stereo.zeroParallaxDistance = cam.zeroParallax;
  s.maxDisparityPx = kMaxDisparityPx;  // no pixel exceeds it (checked above), so nothing is clamped
  s.stereo.microdisparity.wb = o.wb;
  s.stereo.microdisparity.cmax = o.cmax;
  s.stereo.microdisparity.edgeThreshold = o.edgeThreshold;
  s.constraints = constraints;
  s.mode = o.mode;
  s.searchSteps = o.steps;
  s.specular = SpecularMode::Microdisparity;
  out.camera = cam;
  if (cam.skyPixels > 0)
    out.warnings.insert(out.warnings.begin(), std::to_string(cam.skyPixels) + " sky pixels (depth >= " + fmt(sky) +
                                                  " or +inf) placed at infinity");
  return true;
}

}  // namespace

}  // namespace luster::convert
