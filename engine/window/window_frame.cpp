// Luster engine: the window's per-frame work (see window.h): acquire a swapchain image, begin its
// render pass, copy it for a screenshot, submit and present, and hand the screenshot out.
#include "window/window_impl.h"

#include <chrono>
#include <cstring>
#include <string>
#include <utility>

namespace luster::engine {

bool Window::beginFrame(VkCommandBuffer& cmd, std::string& error) {
  Impl& m = *impl_;
  if (m.resized && !recreate(error)) return false;
  const VkResult r =
      vkAcquireNextImageKHR(m.device->device(), m.swapchain, UINT64_MAX, m.acquired, VK_NULL_HANDLE, &m.imageIndex);
  if (r == VK_ERROR_OUT_OF_DATE_KHR) {  // nothing was signalled: rebuild and skip this frame
    recreate(error);
    return false;
  }
  if (r != VK_SUCCESS && r != VK_SUBOPTIMAL_KHR) {  // SUBOPTIMAL: present this one, rebuild after
    error = "vkAcquireNextImageKHR failed (" + std::to_string(int(r)) + ").";
    return false;
  }
  if (r == VK_SUBOPTIMAL_KHR) m.resized = true;
  vkResetCommandBuffer(m.cmd, 0);
  VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  vkBeginCommandBuffer(m.cmd, &bi);
  m.shotRecorded = false;
  cmd = m.cmd;
  return true;
}

void Window::beginRenderPass(VkCommandBuffer cmd, VkClearColorValue clear) {
  Impl& m = *impl_;
  VkClearValue cv{};
  cv.color = clear;
  VkRenderPassBeginInfo bi{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
  bi.renderPass = m.renderPass;
  bi.framebuffer = m.framebuffers[m.imageIndex];
  bi.renderArea = {{0, 0}, m.extent};
  bi.clearValueCount = 1;
  bi.pClearValues = &cv;
  vkCmdBeginRenderPass(cmd, &bi, VK_SUBPASS_CONTENTS_INLINE);
}

void Window::recordScreenshotCopy(VkCommandBuffer cmd) {
  Impl& m = *impl_;
  if (!m.transferSrc) return;
  const VkDeviceSize bytes = VkDeviceSize(m.extent.width) * m.extent.height * 4;
  if (m.shot.size < bytes) {
    if (m.shot.buffer) destroyBuffer(*m.device, m.shot);
    m.shot = createBuffer(*m.device, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, true);
  }
  imageBarrier(cmd, m.images[m.imageIndex], VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR,
               VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
               VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
  VkBufferImageCopy region{};
  region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.imageExtent = {m.extent.width, m.extent.height, 1};
  vkCmdCopyImageToBuffer(cmd, m.images[m.imageIndex], VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, m.shot.buffer, 1, &region);
  // Back to PRESENT_SRC (present waits on the semaphore, not on a stage), and the copy made
  // visible to the host.
  imageBarrier(cmd, m.images[m.imageIndex], VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
               VK_IMAGE_LAYOUT_PRESENT_SRC_KHR, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_NONE,
               VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE);
  memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_HOST_BIT,
                VK_ACCESS_2_HOST_READ_BIT);
  m.shotExtent = m.extent;
  m.shotRecorded = true;
}

double Window::endFrame(std::string& error) {
  Impl& m = *impl_;
  VkDevice d = m.device->device();
  vkEndCommandBuffer(m.cmd);
  const VkPipelineStageFlags waitStage = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
  VkSubmitInfo si{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  si.waitSemaphoreCount = 1;
  si.pWaitSemaphores = &m.acquired;
  si.pWaitDstStageMask = &waitStage;
  si.commandBufferCount = 1;
  si.pCommandBuffers = &m.cmd;
  si.signalSemaphoreCount = 1;
  si.pSignalSemaphores = &m.renderDone[m.imageIndex];
  const auto t0 = std::chrono::steady_clock::now();
  if (vkQueueSubmit(m.device->queue(), 1, &si, m.fence) != VK_SUCCESS ||
      vkWaitForFences(d, 1, &m.fence, VK_TRUE, UINT64_MAX) != VK_SUCCESS) {
    error = "the frame's submit failed.";
    return -1.0;
  }
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  vkResetFences(d, 1, &m.fence);
  VkPresentInfoKHR pi{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
  pi.waitSemaphoreCount = 1;
  pi.pWaitSemaphores = &m.renderDone[m.imageIndex];
  pi.swapchainCount = 1;
  pi.pSwapchains = &m.swapchain;
  pi.pImageIndices = &m.imageIndex;
  const VkResult r = vkQueuePresentKHR(m.device->queue(), &pi);
  if (r == VK_ERROR_OUT_OF_DATE_KHR || r == VK_SUBOPTIMAL_KHR) {
    m.resized = true;  // rebuilt at the next beginFrame
  } else if (r != VK_SUCCESS) {
    error = "vkQueuePresentKHR failed (" + std::to_string(int(r)) + ").";
    return -1.0;
  }
  return ms;
}

bool Window::screenshot(std::vector<uint8_t>& rgba, uint32_t& width, uint32_t& height) const {
  const Impl& m = *impl_;
  if (!m.shotRecorded || !m.shot.mapped) return false;
  width = m.shotExtent.width;
  height = m.shotExtent.height;
  const size_t n = size_t(width) * height;
  rgba.resize(n * 4);
  std::memcpy(rgba.data(), m.shot.mapped, n * 4);
  if (m.surfaceFormat.format == VK_FORMAT_B8G8R8A8_UNORM) {
    for (size_t i = 0; i < n; ++i) std::swap(rgba[i * 4], rgba[i * 4 + 2]);
  }
  return true;
}

}  // namespace luster::engine
