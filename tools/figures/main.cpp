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
#include "options.h"
#include "panels.h"
#include "scene/scene_description.h"
#include "stereo/stereo_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

using namespace luster;
using namespace luster::engine;
using namespace luster::figures;
namespace fs = std::filesystem;

namespace {

/// Everything one performance-path frame gives back.
struct Run {
  std::vector<float> layers[4];    // diffuse L, R, specular L, R (RGBA, W x H)
  std::vector<float> debug;        // 10 planes of W x H (ss = 1)
  std::vector<float> left, right;  // composites D + S
};

/// The device, the renderer of the scene and the debug-map buffer every run reads back.
struct Session {
  const Options* o = nullptr;
  Scene scene;
  CameraPath path;
  std::unique_ptr<Device> dev;
  std::unique_ptr<StereoRenderer> renderer;
  Buffer debug{};
  glm::mat4 world{1.0f};
  float yfov = 1.0f;
  size_t warnings = 0;  ///< loader warnings printed when the scene was opened
};

bool openSession(const Options& o, Session& s, std::string& error) {
  std::vector<std::string> warnings;
  if (!loadAnyScene(o.scene, s.scene, s.path, error, &warnings)) return false;
  if (!o.environment.empty()) setEnvironmentFile(s.scene, o.environment);
  s.warnings = printSceneWarnings("luster-figures", warnings);
  DeviceOptions dopt;
  dopt.preference = o.device;
  s.o = &o;
  s.dev = Device::create(dopt, error);
  if (!s.dev) return false;
  s.renderer = StereoRenderer::create(*s.dev, s.scene, o.width, o.height, error);
  if (!s.renderer) return false;
  s.debug = createBuffer(*s.dev, debugMapsSize(o.width, o.height), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, true);
  s.world = s.path.at(o.t).world();
  s.yfov = s.path.yfov;
  std::printf("luster-figures: %s at t=%.3f, %ux%u on %s, %zu loader warnings\n",
              o.scene.empty() ? "default scene" : o.scene.c_str(), double(o.t), o.width, o.height,
              s.dev->name().c_str(), s.warnings);
  return true;
}

/// One performance-path frame (Exact DIBR) with the given specular mode and settings.
bool renderRun(Session& session, SpecularMode sp, MicrodisparitySettings md, Run& out, std::string& error) {
  const Options& o = *session.o;
  StereoSettings s;
  s.rig = o.rig;
  s.mode = DibrMode::Exact;
  s.specular = sp;
  s.supersample = 1;
  s.rig.microdisparity = md;
  s.debugMaps = session.debug.buffer;
  bool ok = true;
  if (session.dev->submitAndWait([&](VkCommandBuffer cmd) {
        ok = session.renderer->record(cmd, Method::Performance, session.world, session.yfov, s, error);
      }) < 0.0 ||
      !ok)
    return false;
  if (!session.renderer->readLayers(out.layers)) {
    error = "reading the layers back failed";
    return false;
  }
  const size_t n = size_t(o.width) * o.height;
  const float* maps = static_cast<const float*>(session.debug.mapped);
  out.debug.assign(maps, maps + 10 * n);
  out.left.resize(n * 4);
  out.right.resize(n * 4);
  for (size_t i = 0; i < n * 4; ++i) {
    out.left[i] = out.layers[0][i] + out.layers[2][i];
    out.right[i] = out.layers[1][i] + out.layers[3][i];
  }
  return true;
}

/// The five runs the figures compare.
struct Runs {
  Run micro;       ///< microdisparity, all weights and the constraints
  Run onSurface;   ///< specular on the surface, the constraints
  Run microPlain;  ///< microdisparity without constraints (w_a = 1)
  Run microNoWc;   ///< ... and without the curvature weight (w_c = 1)
  Run microNoWe;   ///< ... and without the edge weight (w_e = 1)
};

bool renderRuns(Session& session, Runs& r, std::string& error) {
  const Options& o = *session.o;
  MicrodisparitySettings md;
  md.constraints = o.constraints.data();
  md.constraintCount = uint32_t(o.constraints.size());
  MicrodisparitySettings plain;  // w_a = 1
  MicrodisparitySettings noWc = plain, noWe = plain;
  noWc.cmax = 1e9f;           // |h_x| / c_max ~ 0: w_c = 1 wherever the normal is valid
  noWe.edgeThreshold = 1e9f;  // no pixel counts as an edge: w_e = 1
  return renderRun(session, SpecularMode::Microdisparity, md, r.micro, error) &&
         renderRun(session, SpecularMode::OnSurface, md, r.onSurface, error) &&
         renderRun(session, SpecularMode::Microdisparity, plain, r.microPlain, error) &&
         renderRun(session, SpecularMode::Microdisparity, noWc, r.microNoWc, error) &&
         renderRun(session, SpecularMode::Microdisparity, noWe, r.microNoWe, error);
}

/// The cyclopean G-buffer's diffuse and specular layers of the last frame (all runs render the same one).
bool readCentreLayers(Session& session, FloatImage& dif, FloatImage& spe, std::string& error) {
  GBufferTargets& g = session.renderer->cyclopean(1);
  const uint32_t W = session.o->width, H = session.o->height;
  std::vector<uint8_t> db, sb;
  return readbackImage(*session.dev, g.diffuse, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, db) &&
         readbackImage(*session.dev, g.specular, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, sb) &&
         decodeToRgba(g.diffuse.format, W, H, db, dif, error) && decodeToRgba(g.specular.format, W, H, sb, spe, error);
}

const float* plane(const Run& r, DebugPlane k, size_t n) { return r.debug.data() + size_t(k) * n; }

/// The 52x46 window (scaled with --size) where removing w_e adds the most shift under the
/// brightest specular, i.e. where Fig. 7b's floating highlights would be.
Rect findEdgeCrop(const Options& o, const Runs& runs, const FloatImage& spe) {
  const uint32_t W = o.width, H = o.height;
  const size_t n = size_t(W) * H;
  const float sx = float(W) / 640.0f, sy = float(H) / 360.0f;
  const int cw = std::max(8, int(52.0f * sx)), ch = std::max(8, int(46.0f * sy));
  std::vector<double> integral(size_t(W + 1) * (H + 1), 0.0);
  for (uint32_t y = 0; y < H; ++y)
    for (uint32_t x = 0; x < W; ++x) {
      const size_t i = size_t(y) * W + x;
      const float lum = 0.2126f * spe.pixels[i * 4] + 0.7152f * spe.pixels[i * 4 + 1] + 0.0722f * spe.pixels[i * 4 + 2];
      const double v =
          double(std::max(plane(runs.microNoWe, DebugPlane::W, n)[i] - plane(runs.microPlain, DebugPlane::W, n)[i],
                          0.0f)) *
          std::min(lum, 4.0f);
      integral[size_t(y + 1) * (W + 1) + x + 1] = v + integral[size_t(y) * (W + 1) + x + 1] +
                                                  integral[size_t(y + 1) * (W + 1) + x] -
                                                  integral[size_t(y) * (W + 1) + x];
    }
  double best = -1.0;
  Rect edge;
  for (int y = 0; y + ch <= int(H); y += 2)
    for (int x = 0; x + cw <= int(W); x += 2) {
      auto I = [&](int xx, int yy) { return integral[size_t(yy) * (W + 1) + size_t(xx)]; };
      const double v = I(x + cw, y + ch) - I(x, y + ch) - I(x + cw, y) + I(x, y);
      if (v > best) best = v, edge = {x, y, cw, ch};
    }
  return edge;
}

/// The centre view with the crops (white) and the constraints (green: h > 0, magenta: h < 0) marked.
Rgb overviewWithMarks(const Options& o, const Rgb& centreImg) {
  Rgb overview = centreImg;
  for (const Rect& r : {o.smallSphere, o.largeSphere, o.edge}) outline(overview, r, 1.0f, 1.0f, 1.0f);
  for (const Constraint& c : o.constraints) {
    const int rad = int(std::lround(std::sqrt(1.0f / c.falloff)));  // exp(-1): where s has fallen to h / e
    outline(overview, {int(c.x) - rad, int(c.y) - rad, 2 * rad, 2 * rad}, c.strength > 0 ? 0.2f : 1.0f,
            c.strength > 0 ? 1.0f : 0.2f, c.strength > 0 ? 0.2f : 1.0f);
  }
  return overview;
}

/// Holes: left red, right cyan, over a darkened centre view.
Rgb holesOverCentre(const Run& micro, const Rgb& centreImg, size_t n) {
  Rgb holes = centreImg;
  for (size_t i = 0; i < n; ++i) {
    const bool hl = plane(micro, DebugPlane::HoleLeft, n)[i] > 0.5f,
               hr = plane(micro, DebugPlane::HoleRight, n)[i] > 0.5f;
    float* p = holes.p.data() + i * 3;
    for (int c = 0; c < 3; ++c) p[c] *= 0.35f;
    if (hl) p[0] = 1.0f;
    if (hr) p[1] = p[2] = 1.0f;
  }
  return holes;
}

struct Figure {
  const char* name;
  Rgb img;
};

/// Every figure of the file list at the top, in that order.
std::vector<Figure> makeFigures(const Options& o, const Runs& runs, const FloatImage& spe, const Rgb& centreImg) {
  const uint32_t W = o.width, H = o.height;
  const size_t n = size_t(W) * H;
  const Run &micro = runs.micro, &onSurface = runs.onSurface, &microPlain = runs.microPlain;
  // w_a on a log2 scale: s = log2 w_a in [-2, 2] -> 0..1 (1 = 0.5 of the scale).
  std::vector<float> logWa(n);
  for (size_t i = 0; i < n; ++i) logWa[i] = std::log2(std::max(plane(micro, DebugPlane::Wa, n)[i], 1e-6f));

  // Left over right.
  const Rgb pairOn = vstack({reduce(tonemapped(onSurface.left, W, H, o.exposure), o.reduce),
                             reduce(tonemapped(onSurface.right, W, H, o.exposure), o.reduce)});
  const Rgb pairMicro = vstack({reduce(tonemapped(micro.left, W, H, o.exposure), o.reduce),
                                reduce(tonemapped(micro.right, W, H, o.exposure), o.reduce)});
  const Rgb anaOn = anaglyph(onSurface.left, onSurface.right, W, H, o.exposure);
  const Rgb anaMicro = anaglyph(micro.left, micro.right, W, H, o.exposure);
  const Rgb anaPlain = anaglyph(microPlain.left, microPlain.right, W, H, o.exposure);
  const Rgb anaNoWc = anaglyph(runs.microNoWc.left, runs.microNoWc.right, W, H, o.exposure);
  const Rgb anaNoWe = anaglyph(runs.microNoWe.left, runs.microNoWe.right, W, H, o.exposure);
  const Rgb wPlain = heat(plane(microPlain, DebugPlane::W, n), W, H, 0.0f, kMaxShiftPx);
  const Rgb wNoWc = heat(plane(runs.microNoWc, DebugPlane::W, n), W, H, 0.0f, kMaxShiftPx);
  const Rgb wNoWe = heat(plane(runs.microNoWe, DebugPlane::W, n), W, H, 0.0f, kMaxShiftPx);
  const Rgb wMicro = heat(plane(micro, DebugPlane::W, n), W, H, 0.0f, kMaxShiftPx);

  // Crops: rows of [on-surface | microdisparity (all weights) | microdisparity without the weight],
  // anaglyphs on top and the w map below; zoomed so that a row is at most 640 px wide.
  auto zoomFor = [&](Rect r, int panels) {
    return std::max(1, std::min(6, (640 - 4 * (panels - 1)) / (panels * r.w)));
  };
  auto cropRow = [&](const std::vector<const Rgb*>& imgs, Rect r) {
    std::vector<Rgb> p;
    p.reserve(imgs.size());
    for (const Rgb* im : imgs) p.push_back(crop(*im, r, zoomFor(r, int(imgs.size()))));
    return hstack(p);
  };
  const Rgb cropSpheres = vstack(
      {cropRow({&anaOn, &anaPlain, &anaNoWc}, o.smallSphere), cropRow({&centreImg, &wPlain, &wNoWc}, o.smallSphere),
       cropRow({&anaOn, &anaPlain, &anaNoWc}, o.largeSphere), cropRow({&centreImg, &wPlain, &wNoWc}, o.largeSphere)});
  const Rgb cropEdge =
      vstack({cropRow({&anaOn, &anaPlain, &anaNoWe}, o.edge), cropRow({&centreImg, &wPlain, &wNoWe}, o.edge)});
  // The constraints: [no constraints | with constraints], anaglyph and w, around each constraint.
  std::vector<Rgb> constraintRows;
  for (const Constraint& c : o.constraints) {
    const int rad = int(std::lround(1.25f * std::sqrt(1.0f / c.falloff)));
    const Rect r{int(c.x) - rad, int(c.y) - rad * 3 / 4, 2 * rad, 3 * rad / 2};
    constraintRows.push_back(cropRow({&anaPlain, &anaMicro, &wPlain, &wMicro}, o.constraint.w > 0 ? o.constraint : r));
  }

  const int k = o.reduce;
  return {
      {"cyclopean.png", reduce(overviewWithMarks(o, centreImg), k)},
      {"specular.png",
       reduce(tonemapped(std::vector<float>(spe.pixels.begin(), spe.pixels.end()), W, H, o.exposure), k)},
      {"wc.png", reduce(heat(plane(micro, DebugPlane::Wc, n), W, H, 0.0f, 1.0f), k)},
      {"we.png", reduce(heat(plane(micro, DebugPlane::We, n), W, H, 0.0f, 1.0f), k)},
      {"wa.png", reduce(heat(logWa.data(), W, H, -2.0f, 2.0f), k)},
      {"w.png", reduce(wMicro, k)},
      {"wbar_L.png", reduce(heat(plane(micro, DebugPlane::WbarLeft, n), W, H, 0.0f, kMaxShiftPx, true), k)},
      {"wbar_R.png", reduce(heat(plane(micro, DebugPlane::WbarRight, n), W, H, 0.0f, kMaxShiftPx, true), k)},
      {"holes.png", reduce(holesOverCentre(micro, centreImg, n), k)},
      {"pair_onsurface.png", pairOn},
      {"pair_micro.png", pairMicro},
      {"anaglyph_onsurface.png", reduce(anaOn, k)},
      {"anaglyph_micro.png", reduce(anaMicro, k)},
      {"crop_spheres.png", cropSpheres},
      {"crop_edge.png", cropEdge},
      {"crop_constraints.png", constraintRows.empty() ? Rgb(8, 8) : vstack(constraintRows)},
  };
}

/// A few numbers for the caption: mean |w-bar| over the crops, per variant.
void printCaptionNumbers(const Options& o, const Runs& runs) {
  const uint32_t W = o.width, H = o.height;
  const size_t n = size_t(W) * H;
  auto meanW = [&](const Run& r, Rect c) {
    double s = 0;
    int count = 0;
    for (int y = std::max(c.y, 0); y < std::min(c.y + c.h, int(H)); ++y)
      for (int x = std::max(c.x, 0); x < std::min(c.x + c.w, int(W)); ++x, ++count)
        s += plane(r, DebugPlane::W, n)[size_t(y) * W + size_t(x)];
    return count ? s / count : 0.0;
  };
  std::printf(
      "mean w (output px): small-sphere crop %.3f (without w_c %.3f), large-sphere crop %.3f (without w_c %.3f), "
      "edge crop %.3f (without w_e %.3f)\n",
      meanW(runs.microPlain, o.smallSphere), meanW(runs.microNoWc, o.smallSphere),
      meanW(runs.microPlain, o.largeSphere), meanW(runs.microNoWc, o.largeSphere), meanW(runs.microPlain, o.edge),
      meanW(runs.microNoWe, o.edge));
}

int failWith(const std::string& message) {
  std::fprintf(stderr, "luster-figures: %s\n", message.c_str());
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  if (const int code = parseArguments(argc, argv, o); code >= 0) return code;
  scaleDefaultsToSize(o);

  std::string error;
  Session session;
  if (!openSession(o, session, error)) return failWith(error);
  Runs runs;
  if (!renderRuns(session, runs, error)) return failWith(error);
  FloatImage dif, spe;
  if (!readCentreLayers(session, dif, spe, error)) return failWith("reading the G-buffer back failed " + error);
  const size_t n = size_t(o.width) * o.height;
  std::vector<float> centre(n * 4);
  for (size_t i = 0; i < n * 4; ++i) centre[i] = dif.pixels[i] + spe.pixels[i];

  std::error_code ec;
  fs::create_directories(o.out, ec);
  const fs::path out(o.out);
  const Rgb centreImg = tonemapped(centre, o.width, o.height, o.exposure);
  if (o.edge.w <= 0) {
    o.edge = findEdgeCrop(o, runs, spe);
    std::printf("edge crop (automatic): --crop edge=%d,%d,%d,%d\n", o.edge.x, o.edge.y, o.edge.w, o.edge.h);
  }
  for (const Figure& f : makeFigures(o, runs, spe, centreImg)) {
    if (!writeFigure(out / f.name, f.img, error)) return failWith(error);
  }
  printCaptionNumbers(o, runs);
  destroyBuffer(*session.dev, session.debug);
  return 0;
}
