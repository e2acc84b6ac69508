// Luster engine: a CPU evaluation of the G-buffer pass's shading, written independently of the
// GLSL (plain glm), so the tests compare two implementations of one formula.
//
//   diffuse  = (1 - metallic) * baseColor * (ambient + 1/pi * sum_l N.L * E_l)
//   specular = ambient * F0 * 0.5 + sum_l D_GGX * V_SmithGGXCorrelated * F_Schlick * N.L * E_l
// and with a clearcoat c (F0 0.04, its own roughness, the same normal here):
//   specular = specular * (1 - c F_c(N.V)) + c * sum_l coat lobe,  diffuse *= 1 - c * (0.04 + 0.96/21)
// with alpha = roughness^2, roughness clamped to >= 0.03, F0 = mix(0.04, baseColor, metallic),
// E_l the KHR_lights_punctual irradiance (inverse square, range window, spot cone).
#pragma once

#include "scene/scene.h"

#include <glm/glm.hpp>

#include <vector>

namespace luster::engine {

struct ShadingInput {
  glm::vec3 position{0.0f};            ///< world
  glm::vec3 normal{0.0f, 1.0f, 0.0f};  ///< world, unit, the shading normal
  glm::vec3 eye{0.0f};                 ///< world position the specular layer is shaded from
  glm::vec3 baseColor{1.0f};
  float metallic = 0.0f;
  float roughness = 0.5f;
  float clearcoat = 0.0f;           ///< KHR_materials_clearcoat factor (0 = none)
  float clearcoatRoughness = 0.0f;  ///< its perceptual roughness (clamped like roughness)
};

struct ShadingResult {
  glm::vec3 diffuse{0.0f};
  glm::vec3 specular{0.0f};
};

/// Irradiance (lux) at `p` on a surface facing the light, and the unit direction towards it.
glm::vec3 lightIrradianceCpu(const Light& light, const glm::vec3& p, glm::vec3& toLight);

/// Shades one point with the first 16 lights (like the GPU pass) and the ambient term.
ShadingResult shadeCpu(const ShadingInput& in, const std::vector<Light>& lights, const glm::vec3& ambient);

}  // namespace luster::engine
