// Host-side constants of one frame: depth -> 1/z, disparity scale, weights in input pixels.
#include "frame_constants.h"

#include <cmath>

namespace luster {

float normalQuantisation(VkFormat f) {
  // Two quantisation steps of the encoded components (octahedral coordinates or xyz in [-1, 1]):
  // the octahedral map stretches angles by up to ~2 against its coordinates, xyz decoding by ~1.
  switch (f) {
    case VK_FORMAT_R8G8_SNORM:
    case VK_FORMAT_R8G8B8A8_SNORM:
      return 2.0f / 127.0f;
    case VK_FORMAT_R8G8B8A8_UNORM:
      return 4.0f / 255.0f;
    case VK_FORMAT_A2B10G10R10_UNORM_PACK32:
      return 4.0f / 1023.0f;
    case VK_FORMAT_R16G16_SNORM:
    case VK_FORMAT_R16G16B16A16_SNORM:
      return 2.0f / 32767.0f;
    case VK_FORMAT_R16G16B16A16_UNORM:
      return 4.0f / 65535.0f;
    case VK_FORMAT_R16G16_SFLOAT:
    case VK_FORMAT_R16G16B16A16_SFLOAT:
      return 2.0f / 2048.0f;  // half floats: 11 significant bits near 1
    default:
      return 0.0f;  // 32-bit floats: exact for this purpose
  }
}

bool deriveFrameConstants(const FrameInputs& d, shader::LusterPrepareParams& p, std::string& error) {
  const float* m = d.projection;  // m[col * 4 + row]
  for (int i = 0; i < 16; ++i) {
    if (!std::isfinite(m[i])) {
      error = "projection[" + std::to_string(i) + "] is not finite";
      return false;
    }
  }
  if (m[2 * 4 + 3] != -1.0f || m[3 * 4 + 3] != 0.0f || !(m[0] > 0.0f) || m[3 * 4 + 2] == 0.0f) {
    error =
        "projection is not a perspective matrix in the documented layout (need m[2][3] = -1, "
        "m[3][3] = 0, m[0][0] > 0, m[3][2] != 0; column-major)";
    return false;
  }
  // ndc_depth = -m22 + m32 / z for a point at distance z, so 1/z is affine in depth.
  const float qScale = 1.0f / m[3 * 4 + 2];
  const float qBias = m[2 * 4 + 2] / m[3 * 4 + 2];
  const float nearDepth = d.depthConvention == DepthConvention::ReversedZ ? 1.0f : 0.0f;
  const float qNear = nearDepth * qScale + qBias;
  const float qFar = (1.0f - nearDepth) * qScale + qBias;
  if (!(qNear > 0.0f) || !(qFar > -1e-6f * qNear) || !(qNear > qFar)) {
    error = "projection does not match depthConvention (1/z must be positive and larger at the near plane)";
    return false;
  }
  // The glossiness and distance terms' settings (checked here so the CPU reference refuses them too).
  const MicrodisparitySettings& md = d.stereo.microdisparity;
  if (!(std::isfinite(md.glossRoughness) && md.glossRoughness > 0.0f)) {
    error = "stereo.microdisparity.glossRoughness must be finite and > 0";
    return false;
  }
  if (!(md.glossFloor >= 0.0f && md.glossFloor <= 1.0f)) {  // also false for NaN
    error = "stereo.microdisparity.glossFloor must be in [0, 1]";
    return false;
  }
  if (!(std::isfinite(md.fadeDistance) && md.fadeDistance >= 0.0f)) {
    error = "stereo.microdisparity.fadeDistance must be finite and >= 0 (0: derived from zeroParallaxDistance)";
    return false;
  }
  const StereoParams* fp = d.firstPerson;
  if (fp) {
    const char* bad = nullptr;
    if (!(std::isfinite(fp->interaxial) && fp->interaxial >= 0.0f))
      bad = "firstPerson.interaxial must be finite and >= 0";
    else if (!(std::isfinite(fp->zeroParallaxDistance) && fp->zeroParallaxDistance > 0.0f))
      bad = "firstPerson.zeroParallaxDistance must be finite and > 0";
    else if (!(fp->microdisparity.wb >= 0.0f && fp->microdisparity.wb <= kMaxShiftPx))
      bad = "firstPerson.microdisparity.wb must be finite and in [0, kMaxShiftPx]";
    else if (!(std::isfinite(fp->microdisparity.fadeDistance) && fp->microdisparity.fadeDistance >= 0.0f))
      bad = "firstPerson.microdisparity.fadeDistance must be finite and >= 0";
    if (bad) {
      error = bad;
      return false;
    }
  }
  const uint32_t ss = d.supersample;
  const float fss = float(ss);
  p.inputWidth = int(d.inputWidth);
  p.inputHeight = int(d.inputHeight);
  p.tilesX = int((d.inputWidth + shader::LUSTER_TILE - 1) / shader::LUSTER_TILE);
  p.constraintCount = int(d.stereo.microdisparity.constraintCount);
  p.qScale = qScale;
  p.qBias = qBias;
  p.qFar = std::fmax(qFar, 0.0f);
  p.dispScale = m[0] * float(d.inputWidth) * 0.5f * d.stereo.interaxial * 0.5f;
  p.qZeroParallax = 1.0f / d.stereo.zeroParallaxDistance;
  p.maxDisparity = d.maxDisparityPx * fss;
  p.wb = d.stereo.microdisparity.wb * fss;
  p.cmax = d.stereo.microdisparity.cmax;
  p.curvatureScale = fss;
  p.edgeThreshold = d.stereo.microdisparity.edgeThreshold;
  p.wMax = kMaxShiftPx * fss;
  p.outputPerInput = 1.0f / fss;
  p.invInputWidth = 1.0f / float(d.inputWidth);
  p.invInputHeight = 1.0f / float(d.inputHeight);
  // w_z: t = clamp(q * fadeScale + fadeBias, 0, 1) is 1 at q = 1/z_f and 0 at q = 1/(2 z_f).
  const float zFade =
      md.fadeDistance > 0.0f ? md.fadeDistance : kFadeZeroParallaxMultiple * d.stereo.zeroParallaxDistance;
  p.fadeScale = md.distanceFade ? 2.0f * zFade : 0.0f;
  p.fadeBias = md.distanceFade ? -1.0f : 1.0f;
  const float knee2 = md.glossRoughness * md.glossRoughness;
  p.glossInvKnee4 = 1.0f / (knee2 * knee2);
  p.glossFloor = md.glossFloor;
  p.slopeNoise = normalQuantisation(d.normalFormat);
  // The view ray through input pixel x: x_view / -z_view = (x_ndc + m[2][0]) / m[0][0].
  p.rayScale = 2.0f / (float(d.inputWidth) * m[0]);
  p.rayBias = (m[2 * 4 + 0] - 1.0f) / m[0];
  // The first-person layer: the same formulas with its own b, z_c, w_b and fade distance.
  p.fpDispScale = fp ? m[0] * float(d.inputWidth) * 0.5f * fp->interaxial * 0.5f : 0.0f;
  p.fpQZeroParallax = fp ? 1.0f / fp->zeroParallaxDistance : 0.0f;
  p.fpWb = fp ? fp->microdisparity.wb * fss : 0.0f;
  const float zFadeFp = !fp                                      ? 0.0f
                        : fp->microdisparity.fadeDistance > 0.0f ? fp->microdisparity.fadeDistance
                                                                 : kFadeZeroParallaxMultiple * fp->zeroParallaxDistance;
  p.fpFadeScale = md.distanceFade ? 2.0f * zFadeFp : 0.0f;
  p.fpFadeBias = md.distanceFade ? -1.0f : 1.0f;
  // Finite inputs can still overflow here (a huge focal length times the interaxial): refuse
  // rather than hand the shaders an inf or a NaN.
  const float derived[] = {p.qScale,      p.qBias,    p.qFar,      p.dispScale,     p.qZeroParallax, p.maxDisparity,
                           p.wb,          p.wMax,     p.fadeScale, p.glossInvKnee4, p.fpDispScale,   p.fpQZeroParallax,
                           p.fpFadeScale, p.rayScale, p.rayBias};
  for (float v : derived) {
    if (!std::isfinite(v)) {
      error =
          "projection, interaxial, zeroParallaxDistance, fadeDistance or glossRoughness give a non-finite derived "
          "constant (overflow)";
      return false;
    }
  }
  return true;
}

}  // namespace luster
