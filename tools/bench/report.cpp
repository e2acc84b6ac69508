// bench.json, bench.csv, bench.md (the tables of docs/benchmark.md) and the speed-against-error plot (SVG, written by
// hand: no plotting dependency). PSNR of identical images is +inf; JSON has no infinity, so it is written as 999
// (metrics::finiteForJson), and NaN (no highlight pixels, no shift measured) as null.
#include "bench.h"

#include "io/image_io.h"
#include "metrics/metrics.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

namespace fs = std::filesystem;

namespace luster::bench {
namespace {

std::string num(double v) {
  if (std::isnan(v)) return "null";
  v = metrics::finiteForJson(v);
  char b[32];
  std::snprintf(b, sizeof(b), "%.4f", v);
  return b;
}

std::string quoted(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') o += '\\';
    o += c;
  }
  return o + "\"";
}

bool writeAtomic(const fs::path& path, const std::string& text, std::string& error) {
  return engine::writeTextAtomic(path.string(), text, error);
}

std::string statsJson(const std::vector<double>& v) {
  const Stats s = stats(v);
  return "{\"median\": " + num(s.median) + ", \"p10\": " + num(s.p10) + ", \"p90\": " + num(s.p90) + "}";
}

std::string json(const Report& r) {
  std::ostringstream o;
  o << "{\n  \"device\": " << quoted(r.device) << ",\n  \"width\": " << r.width << ",\n  \"height\": " << r.height
    << ",\n  \"guard_band_px\": " << r.guardBandPx << ",\n  \"output_format\": "
    << quoted(r.outputFormat == VK_FORMAT_B10G11R11_UFLOAT_PACK32 ? "b10g11r11" : "rgba16f")
    << ",\n  \"frames\": " << r.frames << ",\n  \"scene\": " << quoted(r.scene)
    << ",\n  \"near_plane\": " << r.nearPlane << ",\n  \"rig_measure_ms\": " << num(r.rigMeasureMs)
    << ",\n  \"rig\": " << engine::rigJson(r.rig, r.rigFrames, "  ") << ",\n  \"methods\": [\n";
  for (size_t i = 0; i < r.methods.size(); ++i) {
    const MethodResult& m = r.methods[i];
    const ErrorSummary& e = m.error;
    o << "    {\"name\": " << quoted(m.spec.name) << ", \"role\": " << quoted(m.spec.role)
      << ", \"reference_method\": " << (m.spec.isReference ? "true" : "false")
      << ", \"timed_in_rotation\": " << (m.spec.timed ? "true" : "false")
      << ",\n     \"frame_ms\": " << statsJson(m.frameMs)
      << ",\n     \"passes_ms\": {\"prepare\": " << num(stats(m.prepareMs).median)
      << ", \"warp_tiles\": " << num(stats(m.warpTilesMs).median)
      << ", \"reproject\": " << num(stats(m.reprojectMs).median) << ", \"total\": " << num(stats(m.passTotalMs).median)
      << "},\n     \"error\": {\"reference\": " << quoted(e.reference) << ", \"psnr_db\": " << num(e.psnr)
      << ", \"ssim\": " << num(e.ssim) << ", \"hole_percent\": " << num(e.holePercent)
      << ", \"diffuse_psnr_db\": " << num(e.diffusePsnr) << ", \"specular_psnr_db\": " << num(e.specularPsnr)
      << ", \"highlight_psnr_db\": " << num(e.highlightPsnr) << ", \"vs_physical_psnr_db\": " << num(e.physicalPsnr)
      << ", \"shift_mean_px\": " << num(e.shiftMeanPx) << ", \"shift_max_px\": " << num(e.shiftMaxPx)
      << ", \"frames_compared\": " << e.samples / 2
      << ",\n       \"aliased\": {\"reference\": " << quoted(e.aliased.reference)
      << ", \"psnr_db\": " << num(e.aliased.psnr) << ", \"ssim\": " << num(e.aliased.ssim)
      << ", \"diffuse_psnr_db\": " << num(e.aliased.diffusePsnr)
      << ", \"specular_psnr_db\": " << num(e.aliased.specularPsnr)
      << ", \"highlight_psnr_db\": " << num(e.aliased.highlightPsnr) << "},\n       \"regions\": {";
    for (size_t k = 0; k < e.regionPsnr.size(); ++k) {
      o << (k ? ", " : "") << quoted(e.regionPsnr[k].first) << ": {\"psnr_db\": " << num(e.regionPsnr[k].second)
        << ", \"pixel_percent\": " << num(e.regionPercent[k].second) << "}";
    }
    o << "}, \"ghosts_per_1000_edge_px\": " << num(e.ghostsPer1000EdgePx)
      << ", \"temporal_psnr_db\": " << num(e.temporalPsnr)
      << ", \"temporal_unstable_fraction\": " << num(e.temporalUnstable)
      << ", \"temporal_highlight_psnr_db\": " << num(e.temporalHighlightPsnr)
      << ", \"temporal_highlight_unstable_fraction\": " << num(e.temporalHighlightUnstable)
      << ",\n       \"per_eye\": {";
    for (int eye = 0; eye < 2; ++eye) {
      o << (eye ? ", " : "") << (eye ? "\"right\": {" : "\"left\": {");
      for (size_t k = 0; k < e.perEye[eye].size(); ++k) {
        o << (k ? ", " : "") << quoted(e.perEye[eye][k].first) << ": " << num(e.perEye[eye][k].second);
      }
      o << "}";
    }
    o << "}}}" << (i + 1 < r.methods.size() ? "," : "") << "\n";
  }
  // perf_over_two_view is measured against the two-view-render baseline (as is its explicit
  // alias); the microdisparity-reference ratio is kept for comparison with older runs.
  o << "  ],\n  \"ratios\": {\"perf_over_two_view\": " << num(r.perfOverTwoView)
    << ", \"perf_over_two_view_render\": " << num(r.perfOverTwoViewRender)
    << ", \"perf_over_two_view_microdisparity\": " << num(r.perfOverTwoViewMicrodisparity)
    << ", \"perf_over_two_view_paired\": {\"median\": " << num(r.perfOverTwoViewPaired.median)
    << ", \"p10\": " << num(r.perfOverTwoViewPaired.p10) << ", \"p90\": " << num(r.perfOverTwoViewPaired.p90) << "}"
    << ", \"reproject_over_floor\": " << num(r.reprojectOverFloor)
    << ", \"passes_over_gbuffer\": " << num(r.passesOverGBuffer)
    << ", \"exact_gain_over_cryengine_db\": {\"whole\": " << num(r.exactGainOverCryengineDb)
    << ", \"edge_band\": " << num(r.exactGainOverCryengineEdgeDb) << "}}\n}\n";
  return o.str();
}

std::string csv(const Report& r) {
  std::ostringstream o;
  o << "name,frame_ms_median,frame_ms_p10,frame_ms_p90,passes_ms_total,reference,psnr_db,ssim,hole_percent,"
       "diffuse_psnr_db,specular_psnr_db,highlight_psnr_db,vs_physical_psnr_db,shift_mean_px,shift_max_px,role,"
       "aliased_reference,aliased_psnr_db,edge_band_psnr_db,disocclusion_psnr_db,thin_psnr_db,highlight_region_psnr_db,"
       "interior_psnr_db,ghosts_per_1000_edge_px,temporal_psnr_db,temporal_unstable_fraction\n";
  for (const MethodResult& m : r.methods) {
    const Stats s = stats(m.frameMs);
    const ErrorSummary& e = m.error;
    o << m.spec.name << "," << num(s.median) << "," << num(s.p10) << "," << num(s.p90) << ","
      << num(stats(m.passTotalMs).median) << "," << e.reference << "," << num(e.psnr) << "," << num(e.ssim) << ","
      << num(e.holePercent) << "," << num(e.diffusePsnr) << "," << num(e.specularPsnr) << "," << num(e.highlightPsnr)
      << "," << num(e.physicalPsnr) << "," << num(e.shiftMeanPx) << "," << num(e.shiftMaxPx) << "," << m.spec.role
      << "," << e.aliased.reference << "," << num(e.aliased.psnr);
    for (size_t k = 0; k < 5; ++k) o << "," << num(k < e.regionPsnr.size() ? e.regionPsnr[k].second : std::nan(""));
    o << "," << num(e.ghostsPer1000EdgePx) << "," << num(e.temporalPsnr) << "," << num(e.temporalUnstable) << "\n";
  }
  return o.str();
}

// Frame time (x) against composite PSNR to the method's own reference (y). References are drawn
// as squares at the PSNR they get against two-view-physical, so the plot shows both curves; the
// two-view-render baseline (compared with two-view-physical) is a black square, the peers (role
// "peer") are orange circles. one-view-gbuffer has no error and is not drawn.
std::string svg(const Report& r) {
  struct P {
    double x, y;
    std::string label;
    bool ref, baseline, peer;
  };
  std::vector<P> pts;
  for (const MethodResult& m : r.methods) {
    const double x = stats(m.frameMs).median;
    const double y = m.spec.isReference ? m.error.physicalPsnr : m.error.psnr;
    const bool baseline = m.spec.role == "baseline";
    if (std::isfinite(x) && std::isfinite(y) && y < 500)
      pts.push_back({x, y, m.spec.name, m.spec.isReference || baseline, baseline, m.spec.role == "peer"});
  }
  const double W = 900, H = 560, L = 70, R = 260, T = 40, B = 60;
  double x0 = 1e30, x1 = -1e30, y0 = 1e30, y1 = -1e30;
  for (const P& p : pts) {
    x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  }
  if (pts.empty()) x0 = y0 = 0, x1 = y1 = 1;
  const double px = (x1 - x0) * 0.08 + 1e-6, py = (y1 - y0) * 0.08 + 1e-6;
  x0 = std::max(0.0, x0 - px), x1 += px, y0 -= py, y1 += py;
  auto X = [&](double v) { return L + (v - x0) / (x1 - x0) * (W - L - R); };
  auto Y = [&](double v) { return H - B - (v - y0) / (y1 - y0) * (H - T - B); };
  std::ostringstream o;
  o << "<svg xmlns='http://www.w3.org/2000/svg' width='" << W << "' height='" << H
    << "' font-family='sans-serif' font-size='11'>\n"
    << "<rect width='100%' height='100%' fill='white'/>\n<text x='" << L << "' y='22' font-size='14'>" << r.scene
    << " — " << r.device << ", " << r.width << "x" << r.height << "</text>\n";
  o << "<line x1='" << L << "' y1='" << H - B << "' x2='" << W - R << "' y2='" << H - B << "' stroke='black'/>\n"
    << "<line x1='" << L << "' y1='" << T << "' x2='" << L << "' y2='" << H - B << "' stroke='black'/>\n";
  for (int i = 0; i <= 5; ++i) {
    const double xv = x0 + (x1 - x0) * i / 5, yv = y0 + (y1 - y0) * i / 5;
    o << "<text x='" << X(xv) << "' y='" << H - B + 16 << "' text-anchor='middle'>" << int(std::round(xv))
      << "</text>\n"
      << "<text x='" << L - 8 << "' y='" << Y(yv) + 4 << "' text-anchor='end'>" << std::round(yv * 10) / 10
      << "</text>\n";
  }
  o << "<text x='" << (L + W - R) / 2 << "' y='" << H - 18
    << "' text-anchor='middle'>frame time, ms (median, wall: submit + wait)</text>\n"
    << "<text transform='translate(18," << (T + H - B) / 2
    << ") rotate(-90)' text-anchor='middle'>composite PSNR, dB "
       "(performance path: vs its reference; references: vs two-view-physical)</text>\n";
  int k = 0;
  for (const P& p : pts) {
    const std::string colour = p.baseline                                            ? "#000000"
                               : p.ref                                               ? "#c03030"
                               : p.peer                                              ? "#d08000"
                               : p.label.find("microdisparity") != std::string::npos ? "#2060c0"
                                                                                     : "#30a050";
    if (p.ref) {
      o << "<rect x='" << X(p.x) - 5 << "' y='" << Y(p.y) - 5 << "' width='10' height='10' fill='" << colour << "'/>\n";
    } else {
      o << "<circle cx='" << X(p.x) << "' cy='" << Y(p.y) << "' r='4' fill='" << colour << "'/>\n";
    }
    o << "<text x='" << X(p.x) + 7 << "' y='" << Y(p.y) + 3 << "' fill='" << colour << "'>" << ++k << "</text>\n";
    o << "<text x='" << W - R + 16 << "' y='" << T + 14 * k << "' fill='" << colour << "'>" << k << " " << p.label
      << "</text>\n";
  }
  o << "</svg>\n";
  return o.str();
}

// The region table: composite PSNR per region of the reference eye, ghosts, temporal error.
template <class Format>
void regionTable(std::ostringstream& o, const Report& r, const Format& f) {
  const MethodResult* any = nullptr;
  for (const MethodResult& m : r.methods) {
    if (!m.error.regionPsnr.empty()) any = &m;
  }
  if (!any) return;
  o << "\nRegions of the reference eye (composite PSNR dB against the anti-aliased reference; share of the image: ";
  for (size_t k = 0; k < any->error.regionPercent.size(); ++k)
    o << (k ? ", " : "") << any->error.regionPercent[k].first << " " << f(any->error.regionPercent[k].second, 1)
      << " %";
  o << "). Ghosts: per 1000 edge-band pixels. Temporal: the frame-to-frame change against the reference's "
       "(PSNR dB) and the % of pixels whose change differs by > 0.1.\n\n"
       "| method | whole dB | SSIM | vs 1-spp dB | edge band | disocclusion | thin | highlight | interior | "
       "ghosts / 1000 edge px | temporal dB | temporal unstable % | temporal highlight dB / unstable % |\n"
       "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const MethodResult& m : r.methods) {
    const ErrorSummary& e = m.error;
    if (e.regionPsnr.empty()) continue;
    o << "| `" << m.spec.name << "` | " << f(e.psnr, 2, true) << " | " << f(e.ssim, 4) << " | "
      << f(e.aliased.psnr, 2, true) << " | ";
    for (const auto& [name, v] : e.regionPsnr) o << f(v, 2, true) << " | ";
    o << f(e.ghostsPer1000EdgePx, 2) << " | " << f(e.temporalPsnr, 2, true) << " | " << f(100.0 * e.temporalUnstable, 2)
      << " | " << f(e.temporalHighlightPsnr, 2, true) << " / " << f(100.0 * e.temporalHighlightUnstable, 2) << " |\n";
  }
}

