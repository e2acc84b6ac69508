#include "inputs.h"

#include "stereo.h"

#include <stb/stb_image.h>
#include <tinyexr.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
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

bool checkSize(const std::string& what, uint64_t w, uint64_t h, std::string& error) {
  if (w == 0 || h == 0) {
    error = what + " is a zero-size image (" + sizeText(w, h) + ").";
    return false;
  }
  if (w > kMaxImageSide || h > kMaxImageSide || w * h > kMaxImagePixels) {
    error = what + " is " + sizeText(w, h) + ", over the limit of " + std::to_string(kMaxImageSide) +
            " px per side and " + std::to_string(kMaxImagePixels) + " pixels (64 Mpx).";
    return false;
  }
  return true;
}

bool readPngFile(const std::string& what, const std::string& path, LoadedImage& out, std::string& error) {
  // The size from the IHDR chunk first, so zero-size and huge images get a clear message
  // before any decoding (and before stb's own, terser limits).
  {
    std::ifstream in(path, std::ios::binary);
    unsigned char head[24] = {};
    in.read(reinterpret_cast<char*>(head), 24);
    if (in.gcount() < 24 || std::memcmp(head + 12, "IHDR", 4) != 0) {
      error = what + " is not a readable PNG (no IHDR header: truncated or corrupt).";
      return false;
    }
    auto be32 = [&](int o) {
      return (uint64_t(head[o]) << 24) | (uint64_t(head[o + 1]) << 16) | (uint64_t(head[o + 2]) << 8) | head[o + 3];
    };
    if (!checkSize(what, be32(16), be32(20), error)) return false;
  }
  int w = 0, h = 0, comp = 0;
  if (!stbi_info(path.c_str(), &w, &h, &comp)) {
    const char* why = stbi_failure_reason();
    error = what + " is not a readable PNG (" + (why ? why : "unknown error") + ").";
    return false;
  }
  if (!checkSize(what, uint64_t(std::max(w, 0)), uint64_t(std::max(h, 0)), error)) return false;
  const bool is16 = stbi_is_16_bit(path.c_str()) != 0;
  const size_t n = size_t(w) * size_t(h) * size_t(comp);
  // The float pixels are sized only after stb decoded the file, so that a tiny truncated PNG
  // claiming a huge size does not allocate for it first.
  int w2 = 0, h2 = 0, c2 = 0;
  if (is16) {
    stbi_us* data = stbi_load_16(path.c_str(), &w2, &h2, &c2, 0);
    if (data && w2 == w && h2 == h && c2 == comp) {
      out.image.pixels.resize(n);
      for (size_t i = 0; i < n; ++i) out.image.pixels[i] = float(data[i]) / 65535.0f;
    }
    stbi_image_free(data);
    if (!data) w2 = 0;
  } else {
    stbi_uc* data = stbi_load(path.c_str(), &w2, &h2, &c2, 0);
    if (data && w2 == w && h2 == h && c2 == comp) {
      out.image.pixels.resize(n);
      for (size_t i = 0; i < n; ++i) out.image.pixels[i] = float(data[i]) / 255.0f;
    }
    stbi_image_free(data);
    if (!data) w2 = 0;
  }
  if (w2 != w || h2 != h || c2 != comp) {
    const char* why = stbi_failure_reason();
    error = what + " could not be decoded: truncated or corrupt PNG (" + (why ? why : "unknown error") + ").";
    return false;
  }
  out.png = true;
  out.bitDepth = is16 ? 16 : 8;
  out.image.width = uint32_t(w);
  out.image.height = uint32_t(h);
  out.image.channels = uint32_t(comp);
  return true;
}

bool readExrFile(const std::string& what, const std::string& path, LoadedImage& out, std::string& error) {
  EXRVersion version;
  if (ParseEXRVersionFromFile(&version, path.c_str()) != TINYEXR_SUCCESS) {
    error = what + " is not a readable OpenEXR file.";
    return false;
  }
  if (version.multipart || version.tiled || version.non_image) {
    error = what + ": multipart, tiled and deep EXR files are not supported.";
    return false;
  }
  EXRHeader header;
  InitEXRHeader(&header);
  const char* err = nullptr;
  if (ParseEXRHeaderFromFile(&header, &version, path.c_str(), &err) != TINYEXR_SUCCESS) {
    std::string why = err ? err : "unknown error";
    while (!why.empty() && (why.back() == '\n' || why.back() == '.' || why.back() == ' ')) why.pop_back();
    error = what + " could not be decoded: truncated or corrupt EXR header (" + why + ").";
    if (err) FreeEXRErrorMessage(err);
    FreeEXRHeader(&header);  // a failed parse may leave custom attributes allocated (found by fuzz_images)
    return false;
  }
  const int64_t w = int64_t(header.data_window.max_x) - header.data_window.min_x + 1;
  const int64_t h = int64_t(header.data_window.max_y) - header.data_window.min_y + 1;
  FreeEXRHeader(&header);
  if (!checkSize(what, uint64_t(std::max<int64_t>(w, 0)), uint64_t(std::max<int64_t>(h, 0)), error)) return false;
  std::string why;
  if (!engine::readExr(path, out.image, why)) {
    why.erase(std::remove(why.begin(), why.end(), '\n'), why.end());
    while (!why.empty() && (why.back() == '.' || why.back() == ' ')) why.pop_back();
    error = what + " could not be decoded: truncated or corrupt EXR (" + why + ").";
    return false;
  }
  out.png = false;
  out.bitDepth = 32;
  return true;
}

