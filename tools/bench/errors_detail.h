// luster-bench internals shared by the error pass (errors.cpp) and its helpers (error_samples.cpp).
#pragma once

#include "bench.h"
#include "metrics/metrics.h"

#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace luster::bench {

/// One method's read-back images of one frame.
struct Layers {
  std::vector<float> data[4];  ///< diffuse L, diffuse R, specular L, specular R (RGBA)
  std::vector<metrics::Rgba> composite[2];
  std::vector<metrics::Rgba> display[2];  ///< the composites through the display transform
  uint32_t w = 0, h = 0;
  bool aa = false;  ///< a 4x4 anti-aliased reference (its regions are measured)
  metrics::ImageView view(int i) const { return {reinterpret_cast<const metrics::Rgba*>(data[i].data()), w, h}; }
  metrics::ImageView comp(int e) const { return {composite[e].data(), w, h}; }
  metrics::ImageView disp(int e) const { return {display[e].data(), w, h}; }
  /// StereoPair readback (data[0], data[1] are the composites L and R): no separate layers.
  void buildFromComposites();
  /// Layers readback: composite = diffuse + specular, alpha of the diffuse layer.
  void build();
  void buildDisplay();
};

/// Per method: metric key -> one value per eye and error frame ("left."/"right." keys per eye).
using Samples = std::map<std::string, std::map<std::string, std::vector<double>>>;

/// Frames spread over a walkthrough of `frames`, `count` of them at most.
std::vector<int> spreadFrames(int frames, int count);
/// Composite (and unless compositeOnly, layer) errors of eye e of l against r, keys prefixed.
void addLayerErrors(std::map<std::string, std::vector<double>>& smp, const std::string& prefix, const Layers& l,
                    const Layers& r, int e, bool compositeOnly);
/// Highlight shift |w-bar| of the microdisparity method just rendered (its debug maps).
bool addShiftStats(engine::Device& dev, engine::StereoRenderer& renderer, const MethodResult& m,
                   const engine::Buffer& debug, std::map<std::string, std::vector<double>>& smp, std::string& error);
/// The side-by-side stereo image and the left-eye error heat map of one method.
void writeImages(const std::filesystem::path& dir, const std::string& name, const Layers& l, const Layers& ref);
/// The crop around the densest of one eye's ghost pixels (`ghosts`, from metrics::ghostMask): reference | method with
/// its ghosts in magenta | error, as `<name>_ghosts_crop_L.png` / `_R.png`. Written only where the
/// method has ghosts on the image frame.
void writeGhostCrop(const std::filesystem::path& dir, const std::string& name, int eye, metrics::ImageView image,
                    metrics::ImageView reference, const metrics::Mask& ghosts);
/// Fills every MethodResult::error from the samples; refOf: name -> (default, aliased reference).
void summarize(Samples& samples, const std::map<std::string, std::pair<std::string, std::string>>& refOf,
               Report& report);

}  // namespace luster::bench
