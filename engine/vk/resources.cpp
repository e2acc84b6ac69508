// Luster engine: buffers, images, barriers, uploads (with mip generation) and readback.
//
// A small engine: every resource has its own allocation and uploads/readbacks are
// synchronous (staging buffer + submitAndWait). Simple and easy to validate.
#include "vk/device.h"

#include <algorithm>
#include <cstdio>
#include <cstring>

namespace luster::engine {

namespace {

bool isDepthFormat(VkFormat f) {
  return f == VK_FORMAT_D32_SFLOAT || f == VK_FORMAT_D16_UNORM || f == VK_FORMAT_X8_D24_UNORM_PACK32 ||
         f == VK_FORMAT_D24_UNORM_S8_UINT || f == VK_FORMAT_D32_SFLOAT_S8_UINT;
}

/// A host-visible staging buffer, destroyed at scope exit.
struct Staging {
  Device& device;
  Buffer buffer;
  Staging(Device& d, VkDeviceSize size, VkBufferUsageFlags usage) : device(d) {
    buffer = createBuffer(d, size, usage, true);
  }
  ~Staging() { destroyBuffer(device, buffer); }
  Staging(const Staging&) = delete;
  Staging& operator=(const Staging&) = delete;
};

}  // namespace

uint32_t formatTexelBytes(VkFormat format) {
  switch (format) {
    case VK_FORMAT_R8_UNORM:
      return 1;
    case VK_FORMAT_R8G8B8A8_UNORM:
    case VK_FORMAT_R8G8B8A8_SRGB:
    case VK_FORMAT_B8G8R8A8_UNORM:
    case VK_FORMAT_B8G8R8A8_SRGB:
    case VK_FORMAT_R16G16_SNORM:
    case VK_FORMAT_R16G16_SFLOAT:
    case VK_FORMAT_B10G11R11_UFLOAT_PACK32:
    case VK_FORMAT_A2B10G10R10_UNORM_PACK32:
    case VK_FORMAT_R32_SFLOAT:
    case VK_FORMAT_R32_UINT:
    case VK_FORMAT_D32_SFLOAT:
      return 4;
    case VK_FORMAT_R16G16B16A16_SFLOAT:
    case VK_FORMAT_R32G32_SFLOAT:
      return 8;
    case VK_FORMAT_R32G32B32A32_SFLOAT:
      return 16;
    default:
      return 0;
  }
}

bool formatSupports(Device& device, VkFormat format, VkFormatFeatureFlags features) {
  VkFormatProperties p{};
  vkGetPhysicalDeviceFormatProperties(device.physicalDevice(), format, &p);
  return (p.optimalTilingFeatures & features) == features;
}

Buffer createBuffer(Device& device, VkDeviceSize size, VkBufferUsageFlags usage, bool hostVisible) {
  Buffer b;
  VkBufferCreateInfo bci{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  bci.size = std::max<VkDeviceSize>(size, 4);
  bci.usage = usage;
  bci.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  if (vkCreateBuffer(device.device(), &bci, nullptr, &b.buffer) != VK_SUCCESS) return Buffer{};
  VkMemoryRequirements req;
  vkGetBufferMemoryRequirements(device.device(), b.buffer, &req);
  // Host-visible buffers are coherent so that mapped writes need no flush.
  const VkMemoryPropertyFlags flags = hostVisible
                                          ? VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT
                                          : VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT;
  VkMemoryAllocateInfo mai{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  mai.allocationSize = req.size;
  mai.memoryTypeIndex = device.findMemoryType(req.memoryTypeBits, flags);
  if (mai.memoryTypeIndex == UINT32_MAX || vkAllocateMemory(device.device(), &mai, nullptr, &b.memory) != VK_SUCCESS) {
    vkDestroyBuffer(device.device(), b.buffer, nullptr);
    return Buffer{};
  }
  vkBindBufferMemory(device.device(), b.buffer, b.memory, 0);
  b.size = size;
  if (hostVisible && vkMapMemory(device.device(), b.memory, 0, VK_WHOLE_SIZE, 0, &b.mapped) != VK_SUCCESS) {
    destroyBuffer(device, b);
    return Buffer{};
  }
  return b;
}

void destroyBuffer(Device& device, Buffer& buffer) {
  if (buffer.buffer) vkDestroyBuffer(device.device(), buffer.buffer, nullptr);
  if (buffer.memory) vkFreeMemory(device.device(), buffer.memory, nullptr);  // unmaps implicitly
  buffer = Buffer{};
}

Image createImage(Device& device, uint32_t width, uint32_t height, VkFormat format, VkImageUsageFlags usage,
                  uint32_t mipLevels) {
  Image img;
  img.format = format;
  img.width = width;
  img.height = height;
  img.mipLevels = std::max(1u, mipLevels);
  img.aspect = isDepthFormat(format) ? VK_IMAGE_ASPECT_DEPTH_BIT : VK_IMAGE_ASPECT_COLOR_BIT;
  VkImageCreateInfo ici{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
  ici.imageType = VK_IMAGE_TYPE_2D;
  ici.format = format;
  ici.extent = {width, height, 1};
  ici.mipLevels = img.mipLevels;
  ici.arrayLayers = 1;
  ici.samples = VK_SAMPLE_COUNT_1_BIT;
  ici.tiling = VK_IMAGE_TILING_OPTIMAL;
  ici.usage = usage;
  ici.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  ici.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  if (vkCreateImage(device.device(), &ici, nullptr, &img.image) != VK_SUCCESS) return Image{};
  VkMemoryRequirements req;
  vkGetImageMemoryRequirements(device.device(), img.image, &req);
  VkMemoryAllocateInfo mai{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  mai.allocationSize = req.size;
  mai.memoryTypeIndex = device.findMemoryType(req.memoryTypeBits, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
  if (mai.memoryTypeIndex == UINT32_MAX ||
      vkAllocateMemory(device.device(), &mai, nullptr, &img.memory) != VK_SUCCESS) {
    vkDestroyImage(device.device(), img.image, nullptr);
    return Image{};
  }
  vkBindImageMemory(device.device(), img.image, img.memory, 0);
  VkImageViewCreateInfo vci{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
  vci.image = img.image;
  vci.viewType = VK_IMAGE_VIEW_TYPE_2D;
  vci.format = format;
  vci.subresourceRange = {img.aspect, 0, img.mipLevels, 0, 1};
  if (vkCreateImageView(device.device(), &vci, nullptr, &img.view) != VK_SUCCESS) {
    destroyImage(device, img);
    return Image{};
  }
  return img;
}

void destroyImage(Device& device, Image& image) {
  if (image.view) vkDestroyImageView(device.device(), image.view, nullptr);
  if (image.image) vkDestroyImage(device.device(), image.image, nullptr);
  if (image.memory) vkFreeMemory(device.device(), image.memory, nullptr);
  image = Image{};
}

void imageBarrier(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect, uint32_t baseMip, uint32_t mipCount,
                  VkImageLayout oldLayout, VkImageLayout newLayout, VkPipelineStageFlags2 srcStage,
                  VkAccessFlags2 srcAccess, VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess) {
  VkImageMemoryBarrier2 b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
  b.srcStageMask = srcStage;
  b.srcAccessMask = srcAccess;
  b.dstStageMask = dstStage;
  b.dstAccessMask = dstAccess;
  b.oldLayout = oldLayout;
  b.newLayout = newLayout;
  b.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  b.image = image;
  b.subresourceRange = {aspect, baseMip, mipCount, 0, 1};
  VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  dep.imageMemoryBarrierCount = 1;
  dep.pImageMemoryBarriers = &b;
  vkCmdPipelineBarrier2(cmd, &dep);
}
void imageBarrier(VkCommandBuffer cmd, const Image& image, VkImageLayout oldLayout, VkImageLayout newLayout,
                  VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess, VkPipelineStageFlags2 dstStage,
                  VkAccessFlags2 dstAccess) {
  imageBarrier(cmd, image.image, image.aspect, 0, image.mipLevels, oldLayout, newLayout, srcStage, srcAccess, dstStage,
               dstAccess);
}

void bufferBarrier(VkCommandBuffer cmd, VkBuffer buffer, VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess,
                   VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess) {
  VkBufferMemoryBarrier2 b{VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER_2};
  b.srcStageMask = srcStage;
  b.srcAccessMask = srcAccess;
  b.dstStageMask = dstStage;
  b.dstAccessMask = dstAccess;
  b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  b.buffer = buffer;
  b.size = VK_WHOLE_SIZE;
  VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  dep.bufferMemoryBarrierCount = 1;
  dep.pBufferMemoryBarriers = &b;
  vkCmdPipelineBarrier2(cmd, &dep);
}

void memoryBarrier(VkCommandBuffer cmd, VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess,
                   VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess) {
  VkMemoryBarrier2 b{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
  b.srcStageMask = srcStage;
  b.srcAccessMask = srcAccess;
  b.dstStageMask = dstStage;
  b.dstAccessMask = dstAccess;
  VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  dep.memoryBarrierCount = 1;
  dep.pMemoryBarriers = &b;
  vkCmdPipelineBarrier2(cmd, &dep);
}

bool uploadBuffer(Device& device, Buffer& dst, const void* data, size_t bytes) {
  if (bytes == 0) return true;
  if (!dst.buffer || bytes > dst.size) return false;
  if (dst.mapped) {
    std::memcpy(dst.mapped, data, bytes);
    return true;
  }
  Staging staging(device, bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT);
  if (!staging.buffer.mapped) return false;
  std::memcpy(staging.buffer.mapped, data, bytes);
  const double ms = device.submitAndWait([&](VkCommandBuffer cmd) {
    VkBufferCopy region{0, 0, bytes};
    vkCmdCopyBuffer(cmd, staging.buffer.buffer, dst.buffer, 1, &region);
    // Make the copy visible to every later read; the submit's fence wait orders later submits
    // on the host side, this barrier covers later commands in the same queue.
    memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_READ_BIT);
  });
  return ms >= 0.0;
}

bool uploadImage(Device& device, Image& image, const void* data, size_t bytes) {
  const uint32_t texel = formatTexelBytes(image.format);
  if (!image.image || texel == 0 || bytes != size_t(image.width) * image.height * texel) {
    std::fprintf(stderr, "luster: uploadImage: %zu bytes do not match a %ux%u image of format %d\n", bytes, image.width,
                 image.height, int(image.format));
    return false;
  }
  Staging staging(device, bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT);
  if (!staging.buffer.mapped) return false;
  std::memcpy(staging.buffer.mapped, data, bytes);
  // Linear filtering of blits needs a format feature; fall back to nearest (box-less) if absent.
  const bool linear = formatSupports(device, image.format, VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT);
  const double ms = device.submitAndWait([&](VkCommandBuffer cmd) {
    imageBarrier(cmd, image, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_NONE,
                 VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                 VK_ACCESS_2_TRANSFER_WRITE_BIT);  // the copy into mip 0 and the blits into the others
    VkBufferImageCopy region{};
    region.imageSubresource = {image.aspect, 0, 0, 1};
    region.imageExtent = {image.width, image.height, 1};
    vkCmdCopyBufferToImage(cmd, staging.buffer.buffer, image.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
    // Each mip i is blitted from mip i-1: move i-1 to TRANSFER_SRC once it is complete.
    int32_t w = int32_t(image.width), h = int32_t(image.height);
    for (uint32_t mip = 1; mip < image.mipLevels; ++mip) {
      imageBarrier(cmd, image.image, image.aspect, mip - 1, 1, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                   VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                   VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_BLIT_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
      const int32_t nw = std::max(1, w / 2), nh = std::max(1, h / 2);
      VkImageBlit blit{};
      blit.srcSubresource = {image.aspect, mip - 1, 0, 1};
      blit.srcOffsets[1] = {w, h, 1};
      blit.dstSubresource = {image.aspect, mip, 0, 1};
      blit.dstOffsets[1] = {nw, nh, 1};
      vkCmdBlitImage(cmd, image.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, image.image,
                     VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &blit, linear ? VK_FILTER_LINEAR : VK_FILTER_NEAREST);
      w = nw;
      h = nh;
    }
    // Mips 0..n-2 are TRANSFER_SRC now, the last one TRANSFER_DST.
    const uint32_t last = image.mipLevels - 1;
    if (last > 0)
      imageBarrier(cmd, image.image, image.aspect, 0, last, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                   VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_BLIT_BIT, VK_ACCESS_2_NONE,
                   VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                   VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
    imageBarrier(cmd, image.image, image.aspect, last, 1, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                 VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                 VK_ACCESS_2_TRANSFER_WRITE_BIT,
                 VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                 VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
  });
  return ms >= 0.0;
}

bool readbackImage(Device& device, const Image& image, VkImageLayout layout, std::vector<uint8_t>& out, uint32_t mip) {
  const uint32_t texel = formatTexelBytes(image.format);
  if (!image.image || texel == 0 || mip >= image.mipLevels) return false;
  const uint32_t w = std::max(image.width >> mip, 1u), h = std::max(image.height >> mip, 1u);
  const size_t bytes = size_t(w) * h * texel;
  Staging staging(device, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT);
  if (!staging.buffer.mapped) return false;
  const double ms = device.submitAndWait([&](VkCommandBuffer cmd) {
    // Whatever wrote the image before (a render pass, a compute pass) must finish first.
    imageBarrier(cmd, image.image, image.aspect, mip, 1, layout, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                 VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT,
                 VK_ACCESS_2_TRANSFER_READ_BIT);
    VkBufferImageCopy region{};
    region.imageSubresource = {image.aspect, mip, 0, 1};
    region.imageExtent = {w, h, 1};
    vkCmdCopyImageToBuffer(cmd, image.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, staging.buffer.buffer, 1, &region);
    imageBarrier(cmd, image.image, image.aspect, mip, 1, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, layout,
                 VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
                 VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT);
    memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_HOST_BIT,
                  VK_ACCESS_2_HOST_READ_BIT);
  });
  if (ms < 0.0) return false;
  out.resize(bytes);
  std::memcpy(out.data(), staging.buffer.mapped, bytes);
  return true;
}

PFN_vkCmdPushDescriptorSetKHR loadPushDescriptorSet(Device& device, std::string& error) {
  auto fn = reinterpret_cast<PFN_vkCmdPushDescriptorSetKHR>(
      vkGetDeviceProcAddr(device.device(), "vkCmdPushDescriptorSetKHR"));
  if (!fn) error = "The device does not expose vkCmdPushDescriptorSetKHR (VK_KHR_push_descriptor).";
  return fn;
}

bool createPushDescriptorLayout(VkDevice device, const VkDescriptorSetLayoutBinding* bindings, uint32_t count,
                                VkShaderStageFlags pushStages, uint32_t pushBytes, VkDescriptorSetLayout& set,
                                VkPipelineLayout& layout) {
  VkDescriptorSetLayoutCreateInfo dci{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  dci.flags = VK_DESCRIPTOR_SET_LAYOUT_CREATE_PUSH_DESCRIPTOR_BIT_KHR;
  dci.bindingCount = count;
  dci.pBindings = bindings;
  if (vkCreateDescriptorSetLayout(device, &dci, nullptr, &set) != VK_SUCCESS) return false;
  const VkPushConstantRange pcr{pushStages, 0, pushBytes};
  VkPipelineLayoutCreateInfo lci{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  lci.setLayoutCount = 1;
  lci.pSetLayouts = &set;
  lci.pushConstantRangeCount = 1;
  lci.pPushConstantRanges = &pcr;
  return vkCreatePipelineLayout(device, &lci, nullptr, &layout) == VK_SUCCESS;
}

}  // namespace luster::engine