const char* channelName(uint32_t channels, uint32_t c) {
  static const char* rgba[4] = {"R", "G", "B", "A"};
  if (channels == 1) return "Y";
  return rgba[c];
}

bool checkFinite(const std::string& what, const engine::FloatImage& im, std::string& error) {
  for (uint32_t y = 0; y < im.height; ++y)
    for (uint32_t x = 0; x < im.width; ++x)
      for (uint32_t c = 0; c < im.channels; ++c) {
        const float v = im.at(x, y, c);
        if (!std::isfinite(v)) {
          error = what + ": pixel (" + std::to_string(x) + ", " + std::to_string(y) + ") channel " +
                  channelName(im.channels, c) + " is " + (std::isnan(v) ? "NaN" : "Inf") +
                  "; luster-convert refuses non-finite inputs rather than sanitising them.";
          return false;
        }
      }
  return true;
}

}  // namespace

float srgbDecode(float c) { return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f); }

bool readImageFile(const std::string& role, const std::string& path, LoadedImage& out, std::string& error) {
  const std::string what = role + " " + path;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error = what + " cannot be opened (missing or unreadable).";
    return false;
  }
  unsigned char magic[8] = {};
  in.read(reinterpret_cast<char*>(magic), 8);
  const std::streamsize got = in.gcount();
  in.close();
  static const unsigned char png[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  static const unsigned char exr[4] = {0x76, 0x2f, 0x31, 0x01};
  bool ok = false;
  if (got == 8 && std::memcmp(magic, png, 8) == 0) {
    ok = readPngFile(what, path, out, error);
  } else if (got >= 4 && std::memcmp(magic, exr, 4) == 0) {
    ok = readExrFile(what, path, out, error);
  } else {
    error = what + " is neither a PNG nor an OpenEXR file" + (got < 8 ? " (it is empty or truncated)." : ".");
    return false;
  }
  if (!ok) return false;
  return checkFinite(what, out.image, error);
}

bool prepareSet(const Options& o, const std::vector<Constraint>& constraints, const InputSet& set, PreparedSet& out,
                std::string& error) {
  LoadedImage diffuse, specular, depth, normals;
  if (!readImageFile("diffuse", set.diffuse, diffuse, error)) return false;
  if (!readImageFile("specular", set.specular, specular, error)) return false;
  if (!readImageFile("depth", set.depth, depth, error)) return false;
  if (!set.normals.empty() && !readImageFile("normals", set.normals, normals, error)) return false;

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
  for (size_t i = 0; i < n; ++i) {
    const float v = depth.image.pixels[i];
    const bool bad = kind == DepthKind::Disparity ? std::fabs(v) > kMaxDisparityPx : (v < 0.0f || v > 1.0f);
    if (bad) {
      error =
          "depth " + set.depth + ": pixel (" + std::to_string(i % W) + ", " + std::to_string(i / W) + ") is " + fmt(v) +
          (kind == DepthKind::Disparity ? ", outside the disparity limit [-512, 512] px."
                                        : ", outside [0, 1] (linear and inverse depth maps hold values in [0, 1]).");
      return false;
    }
  }

  // Camera: reversed-Z infinite perspective with the given horizontal field of view.
  Camera cam;
  cam.hfovRad = o.hfovDeg * 3.14159265358979323846f / 180.0f;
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
    const double zn = *o.nearZ, zf = *o.farZ;
    for (size_t i = 0; i < n; ++i) {
      const double v = depth.image.pixels[i];
      q[i] = kind == DepthKind::Linear ? 1.0 / (zn + v * (zf - zn)) : 1.0 / zf + v * (1.0 / zn - 1.0 / zf);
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

  cpu::Frame& f = out.frame;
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
  return true;
}

}  // namespace luster::convert
