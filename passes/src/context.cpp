// Context lifetime: samplers, the intermediate buffers and the statistics slots (the pipelines are
// in pipelines.cpp), destruction and the statistics readback.
#include "internal.h"

#include <new>

namespace luster {

Result fromVk(VkResult r) {
  if (r == VK_ERROR_OUT_OF_DEVICE_MEMORY || r == VK_ERROR_OUT_OF_HOST_MEMORY) return Result::OutOfDeviceMemory;
  return r == VK_SUCCESS ? Result::Success : Result::VulkanError;
}

namespace {

VkDeviceSize alignUp(VkDeviceSize v, VkDeviceSize a) { return (v + a - 1) / a * a; }

uint32_t memoryType(const Context& c, uint32_t bits, VkMemoryPropertyFlags want) {
  VkPhysicalDeviceMemoryProperties mp{};
  vkGetPhysicalDeviceMemoryProperties(c.desc.physicalDevice, &mp);
  for (uint32_t i = 0; i < mp.memoryTypeCount; ++i) {
    if ((bits & (1u << i)) && (mp.memoryTypes[i].propertyFlags & want) == want) return i;
  }
  return UINT32_MAX;
}

VkResult makeBuffer(Context& c, VkDeviceSize size, VkBufferUsageFlags usage, VkMemoryPropertyFlags props,
                    VkBuffer& buffer, VkDeviceMemory& memory) {
  VkBufferCreateInfo ci{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  ci.size = size;
  ci.usage = usage;
  VkResult r = vkCreateBuffer(c.desc.device, &ci, c.desc.allocator, &buffer);
  if (r != VK_SUCCESS) return r;
  VkMemoryRequirements req{};
  vkGetBufferMemoryRequirements(c.desc.device, buffer, &req);
  VkMemoryAllocateInfo ai{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  ai.allocationSize = req.size;
  ai.memoryTypeIndex = memoryType(c, req.memoryTypeBits, props);
  if (ai.memoryTypeIndex == UINT32_MAX) return VK_ERROR_OUT_OF_DEVICE_MEMORY;
  r = vkAllocateMemory(c.desc.device, &ai, c.desc.allocator, &memory);
  if (r != VK_SUCCESS) return r;
  return vkBindBufferMemory(c.desc.device, buffer, memory, 0);
}

Result createObjects(Context& c) {
  const VkDevice dev = c.desc.device;
  c.cmdPushDescriptorSet =
      reinterpret_cast<PFN_vkCmdPushDescriptorSetKHR>(vkGetDeviceProcAddr(dev, "vkCmdPushDescriptorSetKHR"));
  if (!c.cmdPushDescriptorSet) {
    c.message(Result::UnsupportedDevice, "VK_KHR_push_descriptor is not enabled on ContextDesc.device");
    return Result::UnsupportedDevice;
  }
  VkSamplerCreateInfo si{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
  si.addressModeU = si.addressModeV = si.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
  si.maxLod = 0.0f;
  VkResult r = vkCreateSampler(dev, &si, c.desc.allocator, &c.nearest);
  si.magFilter = si.minFilter = VK_FILTER_LINEAR;
  if (r == VK_SUCCESS) r = vkCreateSampler(dev, &si, c.desc.allocator, &c.linear);
  if (r != VK_SUCCESS) return fromVk(r);

  using namespace shader;
  // Intermediates, sized for the maxima, in one buffer.
  const VkDeviceSize align = std::max<VkDeviceSize>(c.properties.limits.minStorageBufferOffsetAlignment, 16);
  const VkDeviceSize pixels = VkDeviceSize(c.desc.maxInputWidth) * c.desc.maxInputHeight;
  const VkDeviceSize tilesX = (c.desc.maxInputWidth + LUSTER_TILE - 1) / LUSTER_TILE;
  const VkDeviceSize tilesY = (c.desc.maxInputHeight + LUSTER_TILE - 1) / LUSTER_TILE;
  VkDeviceSize at = 0;
  auto place = [&](Range& rg, VkDeviceSize bytes) {
    rg.offset = at;
    rg.size = bytes;
    at = alignUp(at + bytes, align);
  };
  place(c.disp, pixels * 4);
  place(c.weight, pixels * 4);
  place(c.wbar, pixels * 4);  // two int16 per pixel (LUSTER_WBAR_SCALE)
  place(c.tileMinMax, VkDeviceSize(luster_minmax_half(uint32_t(tilesX), uint32_t(tilesY))) * 2 * 4);
  place(c.tileRange, tilesX * tilesY * 16);
  place(c.constraints, LUSTER_MAX_CONSTRAINTS * 16);
  place(c.firstPersonTiles, tilesX * tilesY * 4);
  // Every binding must fit the device's storage-buffer range (the largest per-pixel ones hold 4
  // bytes per input pixel), and the one allocation its allocation limit: refuse clearly instead of letting
  // a dispatch fail later.
  VkPhysicalDeviceMaintenance3Properties m3{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_MAINTENANCE_3_PROPERTIES};
  VkPhysicalDeviceProperties2 p2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2};
  p2.pNext = &m3;
  vkGetPhysicalDeviceProperties2(c.desc.physicalDevice, &p2);
  if (c.wbar.size > c.properties.limits.maxStorageBufferRange || at > m3.maxMemoryAllocationSize) {
    c.message(Result::InvalidArgument,
              "ContextDesc.maxInputWidth x maxInputHeight needs intermediates of " + std::to_string(at) +
                  " bytes (one binding of " + std::to_string(c.wbar.size) +
                  "), beyond this device's maxStorageBufferRange (" +
                  std::to_string(c.properties.limits.maxStorageBufferRange) + ") or maxMemoryAllocationSize");
    return Result::InvalidArgument;
  }
  r = makeBuffer(
      c, at, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
      VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT, c.buffer, c.memory);
  if (r != VK_SUCCESS) {
    c.message(fromVk(r), "allocating the intermediate buffer (" + std::to_string(at) + " bytes) failed");
    return fromVk(r);
  }
  c.statsStride = alignUp(LUSTER_STAT_COUNT * 4, align);
  r = makeBuffer(c, c.statsStride * c.desc.maxFramesInFlight,
                 VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                 VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT, c.statsBuffer,
                 c.statsMemory);
  if (r == VK_SUCCESS)
    r = vkMapMemory(dev, c.statsMemory, 0, VK_WHOLE_SIZE, 0, reinterpret_cast<void**>(&c.statsMapped));
  if (r != VK_SUCCESS) return fromVk(r);
  for (VkDeviceSize i = 0; i < c.statsStride / 4 * c.desc.maxFramesInFlight; ++i) c.statsMapped[i] = 0;
  return createPipelines(c);
}

// ContextDesc::preparePixelsPerInvocation = 0: on a CPU implementation as many pixels as make the
// 8 x (8 / run) workgroup one subgroup (8 on lavapipe's 8-lane subgroups, 4 on 16-lane ones), so
// that a tile takes one subgroup reduction and one set of atomics and each pixel one normal fetch;
// 1 (the 8 x 8 tile) on GPUs.
// `props` are the device's, already read by createContext; only a CPU device asks for its subgroup size.
uint32_t defaultPrepareRun(VkPhysicalDevice device, const VkPhysicalDeviceProperties& props) {
  if (props.deviceType != VK_PHYSICAL_DEVICE_TYPE_CPU) return 1;
  VkPhysicalDeviceVulkan11Properties p11{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_1_PROPERTIES};
  VkPhysicalDeviceProperties2 p2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2};
  p2.pNext = &p11;
  vkGetPhysicalDeviceProperties2(device, &p2);
  uint32_t run = 8;  // 64 / subgroupSize, a power of two in 1..8
  while (run > 1 && run * p11.subgroupSize > shader::LUSTER_TILE * shader::LUSTER_TILE) run /= 2;
  return run;
}

}  // namespace

uint32_t version() { return LUSTER_VERSION_MAJOR * 10000u + LUSTER_VERSION_MINOR * 100u + LUSTER_VERSION_PATCH; }

const char* toString(Result r) {
  switch (r) {
    case Result::Success:
      return "Success";
    case Result::InvalidArgument:
      return "InvalidArgument";
    case Result::UnsupportedFormat:
      return "UnsupportedFormat";
    case Result::UnsupportedDevice:
      return "UnsupportedDevice";
    case Result::OutOfDeviceMemory:
      return "OutOfDeviceMemory";
    case Result::VulkanError:
      return "VulkanError";
  }
  return "Unknown";
}

Result createContext(const ContextDesc& desc, Context** out) {
  if (!out) return Result::InvalidArgument;
  *out = nullptr;
  std::string error;
  Result r = validateContextDesc(desc, error);
  if (r != Result::Success) {
    if (desc.onMessage) desc.onMessage(r, error.c_str(), desc.messageUser);
    return r;
  }
  VkPhysicalDeviceProperties props{};
  vkGetPhysicalDeviceProperties(desc.physicalDevice, &props);
  if (props.apiVersion < VK_API_VERSION_1_3) {
    if (desc.onMessage)
      desc.onMessage(Result::UnsupportedDevice, "the device does not support Vulkan 1.3", desc.messageUser);
    return Result::UnsupportedDevice;
  }
  Context* c = new (std::nothrow) Context();
  if (!c) return Result::OutOfDeviceMemory;
  c->desc = desc;
  c->properties = props;
  c->prepareRun = desc.preparePixelsPerInvocation != 0 ? desc.preparePixelsPerInvocation
                                                       : defaultPrepareRun(desc.physicalDevice, props);
  r = createObjects(*c);
  if (r != Result::Success) {
    destroyContext(c);
    return r;
  }
  *out = c;
  return Result::Success;
}

void destroyContext(Context* c) {
  if (!c) return;
  const VkDevice dev = c->desc.device;
  const VkAllocationCallbacks* a = c->desc.allocator;
  destroyPipelines(*c);
  vkDestroySampler(dev, c->nearest, a);
  vkDestroySampler(dev, c->linear, a);
  vkDestroyBuffer(dev, c->buffer, a);
  vkFreeMemory(dev, c->memory, a);
  vkDestroyBuffer(dev, c->statsBuffer, a);
  vkFreeMemory(dev, c->statsMemory, a);
  delete c;
}

Result readStatistics(const Context* c, uint32_t frameSlot, Statistics* out) {
  if (!c || !out || frameSlot >= c->desc.maxFramesInFlight) return Result::InvalidArgument;
  if (!c->desc.statistics) {
    *out = Statistics{};
    c->message(Result::InvalidArgument,
               "readStatistics: no statistics are counted, the context was created with ContextDesc.statistics = "
               "false (clampedDisparity, nonFinite, holesLeft, holesRight and outOfRange are unavailable)");
    return Result::InvalidArgument;
  }
  using namespace shader;
  const uint32_t* s = c->statsMapped + frameSlot * (c->statsStride / 4);
  out->clampedDisparity = s[LUSTER_STAT_CLAMPED];
  out->nonFinite = s[LUSTER_STAT_NONFINITE];
  out->holesLeft = s[LUSTER_STAT_HOLES_LEFT];
  out->holesRight = s[LUSTER_STAT_HOLES_RIGHT];
  out->outOfRange = s[LUSTER_STAT_OUT_OF_RANGE];
  return Result::Success;
}

Result readStatistics(const Context* c, Statistics* out) { return readStatistics(c, 0, out); }

}  // namespace luster
