#include "ui_layer.h"

#include "hud.h"

#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_vulkan.h>
#include <imgui.h>

#include <cfloat>

namespace luster::demo {
namespace {

constexpr VkFormat kUiFormat = VK_FORMAT_R8G8B8A8_UNORM;  // display colour, as the UNORM swapchain holds it

/// One colour attachment: cleared, drawn by ImGui, left for the display pass to sample.
VkRenderPass createUiRenderPass(VkDevice d) {
  VkAttachmentDescription att{};
  att.format = kUiFormat;
  att.samples = VK_SAMPLE_COUNT_1_BIT;
  att.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  att.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  att.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
  att.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  att.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;  // cleared every frame
  att.finalLayout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
  VkAttachmentReference ref{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
  VkSubpassDescription sub{};
  sub.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
  sub.colorAttachmentCount = 1;
  sub.pColorAttachments = &ref;
  // Before: the last frame's display pass has finished sampling the layer. After: this frame's
  // display pass samples what ImGui wrote.
  VkSubpassDependency dep[2]{};
  dep[0].srcSubpass = VK_SUBPASS_EXTERNAL;
  dep[0].dstSubpass = 0;
  dep[0].srcStageMask = VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT;
  dep[0].dstStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
  dep[0].dstAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_COLOR_ATTACHMENT_READ_BIT;
  dep[1].srcSubpass = 0;
  dep[1].dstSubpass = VK_SUBPASS_EXTERNAL;
  dep[1].srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
  dep[1].srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
  dep[1].dstStageMask = VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT;
  dep[1].dstAccessMask = VK_ACCESS_SHADER_READ_BIT;
  VkRenderPassCreateInfo rpi{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
  rpi.attachmentCount = 1;
  rpi.pAttachments = &att;
  rpi.subpassCount = 1;
  rpi.pSubpasses = &sub;
  rpi.dependencyCount = 2;
  rpi.pDependencies = dep;
  VkRenderPass rp = VK_NULL_HANDLE;
  return vkCreateRenderPass(d, &rpi, nullptr, &rp) == VK_SUCCESS ? rp : VK_NULL_HANDLE;
}

}  // namespace

std::unique_ptr<UiLayer> UiLayer::create(engine::Device& device, engine::Window& window, uint32_t width,
                                         uint32_t height, std::string& error) {
  std::unique_ptr<UiLayer> u(new UiLayer());
  u->device_ = &device;
  VkDevice d = device.device();
  u->image_ = engine::createImage(device, width, height, kUiFormat,
                                  VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT);
  u->renderPass_ = createUiRenderPass(d);
  if (!u->image_.image || !u->renderPass_) {
    error = "creating the UI layer's image or render pass failed.";
    return nullptr;
  }
  VkFramebufferCreateInfo fci{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
  fci.renderPass = u->renderPass_;
  fci.attachmentCount = 1;
  fci.pAttachments = &u->image_.view;
  fci.width = width;
  fci.height = height;
  fci.layers = 1;
  VkDescriptorPoolSize poolSize{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 8};
  VkDescriptorPoolCreateInfo dpi{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  dpi.flags = VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT;
  dpi.maxSets = 8;
  dpi.poolSizeCount = 1;
  dpi.pPoolSizes = &poolSize;
  if (vkCreateFramebuffer(d, &fci, nullptr, &u->framebuffer_) != VK_SUCCESS ||
      vkCreateDescriptorPool(d, &dpi, nullptr, &u->pool_) != VK_SUCCESS) {
    error = "creating the UI layer's framebuffer or descriptor pool failed.";
    return nullptr;
  }

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  u->context_ = true;
  ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini beside the binary
  ImGui::StyleColorsDark();
  u->glfwBackend_ = ImGui_ImplGlfw_InitForVulkan(window.glfw(), true);
  // ImGui 1.86 builds its pipeline for the render pass given here: the UI layer's, the only one
  // it draws into. It keeps one vertex buffer per image; one frame is in flight, so 2 suffice.
  ImGui_ImplVulkan_InitInfo ii{};
  ii.Instance = device.instance();
  ii.PhysicalDevice = device.physicalDevice();
  ii.Device = d;
  ii.QueueFamily = device.queueFamily();
  ii.Queue = device.queue();
  ii.DescriptorPool = u->pool_;
  ii.MinImageCount = 2;
  ii.ImageCount = 2;
  ii.MSAASamples = VK_SAMPLE_COUNT_1_BIT;
  u->vulkanBackend_ = u->glfwBackend_ && ImGui_ImplVulkan_Init(&ii, u->renderPass_);
  if (!u->vulkanBackend_) {
    error = "initialising Dear ImGui's GLFW or Vulkan backend failed.";
    return nullptr;
  }
  device.submitAndWait([](VkCommandBuffer cmd) { ImGui_ImplVulkan_CreateFontsTexture(cmd); });
  ImGui_ImplVulkan_DestroyFontUploadObjects();
  return u;
}

UiLayer::~UiLayer() {
  if (vulkanBackend_) ImGui_ImplVulkan_Shutdown();
  if (glfwBackend_) ImGui_ImplGlfw_Shutdown();
  if (context_) ImGui::DestroyContext();
  VkDevice d = device_->device();
  if (pool_) vkDestroyDescriptorPool(d, pool_, nullptr);
  if (framebuffer_) vkDestroyFramebuffer(d, framebuffer_, nullptr);
  if (renderPass_) vkDestroyRenderPass(d, renderPass_, nullptr);
  if (image_.image) engine::destroyImage(*device_, image_);
}

void UiLayer::newFrame(const engine::PresentParams& shown) {
  ImGui_ImplVulkan_NewFrame();
  ImGui_ImplGlfw_NewFrame();  // sets the window's size and cursor (window px): replaced by the eye's
  ImGuiIO& io = ImGui::GetIO();
  if (io.MousePos.x != -FLT_MAX && io.MousePos.y != -FLT_MAX) {  // -FLT_MAX: no cursor over the window
    float x = 0, y = 0;
    framebufferToEye(shown, io.MousePos.x * io.DisplayFramebufferScale.x, io.MousePos.y * io.DisplayFramebufferScale.y,
                     true, x, y);
    io.MousePos = ImVec2(x, y);
  }
  io.DisplaySize = ImVec2(float(image_.width), float(image_.height));
  io.DisplayFramebufferScale = ImVec2(1.0f, 1.0f);
  ImGui::NewFrame();
}

void UiLayer::record(VkCommandBuffer cmd, bool draw) {
  VkClearValue clear{};  // transparent: the layer is premultiplied, (0, 0, 0, 0) leaves the eye as it is
  VkRenderPassBeginInfo rbi{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
  rbi.renderPass = renderPass_;
  rbi.framebuffer = framebuffer_;
  rbi.renderArea = {{0, 0}, {image_.width, image_.height}};
  rbi.clearValueCount = 1;
  rbi.pClearValues = &clear;
  vkCmdBeginRenderPass(cmd, &rbi, VK_SUBPASS_CONTENTS_INLINE);
  if (draw) ImGui_ImplVulkan_RenderDrawData(ImGui::GetDrawData(), cmd);
  vkCmdEndRenderPass(cmd);
}

}  // namespace luster::demo
