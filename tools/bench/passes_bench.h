// luster-passes-bench's parts (passes_bench.cpp: options and the variants' rotation;
// passes_bench_gbuffer.cpp: what it measures of the G-buffer itself).
#pragma once

#include "stereo/stereo_renderer.h"
#include "vk/device.h"

#include <vector>

namespace luster::passes_bench {

/// Process CPU time in ms: on lavapipe the passes run on this process's threads, so this is the
/// work itself and barely moves when other processes load the machine (wall time and timestamps do).
double cpuNowMs();
/// The median of `v` (the upper one of an even count); 0 when empty.
double median(std::vector<double> v);
/// The `p` quantile of `v` (p in [0, 1], nearest rank); 0 when empty.
double pct(std::vector<double> v, double p);

/// Times the cyclopean G-buffer alone (Method::OneViewGBuffer), lean (no roughness target) and with
/// the roughness target, in rotation, and prints the medians and the paired ratio. False (message
/// printed) when a frame fails.
bool benchGBuffer(engine::Device& dev, engine::StereoRenderer& renderer, const engine::CameraPath& path, int frames,
                  int repeats);

/// Times whole StereoPair frames (StereoRenderer::record, as luster-bench does: two-view-render,
/// one-view-gbuffer, copy-floor, exact on-surface and exact + microdisparity) on two renderers of
/// `scene`, RGBA16F and B10G11R11 layers, all ten in rotation, and prints wall and process CPU
/// medians and the paired ratios (per round: exact-microdisparity over two-view-render of each
/// format; each method's B10G11R11 over its RGBA16F). False (message printed) when a frame fails.
bool benchFormats(engine::Device& dev, const engine::Scene& scene, const engine::CameraPath& path, uint32_t width,
                  uint32_t height, int frames, int repeats);

/// Fractions of 8x8 tiles of the cyclopean specular layer whose specular is flat to within
/// `threshold` (linear radiance; per channel max - min): the tile alone, and with its left and
/// right neighbours. False when the layer cannot be read back.
bool flatTiles(engine::Device& dev, const engine::GBufferTargets& g, float threshold, double& alone,
               double& withNeighbours);

}  // namespace luster::passes_bench
