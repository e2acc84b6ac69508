// Luster engine: the graphics pipelines of the G-buffer pass (gbuffer.vert + gbuffer.frag).
//
// Two variants of one shader pair, chosen by the fragment shader's LUSTER_ENG_SPEC_FORWARD
// specialization constant: the G-buffer (normal, diffuse, specular, roughness colour targets) and the
// forward variant (one colour target, diffuse + specular). Everything else (vertex input, depth
// test, dynamic state, layout) is shared, so both rasterise the same fragments.
#pragma once

#include <vulkan/vulkan.h>

#include <string>

namespace luster::engine {

struct GBufferPipelineDesc {
  VkDevice device = VK_NULL_HANDLE;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  bool forward = false;
  VkFormat normalFormat = VK_FORMAT_UNDEFINED;    ///< G-buffer variant, colour target 0
  VkFormat radianceFormat = VK_FORMAT_UNDEFINED;  ///< G-buffer variant, colour targets 1 and 2
  VkFormat forwardFormat = VK_FORMAT_UNDEFINED;   ///< forward variant, its only colour target
  VkFormat depthFormat = VK_FORMAT_UNDEFINED;
  VkFormat roughnessFormat = VK_FORMAT_UNDEFINED;  ///< G-buffer variant, colour target 3
};

/// The pipeline, or VK_NULL_HANDLE with `error` filled.
VkPipeline createGBufferPipeline(const GBufferPipelineDesc& desc, std::string& error);

}  // namespace luster::engine
