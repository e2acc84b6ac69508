// Luster engine: the HDR environment of image-based lighting, CPU side: the procedural studio
// (the default, so nothing needs downloading), equirectangular .hdr/.exr files, and the 9 SH
// coefficients of its irradiance. The device side (prefiltered chain, BRDF LUT) is
// environment_gpu.h; docs/gbuffer.md explains the sizes.
#pragma once

#include "scene/scene.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace luster::engine {

/// An equirectangular HDR radiance map (luster_eng_equirect_uv): width = 2 height, top row = +Y,
/// u = 0.5 looks down -Z. Linear RGB, finite, >= 0.
struct EnvironmentImage {
  uint32_t width = 0, height = 0;
  std::vector<glm::vec3> texels;  ///< row-major, top row first
  const glm::vec3& at(uint32_t x, uint32_t y) const { return texels[size_t(y) * width + x]; }
};

/// The studio's resolution: 512x256 (0.7 degrees a texel) keeps the sun disc (1.5 degrees
/// radius) and the softboxes' edges sharp in mirrors and the background at the demo's sizes.
constexpr uint32_t kStudioWidth = 512;
/// Files wider than this are box-filtered down by powers of two on load: the prefiltered chain's
/// level 0 is kPrefilterWidth wide, the source only needs to resolve its mips.
constexpr uint32_t kMaxSourceWidth = 2048;
/// Half-float maximum: the device holds the source and the chain as RGBA16F.
constexpr float kMaxRadiance = 65504.0f;

/// The procedural studio, in HDR: a sky gradient, a darker ground, three rectangular softboxes
/// and a small warm sun disc. Placed for cameras that look down -Z from the +Z side (the
/// generated walkthroughs): the key softbox and the sun behind the camera on its left (so
/// surfaces facing the camera mirror them), a dimmer fill on the right, a strip overhead in front.
EnvironmentImage makeStudioEnvironment(uint32_t width = kStudioWidth);

/// A uniform environment of radiance `value` (the white furnace test).
EnvironmentImage makeUniformEnvironment(const glm::vec3& value, uint32_t width = 64);

/// Reads an equirectangular .hdr (stb_image) or .exr (engine/io readExr). Refuses, naming the file
/// and the problem: a missing or unreadable file, another extension, an image that is not 2:1,
/// NaN/inf or negative texels. Values above kMaxRadiance are clamped to it; images wider than
/// kMaxSourceWidth are box-filtered down.
bool loadEnvironmentFile(const std::string& path, EnvironmentImage& out, std::string& error);

/// The environment a scene asks for: the studio (file empty) or loadEnvironmentFile.
bool loadEnvironment(const EnvironmentSettings& settings, EnvironmentImage& out, std::string& error);

/// Halves both sizes (2x2 box filter).
EnvironmentImage halveEnvironment(const EnvironmentImage& env);

/// The 9 SH coefficients of the environment's radiance, each multiplied by its band's cosine
/// factor (luster_eng_sh_cosine), so luster_eng_sh_irradiance gives irradiance E(n). Projected
/// with every texel's solid angle from a copy halved down to at most 128x64 (irradiance is smooth:
/// bands 0 to 2 do not need more). rgb per coefficient, w = 0.
void projectIrradianceSh(const EnvironmentImage& env, glm::vec4 sh[9]);

}  // namespace luster::engine
