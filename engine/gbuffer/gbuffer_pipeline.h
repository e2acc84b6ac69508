// Luster engine: the graphics pipelines of the G-buffer pass (gbuffer.vert + gbuffer.frag).
//
// Variants of one shader pair, chosen by the fragment shader's specialization constants:
// LUSTER_ENG_SPEC_FORWARD picks the G-buffer (normal, diffuse, specular, roughness colour targets) or the
// forward variant (one colour target, diffuse + specular); LUSTER_ENG_SPEC_ALPHA_TEST adds the
// alpha test of glTF MASK materials (a discard, so opaque draws keep a pipeline without one);
// LUSTER_ENG_SPEC_ROUGHNESS drops the G-buffer's roughness store (the lean variant; the five colour
// target slots stay, see createGBufferPipeline). Everything else (vertex input, depth test,
// dynamic state, layout) is shared, so all rasterise the same fragments.
#pragma once

#include "engine/engine_shared.h"
#include "scene/scene.h"

#include <vulkan/vulkan.h>

#include <string>

namespace luster::engine {

struct GBufferPipelineDesc {
  VkDevice device = VK_NULL_HANDLE;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  bool forward = false;
  bool alphaTest = false;  ///< LUSTER_ENG_SPEC_ALPHA_TEST: the pipeline of alphaMode MASK draws
  /// LUSTER_ENG_SPEC_TRANSPARENT: two forwardFormat colour targets blended premultiplied (the eye's
  /// image, and the layer whose content only fades), no depth attachment (the shader tests depth).
  bool transparent = false;
  VkFormat normalFormat = VK_FORMAT_UNDEFINED;    ///< G-buffer variant, colour target 0
  VkFormat radianceFormat = VK_FORMAT_UNDEFINED;  ///< G-buffer variant, colour targets 1 and 2
  VkFormat forwardFormat = VK_FORMAT_UNDEFINED;   ///< forward variant, its only colour target
  VkFormat depthFormat = VK_FORMAT_UNDEFINED;
  VkFormat roughnessFormat = VK_FORMAT_UNDEFINED;    ///< G-buffer variant, colour target 3
  VkFormat firstPersonFormat = VK_FORMAT_UNDEFINED;  ///< G-buffer variant, colour target 4 (the first-person mask)
  /// background.vert/.frag instead: one full-screen triangle at the sky's depth, no vertex input,
  /// depth test GREATER_OR_EQUAL without writes (only pixels still at the cleared 0 pass).
  bool background = false;
  /// LUSTER_ENG_SPEC_ROUGHNESS: the G-buffer variant stores colour target 3. false (the lean variant):
  /// the store is compiled out; the target keeps its slot (record() gives it a VK_NULL_HANDLE view).
  bool roughness = true;
};

/// The pipeline, or VK_NULL_HANDLE with `error` filled.
VkPipeline createGBufferPipeline(const GBufferPipelineDesc& desc, std::string& error);

/// The shader's material record of `m`: factors, emission and alpha cutoff, and the UV set and
/// KHR_texture_transform rows of each texture slot.
shader::LusterEngMaterial packMaterial(const Material& m, bool hasNormalMap);

}  // namespace luster::engine
