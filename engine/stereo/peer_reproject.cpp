// Luster engine: the peers' two compute passes (see peer_reproject.h).
#include "stereo/peer_reproject.h"

#include "engine/engine_shared.h"
#include "peer_range.comp.spv.h"
#include "peer_reproject.comp.spv.h"
#include "stereo/peer_reference.h"

#include <cstddef>
#include <cstring>

namespace luster::engine {
namespace {

using shader::LusterEngPeerParams;

static_assert(sizeof(LusterEngPeerParams) == 32, "LusterEngPeerParams: 8 scalars, no padding (GLSL std430)");
static_assert(offsetof(LusterEngPeerParams, qScale) == 8 && offsetof(LusterEngPeerParams, maxDisparity) == 28,
              "LusterEngPeerParams layout must match peer_core.glsl");
static_assert(uint32_t(PeerKind::CryEngine) == shader::LUSTER_ENG_PEER_CRYENGINE &&
                  uint32_t(PeerKind::Insomniac16) == shader::LUSTER_ENG_PEER_INSOMNIAC,
              "PeerKind values are the shader's kinds");
static_assert(shader::LUSTER_ENG_BIND_PEER_DEPTH == 0 && shader::LUSTER_ENG_BIND_PEER_SPECULAR_R == 3 &&
                  shader::LUSTER_ENG_BIND_PEER_RANGE == 4 && shader::LUSTER_ENG_BIND_PEER_OUT0 == 5 &&
                  shader::LUSTER_ENG_BIND_PEER_OUT3 == 8,
              "record() writes bindings 0-3 as samplers, 4 as the range buffer, 5-8 as the outputs");
constexpr uint32_t kKinds = shader::LUSTER_ENG_PEER_KIND_COUNT;
constexpr VkDeviceSize kRangeBytes = 2 * sizeof(uint32_t);

VkShaderModule makeModule(VkDevice d, const uint32_t* code, size_t bytes) {
  VkShaderModuleCreateInfo mci{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  mci.codeSize = bytes;
  mci.pCode = code;
  VkShaderModule m = VK_NULL_HANDLE;
  return vkCreateShaderModule(d, &mci, nullptr, &m) == VK_SUCCESS ? m : VK_NULL_HANDLE;
}

}  // namespace

struct PeerReprojectPass::Impl {
  Device* device = nullptr;
  PFN_vkCmdPushDescriptorSetKHR pushDescriptorSet = nullptr;
  VkSampler sampler = VK_NULL_HANDLE;  // nearest: every read is a texelFetch
  VkDescriptorSetLayout rangeSetLayout = VK_NULL_HANDLE, peerSetLayout = VK_NULL_HANDLE;
  VkPipelineLayout rangeLayout = VK_NULL_HANDLE, peerLayout = VK_NULL_HANDLE;
  VkPipeline rangePipeline = VK_NULL_HANDLE;
  VkPipeline peerPipelines[kKinds][2] = {};  // [kind][stereoPair]
  Buffer range;                              // uint[2]: ordered min, max disparity of the frame
  bool rangeUsed = false;

  ~Impl() {
    VkDevice d = device->device();
    for (auto& byKind : peerPipelines)
      for (VkPipeline p : byKind)
        if (p) vkDestroyPipeline(d, p, nullptr);
    if (rangePipeline) vkDestroyPipeline(d, rangePipeline, nullptr);
    if (rangeLayout) vkDestroyPipelineLayout(d, rangeLayout, nullptr);
    if (peerLayout) vkDestroyPipelineLayout(d, peerLayout, nullptr);
    if (rangeSetLayout) vkDestroyDescriptorSetLayout(d, rangeSetLayout, nullptr);
    if (peerSetLayout) vkDestroyDescriptorSetLayout(d, peerSetLayout, nullptr);
    if (sampler) vkDestroySampler(d, sampler, nullptr);
    destroyBuffer(*device, range);
  }

  bool makeLayout(const VkDescriptorSetLayoutBinding* b, uint32_t n, VkDescriptorSetLayout& set,
                  VkPipelineLayout& layout) const {
    return createPushDescriptorLayout(device->device(), b, n, VK_SHADER_STAGE_COMPUTE_BIT, sizeof(LusterEngPeerParams),
                                      set, layout);
  }

