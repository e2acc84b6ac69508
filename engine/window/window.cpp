// Luster engine: the GLFW window, its surface and swapchain (see window.h); the per-frame work is in
// window_frame.cpp.
#include "window/window_impl.h"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include <algorithm>
#include <cstdio>

namespace luster::engine {

namespace {
void onFramebufferSize(GLFWwindow* w, int, int) {
  if (auto* self = static_cast<Window*>(glfwGetWindowUserPointer(w))) self->markResized();
}
void onGlfwError(int code, const char* text) { std::fprintf(stderr, "luster-demo: GLFW error %d: %s\n", code, text); }
}  // namespace

bool Window::initGlfw(std::string& error) {
  glfwSetErrorCallback(onGlfwError);
  if (!glfwInit()) {
    error = "GLFW could not initialise (no display? set DISPLAY, run under xvfb-run, or pass --headless).";
    return false;
  }
  if (!glfwVulkanSupported()) {
    glfwTerminate();
    error = "GLFW found no Vulkan loader with surface support.";
    return false;
  }
  return true;
}

std::vector<const char*> Window::requiredInstanceExtensions() {
  uint32_t n = 0;
  const char** names = glfwGetRequiredInstanceExtensions(&n);
  return std::vector<const char*>(names, names + n);
}

void Window::terminateGlfw() { glfwTerminate(); }

std::unique_ptr<Window> Window::create(Device& device, const WindowDesc& desc, std::string& error) {
  std::unique_ptr<Window> w(new Window());
  w->impl_ = std::make_unique<Impl>();
  Impl& m = *w->impl_;
  m.device = &device;
  glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
  glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
  m.window = glfwCreateWindow(desc.width, desc.height, desc.title.c_str(), nullptr, nullptr);
  if (!m.window) {
    error = "glfwCreateWindow failed.";
    return nullptr;
  }
  glfwSetWindowUserPointer(m.window, w.get());
  glfwSetFramebufferSizeCallback(m.window, onFramebufferSize);
  if (glfwCreateWindowSurface(device.instance(), m.window, nullptr, &m.surface) != VK_SUCCESS) {
    error = "glfwCreateWindowSurface failed (was the device created with the GLFW instance extensions?).";
    return nullptr;
  }
  VkBool32 supported = VK_FALSE;
  vkGetPhysicalDeviceSurfaceSupportKHR(device.physicalDevice(), device.queueFamily(), m.surface, &supported);
  if (!supported) {
    error = "the device's queue cannot present to this window.";
    return nullptr;
  }
  // A UNORM format: the display pass writes sRGB-encoded values itself, exactly the bytes the
  // headless PNGs hold, so a screenshot compares with them directly.
  uint32_t n = 0;
  vkGetPhysicalDeviceSurfaceFormatsKHR(device.physicalDevice(), m.surface, &n, nullptr);
  std::vector<VkSurfaceFormatKHR> formats(n);
  vkGetPhysicalDeviceSurfaceFormatsKHR(device.physicalDevice(), m.surface, &n, formats.data());
  if (formats.empty()) {
    error = "the surface offers no formats.";
    return nullptr;
  }
  m.surfaceFormat = formats[0];
  for (const VkSurfaceFormatKHR& f : formats) {
    if ((f.format == VK_FORMAT_B8G8R8A8_UNORM || f.format == VK_FORMAT_R8G8B8A8_UNORM) &&
        f.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR) {
      m.surfaceFormat = f;
      break;
    }
  }
  if (m.surfaceFormat.format != VK_FORMAT_B8G8R8A8_UNORM && m.surfaceFormat.format != VK_FORMAT_R8G8B8A8_UNORM) {
    error = "the surface offers no B8G8R8A8_UNORM or R8G8B8A8_UNORM format.";
    return nullptr;
  }
  if (!desc.vsync) {
    vkGetPhysicalDeviceSurfacePresentModesKHR(device.physicalDevice(), m.surface, &n, nullptr);
    std::vector<VkPresentModeKHR> modes(n);
    vkGetPhysicalDeviceSurfacePresentModesKHR(device.physicalDevice(), m.surface, &n, modes.data());
    for (VkPresentModeKHR want : {VK_PRESENT_MODE_MAILBOX_KHR, VK_PRESENT_MODE_IMMEDIATE_KHR}) {
      if (std::find(modes.begin(), modes.end(), want) != modes.end()) {
        m.presentMode = want;
        break;
      }
    }
  }

  VkDevice d = device.device();
  // The acquire semaphore is waited on at COLOR_ATTACHMENT_OUTPUT; the layout transition must
  // come after it, and after last frame's screenshot copy of the same image.
  VkSubpassDependency dep{};
  dep.srcSubpass = VK_SUBPASS_EXTERNAL;
  dep.dstSubpass = 0;
  dep.srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT;
  dep.dstStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
  dep.dstAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_COLOR_ATTACHMENT_READ_BIT;
  m.renderPass = createColorRenderPass(d, m.surfaceFormat.format, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR, &dep, 1);
  VkCommandPoolCreateInfo pi{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  pi.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  pi.queueFamilyIndex = device.queueFamily();
  VkSemaphoreCreateInfo si{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
  VkFenceCreateInfo fi{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  if (!m.renderPass || vkCreateCommandPool(d, &pi, nullptr, &m.pool) != VK_SUCCESS ||
      vkCreateSemaphore(d, &si, nullptr, &m.acquired) != VK_SUCCESS ||
      vkCreateFence(d, &fi, nullptr, &m.fence) != VK_SUCCESS) {
    error = "creating the window's render pass, command pool or sync objects failed.";
    return nullptr;
  }
  VkCommandBufferAllocateInfo ai{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  ai.commandPool = m.pool;
  ai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  ai.commandBufferCount = 1;
  if (vkAllocateCommandBuffers(d, &ai, &m.cmd) != VK_SUCCESS || !w->recreate(error)) {
    if (error.empty()) error = "allocating the window's command buffer failed.";
    return nullptr;
  }
  m.recreations = 0;
  return w;
}

Window::~Window() {
  if (!impl_) return;
  Impl& m = *impl_;
  VkDevice d = m.device->device();
  vkDeviceWaitIdle(d);
  m.destroySwapchainObjects();
  if (m.shot.buffer) destroyBuffer(*m.device, m.shot);
  if (m.swapchain) vkDestroySwapchainKHR(d, m.swapchain, nullptr);
  if (m.surface) vkDestroySurfaceKHR(m.device->instance(), m.surface, nullptr);
  if (m.fence) vkDestroyFence(d, m.fence, nullptr);
  if (m.acquired) vkDestroySemaphore(d, m.acquired, nullptr);
  if (m.pool) vkDestroyCommandPool(d, m.pool, nullptr);
  if (m.renderPass) vkDestroyRenderPass(d, m.renderPass, nullptr);
  if (m.window) glfwDestroyWindow(m.window);
}

bool Window::recreate(std::string& error) {
  Impl& m = *impl_;
  VkDevice d = m.device->device();
  int fw = 0, fh = 0;
  glfwGetFramebufferSize(m.window, &fw, &fh);
  while ((fw == 0 || fh == 0) && !glfwWindowShouldClose(m.window)) {  // minimised: nothing to present to
    glfwWaitEvents();
    glfwGetFramebufferSize(m.window, &fw, &fh);
  }
  vkDeviceWaitIdle(d);  // the old images' last present and the semaphores are done with
  VkSurfaceCapabilitiesKHR caps{};
  vkGetPhysicalDeviceSurfaceCapabilitiesKHR(m.device->physicalDevice(), m.surface, &caps);
  VkExtent2D ext = caps.currentExtent;
  if (ext.width == 0xFFFFFFFFu) {
    ext.width = std::clamp(uint32_t(std::max(fw, 1)), caps.minImageExtent.width, caps.maxImageExtent.width);
    ext.height = std::clamp(uint32_t(std::max(fh, 1)), caps.minImageExtent.height, caps.maxImageExtent.height);
  }
  if (ext.width == 0 || ext.height == 0) return true;  // closing while minimised
  m.minImages = std::max(2u, caps.minImageCount);
  uint32_t count = caps.minImageCount + 1;
  if (caps.maxImageCount) count = std::min(count, caps.maxImageCount);
  m.transferSrc = (caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_SRC_BIT) != 0;
  VkSwapchainCreateInfoKHR ci{VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR};
  ci.surface = m.surface;
  ci.minImageCount = count;
  ci.imageFormat = m.surfaceFormat.format;
  ci.imageColorSpace = m.surfaceFormat.colorSpace;
  ci.imageExtent = ext;
  ci.imageArrayLayers = 1;
  ci.imageUsage =
      VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | (m.transferSrc ? VkImageUsageFlags(VK_IMAGE_USAGE_TRANSFER_SRC_BIT) : 0u);
  ci.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
  ci.preTransform = caps.currentTransform;
  ci.compositeAlpha = (caps.supportedCompositeAlpha & VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR)
                          ? VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR
                          : VkCompositeAlphaFlagBitsKHR(caps.supportedCompositeAlpha & -caps.supportedCompositeAlpha);
  ci.presentMode = m.presentMode;
  ci.clipped = VK_TRUE;
  ci.oldSwapchain = m.swapchain;
  VkSwapchainKHR fresh = VK_NULL_HANDLE;
  if (vkCreateSwapchainKHR(d, &ci, nullptr, &fresh) != VK_SUCCESS) {
    error = "vkCreateSwapchainKHR failed.";
    return false;
  }
  m.destroySwapchainObjects();
  if (m.swapchain) vkDestroySwapchainKHR(d, m.swapchain, nullptr);
  m.swapchain = fresh;
  m.extent = ext;
  vkGetSwapchainImagesKHR(d, m.swapchain, &count, nullptr);
  m.images.resize(count);
  vkGetSwapchainImagesKHR(d, m.swapchain, &count, m.images.data());
  for (VkImage img : m.images) {
    VkImageViewCreateInfo vi{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    vi.image = img;
    vi.viewType = VK_IMAGE_VIEW_TYPE_2D;
    vi.format = m.surfaceFormat.format;
    vi.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    VkImageView view = VK_NULL_HANDLE;
    VkSemaphore sem = VK_NULL_HANDLE;
    VkSemaphoreCreateInfo si{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
    if (vkCreateImageView(d, &vi, nullptr, &view) != VK_SUCCESS) return error = "vkCreateImageView failed.", false;
    m.views.push_back(view);
    const VkFramebuffer fb = createFramebuffer(d, m.renderPass, view, ext);
    if (!fb) return error = "vkCreateFramebuffer failed.", false;
    m.framebuffers.push_back(fb);
    if (vkCreateSemaphore(d, &si, nullptr, &sem) != VK_SUCCESS) return error = "vkCreateSemaphore failed.", false;
    m.renderDone.push_back(sem);
  }
  m.resized = false;
  ++m.recreations;
  return true;
}

GLFWwindow* Window::glfw() const { return impl_->window; }
VkRenderPass Window::renderPass() const { return impl_->renderPass; }
VkExtent2D Window::extent() const { return impl_->extent; }
VkFormat Window::format() const { return impl_->surfaceFormat.format; }
uint32_t Window::imageCount() const { return uint32_t(impl_->images.size()); }
uint32_t Window::minImageCount() const { return impl_->minImages; }
bool Window::canScreenshot() const { return impl_->transferSrc; }
void Window::markResized() { impl_->resized = true; }
uint32_t Window::recreations() const { return impl_->recreations; }

}  // namespace luster::engine
