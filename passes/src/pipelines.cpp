// Pipeline creation: push-descriptor layouts, shader modules and every pipeline a dispatch can bind
// (prepare, warpmap, tiles, and reproject for each declared variant and its twins).
#include "internal.h"

#include "prepare.comp.spv.h"
#include "reproject.comp.spv.h"
#include "tiles.comp.spv.h"
#include "warpmap.comp.spv.h"

namespace luster {
namespace {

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

VkResult makeLayouts(Context& c) {
  using namespace shader;
  const VkDescriptorType SMP = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, BUF = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
                         IMG = VK_DESCRIPTOR_TYPE_STORAGE_IMAGE;
  const VkSampler* N = &c.nearest;
  const VkSampler* L = &c.linear;
  VkResult r = makeLayout(c,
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
  return r;
}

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

}  // namespace

Result createPipelines(Context& c) {
  using namespace shader;
  const VkResult r = makeLayouts(c);
  if (r != VK_SUCCESS) return fromVk(r);

  const uint32_t enc = uint32_t(c.desc.normalEncoding);
  for (uint32_t dbg = 0; dbg < 2; ++dbg) {
    for (uint32_t weights = 0; weights < 2; ++weights) {
      // w_g and w_z are spec constants: frames without a roughness input or without the fade run
      // the pipeline without them (the same code as before the terms existed). b = 0 frames, which
      // run prepare only for w, take the twin without the tile bounds (LUSTER_SPEC_TILE_BOUNDS 0).
      const uint32_t roughVariants = weights != 0 && c.desc.roughnessFormat != VK_FORMAT_UNDEFINED ? 2 : 1;
      const uint32_t fadeVariants = weights != 0 ? 2 : 1;
      const uint32_t fpVariants = c.desc.firstPersonMaskFormat != VK_FORMAT_UNDEFINED ? 2 : 1;
      for (uint32_t bounds = weights != 0 ? 0 : 1; bounds < 2; ++bounds) {
        for (uint32_t rough = 0; rough < roughVariants; ++rough) {
          for (uint32_t fade = 0; fade < fadeVariants; ++fade) {
            for (uint32_t fp = 0; fp < fpVariants; ++fp) {
              VkPipeline& pipe = c.prepare[bounds][weights][dbg][rough][fade][fp];
              pipe = makePipeline(c, c.prepareModule, c.preparePipeLayout,
                                  {{LUSTER_SPEC_NORMAL_ENCODING, enc},
                                   {LUSTER_SPEC_DEBUG, dbg},
                                   {LUSTER_SPEC_WEIGHTS, weights},
                                   {LUSTER_SPEC_ROUGHNESS, rough},
                                   {LUSTER_SPEC_FADE, fade},
                                   {LUSTER_SPEC_FIRST_PERSON, fp},
                                   {LUSTER_SPEC_STATS, c.desc.statistics ? 1u : 0u},
                                   {LUSTER_SPEC_TILE_BOUNDS, bounds},
                                   {LUSTER_SPEC_PREPARE_WG_Y, LUSTER_TILE / c.prepareRun}});
              if (!pipe) return Result::VulkanError;
            }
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
  if (c.desc.variantCount == 0) {
    const VariantDesc defaults;
    return createVariantPipelines(c, &defaults, 1);
  }
  return createVariantPipelines(c, c.desc.variants, c.desc.variantCount);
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

void destroyPipelines(Context& c) {
  const VkDevice dev = c.desc.device;
  const VkAllocationCallbacks* a = c.desc.allocator;
  for (auto& [key, pipe] : c.reproject) vkDestroyPipeline(dev, pipe, a);
  for (auto& byBounds : c.prepare)
    for (auto& byWeights : byBounds)
      for (auto& byDebug : byWeights)
        for (auto& byRough : byDebug)
          for (auto& byFade : byRough)
            for (VkPipeline p : byFade) vkDestroyPipeline(dev, p, a);  // null handles are ignored
  for (VkPipeline p : {c.warp[0], c.warp[1], c.tiles, c.tilesFirstPerson}) vkDestroyPipeline(dev, p, a);
  for (VkShaderModule m : {c.prepareModule, c.warpModule, c.tilesModule, c.reprojectModule})
    vkDestroyShaderModule(dev, m, a);
  for (VkPipelineLayout l : {c.preparePipeLayout, c.warpPipeLayout, c.tilesPipeLayout, c.reprojectPipeLayout})
    vkDestroyPipelineLayout(dev, l, a);
  for (VkDescriptorSetLayout l : {c.prepareLayout, c.warpLayout, c.tilesLayout, c.reprojectLayout})
    vkDestroyDescriptorSetLayout(dev, l, a);
}

}  // namespace luster
