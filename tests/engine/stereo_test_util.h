// Shared helper for the engine's StereoRenderer tests: one frame of the default walkthrough
// (t = 0.14 unless given) recorded with the given method and settings, submitted, and its four layers read back.
#pragma once

#include <gtest/gtest.h>

#include "scene/default_scene.h"
#include "stereo/stereo_renderer.h"
#include "vk/device.h"

#include <string>
#include <vector>

namespace luster::test {

/// Records `m` with `s` at walkthrough time `t` into `r`'s targets, waits, and reads the four
/// images back as StereoRenderer::readLayers does (in the Layers form: diffuse L, diffuse R,
/// specular L, specular R). A recording error is a test failure.
inline bool renderWalkthroughLayers(engine::Device& dev, engine::StereoRenderer& r, engine::Method m,
                                    const engine::StereoSettings& s, std::vector<float> out[4], float t = 0.14f) {
  const engine::CameraPath path = engine::defaultWalkthrough();
  std::string err;
  bool ok = false;
  if (dev.submitAndWait([&](VkCommandBuffer cmd) { ok = r.record(cmd, m, path.at(t).world(), path.yfov, s, err); }) <
          0.0 ||
      !ok) {
    ADD_FAILURE() << err;
    return false;
  }
  return r.readLayers(out);
}

}  // namespace luster::test
