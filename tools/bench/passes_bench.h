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

/// Fractions of 8x8 tiles of the cyclopean specular layer whose specular is flat to within
/// `threshold` (linear radiance; per channel max - min): the tile alone, and with its left and
/// right neighbours. False when the layer cannot be read back.
bool flatTiles(engine::Device& dev, const engine::GBufferTargets& g, float threshold, double& alone,
               double& withNeighbours);

}  // namespace luster::passes_bench
