// Luster engine: the window's state (window.h's Window::Impl), shared by window.cpp (GLFW, the
// surface and the swapchain) and window_frame.cpp (acquire, record, submit, present, screenshots).
// Private to engine/window.
#pragma once

#include "window/window.h"

#include <vector>

namespace luster::engine {

struct Window::Impl {
  Device* device = nullptr;
  GLFWwindow* window = nullptr;
  VkSurfaceKHR surface = VK_NULL_HANDLE;
  VkSurfaceFormatKHR surfaceFormat{};
  VkPresentModeKHR presentMode = VK_PRESENT_MODE_FIFO_KHR;
  VkSwapchainKHR swapchain = VK_NULL_HANDLE;
  VkExtent2D extent{};
  uint32_t minImages = 2;
  bool transferSrc = false;
  std::vector<VkImage> images;
  std::vector<VkImageView> views;
  std::vector<VkFramebuffer> framebuffers;
  // One "render finished" semaphore per swapchain image: the present of image i waits on it, and
  // it is only signalled again after image i was re-acquired, so it is never reused too early.
  std::vector<VkSemaphore> renderDone;
  VkSemaphore acquired = VK_NULL_HANDLE;  // one frame in flight: reusable after each fence wait
  VkRenderPass renderPass = VK_NULL_HANDLE;
  VkCommandPool pool = VK_NULL_HANDLE;
  VkCommandBuffer cmd = VK_NULL_HANDLE;
  VkFence fence = VK_NULL_HANDLE;
  uint32_t imageIndex = 0;
  bool resized = false;
  uint32_t recreations = 0;
  Buffer shot{};
  VkExtent2D shotExtent{};
  bool shotRecorded = false;

  void destroySwapchainObjects() {
    VkDevice d = device->device();
    for (VkFramebuffer f : framebuffers) vkDestroyFramebuffer(d, f, nullptr);
    for (VkImageView v : views) vkDestroyImageView(d, v, nullptr);
    for (VkSemaphore s : renderDone) vkDestroySemaphore(d, s, nullptr);
    framebuffers.clear();
    views.clear();
    renderDone.clear();
  }
};

}  // namespace luster::engine
