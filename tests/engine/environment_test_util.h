// Shared helpers for the environment tests: analytic environments written as EXR, a lone sphere
// lit only by the environment, and CPU sampling of the device's prefiltered chain and LUT.
#pragma once

#include "engine/engine_shared.h"
#include "gbuffer/environment.h"
#include "io/image_io.h"
#include "scene/mesh_utils.h"
#include "scene/scene.h"

#include <glm/glm.hpp>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

namespace luster::test {

/// Writes the equirect of `radiance(direction)` at texel centres as an RGB EXR.
inline bool writeEnvironmentExr(const std::string& path, uint32_t width,
                                const std::function<glm::vec3(const glm::vec3&)>& radiance) {
  engine::FloatImage img;
  img.width = width;
  img.height = width / 2;
  img.channels = 3;
  img.pixels.resize(size_t(img.width) * img.height * 3);
  for (uint32_t y = 0; y < img.height; ++y)
    for (uint32_t x = 0; x < img.width; ++x) {
      const glm::vec2 uv((float(x) + 0.5f) / float(img.width), (float(y) + 0.5f) / float(img.height));
      const glm::vec3 c = radiance(engine::shader::luster_eng_equirect_dir(uv));
      for (int k = 0; k < 3; ++k) img.pixels[(size_t(y) * img.width + x) * 3 + size_t(k)] = c[k];
    }
  std::string err;
  return engine::writeExr(path, img, err);
}

/// A unit sphere at the origin with one material, no lights, the environment from `file`.
inline engine::Scene environmentSphere(const engine::Material& m, const std::string& file) {
  engine::Scene s;
  s.name = "environment-sphere";
  s.meshes.push_back(engine::makeUvSphere(1.0f, 96, 48));
  s.meshes[0].material = 0;
  s.materials = {m};
  s.instances.push_back(engine::Instance{0, glm::mat4(1.0f), false});
  s.environment.enabled = true;
  s.environment.file = file;
  s.updateBounds();
  return s;
}

/// Bilinear sample of one RGBA level (u repeats, v clamps: the G-buffer's equirect sampler).
inline glm::vec3 sampleLevel(const std::vector<glm::vec4>& texels, uint32_t w, uint32_t h, glm::vec2 uv, bool wrapU) {
  const float fx = uv.x * float(w) - 0.5f, fy = uv.y * float(h) - 0.5f;
  const int x0 = int(std::floor(fx)), y0 = int(std::floor(fy));
  const float ax = fx - float(x0), ay = fy - float(y0);
  auto at = [&](int x, int y) {
    x = wrapU ? ((x % int(w)) + int(w)) % int(w) : std::clamp(x, 0, int(w) - 1);
    y = std::clamp(y, 0, int(h) - 1);
    return glm::vec3(texels[size_t(y) * w + size_t(x)]);
  };
  return glm::mix(glm::mix(at(x0, y0), at(x0 + 1, y0), ax), glm::mix(at(x0, y0 + 1), at(x0 + 1, y0 + 1), ax), ay);
}

}  // namespace luster::test
