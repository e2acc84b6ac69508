// Luster engine: a small Vulkan 1.3 device for the demo, the benchmark and the tests.
//
// Headless by default. Picks lavapipe or a GPU (DeviceOptions::preference, or the
// environment variable LUSTER_DEVICE=cpu|gpu). In tests the Khronos validation layer
// runs with synchronization validation, and every error message is counted so a
// test can fail on it.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace luster::engine {

enum class DevicePreference { Auto, Cpu, Gpu };

struct DeviceOptions {
  DevicePreference preference = DevicePreference::Auto;  ///< Auto: LUSTER_DEVICE, else GPU if any, else lavapipe
  bool validation = false;                               ///< VK_LAYER_KHRONOS_validation (+ synchronization validation)
  bool requireValidation = false;                        ///< fail (clear message) if the layer is missing
  std::vector<const char*> instanceExtensions;           ///< e.g. from glfwGetRequiredInstanceExtensions
  bool swapchain = false;                                ///< enable VK_KHR_swapchain on the device
};

/// Owns instance, debug messenger, device, one queue (graphics+compute+transfer),
/// a command pool and a fence for immediate submits.
class Device {
 public:
  /// Returns nullptr and fills `error` with a clear sentence when there is no usable
  /// Vulkan 1.3 device, or a requested layer or extension is missing.
  static std::unique_ptr<Device> create(const DeviceOptions& options, std::string& error);
  ~Device();
  Device(const Device&) = delete;
  Device& operator=(const Device&) = delete;

  VkInstance instance() const;
  VkPhysicalDevice physicalDevice() const;
  VkDevice device() const;
  VkQueue queue() const;
  uint32_t queueFamily() const;
  const VkPhysicalDeviceProperties& properties() const;
  std::string name() const;  ///< e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
  bool isCpu() const;        ///< VK_PHYSICAL_DEVICE_TYPE_CPU

  /// Validation messages of severity ERROR seen so far (warnings are logged, not counted).
  uint32_t validationErrorCount() const;
  const std::vector<std::string>& validationErrors() const;

  /// Records with `record` into a fresh primary command buffer, submits, waits.
  /// Returns the wall time of submit + wait in milliseconds, or a negative value on failure.
  double submitAndWait(const std::function<void(VkCommandBuffer)>& record);

  uint32_t findMemoryType(uint32_t typeBits, VkMemoryPropertyFlags flags) const;

 private:
  Device() = default;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// A buffer with its own memory (small engine: no sub-allocation).
struct Buffer {
  VkBuffer buffer = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  VkDeviceSize size = 0;
  void* mapped = nullptr;  ///< non-null for host-visible buffers (persistently mapped)
};

/// A 2D image with its own memory and one view of all mips.
struct Image {
  VkImage image = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  VkImageView view = VK_NULL_HANDLE;
  VkFormat format = VK_FORMAT_UNDEFINED;
  uint32_t width = 0, height = 0, mipLevels = 1;
  VkImageAspectFlags aspect = VK_IMAGE_ASPECT_COLOR_BIT;
};

Buffer createBuffer(Device& device, VkDeviceSize size, VkBufferUsageFlags usage, bool hostVisible);
void destroyBuffer(Device& device, Buffer& buffer);
Image createImage(Device& device, uint32_t width, uint32_t height, VkFormat format, VkImageUsageFlags usage,
                  uint32_t mipLevels = 1);
void destroyImage(Device& device, Image& image);

/// One synchronization2 image barrier over all mips (helper for recording).
void imageBarrier(VkCommandBuffer cmd, const Image& image, VkImageLayout oldLayout, VkImageLayout newLayout,
                  VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess, VkPipelineStageFlags2 dstStage,
                  VkAccessFlags2 dstAccess);

/// The same for a raw image (e.g. a swapchain image) and a mip range, one array layer.
void imageBarrier(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect, uint32_t baseMip, uint32_t mipCount,
                  VkImageLayout oldLayout, VkImageLayout newLayout, VkPipelineStageFlags2 srcStage,
                  VkAccessFlags2 srcAccess, VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess);

/// One synchronization2 barrier over a whole buffer.
void bufferBarrier(VkCommandBuffer cmd, VkBuffer buffer, VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess,
                   VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess);

/// One synchronization2 global memory barrier (every resource), e.g. a copy made visible to the host.
void memoryBarrier(VkCommandBuffer cmd, VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess,
                   VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess);

/// A render pass of one subpass and one colour attachment of `format`: cleared on load, stored, left in
/// `finalLayout`, with the caller's `dependencyCount` external dependencies. VK_NULL_HANDLE on failure.
VkRenderPass createColorRenderPass(VkDevice device, VkFormat format, VkImageLayout finalLayout,
                                   const VkSubpassDependency* dependencies, uint32_t dependencyCount);
/// A one-layer framebuffer of the single attachment `view` for `renderPass`. VK_NULL_HANDLE on failure.
VkFramebuffer createFramebuffer(VkDevice device, VkRenderPass renderPass, VkImageView view, VkExtent2D extent);

/// Uploads tightly packed texel data into mip 0 of `image` (final layout SHADER_READ_ONLY_OPTIMAL),
/// generating the other mips with blits when image.mipLevels > 1.
bool uploadImage(Device& device, Image& image, const void* data, size_t bytes);
/// Reads mip `mip` of `image` (in layout `layout`, left there afterwards) as tightly packed texels.
bool readbackImage(Device& device, const Image& image, VkImageLayout layout, std::vector<uint8_t>& out,
                   uint32_t mip = 0);

/// Bytes per texel of the formats the engine uses (0 for a format it does not know).
uint32_t formatTexelBytes(VkFormat format);
/// True when `format` supports every feature in `features` with optimal tiling.
bool formatSupports(Device& device, VkFormat format, VkFormatFeatureFlags features);
/// Copies `bytes` from host memory into a device buffer through a staging buffer.
bool uploadBuffer(Device& device, Buffer& dst, const void* data, size_t bytes);
/// vkCmdPushDescriptorSetKHR of `device` (VK_KHR_push_descriptor, which Device::create enables),
/// or nullptr with `error` filled.
PFN_vkCmdPushDescriptorSetKHR loadPushDescriptorSet(Device& device, std::string& error);
/// The one-set layout every engine pass uses: a push-descriptor set of `bindings` and one push-constant
/// range of `pushBytes` bytes at offset 0 for `pushStages`. On failure returns false; what was made is
/// left in `set` / `layout` for the caller's usual cleanup.
bool createPushDescriptorLayout(VkDevice device, const VkDescriptorSetLayoutBinding* bindings, uint32_t count,
                                VkShaderStageFlags pushStages, uint32_t pushBytes, VkDescriptorSetLayout& set,
                                VkPipelineLayout& layout);

}  // namespace luster::engine