// The tables of docs/benchmark.md: one row per method.
std::string markdown(const Report& r) {
  std::ostringstream o;
  // PSNR of identical images is +inf (999 in the JSON); times and other values are printed as is.
  auto f = [](double v, int digits, bool psnr = false) {
    if (std::isnan(v)) return std::string("–");
    if (psnr && v >= 998.0) return std::string("∞");
    char b[32];
    std::snprintf(b, sizeof(b), "%.*f", digits, v);
    return std::string(b);
  };
  o << "Device: " << r.device << ". Scene: `" << r.scene << "`, " << r.width << "x" << r.height << " per eye, "
    << r.frames << " frames (frame 0 warm-up). perf_over_two_view = " << f(r.perfOverTwoView, 3)
    << " (dibr-exact-microdisparity over the two-view-render baseline; frame by frame: median "
    << f(r.perfOverTwoViewPaired.median, 3) << ", p10-p90 " << f(r.perfOverTwoViewPaired.p10, 3) << "-"
    << f(r.perfOverTwoViewPaired.p90, 3) << "; over two-view-microdisparity: " << f(r.perfOverTwoViewMicrodisparity, 3)
    << "), reproject_over_floor = " << f(r.reprojectOverFloor, 2)
    << ", passes_over_gbuffer = " << f(r.passesOverGBuffer, 2)
    << ", exact_gain_over_cryengine_db = " << f(r.exactGainOverCryengineDb, 2) << " dB (edge band "
    << f(r.exactGainOverCryengineEdgeDb, 2) << " dB).\n\n";
  o << "Stereo rig: " << engine::rigSummary(r.rig, r.rigFrames) << " (every method of a frame has that frame's rig; "
    << "near plane " << r.nearPlane << ").\n\n";
  o << "Errors against the 4x4 anti-aliased reference of the method's highlight model (`error.reference`); "
       "`vs 1-spp dB`: the composite against the 1-spp reference (`error.aliased`). Frame times marked * are the "
       "error-frame renders of the anti-aliased references (not in the rotation).\n\n";
  o << "| method | role | frame ms median (p10–p90) | passes ms: prepare / warp+tiles / reproject | PSNR dB | SSIM | "
       "vs 1-spp dB | holes % | diffuse dB | specular dB | highlight dB | vs physical dB | shift mean / max px |\n"
       "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const MethodResult& m : r.methods) {
    const Stats s = stats(m.frameMs);
    const ErrorSummary& e = m.error;
    o << "| `" << m.spec.name << "` | " << m.spec.role << " | " << f(s.median, 1) << (m.spec.timed ? "" : "*") << " ("
      << f(s.p10, 1) << "–" << f(s.p90, 1) << ") | ";
    if (m.passTotalMs.empty()) {
      o << "– | ";
    } else {
      o << f(stats(m.prepareMs).median, 1) << " / " << f(stats(m.warpTilesMs).median, 1) << " / "
        << f(stats(m.reprojectMs).median, 1) << " | ";
    }
    o << f(e.psnr, 2, true) << " | " << f(e.ssim, 4) << " | " << f(e.aliased.psnr, 2, true) << " | "
      << f(e.holePercent, 2) << " | " << f(e.diffusePsnr, 2, true) << " | " << f(e.specularPsnr, 2, true) << " | "
      << f(e.highlightPsnr, 2, true) << " | " << f(e.physicalPsnr, 2, true) << " | " << f(e.shiftMeanPx, 2) << " / "
      << f(e.shiftMaxPx, 2) << " |\n";
  }
  regionTable(o, r, f);
  return o.str();
}

}  // namespace

bool writeReport(const Options& o, const Report& r, std::string& error) {
  const fs::path dir = o.out;
  return writeAtomic(dir / "bench.json", json(r), error) && writeAtomic(dir / "bench.csv", csv(r), error) &&
         writeAtomic(dir / "speed_vs_error.svg", svg(r), error) && writeAtomic(dir / "bench.md", markdown(r), error);
}

}  // namespace luster::bench
