// The constants of one frame, derived once per dispatch from handle-free inputs. The GPU path
// (validateDispatchDesc) and the CPU reference (cpu::deriveConstants) both call this one function,
// so the two can never derive different numbers or word an error differently.
#pragma once

#include <luster/passes.h>

#include "luster_shared.h"

#include <string>

namespace luster {

/// What the frame constants depend on: the projection, the rig, the sizes and the microdisparity
/// settings (no Vulkan handles).
struct FrameInputs {
  const float* projection = nullptr;  ///< 16 floats, column-major (see passes.h)
  DepthConvention depthConvention = DepthConvention::ReversedZ;
  uint32_t inputWidth = 0, inputHeight = 0;
  uint32_t supersample = 1;
  float maxDisparityPx = 128.0f;  ///< output px (the context's value)
  StereoParams stereo;            ///< the constraints themselves are not read, only their count
  /// The normal input's format: its quantisation sets the curvature noise floor (slopeNoise).
  VkFormat normalFormat = VK_FORMAT_R32G32B32A32_SFLOAT;
  /// The first-person layer's rig when the frame has the layer; null: no layer (its constants 0).
  const StereoParams* firstPerson = nullptr;
};

/// Angular quantisation (rad) of a normal format: about two steps of its encoding; 0 for 32-bit floats.
float normalQuantisation(VkFormat normalFormat);

/// false with `error` naming the problem (a projection that is not a perspective matrix in the
/// documented layout, or a derived constant that overflows).
bool deriveFrameConstants(const FrameInputs& in, shader::LusterPrepareParams& out, std::string& error);

}  // namespace luster
