// luster-gloss-study highlights: how far highlights move between the eyes, per roughness.
//
// Per scene, one frame is rendered five ways: the physical two-view reference (specular shaded
// from each eye), the two-view on-surface reference, and the performance path on-surface, with
// microdisparity, and with microdisparity + w_g (the G-buffer's roughness). Objects are the
// connected regions of the cyclopean depth (4-neighbours whose 1/z differs by < 2 %). In each eye's
// specular layer the object's highlight is the part above half its peak luminance, and its
// position the luminance-weighted centroid of (L - peak/2) over the object's pixels (the object's
// mask moved by its mean surface disparity and widened by 3 px). The highlight disparity relative
// to the surface is the change of (x_L - x_R) against the matching on-surface run, signed so that
// "behind the surface" is positive (the physical sign on convex objects).
#include "study.h"

#include "scene/scene_description.h"
#include "stereo.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

namespace luster::gloss {
namespace {

constexpr int kMinObjectPx = 150;

struct Object {
  std::vector<uint32_t> pixels;
  float roughness = 0, disparity = 0;  // median roughness; mean left-eye surface disparity, output px
  float peak = 0;                      // cyclopean specular peak luminance
};

/// Connected regions of continuous depth (sky excluded).
std::vector<Object> findObjects(const std::vector<float>& depth, uint32_t W, uint32_t H) {
  std::vector<int> label(depth.size(), -1);
  std::vector<Object> objects;
  std::vector<uint32_t> stack;
  for (uint32_t start = 0; start < depth.size(); ++start) {
    if (label[start] >= 0 || !(depth[start] > 0.0f)) continue;
    Object o;
    stack.assign(1, start);
    label[start] = int(objects.size());
    while (!stack.empty()) {
      const uint32_t i = stack.back();
      stack.pop_back();
      o.pixels.push_back(i);
      const uint32_t x = i % W, y = i / W;
      const uint32_t nb[4] = {x > 0 ? i - 1 : i, x + 1 < W ? i + 1 : i, y > 0 ? i - W : i, y + 1 < H ? i + W : i};
      for (uint32_t j : nb) {
        if (label[j] >= 0 || !(depth[j] > 0.0f)) continue;
        if (std::fabs(depth[j] - depth[i]) > 0.02f * depth[i]) continue;
        label[j] = label[start];
        stack.push_back(j);
      }
    }
    objects.push_back(std::move(o));
  }
  objects.erase(std::remove_if(objects.begin(), objects.end(),
                               [](const Object& o) { return o.pixels.size() < size_t(kMinObjectPx); }),
                objects.end());
  return objects;
}

float luminance(const std::vector<float>& rgba, size_t i) {
  return 0.2126f * rgba[i * 4] + 0.7152f * rgba[i * 4 + 1] + 0.0722f * rgba[i * 4 + 2];
}

/// Centroid x of the highlight of `o` in one eye's specular layer (g = +1 left, -1 right); NaN if none.
float highlightX(const Object& o, const std::vector<float>& spec, int g, uint32_t W, uint32_t H) {
  std::vector<uint8_t> mask(size_t(W) * H, 0);
  const int shift = int(std::lround(float(g) * o.disparity));
  for (uint32_t i : o.pixels) {
    const int x = int(i % W) + shift, y = int(i / W);
    for (int dx = -3; dx <= 3; ++dx)
      if (x + dx >= 0 && x + dx < int(W)) mask[size_t(y) * W + size_t(x + dx)] = 1;
  }
  float peak = 0.0f;
  for (size_t i = 0; i < mask.size(); ++i)
    if (mask[i]) peak = std::max(peak, luminance(spec, i));
  if (!(peak > 1e-4f)) return std::nanf("");
  double sw = 0.0, sx = 0.0;
  for (size_t i = 0; i < mask.size(); ++i) {
    if (!mask[i]) continue;
    const double wgt = std::max(0.0f, luminance(spec, i) - 0.5f * peak);
    sw += wgt;
    sx += wgt * (double(i % W) + 0.5);
  }
  return sw > 0.0 ? float(sx / sw) : std::nanf("");
}

/// x_L - x_R of the object's highlight in one run.
float eyeDifference(const Object& o, const Frame& f, uint32_t W, uint32_t H) {
  return highlightX(o, f.layers[2], +1, W, H) - highlightX(o, f.layers[3], -1, W, H);
}

struct Row {
  std::string scene;
  float roughness, physical, onSurfaceCheck, micro, microGloss, microNoWc, microGlossNoWc;
  size_t pixels;
};

bool measureScene(const Options& o, const std::string& scene, std::vector<Row>& rows, std::string& error) {
  Session s;
  if (!openSession(o, scene, s, error)) return false;
  const glm::mat4 world = s.path.at(o.t).world();
  engine::StereoSettings st;
  st.mode = DibrMode::Exact;
  // The rig scaled to the scene: zero parallax at the median distance of the view, interaxial in
  // the default rig's ratio (0.065 / 3), so every scene is viewed like the default one.
  Frame probe;
  std::vector<float> depth, rough, lum;
  st.specular = SpecularMode::OnSurface;
  if (!renderFrame(s, engine::Method::Performance, st, world, probe, error) || !readCentre(s, depth, rough, lum, error))
    return false;
  const float znear = s.renderer->nearPlane();  // the G-buffer's depth is znear / distance
  std::vector<float> dist;
  for (float d : depth)
    if (d > 0.0f) dist.push_back(znear / d);
  if (dist.empty()) return error = scene + ": nothing in view", false;
  std::nth_element(dist.begin(), dist.begin() + long(dist.size() / 2), dist.end());
  st.rig.zeroParallaxDistance = dist[dist.size() / 2];
  st.rig.interaxial = 0.065f / 3.0f * st.rig.zeroParallaxDistance;

  Frame phys, onTwo, onPerf, micro, microGloss, microNoWc, microGlossNoWc;
  st.specular = SpecularMode::Microdisparity;
  bool ok = renderFrame(s, engine::Method::TwoViewPhysical, st, world, phys, error) &&
            renderFrame(s, engine::Method::TwoViewOnSurface, st, world, onTwo, error) &&
            renderFrame(s, engine::Method::Performance, st, world, micro, error);
  st.roughness = true;
  ok = ok && renderFrame(s, engine::Method::Performance, st, world, microGloss, error);
  // The same two without the curvature weight (c_max huge: w_c = 1), to see w_g where w_c does not
  // already remove the shift (small spheres have w_c = 0 at this size).
  st.rig.microdisparity.cmax = 1e9f;
  ok = ok && renderFrame(s, engine::Method::Performance, st, world, microGlossNoWc, error);
  st.roughness = false;
  ok = ok && renderFrame(s, engine::Method::Performance, st, world, microNoWc, error);
  st.rig.microdisparity.cmax = MicrodisparitySettings{}.cmax;
  st.specular = SpecularMode::OnSurface;
  ok = ok && renderFrame(s, engine::Method::Performance, st, world, onPerf, error) &&
       readCentre(s, depth, rough, lum, error);
  if (!ok) return false;

  const uint32_t W = s.width, H = s.height;
  std::filesystem::create_directories(o.out);
  const std::string base = std::filesystem::path(scene).stem().string();
  writePlanePng(o.out + "/" + base + "_wg.png", microGloss, DebugPlane::Wg, W, H);
  const glm::mat4 proj = s.renderer->projection(s.path.yfov);
  const float dispScale = proj[0][0] * float(W) * 0.5f * st.rig.interaxial * 0.5f;
  std::vector<Object> objects = findObjects(depth, W, H);
  size_t kept = 0, unreliable = 0;
  for (Object& ob : objects) {
    std::vector<float> r;
    double dsum = 0.0;
    for (uint32_t i : ob.pixels) {
      r.push_back(rough[i]);
      dsum += double(dispScale * (depth[i] / znear - 1.0f / st.rig.zeroParallaxDistance));
      ob.peak = std::max(ob.peak, lum[i]);
    }
    std::nth_element(r.begin(), r.begin() + long(r.size() / 2), r.end());
    ob.roughness = r[r.size() / 2];
    ob.disparity = float(dsum / double(ob.pixels.size()));
    if (!(ob.peak > 1e-3f)) continue;  // no highlight to measure
    const float refTwo = eyeDifference(ob, onTwo, W, H), refPerf = eyeDifference(ob, onPerf, W, H);
    Row row{scene.substr(scene.find_last_of('/') + 1),
            ob.roughness,
            refTwo - eyeDifference(ob, phys, W, H),
            refTwo - refPerf,
            refPerf - eyeDifference(ob, micro, W, H),
            refPerf - eyeDifference(ob, microGloss, W, H),
            refPerf - eyeDifference(ob, microNoWc, W, H),
            refPerf - eyeDifference(ob, microGlossNoWc, W, H),
            ob.pixels.size()};
    if (!std::isfinite(row.physical) || !std::isfinite(row.onSurfaceCheck) || !std::isfinite(row.micro) ||
        !std::isfinite(row.microGloss) || !std::isfinite(row.microNoWc) || !std::isfinite(row.microGlossNoWc))
      continue;
    // The two on-surface runs put the highlight at the surface's disparity in both: where the
    // measurement of one object disagrees by more than half a pixel between them (a neighbour's
    // highlight in the mask, a highlight split across a silhouette), it cannot resolve the
    // sub-pixel differences measured here, and the object is left out.
    if (std::fabs(row.onSurfaceCheck) > 0.5f) {
      ++unreliable;
      continue;
    }
    rows.push_back(row);
    ++kept;
  }
  std::printf("%s: z_c %.3f, b %.4f, %zu objects, %zu measured (%zu left out: on-surface runs disagree > 0.5 px)\n",
              scene.c_str(), double(st.rig.zeroParallaxDistance), double(st.rig.interaxial), objects.size(), kept,
              unreliable);
  closeSession(s);
  return true;
}

/// disparity against roughness: per-object points (faint) and per-bin means (lines).
constexpr int kSeries = 6;

void writeSvg(const std::string& path, const std::vector<Row>& rows, const float binMean[][kSeries],
              const int binCount[], int bins) {
  const float w = 720, h = 420, ml = 60, mr = 250, mt = 20, mb = 50;
  float ymax = 0.5f, ymin = -0.5f;
  for (int b = 0; b < bins; ++b)
    for (int c = 0; c < kSeries; ++c)
      if (binCount[b] > 0) ymax = std::max(ymax, binMean[b][c]), ymin = std::min(ymin, binMean[b][c]);
  ymax = std::min(ymax + 0.25f, 4.0f);  // per-object points beyond the range are clipped
  ymin = std::max(ymin - 0.25f, -2.0f);
  ymax = std::ceil(ymax * 2.0f) / 2.0f;
  ymin = std::floor(ymin * 2.0f) / 2.0f;
  auto X = [&](float r) { return ml + r * (w - ml - mr); };
  auto Y = [&](float v) { return mt + (ymax - v) / (ymax - ymin) * (h - mt - mb); };
  std::ofstream f(path);
  f << "<svg xmlns='http://www.w3.org/2000/svg' width='" << w << "' height='" << h
    << "' font-family='sans-serif' font-size='12'>\n<rect width='100%' height='100%' fill='white'/>\n";
  for (float v = ymin; v <= ymax + 1e-3f; v += 0.5f) {
    f << "<line x1='" << ml << "' x2='" << w - mr << "' y1='" << Y(v) << "' y2='" << Y(v) << "' stroke='"
      << (std::fabs(v) < 1e-3f ? "#888" : "#ddd") << "'/>\n<text x='" << ml - 6 << "' y='" << Y(v) + 4
      << "' text-anchor='end'>" << v << "</text>\n";
  }
  for (int k = 0; k <= 10; k += 2)
    f << "<text x='" << X(float(k) / 10.0f) << "' y='" << h - mb + 16 << "' text-anchor='middle'>" << float(k) / 10.0f
      << "</text>\n";
  f << "<text x='" << (ml + w - mr) / 2 << "' y='" << h - 12 << "' text-anchor='middle'>perceptual roughness</text>\n"
    << "<text transform='translate(16," << (mt + h - mb) / 2
    << ") rotate(-90)' text-anchor='middle'>highlight disparity vs surface (output px, behind +)</text>\n";
  const char* colours[kSeries] = {"#d62728", "#7f7f7f", "#1f77b4", "#2ca02c", "#1f77b4", "#2ca02c"};
  const char* names[kSeries] = {"physical (two-view)",  "on-surface",      "microdisparity",
                                "microdisparity + w_g", "  same, w_c off", "  same + w_g, w_c off"};
  for (const Row& r : rows) {
    const float v[kSeries] = {r.physical, 0.0f, r.micro, r.microGloss, r.microNoWc, r.microGlossNoWc};
    for (int c : {0, 2, 3}) {
      if (v[c] < ymin || v[c] > ymax) continue;
      f << "<circle cx='" << X(r.roughness) << "' cy='" << Y(v[c]) << "' r='2' fill='" << colours[c]
        << "' fill-opacity='0.3'/>\n";
    }
  }
  for (int c = 0; c < kSeries; ++c) {
    f << "<polyline fill='none' stroke-width='2' stroke='" << colours[c] << "'"
      << (c == 1   ? " stroke-dasharray='4 3'"
          : c >= 4 ? " stroke-dasharray='2 2'"
                   : "")
      << " points='";
    for (int b = 0; b < bins; ++b)
      if (binCount[b] > 0) f << X((float(b) + 0.5f) / float(bins)) << "," << Y(binMean[b][c]) << " ";
    f << "'/>\n<line x1='" << w - mr + 12 << "' x2='" << w - mr + 32 << "' y1='" << mt + 12 + 18 * c << "' y2='"
      << mt + 12 + 18 * c << "' stroke-width='2' stroke='" << colours[c] << "'"
      << (c == 1   ? " stroke-dasharray='4 3'"
          : c >= 4 ? " stroke-dasharray='2 2'"
                   : "")
      << "/><text x='" << w - mr + 36 << "' y='" << mt + 16 + 18 * c << "'>" << names[c] << "</text>\n";
  }
  f << "</svg>\n";
}

}  // namespace

int runHighlights(const Options& opts) {
  Options o = opts;
  if (o.scenes.empty()) {
    const std::string a = engine::assetsDir();
    o.scenes = {a + "/anisotropy-spheres/AnisotropyStrengthTest.glb", a + "/clearcoat-test/ClearCoatTest.glb"};
  }
  std::vector<Row> rows;
  std::string error;
  for (const std::string& sc : o.scenes) {
    if (!measureScene(o, sc, rows, error)) {
      std::fprintf(stderr, "luster-gloss-study: %s\n", error.c_str());
      return 1;
    }
  }
  std::filesystem::create_directories(o.out);
  std::ofstream csv(o.out + "/highlights.csv");
  csv << "scene,roughness,pixels,physical,onsurface_two_view_minus_perf,microdisparity,microdisparity_wg,"
         "microdisparity_no_wc,microdisparity_wg_no_wc\n";
  for (const Row& r : rows)
    csv << r.scene << "," << r.roughness << "," << r.pixels << "," << r.physical << "," << r.onSurfaceCheck << ","
        << r.micro << "," << r.microGloss << "," << r.microNoWc << "," << r.microGlossNoWc << "\n";
  // Per roughness bin the median of each measure over the objects (robust to the odd object whose
  // half-maximum region catches a neighbour's highlight).
  constexpr int kBins = 5;
  float median[kBins][kSeries] = {};
  int count[kBins] = {};
  std::vector<float> values[kBins][kSeries];
  for (const Row& r : rows) {
    const int b = std::min(kBins - 1, int(r.roughness * float(kBins)));
    const float v[kSeries] = {r.physical, r.onSurfaceCheck, r.micro, r.microGloss, r.microNoWc, r.microGlossNoWc};
    for (int c = 0; c < kSeries; ++c) values[b][c].push_back(v[c]);
    ++count[b];
  }
  std::printf(
      "| roughness | objects | physical | two-view on-surface - perf on-surface | microdisparity | "
      "microdisparity + w_g | microdisparity, w_c off | + w_g, w_c off |\n"
      "| --- | --- | --- | --- | --- | --- | --- | --- |\n");
  for (int b = 0; b < kBins; ++b) {
    if (!count[b]) continue;
    for (int c = 0; c < kSeries; ++c) {
      std::vector<float>& v = values[b][c];
      std::sort(v.begin(), v.end());
      median[b][c] = v.size() % 2 ? v[v.size() / 2] : 0.5f * (v[v.size() / 2 - 1] + v[v.size() / 2]);
    }
    std::printf("| %.1f-%.1f | %d | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f |\n", double(b) / kBins,
                double(b + 1) / kBins, count[b], double(median[b][0]), double(median[b][1]), double(median[b][2]),
                double(median[b][3]), double(median[b][4]), double(median[b][5]));
  }
  float plotted[kBins][kSeries];
  for (int b = 0; b < kBins; ++b) {
    for (int c = 0; c < kSeries; ++c) plotted[b][c] = median[b][c];
    plotted[b][1] = 0.0f;  // on-surface: no disparity relative to the surface, by construction
  }
  writeSvg(o.out + "/gloss_disparity.svg", rows, plotted, count, kBins);
  std::printf("wrote %s/highlights.csv and %s/gloss_disparity.svg\n", o.out.c_str(), o.out.c_str());
  return 0;
}

}  // namespace luster::gloss
