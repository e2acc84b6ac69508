// Context creation: samplers, push-descriptor layouts, pipelines and the intermediate buffers.
#include "internal.h"

#include "prepare.comp.spv.h"
#include "reproject.comp.spv.h"
#include "tiles.comp.spv.h"
#include "warpmap.comp.spv.h"

#include <new>

namespace luster {
namespace {

Result createVariantPipelines(Context& c, const VariantDesc* variants, uint32_t count);  // below

VkDeviceSize alignUp(VkDeviceSize v, VkDeviceSize a) { return (v + a - 1) / a * a; }

Result fromVk(VkResult r) {
  if (r == VK_ERROR_OUT_OF_DEVICE_MEMORY || r == VK_ERROR_OUT_OF_HOST_MEMORY) return Result::OutOfDeviceMemory;
  return r == VK_SUCCESS ? Result::Success : Result::VulkanError;
}

struct Binding {
  uint32_t binding;
  VkDescriptorType type;
  const VkSampler* sampler;  // immutable sampler for combined image samplers
};

VkResult makeLayout(Context& c, std::initializer_list<Binding> bindings, uint32_t pushBytes,
                    VkDescriptorSetLayout& setLayout, VkPipelineLayout& pipeLayout) {
  std::vector<VkDescriptorSetLayoutBinding> b;
  for (const Binding& x : bindings) {
    VkDescriptorSetLayoutBinding l{};
    l.binding = x.binding;
    l.descriptorType = x.type;
    l.descriptorCount = 1;
    l.stageFlags = VK_SHADER_STAGE_COMPUTE_BIT;
    l.pImmutableSamplers = x.sampler;
    b.push_back(l);
  }
  VkDescriptorSetLayoutCreateInfo ci{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  ci.flags = VK_DESCRIPTOR_SET_LAYOUT_CREATE_PUSH_DESCRIPTOR_BIT_KHR;
  ci.bindingCount = uint32_t(b.size());
  ci.pBindings = b.data();
  VkResult r = vkCreateDescriptorSetLayout(c.desc.device, &ci, c.desc.allocator, &setLayout);
  if (r != VK_SUCCESS) return r;
  VkPushConstantRange range{VK_SHADER_STAGE_COMPUTE_BIT, 0, pushBytes};
  VkPipelineLayoutCreateInfo pci{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  pci.setLayoutCount = 1;
  pci.pSetLayouts = &setLayout;
  pci.pushConstantRangeCount = 1;
  pci.pPushConstantRanges = &range;
  return vkCreatePipelineLayout(c.desc.device, &pci, c.desc.allocator, &pipeLayout);
}

VkResult makeModule(Context& c, const uint32_t* code, size_t bytes, VkShaderModule& out) {
  VkShaderModuleCreateInfo ci{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  ci.codeSize = bytes;
  ci.pCode = code;
  return vkCreateShaderModule(c.desc.device, &ci, c.desc.allocator, &out);
}

VkPipeline makePipeline(Context& c, VkShaderModule module, VkPipelineLayout layout,
                        const std::vector<std::pair<uint32_t, uint32_t>>& spec) {
  std::vector<VkSpecializationMapEntry> entries;
  std::vector<uint32_t> data;
  for (const auto& [id, value] : spec) {
    entries.push_back({id, uint32_t(data.size() * sizeof(uint32_t)), sizeof(uint32_t)});
    data.push_back(value);
  }
  VkSpecializationInfo si{uint32_t(entries.size()), entries.data(), data.size() * sizeof(uint32_t), data.data()};
  VkComputePipelineCreateInfo ci{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
  ci.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
  ci.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
  ci.stage.module = module;
  ci.stage.pName = "main";
  ci.stage.pSpecializationInfo = entries.empty() ? nullptr : &si;
  ci.layout = layout;
  VkPipeline p = VK_NULL_HANDLE;
  if (vkCreateComputePipelines(c.desc.device, VK_NULL_HANDLE, 1, &ci, c.desc.allocator, &p) != VK_SUCCESS) {
    return VK_NULL_HANDLE;
  }
  return p;
}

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
  const VkDescriptorType SMP = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, BUF = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
                         IMG = VK_DESCRIPTOR_TYPE_STORAGE_IMAGE;
  const VkSampler* N = &c.nearest;
  const VkSampler* L = &c.linear;
  r = makeLayout(c,
                 {{LUSTER_BIND_PREPARE_DEPTH, SMP, N},
                  {LUSTER_BIND_PREPARE_NORMAL, SMP, N},
                  {LUSTER_BIND_PREPARE_DISP, BUF, nullptr},
                  {LUSTER_BIND_PREPARE_WEIGHT, BUF, nullptr},
                  {LUSTER_BIND_PREPARE_TILES, BUF, nullptr},
                  {LUSTER_BIND_PREPARE_STATS, BUF, nullptr},
                  {LUSTER_BIND_PREPARE_CONSTRAINTS, BUF, nullptr},
                  {LUSTER_BIND_PREPARE_DEBUG, BUF, nullptr},
                  {LUSTER_BIND_PREPARE_ROUGHNESS, SMP, N},
                  {LUSTER_BIND_PREPARE_FP_MASK, SMP, N},
                  {LUSTER_BIND_PREPARE_FP_TILES, BUF, nullptr}},
                 sizeof(LusterPrepareParams), c.prepareLayout, c.preparePipeLayout);
  if (r == VK_SUCCESS)
    r = makeLayout(c,
                   {{LUSTER_BIND_WARP_WEIGHT, BUF, nullptr},
                    {LUSTER_BIND_WARP_WBAR, BUF, nullptr},
                    {LUSTER_BIND_WARP_DEBUG, BUF, nullptr}},
                   sizeof(LusterWarpParams), c.warpLayout, c.warpPipeLayout);
  if (r == VK_SUCCESS)
    r = makeLayout(c,
                   {{LUSTER_BIND_TILES_MINMAX, BUF, nullptr},
                    {LUSTER_BIND_TILES_RANGE, BUF, nullptr},
                    {LUSTER_BIND_TILES_FP, BUF, nullptr}},
                   sizeof(LusterTilesParams), c.tilesLayout, c.tilesPipeLayout);
  if (r == VK_SUCCESS)
    r = makeLayout(c,
                   {{LUSTER_BIND_REPRO_DEPTH, SMP, N},
                    {LUSTER_BIND_REPRO_NORMAL, SMP, N},
                    {LUSTER_BIND_REPRO_DIFFUSE, SMP, L},
                    {LUSTER_BIND_REPRO_SPECULAR, SMP, L},
                    {LUSTER_BIND_REPRO_DISP, BUF, nullptr},
                    {LUSTER_BIND_REPRO_WBAR, BUF, nullptr},
                    {LUSTER_BIND_REPRO_RANGE, BUF, nullptr},
                    {LUSTER_BIND_REPRO_STATS, BUF, nullptr},
                    {LUSTER_BIND_REPRO_OUT0, IMG, nullptr},
                    {LUSTER_BIND_REPRO_OUT1, IMG, nullptr},
                    {LUSTER_BIND_REPRO_OUT2, IMG, nullptr},
                    {LUSTER_BIND_REPRO_OUT3, IMG, nullptr},
                    {LUSTER_BIND_REPRO_DEBUG, BUF, nullptr},
                    {LUSTER_BIND_REPRO_DEPTH_OUT_L, IMG, nullptr},
                    {LUSTER_BIND_REPRO_DEPTH_OUT_R, IMG, nullptr}},
                   sizeof(LusterReprojectParams), c.reprojectLayout, c.reprojectPipeLayout);
  if (r == VK_SUCCESS) r = makeModule(c, luster_spv_prepare_comp, sizeof(luster_spv_prepare_comp), c.prepareModule);
  if (r == VK_SUCCESS) r = makeModule(c, luster_spv_warpmap_comp, sizeof(luster_spv_warpmap_comp), c.warpModule);
  if (r == VK_SUCCESS) r = makeModule(c, luster_spv_tiles_comp, sizeof(luster_spv_tiles_comp), c.tilesModule);
  if (r == VK_SUCCESS)
    r = makeModule(c, luster_spv_reproject_comp, sizeof(luster_spv_reproject_comp), c.reprojectModule);
  if (r != VK_SUCCESS) return fromVk(r);

  const uint32_t enc = uint32_t(c.desc.normalEncoding);
  for (uint32_t dbg = 0; dbg < 2; ++dbg) {
    for (uint32_t weights = 0; weights < 2; ++weights) {
      // w_g and w_z are spec constants: frames without a roughness input or without the fade run
      // the pipeline without them (the same code as before the terms existed).
      const uint32_t roughVariants = weights != 0 && c.desc.roughnessFormat != VK_FORMAT_UNDEFINED ? 2 : 1;
      const uint32_t fadeVariants = weights != 0 ? 2 : 1;
      const uint32_t fpVariants = c.desc.firstPersonMaskFormat != VK_FORMAT_UNDEFINED ? 2 : 1;
      for (uint32_t rough = 0; rough < roughVariants; ++rough) {
        for (uint32_t fade = 0; fade < fadeVariants; ++fade) {
          for (uint32_t fp = 0; fp < fpVariants; ++fp) {
            VkPipeline& pipe = c.prepare[weights][dbg][rough][fade][fp];
            pipe = makePipeline(c, c.prepareModule, c.preparePipeLayout,
                                {{LUSTER_SPEC_NORMAL_ENCODING, enc},
                                 {LUSTER_SPEC_DEBUG, dbg},
                                 {LUSTER_SPEC_WEIGHTS, weights},
                                 {LUSTER_SPEC_ROUGHNESS, rough},
                                 {LUSTER_SPEC_FADE, fade},
                                 {LUSTER_SPEC_FIRST_PERSON, fp},
                                 {LUSTER_SPEC_STATS, c.desc.statistics ? 1u : 0u}});
            if (!pipe) return Result::VulkanError;
          }
        }
      }
    }
    c.warp[dbg] = makePipeline(c, c.warpModule, c.warpPipeLayout, {{LUSTER_SPEC_DEBUG, dbg}});
    if (!c.warp[dbg]) return Result::VulkanError;
  }
  c.tiles = makePipeline(c, c.tilesModule, c.tilesPipeLayout, {});
  if (!c.tiles) return Result::VulkanError;
  if (c.desc.firstPersonMaskFormat != VK_FORMAT_UNDEFINED) {
    c.tilesFirstPerson = makePipeline(c, c.tilesModule, c.tilesPipeLayout, {{LUSTER_SPEC_FIRST_PERSON, 1u}});
    if (!c.tilesFirstPerson) return Result::VulkanError;
  }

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
  if (c.desc.variantCount == 0) {
    const VariantDesc defaults;
    return createVariantPipelines(c, &defaults, 1);
  }
  return createVariantPipelines(c, c.desc.variants, c.desc.variantCount);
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

ReprojectKey reprojectKey(const VariantDesc& v, bool identity, bool firstPerson) {
  using namespace shader;
  const bool floor = v.mode == DibrMode::CopyFloor;
  const bool micro = v.specularMode == SpecularMode::Microdisparity && !floor;
  // A copy floor ignores the rig; every other mode has an interaxial = 0 twin that copies.
  const uint32_t mode = identity && !floor ? LUSTER_MODE_IDENTITY : uint32_t(v.mode);
  const uint32_t steps = mode == LUSTER_MODE_SEARCH ? v.searchSteps : 1u;
  // Only the modes that read disparities have a first-person twin.
  const bool layered = firstPerson && mode != LUSTER_MODE_IDENTITY && mode != LUSTER_MODE_COPY_FLOOR;
  ReprojectKey k{
      mode, steps, v.supersample, uint32_t(v.form), uint32_t(v.encoding), micro ? 1u : 0u, v.debugMaps ? 1u : 0u};
  k.firstPerson = layered ? 1u : 0u;
  return k;
}

VkPipeline findReprojectPipeline(const Context& c, const ReprojectKey& k) {
  for (const auto& [key, pipe] : c.reproject) {
    if (key == k) return pipe;
  }
  return VK_NULL_HANDLE;
}

namespace {

Result createReprojectPipeline(Context& c, const ReprojectKey& k) {
  if (findReprojectPipeline(c, k)) return Result::Success;
  using namespace shader;
  VkPipeline p = makePipeline(c, c.reprojectModule, c.reprojectPipeLayout,
                              {{LUSTER_SPEC_MODE, k.mode},
                               {LUSTER_SPEC_SEARCH_STEPS, k.steps},
                               {LUSTER_SPEC_SUPERSAMPLE, k.supersample},
                               {LUSTER_SPEC_OUTPUT_FORM, k.form},
                               {LUSTER_SPEC_ENCODING, k.encoding},
                               {LUSTER_SPEC_MICRODISPARITY, k.micro},
                               {LUSTER_SPEC_NORMAL_ENCODING, uint32_t(c.desc.normalEncoding)},
                               {LUSTER_SPEC_DEBUG, k.debug},
                               // A context-wide choice: without a declared depth output no pipeline writes one.
                               {LUSTER_SPEC_DEPTH_OUTPUT, c.desc.depthOutputFormat != VK_FORMAT_UNDEFINED ? 1u : 0u},
                               {LUSTER_SPEC_FIRST_PERSON, k.firstPerson},
                               {LUSTER_SPEC_STATS, c.desc.statistics ? 1u : 0u}});
  if (!p) {
    c.message(Result::VulkanError, "creating a reproject pipeline variant failed");
    return Result::VulkanError;
  }
  c.reproject.emplace_back(k, p);
  return Result::Success;
}

Result createVariantPipelines(Context& c, const VariantDesc* variants, uint32_t count) {
  for (uint32_t i = 0; i < count; ++i) {
    for (bool identity : {false, true}) {
      for (bool fp : {false, true}) {
        if (fp && c.desc.firstPersonMaskFormat == VK_FORMAT_UNDEFINED) continue;
        const Result r = createReprojectPipeline(c, reprojectKey(variants[i], identity, fp));
        if (r != Result::Success) return r;
      }
    }
  }
  return Result::Success;
}

}  // namespace

Result createVariants(Context* c, const VariantDesc* variants, uint32_t count) {
  if (!c || (count > 0 && !variants)) return Result::InvalidArgument;
  for (uint32_t i = 0; i < count; ++i) {
    std::string why;
    if (!validVariant(variants[i], why)) {
      c->message(Result::InvalidArgument, "createVariants: variants[" + std::to_string(i) + "]" + why);
      return Result::InvalidArgument;
    }
  }
  return createVariantPipelines(*c, variants, count);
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
  for (auto& [key, pipe] : c->reproject) vkDestroyPipeline(dev, pipe, a);
  for (auto& byWeights : c->prepare)
    for (auto& byDebug : byWeights)
      for (auto& byRough : byDebug)
        for (auto& byFade : byRough)
          for (VkPipeline p : byFade) vkDestroyPipeline(dev, p, a);  // null handles are ignored
  for (VkPipeline p : {c->warp[0], c->warp[1], c->tiles, c->tilesFirstPerson}) vkDestroyPipeline(dev, p, a);
  for (VkShaderModule m : {c->prepareModule, c->warpModule, c->tilesModule, c->reprojectModule})
    vkDestroyShaderModule(dev, m, a);
  for (VkPipelineLayout l : {c->preparePipeLayout, c->warpPipeLayout, c->tilesPipeLayout, c->reprojectPipeLayout})
    vkDestroyPipelineLayout(dev, l, a);
  for (VkDescriptorSetLayout l : {c->prepareLayout, c->warpLayout, c->tilesLayout, c->reprojectLayout})
    vkDestroyDescriptorSetLayout(dev, l, a);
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
