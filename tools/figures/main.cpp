// luster-figures: the weight maps of one frame of a scene, in the manner of Fig. 7 of Templin et
// al. 2012 (see docs/passes.md, "Weight maps of the default scene (Fig. 7)").
//
// Renders the cyclopean G-buffer at one walkthrough time, runs the performance path
// (engine::StereoRenderer, Method::Performance, Exact DIBR) with the library's debug maps, and
// writes PNGs under --out:
//   cyclopean.png                      the centre view, diffuse + specular (tonemapped), crops and constraints marked
//   specular.png                       the centre view's specular layer alone
//   wc.png we.png wa.png w.png         the weights (colour-mapped, scales below)
//   wbar_L.png wbar_R.png              |w-bar| of each eye, 0 .. kMaxShiftPx output px
//   holes.png                          left (red) and right (cyan) disocclusions over the centre view
//   pair_onsurface.png pair_micro.png  left over right, specular on the surface / with microdisparity
//   anaglyph_onsurface.png anaglyph_micro.png
//   crop_spheres.png  crop_edge.png  crop_constraints.png  (nearest-neighbour zooms, see --help)
#include "gbuffer/gbuffer.h"
#include "io/image_io.h"
#include "luster_shared.h"
#include "metrics/metrics.h"
#include "scene/scene_description.h"
#include "stereo/stereo_renderer.h"

#include <luster/reference.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

using namespace luster;
using namespace luster::engine;
namespace fs = std::filesystem;