  VkPipeline makePipeline(VkShaderModule module, VkPipelineLayout layout, const VkSpecializationInfo* spec) const {
    VkComputePipelineCreateInfo ci{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
    ci.stage.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO;
    ci.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
    ci.stage.module = module;
    ci.stage.pName = "main";
    ci.stage.pSpecializationInfo = spec;
    ci.layout = layout;
    VkPipeline p = VK_NULL_HANDLE;
    return vkCreateComputePipelines(device->device(), VK_NULL_HANDLE, 1, &ci, nullptr, &p) == VK_SUCCESS
               ? p
               : VK_NULL_HANDLE;
  }

  bool build(std::string& error) {
    VkDevice d = device->device();
    pushDescriptorSet = loadPushDescriptorSet(*device, error);
    if (!pushDescriptorSet) return false;
    VkSamplerCreateInfo sci{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    sci.magFilter = sci.minFilter = VK_FILTER_NEAREST;
    sci.addressModeU = sci.addressModeV = sci.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    if (vkCreateSampler(d, &sci, nullptr, &sampler) != VK_SUCCESS) {
      error = "vkCreateSampler failed (peer passes).";
      return false;
    }
    const VkShaderStageFlags cs = VK_SHADER_STAGE_COMPUTE_BIT;
    const VkDescriptorSetLayoutBinding rb[2] = {
        {shader::LUSTER_ENG_BIND_RANGE_DEPTH, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, cs, nullptr},
        {shader::LUSTER_ENG_BIND_RANGE_OUT, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, cs, nullptr},
    };
    VkDescriptorSetLayoutBinding pb[9] = {};
    for (uint32_t i = 0; i < 9; ++i) {
      const VkDescriptorType t = i < shader::LUSTER_ENG_BIND_PEER_RANGE    ? VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER
                                 : i == shader::LUSTER_ENG_BIND_PEER_RANGE ? VK_DESCRIPTOR_TYPE_STORAGE_BUFFER
                                                                           : VK_DESCRIPTOR_TYPE_STORAGE_IMAGE;
      pb[i] = {i, t, 1, cs, nullptr};
    }
    if (!makeLayout(rb, 2, rangeSetLayout, rangeLayout) || !makeLayout(pb, 9, peerSetLayout, peerLayout)) {
      error = "Creating the peer passes' layouts failed.";
      return false;
    }
    VkShaderModule rm = makeModule(d, luster_spv_peer_range_comp, sizeof(luster_spv_peer_range_comp));
    VkShaderModule pm = makeModule(d, luster_spv_peer_reproject_comp, sizeof(luster_spv_peer_reproject_comp));
    bool ok = rm && pm;
    if (ok) rangePipeline = makePipeline(rm, rangeLayout, nullptr);
    ok = ok && rangePipeline;
    for (uint32_t k = 0; ok && k < kKinds; ++k) {
      for (uint32_t pair = 0; ok && pair < 2; ++pair) {
        const uint32_t values[2] = {k, pair};
        const VkSpecializationMapEntry entries[2] = {{shader::LUSTER_ENG_SPEC_PEER_KIND, 0, 4},
                                                     {shader::LUSTER_ENG_SPEC_PEER_PAIR, 4, 4}};
        const VkSpecializationInfo spec{2, entries, sizeof(values), values};
        peerPipelines[k][pair] = makePipeline(pm, peerLayout, &spec);
        ok = peerPipelines[k][pair] != VK_NULL_HANDLE;
      }
    }
    if (rm) vkDestroyShaderModule(d, rm, nullptr);
    if (pm) vkDestroyShaderModule(d, pm, nullptr);
    if (!ok) {
      error = "Creating the peer passes' shader modules or pipelines failed.";
      return false;
    }
    range = createBuffer(*device, kRangeBytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                         false);
    if (!range.buffer) {
      error = "Creating the peer range buffer failed.";
      return false;
    }
    return true;
  }
};

std::unique_ptr<PeerReprojectPass> PeerReprojectPass::create(Device& device, std::string& error) {
  std::unique_ptr<PeerReprojectPass> p(new PeerReprojectPass());
  p->impl_ = std::make_unique<Impl>();
  p->impl_->device = &device;
  if (!p->impl_->build(error)) return nullptr;
  return p;
}

PeerReprojectPass::~PeerReprojectPass() = default;

bool PeerReprojectPass::record(VkCommandBuffer cmd, const PeerDispatch& pd, std::string& error) {
  Impl& m = *impl_;
  if (pd.width == 0 || pd.height == 0) {
    error = "peer dispatch: width and height must be > 0";
    return false;
  }
  const uint32_t outs = pd.stereoPair ? 2u : 4u;
  bool viewsOk = pd.depth.view && pd.diffuse.view && pd.specular[0].view && pd.specular[1].view;
  for (uint32_t i = 0; i < outs; ++i) viewsOk = viewsOk && pd.outputs[i];
  if (!viewsOk) {
    error = "peer dispatch: an input view (depth, diffuse, specular L/R) or one of its " + std::to_string(outs) +
            " output views is null";
    return false;
  }
  if (uint32_t(pd.kind) >= kKinds) {
    error = "peer dispatch: unknown PeerKind " + std::to_string(uint32_t(pd.kind));
    return false;
  }
  PeerConstants k;
  if (!derivePeerConstants(pd.projection, pd.depthConvention, pd.rig, pd.maxDisparityPx, pd.width, k, error)) {
    error = "peer dispatch: " + error;
    return false;
  }
  LusterEngPeerParams params{int(pd.width), int(pd.height), k.qScale,        k.qBias,
                             k.qFar,        k.dispScale,    k.qZeroParallax, k.maxDisparity};

  auto stamp = [&](uint32_t i) {
    if (pd.timestamps)
      vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, pd.timestamps, pd.firstTimestamp + i);
  };
  stamp(0);
  // The range buffer: after the previous frame's reads, cleared to (+max, 0) in ordered encoding.
  if (m.rangeUsed) {
    bufferBarrier(cmd, m.range.buffer, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_READ_BIT,
                  VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
  }
  m.rangeUsed = true;
  vkCmdFillBuffer(cmd, m.range.buffer, 0, 4, 0xFFFFFFFFu);
  vkCmdFillBuffer(cmd, m.range.buffer, 4, 4, 0u);
  bufferBarrier(cmd, m.range.buffer, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);

  const uint32_t gx = (pd.width + shader::LUSTER_ENG_PEER_WG - 1) / shader::LUSTER_ENG_PEER_WG;
  const uint32_t gy = (pd.height + shader::LUSTER_ENG_PEER_WG - 1) / shader::LUSTER_ENG_PEER_WG;
  auto sampled = [&](const PeerInput& in) { return VkDescriptorImageInfo{m.sampler, in.view, in.layout}; };
  const VkDescriptorBufferInfo rangeInfo{m.range.buffer, 0, kRangeBytes};
  {
    const VkDescriptorImageInfo depth = sampled(pd.depth);
    VkWriteDescriptorSet w[2] = {{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET}, {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET}};
    w[0].dstBinding = shader::LUSTER_ENG_BIND_RANGE_DEPTH;
    w[0].descriptorCount = 1;
    w[0].descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    w[0].pImageInfo = &depth;
    w[1].dstBinding = shader::LUSTER_ENG_BIND_RANGE_OUT;
    w[1].descriptorCount = 1;
    w[1].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    w[1].pBufferInfo = &rangeInfo;
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, m.rangePipeline);
    m.pushDescriptorSet(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, m.rangeLayout, 0, 2, w);
    vkCmdPushConstants(cmd, m.rangeLayout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(params), &params);
    vkCmdDispatch(cmd, gx, gy, 1);
  }
  bufferBarrier(cmd, m.range.buffer, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_READ_BIT);
  stamp(1);
  stamp(2);  // no tile pass: the library's warp + tiles interval is empty
  {
    const VkDescriptorImageInfo in[4] = {sampled(pd.depth), sampled(pd.diffuse), sampled(pd.specular[0]),
                                         sampled(pd.specular[1])};
    // The pair form writes two outputs; the shader still declares four, so 2 and 3 alias 0 and 1.
    VkDescriptorImageInfo out[4];
    for (uint32_t i = 0; i < 4; ++i)
      out[i] = {VK_NULL_HANDLE, pd.outputs[i < outs ? i : i - 2], VK_IMAGE_LAYOUT_GENERAL};
    VkWriteDescriptorSet w[9];
    for (uint32_t i = 0; i < 9; ++i) {
      w[i] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
      w[i].dstBinding = i;
      w[i].descriptorCount = 1;
      if (i < shader::LUSTER_ENG_BIND_PEER_RANGE) {
        w[i].descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
        w[i].pImageInfo = &in[i];
      } else if (i == shader::LUSTER_ENG_BIND_PEER_RANGE) {
        w[i].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
        w[i].pBufferInfo = &rangeInfo;
      } else {
        w[i].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_IMAGE;
        w[i].pImageInfo = &out[i - shader::LUSTER_ENG_BIND_PEER_OUT0];
      }
    }
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, m.peerPipelines[uint32_t(pd.kind)][pd.stereoPair ? 1 : 0]);
    m.pushDescriptorSet(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, m.peerLayout, 0, 9, w);
    vkCmdPushConstants(cmd, m.peerLayout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(params), &params);
    vkCmdDispatch(cmd, gx, gy, 1);
  }
  stamp(3);
  return true;
}

}  // namespace luster::engine
