#include "window/present_pass.h"

#include "present.frag.spv.h"
#include "present.vert.spv.h"

#include <luster/passes.h>

namespace luster::engine {

static_assert(shader::LUSTER_ENG_PLANE_WA == int(DebugPlane::Wa) && shader::LUSTER_ENG_PLANE_W == int(DebugPlane::W) &&
                  shader::LUSTER_ENG_PLANE_WBAR_L == int(DebugPlane::WbarLeft) &&
                  shader::LUSTER_ENG_PLANE_WBAR_R == int(DebugPlane::WbarRight),
              "present.frag's plane constants are luster::DebugPlane values");

struct PresentPass::Impl {
  Device* device = nullptr;
  VkDescriptorSetLayout setLayout = VK_NULL_HANDLE;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  VkPipeline pipeline = VK_NULL_HANDLE;
  VkDescriptorPool pool = VK_NULL_HANDLE;
  VkDescriptorSet set = VK_NULL_HANDLE;
  VkSampler sampler = VK_NULL_HANDLE;
  VkSampler uiSampler = VK_NULL_HANDLE;  // bilinear, transparent black outside the UI layer
  // Bound when there are no debug maps, so the set is always complete.
  Buffer dummy{};
};

std::unique_ptr<PresentPass> PresentPass::create(Device& device, VkRenderPass renderPass, std::string& error) {
  std::unique_ptr<PresentPass> p(new PresentPass());
  p->impl_ = std::make_unique<Impl>();
  Impl& m = *p->impl_;
  m.device = &device;
  VkDevice d = device.device();
  // 0-3 the layers, 4 the debug maps, 5 the UI layer.
  VkDescriptorSetLayoutBinding b[6]{};
  for (uint32_t i = 0; i < 6; ++i) {
    b[i].binding = i;
    b[i].descriptorType = i != 4 ? VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER : VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    b[i].descriptorCount = 1;
    b[i].stageFlags = VK_SHADER_STAGE_FRAGMENT_BIT;
  }
  VkDescriptorSetLayoutCreateInfo dci{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  dci.bindingCount = 6;
  dci.pBindings = b;
  VkPushConstantRange pc{VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(PresentParams)};
  VkDescriptorPoolSize sizes[2] = {{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 5},
                                   {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1}};
  VkDescriptorPoolCreateInfo pci{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  pci.maxSets = 1;
  pci.poolSizeCount = 2;
  pci.pPoolSizes = sizes;
  VkSamplerCreateInfo sci{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
  sci.magFilter = sci.minFilter = VK_FILTER_NEAREST;  // texelFetch only: no filtering wanted
  sci.addressModeU = sci.addressModeV = sci.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
  // The UI layer is sampled at a sub-pixel HUD shift: bilinear moves it by exactly that amount.
  VkSamplerCreateInfo uci = sci;
  uci.magFilter = uci.minFilter = VK_FILTER_LINEAR;
  uci.addressModeU = uci.addressModeV = uci.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_BORDER;
  uci.borderColor = VK_BORDER_COLOR_FLOAT_TRANSPARENT_BLACK;
  if (vkCreateDescriptorSetLayout(d, &dci, nullptr, &m.setLayout) != VK_SUCCESS ||
      vkCreateDescriptorPool(d, &pci, nullptr, &m.pool) != VK_SUCCESS ||
      vkCreateSampler(d, &sci, nullptr, &m.sampler) != VK_SUCCESS ||
      vkCreateSampler(d, &uci, nullptr, &m.uiSampler) != VK_SUCCESS) {
    error = "creating the display pass's descriptor objects failed.";
    return nullptr;
  }
  VkPipelineLayoutCreateInfo lci{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  lci.setLayoutCount = 1;
  lci.pSetLayouts = &m.setLayout;
  lci.pushConstantRangeCount = 1;
  lci.pPushConstantRanges = &pc;
  VkDescriptorSetAllocateInfo ai{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  ai.descriptorPool = m.pool;
  ai.descriptorSetCount = 1;
  ai.pSetLayouts = &m.setLayout;
  if (vkCreatePipelineLayout(d, &lci, nullptr, &m.layout) != VK_SUCCESS ||
      vkAllocateDescriptorSets(d, &ai, &m.set) != VK_SUCCESS) {
    error = "creating the display pass's pipeline layout failed.";
    return nullptr;
  }
  m.dummy = createBuffer(device, 16, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, false);

  VkShaderModule mods[2] = {};
  const uint32_t* code[2] = {luster_spv_present_vert, luster_spv_present_frag};
  const size_t bytes[2] = {sizeof(luster_spv_present_vert), sizeof(luster_spv_present_frag)};
  VkPipelineShaderStageCreateInfo stages[2]{};
  for (int i = 0; i < 2; ++i) {
    VkShaderModuleCreateInfo mci{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
    mci.codeSize = bytes[i];
    mci.pCode = code[i];
    if (vkCreateShaderModule(d, &mci, nullptr, &mods[i]) != VK_SUCCESS) {
      error = "creating the display pass's shader modules failed.";
      return nullptr;
    }
    stages[i] = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
    stages[i].stage = i == 0 ? VK_SHADER_STAGE_VERTEX_BIT : VK_SHADER_STAGE_FRAGMENT_BIT;
    stages[i].module = mods[i];
    stages[i].pName = "main";
  }
  VkPipelineVertexInputStateCreateInfo vin{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
  VkPipelineInputAssemblyStateCreateInfo ia{VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
  ia.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
  VkPipelineViewportStateCreateInfo vp{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
  vp.viewportCount = vp.scissorCount = 1;
  VkPipelineRasterizationStateCreateInfo rs{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
  rs.polygonMode = VK_POLYGON_MODE_FILL;
  rs.cullMode = VK_CULL_MODE_NONE;
  rs.lineWidth = 1.0f;
  VkPipelineMultisampleStateCreateInfo ms{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
  ms.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
  VkPipelineColorBlendAttachmentState cba{};
  cba.colorWriteMask = 0xF;
  VkPipelineColorBlendStateCreateInfo cb{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
  cb.attachmentCount = 1;
  cb.pAttachments = &cba;
  const VkDynamicState dyn[2] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
  VkPipelineDynamicStateCreateInfo ds{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
  ds.dynamicStateCount = 2;
  ds.pDynamicStates = dyn;
  VkGraphicsPipelineCreateInfo gci{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO};
  gci.stageCount = 2;
  gci.pStages = stages;
  gci.pVertexInputState = &vin;
  gci.pInputAssemblyState = &ia;
  gci.pViewportState = &vp;
  gci.pRasterizationState = &rs;
  gci.pMultisampleState = &ms;
  gci.pColorBlendState = &cb;
  gci.pDynamicState = &ds;
  gci.layout = m.layout;
  gci.renderPass = renderPass;
  const VkResult r = vkCreateGraphicsPipelines(d, VK_NULL_HANDLE, 1, &gci, nullptr, &m.pipeline);
  for (VkShaderModule s : mods) vkDestroyShaderModule(d, s, nullptr);
  if (r != VK_SUCCESS || !m.dummy.buffer) {
    error = "creating the display pipeline failed.";
    return nullptr;
  }
  return p;
}

PresentPass::~PresentPass() {
  if (!impl_) return;
  Impl& m = *impl_;
  VkDevice d = m.device->device();
  if (m.pipeline) vkDestroyPipeline(d, m.pipeline, nullptr);
  if (m.layout) vkDestroyPipelineLayout(d, m.layout, nullptr);
  if (m.pool) vkDestroyDescriptorPool(d, m.pool, nullptr);
  if (m.setLayout) vkDestroyDescriptorSetLayout(d, m.setLayout, nullptr);
  if (m.sampler) vkDestroySampler(d, m.sampler, nullptr);
  if (m.uiSampler) vkDestroySampler(d, m.uiSampler, nullptr);
  if (m.dummy.buffer) destroyBuffer(*m.device, m.dummy);
}

void PresentPass::setInputs(const Image* const layers[4], VkBuffer maps, VkDeviceSize mapsBytes, const Image& ui) {
  Impl& m = *impl_;
  // Bindings 0-3 the layers (StereoRenderer leaves them GENERAL), 5 the UI layer, 4 the maps.
  VkDescriptorImageInfo img[5];
  for (uint32_t i = 0; i < 4; ++i) img[i] = {m.sampler, layers[i]->view, VK_IMAGE_LAYOUT_GENERAL};
  img[4] = {m.uiSampler, ui.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
  VkWriteDescriptorSet w[6]{};
  for (uint32_t i = 0; i < 5; ++i) {
    w[i] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    w[i].dstSet = m.set;
    w[i].dstBinding = i < 4 ? i : 5;
    w[i].descriptorCount = 1;
    w[i].descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    w[i].pImageInfo = &img[i];
  }
  VkDescriptorBufferInfo buf{maps ? maps : m.dummy.buffer, 0, maps ? mapsBytes : VK_WHOLE_SIZE};
  w[5] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
  w[5].dstSet = m.set;
  w[5].dstBinding = 4;
  w[5].descriptorCount = 1;
  w[5].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
  w[5].pBufferInfo = &buf;
  vkUpdateDescriptorSets(m.device->device(), 6, w, 0, nullptr);
}

void PresentPass::record(VkCommandBuffer cmd, VkExtent2D extent, const PresentParams& params) {
  Impl& m = *impl_;
  VkViewport vp{0.0f, 0.0f, float(extent.width), float(extent.height), 0.0f, 1.0f};
  VkRect2D sc{{0, 0}, extent};
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, m.pipeline);
  vkCmdSetViewport(cmd, 0, 1, &vp);
  vkCmdSetScissor(cmd, 0, 1, &sc);
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, m.layout, 0, 1, &m.set, 0, nullptr);
  vkCmdPushConstants(cmd, m.layout, VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(PresentParams), &params);
  vkCmdDraw(cmd, 3, 1, 0, 0);
}

}  // namespace luster::engine