namespace {

const char* kHelp =
    "usage: luster-figures [options]\n"
    "  --out DIR            output folder (default out/figures)\n"
    "  --scene FILE         scene description .json or glTF (default: the built-in scene)\n"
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

struct Rect {
  int x = 0, y = 0, w = 0, h = 0;
};

struct Options {
  std::string out = "out/figures", scene;
  float t = 0.02f;
  uint32_t width = 640, height = 360;
  DevicePreference device = DevicePreference::Auto;
  StereoRig rig;
  float exposure = 1.0f;
  std::vector<Constraint> constraints;
  bool constraintsGiven = false;
  // Crops: defaults are for 640x360 and scaled with --size.
  Rect smallSphere{557, 163, 52, 46}, largeSphere{238, 148, 52, 46}, edge{0, 0, 0, 0}, constraint{0, 0, 0, 0};
  int reduce = 2;  // full-frame images are box-filtered by this factor (crops are not)
};

/// A display-referred RGB image in [0,1].
struct Rgb {
  uint32_t w = 0, h = 0;
  std::vector<float> p;  // 3 per pixel
  Rgb() = default;
  Rgb(uint32_t ww, uint32_t hh, float v = 0.0f) : w(ww), h(hh), p(size_t(ww) * hh * 3, v) {}
  float* at(uint32_t x, uint32_t y) { return p.data() + (size_t(y) * w + x) * 3; }
  const float* at(uint32_t x, uint32_t y) const { return p.data() + (size_t(y) * w + x) * 3; }
};

float display(float linear, float exposure) {
  return shader::luster_srgb_encode(shader::luster_tonemap(linear * exposure));
}

Rgb tonemapped(const std::vector<float>& rgba, uint32_t w, uint32_t h, float exposure) {
  Rgb r(w, h);
  for (size_t i = 0; i < size_t(w) * h; ++i)
    for (int c = 0; c < 3; ++c) r.p[i * 3 + size_t(c)] = display(rgba[i * 4 + size_t(c)], exposure);
  return r;
}

Rgb heat(const float* v, uint32_t w, uint32_t h, float lo, float hi, bool absolute = false) {
  Rgb r(w, h);
  for (size_t i = 0; i < size_t(w) * h; ++i) {
    const float x = absolute ? std::fabs(v[i]) : v[i];
    const std::array<float, 3> c = metrics::heatColour((x - lo) / (hi - lo));
    for (int k = 0; k < 3; ++k) r.p[i * 3 + size_t(k)] = c[size_t(k)];
  }
  return r;
}

/// Red-cyan anaglyph of two linear composites, as the library's Anaglyph form with TonemappedSrgb:
/// tonemap each eye, Dubois matrices, sRGB encode.
Rgb anaglyph(const std::vector<float>& L, const std::vector<float>& R, uint32_t w, uint32_t h, float exposure) {
  Rgb out(w, h);
  for (size_t i = 0; i < size_t(w) * h; ++i) {
    cpu::Vec3 l{}, r{};
    for (int c = 0; c < 3; ++c) {
      l[size_t(c)] = shader::luster_tonemap(L[i * 4 + size_t(c)] * exposure);
      r[size_t(c)] = shader::luster_tonemap(R[i * 4 + size_t(c)] * exposure);
    }
    const cpu::Vec3 a = cpu::anaglyphDubois(l, r);
    for (int c = 0; c < 3; ++c) out.p[i * 3 + size_t(c)] = shader::luster_srgb_encode(a[size_t(c)]);
  }
  return out;
}

Rgb crop(const Rgb& src, Rect r, int zoom) {
  r.x = std::clamp(r.x, 0, int(src.w) - 1);
  r.y = std::clamp(r.y, 0, int(src.h) - 1);
  r.w = std::clamp(r.w, 1, int(src.w) - r.x);
  r.h = std::clamp(r.h, 1, int(src.h) - r.y);
  Rgb out(uint32_t(r.w * zoom), uint32_t(r.h * zoom));
  for (uint32_t y = 0; y < out.h; ++y)
    for (uint32_t x = 0; x < out.w; ++x)
      std::memcpy(out.at(x, y), src.at(uint32_t(r.x) + x / uint32_t(zoom), uint32_t(r.y) + y / uint32_t(zoom)),
                  3 * sizeof(float));
  return out;
}

/// Box filter by an integer factor (display values; for small documentation images).
Rgb reduce(const Rgb& src, int k) {
  if (k <= 1) return src;
  Rgb out(src.w / uint32_t(k), src.h / uint32_t(k));
  for (uint32_t y = 0; y < out.h; ++y)
    for (uint32_t x = 0; x < out.w; ++x)
      for (int c = 0; c < 3; ++c) {
        float sum = 0.0f;
        for (int j = 0; j < k; ++j)
          for (int i = 0; i < k; ++i) sum += src.at(x * uint32_t(k) + uint32_t(i), y * uint32_t(k) + uint32_t(j))[c];
        out.at(x, y)[c] = sum / float(k * k);
      }
  return out;
}

/// Panels side by side (tops aligned), separated by `gap` white pixels.
Rgb hstack(const std::vector<Rgb>& panels, uint32_t gap = 4) {
  uint32_t w = 0, h = 0;
  for (const Rgb& p : panels) w += p.w, h = std::max(h, p.h);
  w += gap * uint32_t(panels.size() - 1);
  Rgb out(w, h, 1.0f);
  uint32_t x0 = 0;
  for (const Rgb& p : panels) {
    for (uint32_t y = 0; y < p.h; ++y) std::memcpy(out.at(x0, y), p.at(0, y), size_t(p.w) * 3 * sizeof(float));
    x0 += p.w + gap;
  }
  return out;
}

/// Panels one above the other (left aligned).
Rgb vstack(const std::vector<Rgb>& rows, uint32_t gap = 4) {
  uint32_t w = 0, h = 0;
  for (const Rgb& r : rows) w = std::max(w, r.w), h += r.h;
  h += gap * uint32_t(rows.size() - 1);
  Rgb out(w, h, 1.0f);
  uint32_t y0 = 0;
  for (const Rgb& r : rows) {
    for (uint32_t y = 0; y < r.h; ++y) std::memcpy(out.at(0, y0 + y), r.at(0, y), size_t(r.w) * 3 * sizeof(float));
    y0 += r.h + gap;
  }
  return out;
}

/// Draws a 2-px rectangle outline (for marking crops and constraints on overview images).
void outline(Rgb& img, Rect r, float red, float green, float blue) {
  auto put = [&](int x, int y) {
    if (x < 0 || y < 0 || x >= int(img.w) || y >= int(img.h)) return;
    float* p = img.at(uint32_t(x), uint32_t(y));
    p[0] = red, p[1] = green, p[2] = blue;
  };
  for (int t = 0; t < 2; ++t) {  // 2 px, so that the outline survives --reduce 2
    for (int x = r.x; x < r.x + r.w; ++x) put(x, r.y + t), put(x, r.y + r.h - 1 - t);
    for (int y = r.y; y < r.y + r.h; ++y) put(r.x + t, y), put(r.x + r.w - 1 - t, y);
  }
}

bool write(const fs::path& path, const Rgb& img, std::string& error) {
  FloatImage f;
  f.width = img.w;
  f.height = img.h;
  f.channels = 3;
  f.pixels = img.p;
  if (!writePngDirect(path.string(), f, error)) return false;
  std::printf("  %s (%ux%u)\n", path.string().c_str(), img.w, img.h);
  return true;
}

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

/// Everything one performance-path frame gives back.
struct Run {
  std::vector<float> layers[4];  // diffuse L, R, specular L, R (RGBA, W x H)
  std::vector<float> debug;      // 10 planes of W x H (ss = 1)
  std::vector<float> left, right;  // composites D + S
};

}  // namespace

