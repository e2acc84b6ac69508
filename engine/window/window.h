// Luster engine: a GLFW window with a Vulkan swapchain, for the interactive demo.
//
// One frame in flight: the viewer records one command buffer per frame (stereo frame, display
// pass, UI), submits, waits on the fence, then presents. The stereo renderer owns a single set of
// layer images, so overlapping frames would only add hazards for no gain on lavapipe.
// The swapchain is recreated on VK_ERROR_OUT_OF_DATE_KHR, VK_SUBOPTIMAL_KHR and on framebuffer
// size changes (GLFW callback); a minimised (0 x 0) window waits for events instead.
#pragma once

#include "vk/device.h"

#include <vulkan/vulkan.h>

#include <memory>
#include <string>
#include <vector>

struct GLFWwindow;

namespace luster::engine {

struct WindowDesc {
  std::string title = "Luster";
  int width = 1280, height = 720;
  bool vsync = true;  ///< FIFO; false picks MAILBOX or IMMEDIATE when the surface offers one
};

class Window {
 public:
  /// glfwInit + Vulkan support check; false with a sentence in `error` (e.g. no display).
  static bool initGlfw(std::string& error);
  /// The instance extensions the surface needs (valid after initGlfw).
  static std::vector<const char*> requiredInstanceExtensions();
  static void terminateGlfw();

  /// Window, surface, swapchain, render pass (one colour attachment, final layout PRESENT_SRC),
  /// framebuffers, command buffer, semaphores and fence. `device` must have the swapchain enabled.
  static std::unique_ptr<Window> create(Device& device, const WindowDesc& desc, std::string& error);
  ~Window();
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;

  GLFWwindow* glfw() const;
  VkRenderPass renderPass() const;
  VkExtent2D extent() const;
  VkFormat format() const;
  uint32_t imageCount() const;
  uint32_t minImageCount() const;
  bool canScreenshot() const;  ///< the swapchain images allow TRANSFER_SRC

  /// Acquires the next image and begins the frame's command buffer. False when the frame is to be
  /// skipped (swapchain recreated or window minimised); `error` set on a real failure.
  bool beginFrame(VkCommandBuffer& cmd, std::string& error);
  /// Begins the render pass on the acquired image (render area = whole extent).
  void beginRenderPass(VkCommandBuffer cmd, VkClearColorValue clear);
  /// After the render pass: copies the acquired image into a host buffer (read by screenshot()).
  void recordScreenshotCopy(VkCommandBuffer cmd);
  /// Ends, submits, waits, presents. Returns the submit-to-fence wall time in ms, < 0 on failure.
  double endFrame(std::string& error);
  /// RGBA8 pixels of the last recordScreenshotCopy (after endFrame), extent() sized.
  bool screenshot(std::vector<uint8_t>& rgba, uint32_t& width, uint32_t& height) const;

  /// Called by the GLFW size callback; also usable to force a recreation.
  void markResized();
  uint32_t recreations() const;  ///< how many times the swapchain was rebuilt (for tests)

 private:
  Window() = default;
  bool recreate(std::string& error);
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace luster::engine
