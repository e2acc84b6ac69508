// Luster engine: the G-buffer pass's graphics pipelines (see gbuffer_pipeline.h).
#include "gbuffer/gbuffer_pipeline.h"

#include "background.frag.spv.h"
#include "background.vert.spv.h"
#include "engine/engine_shared.h"
#include "gbuffer.frag.spv.h"
#include "gbuffer.vert.spv.h"
#include "scene/scene.h"

#include <cmath>
#include <cstddef>

namespace luster::engine {

VkPipeline createGBufferPipeline(const GBufferPipelineDesc& g, std::string& error) {
  VkDevice d = g.device;
  VkShaderModule modules[2] = {};
  const uint32_t* code[2] = {g.background ? luster_spv_background_vert : luster_spv_gbuffer_vert,
                             g.background ? luster_spv_background_frag : luster_spv_gbuffer_frag};
  const size_t sizes[2] = {g.background ? sizeof(luster_spv_background_vert) : sizeof(luster_spv_gbuffer_vert),
                           g.background ? sizeof(luster_spv_background_frag) : sizeof(luster_spv_gbuffer_frag)};
  for (int i = 0; i < 2; ++i) {
    VkShaderModuleCreateInfo mci{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
    mci.codeSize = sizes[i];
    mci.pCode = code[i];
    if (vkCreateShaderModule(d, &mci, nullptr, &modules[i]) != VK_SUCCESS) {
      if (modules[0]) vkDestroyShaderModule(d, modules[0], nullptr);
      error = "Could not create the G-buffer shader modules.";
      return VK_NULL_HANDLE;
    }
  }
  const VkBool32 constants[4] = {g.forward ? VK_TRUE : VK_FALSE, g.alphaTest ? VK_TRUE : VK_FALSE,
                                 g.transparent ? VK_TRUE : VK_FALSE, g.roughness ? VK_TRUE : VK_FALSE};
  const VkSpecializationMapEntry entries[4] = {{shader::LUSTER_ENG_SPEC_FORWARD, 0, sizeof(VkBool32)},
                                               {shader::LUSTER_ENG_SPEC_ALPHA_TEST, 4, sizeof(VkBool32)},
                                               {shader::LUSTER_ENG_SPEC_TRANSPARENT, 8, sizeof(VkBool32)},
                                               {shader::LUSTER_ENG_SPEC_ROUGHNESS, 12, sizeof(VkBool32)}};
  const VkSpecializationInfo spec{4, entries, sizeof(constants), constants};
  VkPipelineShaderStageCreateInfo stages[2] = {{VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO},
                                               {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO}};
  stages[0].stage = VK_SHADER_STAGE_VERTEX_BIT;
  stages[0].module = modules[0];
  stages[0].pName = "main";
  stages[1].stage = VK_SHADER_STAGE_FRAGMENT_BIT;
  stages[1].module = modules[1];
  stages[1].pName = "main";
  stages[1].pSpecializationInfo = &spec;

  VkVertexInputBindingDescription vb{0, sizeof(Vertex), VK_VERTEX_INPUT_RATE_VERTEX};
  VkVertexInputAttributeDescription va[5] = {
      {0, 0, VK_FORMAT_R32G32B32_SFLOAT, uint32_t(offsetof(Vertex, position))},
      {1, 0, VK_FORMAT_R32G32B32_SFLOAT, uint32_t(offsetof(Vertex, normal))},
      {2, 0, VK_FORMAT_R32G32B32A32_SFLOAT, uint32_t(offsetof(Vertex, tangent))},
      {3, 0, VK_FORMAT_R32G32_SFLOAT, uint32_t(offsetof(Vertex, uv))},
      {4, 0, VK_FORMAT_R32G32_SFLOAT, uint32_t(offsetof(Vertex, uv1))},
  };
  VkPipelineVertexInputStateCreateInfo vi{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
  vi.vertexBindingDescriptionCount = g.background ? 0 : 1;
  vi.pVertexBindingDescriptions = &vb;
  vi.vertexAttributeDescriptionCount = g.background ? 0 : 5;
  vi.pVertexAttributeDescriptions = va;
  VkPipelineInputAssemblyStateCreateInfo ia{VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
  ia.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
  VkPipelineViewportStateCreateInfo vp{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
  vp.viewportCount = 1;
  vp.scissorCount = 1;
  VkPipelineRasterizationStateCreateInfo rs{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
  rs.polygonMode = VK_POLYGON_MODE_FILL;
  rs.lineWidth = 1.0f;  // cull mode and front face are dynamic (doubleSided, flipWinding)
  VkPipelineMultisampleStateCreateInfo ms{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
  ms.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
  VkPipelineDepthStencilStateCreateInfo ds{VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
  ds.depthTestEnable = g.transparent ? VK_FALSE : VK_TRUE;
  ds.depthWriteEnable = g.transparent || g.background ? VK_FALSE : VK_TRUE;
  ds.depthCompareOp = VK_COMPARE_OP_GREATER_OR_EQUAL;  // reversed-Z: nearer is larger
  VkPipelineColorBlendAttachmentState cb[5] = {};
  for (auto& a : cb) a.colorWriteMask = 0xF;
  // The forward variant has one colour target; its shader's locations 1 to 4 are never written
  // (the specialization constant returns before them).
  // The G-buffer variants (lean or not, and the background) share one attachment layout of five
  // slots (normal, diffuse, specular, roughness, first-person mask: the shaders' locations 0 to 4).
  // The lean variant only compiles out the roughness store, and record() passes a VK_NULL_HANDLE
  // view for that slot (as for the mask of views without the first-person layer): no clear and no
  // store for it, while the background pipeline (which writes all five locations) and every draw
  // stay compatible with the one rendering instance. Dropping the slot instead would renumber the
  // mask's location 4 (dynamic rendering maps location i to attachment i).
  const uint32_t colorCount = g.transparent ? 2u : g.forward ? 1u : 5u;
  if (g.transparent) {
    // Premultiplied over on the eye's image: C = C_t + (1 - a) C; the second target (the specular
    // layer of the Layers form) only fades (the shader writes colour 0 there): S = (1 - a) S, so
    // that D + S is the composite's over. Destination alpha (1 - hole fraction) is kept. One blend
    // state for both (no independentBlend needed).
    for (int i = 0; i < 2; ++i) {
      cb[i].blendEnable = VK_TRUE;
      cb[i].srcColorBlendFactor = VK_BLEND_FACTOR_ONE;
      cb[i].dstColorBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
      cb[i].colorBlendOp = VK_BLEND_OP_ADD;
      cb[i].srcAlphaBlendFactor = VK_BLEND_FACTOR_ZERO;
      cb[i].dstAlphaBlendFactor = VK_BLEND_FACTOR_ONE;
      cb[i].alphaBlendOp = VK_BLEND_OP_ADD;
    }
  }
  const VkFormat transparentFormats[2] = {g.forwardFormat, g.forwardFormat};
  VkPipelineColorBlendStateCreateInfo cbs{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
  cbs.attachmentCount = colorCount;
  cbs.pAttachments = cb;
  VkDynamicState dyn[4] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR, VK_DYNAMIC_STATE_CULL_MODE,
                           VK_DYNAMIC_STATE_FRONT_FACE};
  VkPipelineDynamicStateCreateInfo dy{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
  dy.dynamicStateCount = 4;
  dy.pDynamicStates = dyn;
  const VkFormat gbufferFormats[5] = {g.normalFormat, g.radianceFormat, g.radianceFormat, g.roughnessFormat,
                                      g.firstPersonFormat};
  VkPipelineRenderingCreateInfo rci{VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO};
  rci.colorAttachmentCount = colorCount;
  rci.pColorAttachmentFormats = g.transparent ? transparentFormats : g.forward ? &g.forwardFormat : gbufferFormats;
  rci.depthAttachmentFormat = g.transparent ? VK_FORMAT_UNDEFINED : g.depthFormat;

  VkGraphicsPipelineCreateInfo pci{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO};
  pci.pNext = &rci;
  pci.stageCount = 2;
  pci.pStages = stages;
  pci.pVertexInputState = &vi;
  pci.pInputAssemblyState = &ia;
  pci.pViewportState = &vp;
  pci.pRasterizationState = &rs;
  pci.pMultisampleState = &ms;
  pci.pDepthStencilState = &ds;
  pci.pColorBlendState = &cbs;
  pci.pDynamicState = &dy;
  pci.layout = g.layout;
  VkPipeline pipeline = VK_NULL_HANDLE;
  const VkResult r = vkCreateGraphicsPipelines(d, VK_NULL_HANDLE, 1, &pci, nullptr, &pipeline);
  vkDestroyShaderModule(d, modules[0], nullptr);
  vkDestroyShaderModule(d, modules[1], nullptr);
  if (r != VK_SUCCESS) {
    error = std::string("vkCreateGraphicsPipelines failed for the G-buffer pass") + (g.forward ? " (forward)" : "") +
            (g.alphaTest ? " (alpha test)" : "") + (g.transparent ? " (transparent)" : "") +
            (!g.forward && !g.transparent && !g.background && !g.roughness ? " (no roughness)" : "") +
            (g.background ? " (background)" : "") + " (VkResult " + std::to_string(r) + ").";
    return VK_NULL_HANDLE;
  }
  return pipeline;
}

shader::LusterEngMaterial packMaterial(const Material& m, bool hasNormalMap) {
  shader::LusterEngMaterial g{};
  g.baseColorFactor = m.baseColorFactor;
  g.factors = glm::vec4(m.metallicFactor, m.roughnessFactor, m.normalScale, hasNormalMap ? 1.0f : 0.0f);
  // Opaque and BLEND draws never test alpha (their pipeline has no discard); the cutoff is kept.
  g.emissive = glm::vec4(m.emissiveFactor, m.alphaCutoff);
  g.clearcoat = glm::vec4(m.clearcoatFactor, m.clearcoatRoughnessFactor, 0.0f, 0.0f);
  for (int s = 0; s < shader::LUSTER_ENG_SLOT_COUNT; ++s) {
    glm::vec3 r0, r1;
    m.uvTransform[s].rows(r0, r1);
    g.uvRows[2 * s] = glm::vec4(r0, m.uvTransform[s].texCoord == 1 ? 1.0f : 0.0f);
    g.uvRows[2 * s + 1] = glm::vec4(r1, 0.0f);
  }
  return g;
}

}  // namespace luster::engine
