// Luster engine: the one-colour-attachment render pass and framebuffer that the window and the
// demo's UI layer draw into (the G-buffer and the passes use dynamic rendering or compute).
#include "vk/device.h"

namespace luster::engine {

VkRenderPass createColorRenderPass(VkDevice device, VkFormat format, VkImageLayout finalLayout,
                                   const VkSubpassDependency* dependencies, uint32_t dependencyCount) {
  VkAttachmentDescription att{};
  att.format = format;
  att.samples = VK_SAMPLE_COUNT_1_BIT;
  att.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  att.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  att.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
  att.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  att.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;  // cleared every time: the old contents are not needed
  att.finalLayout = finalLayout;
  VkAttachmentReference colorRef{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
  VkSubpassDescription sub{};
  sub.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
  sub.colorAttachmentCount = 1;
  sub.pColorAttachments = &colorRef;
  VkRenderPassCreateInfo rpi{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
  rpi.attachmentCount = 1;
  rpi.pAttachments = &att;
  rpi.subpassCount = 1;
  rpi.pSubpasses = &sub;
  rpi.dependencyCount = dependencyCount;
  rpi.pDependencies = dependencies;
  VkRenderPass renderPass = VK_NULL_HANDLE;
  return vkCreateRenderPass(device, &rpi, nullptr, &renderPass) == VK_SUCCESS ? renderPass : VK_NULL_HANDLE;
}

VkFramebuffer createFramebuffer(VkDevice device, VkRenderPass renderPass, VkImageView view, VkExtent2D extent) {
  VkFramebufferCreateInfo fci{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
  fci.renderPass = renderPass;
  fci.attachmentCount = 1;
  fci.pAttachments = &view;
  fci.width = extent.width;
  fci.height = extent.height;
  fci.layers = 1;
  VkFramebuffer framebuffer = VK_NULL_HANDLE;
  return vkCreateFramebuffer(device, &fci, nullptr, &framebuffer) == VK_SUCCESS ? framebuffer : VK_NULL_HANDLE;
}

}  // namespace luster::engine
