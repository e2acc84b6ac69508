// Luster engine: the environment on the device, prepared once at load by environment.comp:
//   source   RGBA16F, the equirect at its own size (<= kMaxSourceWidth) with a full mip chain
//            (blits): what the prefilter reads, each sample at the lod of its solid angle
//   chain    RGBA16F 512x256 .. 8x4, kPrefilterLevels mips: level k = GGX prefiltered radiance
//            for roughness k / (kPrefilterLevels - 1); level 0 (roughness 0) is the source at
//            512x256, the mirror lookups and the background
//   lut      RGBA16F 32x32 (rg used): the split-sum BRDF LUT, u = N.V, v = roughness
// plus the 9 SH irradiance coefficients (CPU, environment.h). Sizes: docs/gbuffer.md.
#pragma once

#include "gbuffer/environment.h"
#include "vk/device.h"

#include <glm/glm.hpp>

#include <string>
#include <vector>

namespace luster::engine {

constexpr uint32_t kPrefilterWidth = 512;   ///< level 0 of the chain (0.7 degrees a texel)
constexpr uint32_t kPrefilterLevels = 7;    ///< 512x256 down to 8x4 (roughness 1 needs no more)
constexpr uint32_t kPrefilterSamples = 64;  ///< GGX samples per texel (mip-filtered source: no aliasing)
constexpr uint32_t kBrdfLutSize = 32;       ///< LUT texels per side (A and B are smooth)
constexpr uint32_t kBrdfLutSamples = 512;   ///< GGX samples per LUT texel

struct EnvironmentGpu {
  Image source, chain, lut;
  VkSampler equirect = VK_NULL_HANDLE;  ///< linear, mip-linear, u repeats (the seam), v clamps (the poles)
  VkSampler clamped = VK_NULL_HANDLE;   ///< linear, clamp to edge (the LUT)
  glm::vec4 sh[9] = {};
  float lastLod = float(kPrefilterLevels - 1);
  double prefilterMs = 0.0;  ///< wall time of the compute passes (chain + LUT)
};

/// Uploads `env`, runs the prefilter and the LUT on the device, projects the SH. Prints a progress
/// line per level on stderr once the work has taken more than a second. False with `error` filled.
bool buildEnvironmentGpu(Device& device, const EnvironmentImage& env, EnvironmentGpu& out, std::string& error);
void destroyEnvironmentGpu(Device& device, EnvironmentGpu& env);

/// Mip `level` of `image` (chain or LUT, RGBA16F, in SHADER_READ_ONLY_OPTIMAL) as RGBA floats.
bool readbackEnvironmentLevel(Device& device, const Image& image, uint32_t level, std::vector<glm::vec4>& out);

}  // namespace luster::engine
