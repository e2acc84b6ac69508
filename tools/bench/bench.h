// luster-bench: speed against error of the performance path and the two-view references.
#pragma once

#include "scene/scene.h"
#include "stereo/rig_controller.h"
#include "stereo/stereo_renderer.h"
#include "vk/device.h"

#include <string>
#include <vector>

namespace luster::bench {

struct Options {
  std::string scene;        ///< empty: the default scene
  std::string environment;  ///< --environment FILE (.hdr/.exr); empty: the scene's
  uint32_t width = 1280, height = 720;
  int frames = 10;
  int errorFrames = 3;  ///< frames (spread over the path) whose images are compared
  std::string out = "out/bench";
  engine::DevicePreference device = engine::DevicePreference::Auto;
  bool quick = false;             ///< fewer methods (one search step count, no supersampling of search)
  int imageFrame = -1;            ///< frame whose stereo images are written (-1: the middle error frame)
  engine::StereoRig rig;          ///< the manual rig (its microdisparity settings are used in both modes)
  engine::RigOptions rigOptions;  ///< --rig (default auto), --comfort-crossed, --comfort-uncrossed
  /// --guard-band PX: StereoSettings::guardBandPx of the performance path and one-view-gbuffer
  /// (0: none). The rig is planned on the band-less centre view, so it is the same with and without.
  uint32_t guardBandPx = 0;
  /// --output-format: the format of every method's output (StereoRenderer's layerFormat: the
  /// library's outputs, the two-view-render baseline's colour target). B10G11R11 has no alpha, so
  /// the holes column reads 0 with it.
  VkFormat outputFormat = VK_FORMAT_R16G16B16A16_SFLOAT;
};

/// One method of the benchmark: a reference or a performance-path setting.
struct MethodSpec {
  std::string name;  ///< e.g. "dibr-exact-microdisparity", "two-view-physical", "copy-floor"
  engine::Method method = engine::Method::Performance;
  engine::StereoSettings settings;
  std::string reference;     ///< the reference of the same highlight model ("" for references)
  bool isReference = false;  ///< role == "reference"
  /// What the method is for (bench.json "role"):
  ///   "reference"   two-view-* error references (their frame times are reported, not compared);
  ///   "baseline"    two-view-render, the frame perf_over_two_view divides by;
  ///   "performance" dibr-*, the performance path;
  ///   "floor"       copy-floor, the performance path's lower bound (G-buffer + a copy);
  ///   "component"   one-view-gbuffer, one part of a frame (no images, no errors);
  ///   "peer"        the field's baselines (peer-cryengine[-microdisparity], peer-insomniac16) and
  ///                 identity (the centre view to both eyes), tools/bench/peers.cpp.
  std::string role = "performance";
  /// false: rendered on the error frames only, not in the timing rotation (the 4x4 anti-aliased
  /// references); frame_ms then holds the wall times of those error-frame renders.
  bool timed = true;
};

struct Stats {
  double median = 0, p10 = 0, p90 = 0;
};

/// The error of one method against one reference, mean over eyes and error frames.
struct AliasedErrors {
  std::string reference;  ///< the 1-spp reference of the same highlight model ("" if none)
  double psnr = 0, ssim = 0, diffusePsnr = 0, specularPsnr = 0, highlightPsnr = 0;
};

/// Mean over eyes and error frames.
struct ErrorSummary {
  /// The default reference: the anti-aliased (4x4) two-view reference of the method's highlight
  /// model (`<1-spp reference>-aa`) where the run has one, else the 1-spp one.
  std::string reference;
  double psnr = 0, ssim = 0, holePercent = 0;  ///< composite
  double diffusePsnr = 0, specularPsnr = 0, highlightPsnr = 0;
  double physicalPsnr = 0;                 ///< composite against two-view-physical
  double shiftMeanPx = 0, shiftMaxPx = 0;  ///< |w-bar| over highlight pixels, output px (NaN: none)
  int samples = 0;
  AliasedErrors aliased;  ///< the same errors against the 1-spp reference
  /// Composite PSNR (dB) over the regions of the reference eye (errors.cpp): edge_band,
  /// disocclusion, thin, highlight, interior; and the share of the image each covers (%).
  std::vector<std::pair<std::string, double>> regionPsnr, regionPercent;
  double ghostsPer1000EdgePx = 0;  ///< ghost pixels per 1000 edge-band pixels (metrics::ghostCount)
  double temporalPsnr = 0;         ///< frame-to-frame change against the reference's, dB
  double temporalUnstable = 0;     ///< fraction of pixels whose change differs by > 0.1
  /// The temporal error over the reference's highlight pixels (in either frame) only.
  double temporalHighlightPsnr = 0, temporalHighlightUnstable = 0;
  /// Per eye (index 0 left, 1 right), mean over the error frames: metric name -> value
  /// (composite/diffuse/specular PSNR and SSIM, highlight PSNR, holes, shift mean/max).
  std::vector<std::pair<std::string, double>> perEye[2];
};

struct MethodResult {
  MethodSpec spec;
  std::vector<double> frameMs, prepareMs, warpTilesMs, reprojectMs, passTotalMs;
  ErrorSummary error;
};

struct Report {
  std::string device, scene;
  uint32_t width = 0, height = 0;
  uint32_t guardBandPx = 0;                               ///< Options::guardBandPx (bench.json "guard_band_px")
  VkFormat outputFormat = VK_FORMAT_R16G16B16A16_SFLOAT;  ///< Options::outputFormat ("output_format")
  int frames = 0;
  std::vector<MethodResult> methods;
  /// perfOverTwoView = perfOverTwoViewRender: dibr-exact-microdisparity over two-view-render
  /// (frame medians). perfOverTwoViewMicrodisparity: the same over the microdisparity reference,
  /// which runs library dispatches no two-view renderer does (kept only to compare with old runs).
  double perfOverTwoView = 0, perfOverTwoViewRender = 0, perfOverTwoViewMicrodisparity = 0;
  /// The same ratio frame by frame (both methods render each timed frame in the one rotation):
  /// median and spread of exact / two-view-render per frame, less moved by the machine's drift over
  /// the run than the quotient of the two medians (bench.json "perf_over_two_view_paired").
  Stats perfOverTwoViewPaired;
  double reprojectOverFloor = 0;
  /// Library pass time (timestamps total) of dibr-exact-microdisparity over the frame time of one
  /// cyclopean G-buffer raster (one-view-gbuffer), medians.
  double passesOverGBuffer = 0;
  /// PSNR(dibr-exact-on-surface) - PSNR(peer-cryengine), whole image, same reference (NaN: either missing).
  double exactGainOverCryengineDb = 0, exactGainOverCryengineEdgeDb = 0;  ///< whole image, edge band
  /// The rig of every walkthrough frame (planRig), the same for every method of that frame, and
  /// the parallax it gave on that frame's cyclopean depth.
  engine::RigOptions rig;
  std::vector<engine::RigFrameRecord> rigFrames;
  float nearPlane = 0;
  double rigMeasureMs = 0;  ///< median host time of one measurement + rig update
};

/// Fills report.rigFrames: frame by frame along the walkthrough, the cyclopean G-buffer
/// (one-view-gbuffer) and the depth copy of the automatic rig; frame f's rig comes from frame f-1's
/// depth (frame 0's from its own), as in luster-demo. With --rig manual every frame has the manual
/// rig and the parallax is only measured.
bool planRig(const Options& o, engine::Device& device, engine::StereoRenderer& renderer, const engine::CameraPath& path,
             Report& report, std::string& error);
/// The rig of walkthrough frame f: o.rig with that frame's interaxial and zero-parallax distance.
engine::StereoRig rigOfFrame(const Options& o, const Report& report, int f);
/// `base` with frame f's rig (rigOfFrame), the debug-map buffer and the output form (Layers or StereoPair).
engine::StereoSettings settingsOfFrame(const Options& o, const Report& report, int f, engine::StereoSettings base,
                                       VkBuffer debug, bool layers);

std::vector<MethodSpec> methodList(const Options& o);
/// Appends the peer methods (role "peer", tools/bench/peers.cpp) to `list`.
void addPeerMethods(const Options& o, std::vector<MethodSpec>& list);
/// ratios.exact_gain_over_cryengine_db of a report whose errors are measured: PSNR of
/// dibr-exact-on-surface minus that of peer-cryengine (same reference) over the whole image
/// (`region` empty) or over one region of ErrorSummary::regionPsnr (e.g. "edge_band"); NaN when
/// either method or the region is missing.
double exactGainOverCryengineDb(const Report& r, const std::string& region = "");
/// The error pass (errors.cpp): renders the references and every method on the error frames (and
/// the frame before each, for the temporal error), fills every MethodResult::error, writes the
/// images (side by side, heat maps, crops of the worst silhouette) to o.out/images.
bool measureErrors(const Options& o, engine::Device& device, engine::StereoRenderer& renderer,
                   const engine::CameraPath& path, Report& report, std::string& error);
/// Runs everything; prints progress; false with `error` on failure.
bool run(const Options& o, Report& report, std::string& error);
Stats stats(std::vector<double> v);
/// bench.json, bench.csv, bench.md, speed_vs_error.svg in o.out.
bool writeReport(const Options& o, const Report& r, std::string& error);

}  // namespace luster::bench