int main(int argc, char** argv) {
  Options o;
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
    if (a == "--out") o.out = v;
    else if (a == "--scene") o.scene = v;
    else if (a == "--t") {
      if (!parseFloats(v, f, 1) || f[0] < 0.0f || f[0] > 1.0f) return fail("--t must be in [0,1]");
      o.t = f[0];
    } else if (a == "--size") {
      unsigned w = 0, h = 0;
      if (std::sscanf(v, "%ux%u", &w, &h) != 2 || w < 64 || h < 64 || w > 4096 || h > 4096)
        return fail("--size must be WxH with sides in 64..4096");
      o.width = w, o.height = h;
    } else if (a == "--device") {
      if (!std::strcmp(v, "cpu")) o.device = DevicePreference::Cpu;
      else if (!std::strcmp(v, "gpu")) o.device = DevicePreference::Gpu;
      else return fail("--device must be cpu or gpu");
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
      if (name == "spheres-small") o.smallSphere = r;
      else if (name == "spheres-large") o.largeSphere = r;
      else if (name == "edge") o.edge = r;
      else if (name == "constraints") o.constraint = r;
      else return fail("--crop NAME must be spheres-small, spheres-large, edge or constraints");
    } else {
      return fail("unknown option '" + a + "' (see --help)");
    }
  }
  const uint32_t W = o.width, H = o.height;
  const float sx = float(W) / 640.0f, sy = float(H) / 360.0f;
  if (!o.constraintsGiven) {
    // Placed for the default scene at t = 0.02, 640x360: raise the large red sphere's highlight
    // disparity (h = +1: twice the shift) and lower the mirror panel's (h = -2: a quarter of it,
    // against the cardboard reflection of Fig. 8).
    o.constraints = {{262.0f * sx, 178.0f * sy, 1.0f, 1.0f / (30.0f * 30.0f * sx * sx)},
                     {466.0f * sx, 135.0f * sy, -2.0f, 1.0f / (40.0f * 40.0f * sx * sx)}};
  }
  auto scaled = [&](Rect r) { return Rect{int(float(r.x) * sx), int(float(r.y) * sy), std::max(1, int(float(r.w) * sx)), std::max(1, int(float(r.h) * sy))}; };
  o.smallSphere = scaled(o.smallSphere);
  o.largeSphere = scaled(o.largeSphere);
  if (o.edge.w > 0) o.edge = scaled(o.edge);

  std::string error;
  Scene scene;
  CameraPath path;
  if (!loadAnyScene(o.scene, scene, path, error)) {
    std::fprintf(stderr, "luster-figures: %s\n", error.c_str());
    return 1;
  }
  DeviceOptions dopt;
  dopt.preference = o.device;
  auto dev = Device::create(dopt, error);
  if (!dev) {
    std::fprintf(stderr, "luster-figures: %s\n", error.c_str());
    return 1;
  }
  auto renderer = StereoRenderer::create(*dev, scene, W, H, error);
  if (!renderer) {
    std::fprintf(stderr, "luster-figures: %s\n", error.c_str());
    return 1;
  }
  Buffer debug = createBuffer(*dev, debugMapsSize(W, H), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, true);
  const glm::mat4 world = path.at(o.t).world();
  std::printf("luster-figures: %s at t=%.3f, %ux%u on %s\n", o.scene.empty() ? "default scene" : o.scene.c_str(),
              double(o.t), W, H, dev->name().c_str());

  auto run = [&](SpecularMode sp, MicrodisparitySettings md, Run& out) {
    StereoSettings s;
    s.rig = o.rig;
    s.mode = DibrMode::Exact;
    s.specular = sp;
    s.supersample = 1;
    s.microdisparity = md;
    s.debugMaps = debug.buffer;
    bool ok = true;
    if (dev->submitAndWait([&](VkCommandBuffer cmd) { ok = renderer->record(cmd, Method::Performance, world, path.yfov, s, error); }) < 0.0 || !ok)
      return false;
    if (!renderer->readLayers(out.layers)) {
      error = "reading the layers back failed";
      return false;
    }
    const size_t n = size_t(W) * H;
    out.debug.assign(static_cast<const float*>(debug.mapped), static_cast<const float*>(debug.mapped) + 10 * n);
    out.left.resize(n * 4);
    out.right.resize(n * 4);
    for (size_t i = 0; i < n * 4; ++i) {
      out.left[i] = out.layers[0][i] + out.layers[2][i];
      out.right[i] = out.layers[1][i] + out.layers[3][i];
    }
    return true;
  };

  MicrodisparitySettings md;
  md.constraints = o.constraints.data();
  md.constraintCount = uint32_t(o.constraints.size());
  MicrodisparitySettings plain;  // w_a = 1
  MicrodisparitySettings noWc = plain, noWe = plain;
  noWc.cmax = 1e9f;           // |h_x| / c_max ~ 0: w_c = 1 wherever the normal is valid
  noWe.edgeThreshold = 1e9f;  // no pixel counts as an edge: w_e = 1
  Run micro, onSurface, microPlain, microNoWc, microNoWe;
  if (!run(SpecularMode::Microdisparity, md, micro) || !run(SpecularMode::OnSurface, md, onSurface) ||
      !run(SpecularMode::Microdisparity, plain, microPlain) || !run(SpecularMode::Microdisparity, noWc, microNoWc) ||
      !run(SpecularMode::Microdisparity, noWe, microNoWe)) {
    std::fprintf(stderr, "luster-figures: %s\n", error.c_str());
    return 1;
  }

  // The cyclopean G-buffer of the last frame (all runs render the same one).
  GBufferTargets& g = renderer->cyclopean(1);
  std::vector<uint8_t> db, sb;
  FloatImage dif, spe;
  if (!readbackImage(*dev, g.diffuse, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, db) ||
      !readbackImage(*dev, g.specular, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, sb) ||
      !decodeToRgba(g.diffuse.format, W, H, db, dif, error) || !decodeToRgba(g.specular.format, W, H, sb, spe, error)) {
    std::fprintf(stderr, "luster-figures: reading the G-buffer back failed %s\n", error.c_str());
    return 1;
  }
  const size_t n = size_t(W) * H;
  std::vector<float> centre(n * 4);
  for (size_t i = 0; i < n * 4; ++i) centre[i] = dif.pixels[i] + spe.pixels[i];

  std::error_code ec;
  fs::create_directories(o.out, ec);
  const fs::path out(o.out);
  auto plane = [&](const Run& r, int k) { return r.debug.data() + size_t(k) * n; };
  const Rgb centreImg = tonemapped(centre, W, H, o.exposure);

  // The edge crop, unless given: the 52x46 window (scaled with --size) where removing w_e adds the
  // most shift under the brightest specular, i.e. where Fig. 7b's floating highlights would be.
  if (o.edge.w <= 0) {
    const int cw = std::max(8, int(52.0f * sx)), ch = std::max(8, int(46.0f * sy));
    std::vector<double> integral(size_t(W + 1) * (H + 1), 0.0);
    for (uint32_t y = 0; y < H; ++y)
      for (uint32_t x = 0; x < W; ++x) {
        const size_t i = size_t(y) * W + x;
        const float lum = 0.2126f * spe.pixels[i * 4] + 0.7152f * spe.pixels[i * 4 + 1] + 0.0722f * spe.pixels[i * 4 + 2];
        const double v = double(std::max(plane(microNoWe, 3)[i] - plane(microPlain, 3)[i], 0.0f)) * std::min(lum, 4.0f);
        integral[size_t(y + 1) * (W + 1) + x + 1] = v + integral[size_t(y) * (W + 1) + x + 1] +
                                                    integral[size_t(y + 1) * (W + 1) + x] - integral[size_t(y) * (W + 1) + x];
      }
    double best = -1.0;
    for (int y = 0; y + ch <= int(H); y += 2)
      for (int x = 0; x + cw <= int(W); x += 2) {
        auto I = [&](int xx, int yy) { return integral[size_t(yy) * (W + 1) + size_t(xx)]; };
        const double v = I(x + cw, y + ch) - I(x, y + ch) - I(x + cw, y) + I(x, y);
        if (v > best) best = v, o.edge = {x, y, cw, ch};
      }
    std::printf("edge crop (automatic): --crop edge=%d,%d,%d,%d\n", o.edge.x, o.edge.y, o.edge.w, o.edge.h);
  }

  // Overview with the crops (white) and the constraints (green: h > 0, magenta: h < 0) marked.
  Rgb overview = centreImg;
  for (const Rect& r : {o.smallSphere, o.largeSphere, o.edge}) outline(overview, r, 1.0f, 1.0f, 1.0f);
  for (const Constraint& c : o.constraints) {
    const int rad = int(std::lround(std::sqrt(1.0f / c.falloff)));  // exp(-1): where s has fallen to h / e
    outline(overview, {int(c.x) - rad, int(c.y) - rad, 2 * rad, 2 * rad}, c.strength > 0 ? 0.2f : 1.0f,
            c.strength > 0 ? 1.0f : 0.2f, c.strength > 0 ? 0.2f : 1.0f);
  }
  // w_a on a log2 scale: s = log2 w_a in [-2, 2] -> 0..1 (1 = 0.5 of the scale).
  std::vector<float> logWa(n);
  for (size_t i = 0; i < n; ++i) logWa[i] = std::log2(std::max(plane(micro, 2)[i], 1e-6f));
  // Holes: left red, right cyan, over a darkened centre view.
  Rgb holes = centreImg;
  for (size_t i = 0; i < n; ++i) {
    const bool hl = plane(micro, 6)[i] > 0.5f, hr = plane(micro, 7)[i] > 0.5f;
    float* p = holes.p.data() + i * 3;
    for (int c = 0; c < 3; ++c) p[c] *= 0.35f;
    if (hl) p[0] = 1.0f;
    if (hr) p[1] = p[2] = 1.0f;
  }

  // Left over right.
  const Rgb pairOn = vstack({reduce(tonemapped(onSurface.left, W, H, o.exposure), o.reduce),
                             reduce(tonemapped(onSurface.right, W, H, o.exposure), o.reduce)});
  const Rgb pairMicro = vstack({reduce(tonemapped(micro.left, W, H, o.exposure), o.reduce),
                                reduce(tonemapped(micro.right, W, H, o.exposure), o.reduce)});
  const Rgb anaOn = anaglyph(onSurface.left, onSurface.right, W, H, o.exposure);
  const Rgb anaMicro = anaglyph(micro.left, micro.right, W, H, o.exposure);
  const Rgb anaPlain = anaglyph(microPlain.left, microPlain.right, W, H, o.exposure);
  const Rgb anaNoWc = anaglyph(microNoWc.left, microNoWc.right, W, H, o.exposure);
  const Rgb anaNoWe = anaglyph(microNoWe.left, microNoWe.right, W, H, o.exposure);
  const Rgb wPlain = heat(plane(microPlain, 3), W, H, 0.0f, kMaxShiftPx);
  const Rgb wNoWc = heat(plane(microNoWc, 3), W, H, 0.0f, kMaxShiftPx);
  const Rgb wNoWe = heat(plane(microNoWe, 3), W, H, 0.0f, kMaxShiftPx);
  const Rgb wMicro = heat(plane(micro, 3), W, H, 0.0f, kMaxShiftPx);

  // Crops: rows of [on-surface | microdisparity (all weights) | microdisparity without the weight],
  // anaglyphs on top and the w map below; zoomed so that a row is at most 640 px wide.
  auto zoomFor = [&](Rect r, int panels) { return std::max(1, std::min(6, (640 - 4 * (panels - 1)) / (panels * r.w))); };
  auto cropRow = [&](const std::vector<const Rgb*>& imgs, Rect r) {
    std::vector<Rgb> p;
    for (const Rgb* im : imgs) p.push_back(crop(*im, r, zoomFor(r, int(imgs.size()))));
    return hstack(p);
  };
  const Rgb cropSpheres = vstack({cropRow({&anaOn, &anaPlain, &anaNoWc}, o.smallSphere),
                                  cropRow({&centreImg, &wPlain, &wNoWc}, o.smallSphere),
                                  cropRow({&anaOn, &anaPlain, &anaNoWc}, o.largeSphere),
                                  cropRow({&centreImg, &wPlain, &wNoWc}, o.largeSphere)});
  const Rgb cropEdge = vstack({cropRow({&anaOn, &anaPlain, &anaNoWe}, o.edge), cropRow({&centreImg, &wPlain, &wNoWe}, o.edge)});
  // The constraints: [no constraints | with constraints], anaglyph and w, around each constraint.
  std::vector<Rgb> constraintRows;
  for (const Constraint& c : o.constraints) {
    const int rad = int(std::lround(1.25f * std::sqrt(1.0f / c.falloff)));
    const Rect r{int(c.x) - rad, int(c.y) - rad * 3 / 4, 2 * rad, 3 * rad / 2};
    constraintRows.push_back(cropRow({&anaPlain, &anaMicro, &wPlain, &wMicro}, o.constraint.w > 0 ? o.constraint : r));
  }

  const int k = o.reduce;
  const struct {
    const char* name;
    Rgb img;
  } files[] = {
      {"cyclopean.png", reduce(overview, k)},
      {"specular.png", reduce(tonemapped(std::vector<float>(spe.pixels.begin(), spe.pixels.end()), W, H, o.exposure), k)},
      {"wc.png", reduce(heat(plane(micro, 0), W, H, 0.0f, 1.0f), k)},
      {"we.png", reduce(heat(plane(micro, 1), W, H, 0.0f, 1.0f), k)},
      {"wa.png", reduce(heat(logWa.data(), W, H, -2.0f, 2.0f), k)},
      {"w.png", reduce(wMicro, k)},
      {"wbar_L.png", reduce(heat(plane(micro, 4), W, H, 0.0f, kMaxShiftPx, true), k)},
      {"wbar_R.png", reduce(heat(plane(micro, 5), W, H, 0.0f, kMaxShiftPx, true), k)},
      {"holes.png", reduce(holes, k)},
      {"pair_onsurface.png", pairOn},
      {"pair_micro.png", pairMicro},
      {"anaglyph_onsurface.png", reduce(anaOn, k)},
      {"anaglyph_micro.png", reduce(anaMicro, k)},
      {"crop_spheres.png", cropSpheres},
      {"crop_edge.png", cropEdge},
      {"crop_constraints.png", constraintRows.empty() ? Rgb(8, 8) : vstack(constraintRows)},
  };
  for (const auto& f : files) {
    if (!write(out / f.name, f.img, error)) {
      std::fprintf(stderr, "luster-figures: %s\n", error.c_str());
      return 1;
    }
  }
  // A few numbers for the caption: mean |w-bar| over the crops, per variant.
  auto meanW = [&](const Run& r, Rect c) {
    double s = 0;
    int count = 0;
    for (int y = std::max(c.y, 0); y < std::min(c.y + c.h, int(H)); ++y)
      for (int x = std::max(c.x, 0); x < std::min(c.x + c.w, int(W)); ++x, ++count) s += plane(r, 3)[size_t(y) * W + size_t(x)];
    return count ? s / count : 0.0;
  };
  std::printf("mean w (output px): small-sphere crop %.3f (without w_c %.3f), large-sphere crop %.3f (without w_c %.3f), "
              "edge crop %.3f (without w_e %.3f)\n",
              meanW(microPlain, o.smallSphere), meanW(microNoWc, o.smallSphere), meanW(microPlain, o.largeSphere),
              meanW(microNoWc, o.largeSphere), meanW(microPlain, o.edge), meanW(microNoWe, o.edge));
  destroyBuffer(*dev, debug);
  return 0;
}
