// Luster engine: the cyclopean G-buffer pass (see gbuffer.h for the target contract).
#include "gbuffer/gbuffer.h"

#include "engine/engine_shared.h"
#include "gbuffer/gbuffer_impl.h"
#include "gbuffer/gbuffer_pipeline.h"
#include "stereo.h"

#include <glm/gtc/matrix_inverse.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstring>

namespace luster::engine {

using shader::LusterEngDraw;
using shader::LusterEngLight;
using shader::LusterEngMaterial;
using shader::LusterEngView;

// The shared header's structs must match std140/std430 exactly (vec4/mat4 at 16-byte offsets).
static_assert(sizeof(LusterEngLight) == 64);
static_assert(offsetof(LusterEngLight, spot) == 48);
static_assert(sizeof(LusterEngView) == 160 + 64 * shader::LUSTER_ENG_MAX_LIGHTS + 64 + 16 + 16 * 9);
static_assert(offsetof(LusterEngView, viewProj) == 64);
static_assert(offsetof(LusterEngView, shadingEye) == 128);
static_assert(offsetof(LusterEngView, ambient) == 144);
static_assert(offsetof(LusterEngView, lights) == 160);
static_assert(offsetof(LusterEngView, invViewProj) == 160 + 64 * shader::LUSTER_ENG_MAX_LIGHTS);
static_assert(offsetof(LusterEngView, sh) == offsetof(LusterEngView, invViewProj) + 80);
static_assert(sizeof(LusterEngMaterial) == 64 + 32 * shader::LUSTER_ENG_SLOT_COUNT);
static_assert(offsetof(LusterEngMaterial, factors) == 16 && offsetof(LusterEngMaterial, uvRows) == 64);
static_assert(int(kSlotClearcoatRoughness) == shader::LUSTER_ENG_SLOT_CLEARCOAT_ROUGHNESS &&
              sizeof(Material::uvTransform) / sizeof(TextureTransform) == size_t(shader::LUSTER_ENG_SLOT_COUNT));
static_assert(sizeof(LusterEngDraw) == 128, "128 bytes: the guaranteed push-constant minimum");
static_assert(offsetof(LusterEngDraw, normal0) == 64);
static_assert(offsetof(LusterEngDraw, params) == 112);
static_assert(sizeof(Vertex) == 56 && offsetof(Vertex, tangent) == 24 && offsetof(Vertex, uv) == 40 &&
              offsetof(Vertex, uv1) == 48);

bool GBufferPass::Impl::buildPipeline(std::string& error) {
  VkDevice d = device->device();
  pushDescriptorSet = loadPushDescriptorSet(*device, error);
  if (!pushDescriptorSet) return false;
  VkSamplerCreateInfo sci{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
  sci.magFilter = sci.minFilter = VK_FILTER_LINEAR;
  sci.mipmapMode = VK_SAMPLER_MIPMAP_MODE_LINEAR;
  sci.addressModeU = sci.addressModeV = sci.addressModeW = VK_SAMPLER_ADDRESS_MODE_REPEAT;
  sci.maxLod = VK_LOD_CLAMP_NONE;
  VkSamplerCreateInfo nci{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
  nci.addressModeU = nci.addressModeV = nci.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
  if (vkCreateSampler(d, &sci, nullptr, &sampler) != VK_SUCCESS ||
      vkCreateSampler(d, &nci, nullptr, &nearest) != VK_SUCCESS) {
    error = "vkCreateSampler failed.";
    return false;
  }

  const VkShaderStageFlags vf = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
  VkDescriptorSetLayoutBinding b[shader::LUSTER_ENG_BINDING_COUNT] = {
      {shader::LUSTER_ENG_BIND_VIEW, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, vf, nullptr},
      {shader::LUSTER_ENG_BIND_MATERIALS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
      {shader::LUSTER_ENG_BIND_BASECOLOR, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT,
       nullptr},
      {shader::LUSTER_ENG_BIND_METALROUGH, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT,
       nullptr},
      {shader::LUSTER_ENG_BIND_NORMALMAP, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT,
       nullptr},
      {shader::LUSTER_ENG_BIND_EMISSIVE, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT,
       nullptr},
      {shader::LUSTER_ENG_BIND_ENVIRONMENT, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT,
       nullptr},
      {shader::LUSTER_ENG_BIND_BRDF_LUT, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT,
       nullptr},
      {shader::LUSTER_ENG_BIND_CLEARCOAT, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT,
       nullptr},
      {shader::LUSTER_ENG_BIND_CLEARCOAT_ROUGHNESS, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1,
       VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
      {shader::LUSTER_ENG_BIND_SCENE_DEPTH, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT,
       nullptr},
  };
  if (!createPushDescriptorLayout(d, b, shader::LUSTER_ENG_BINDING_COUNT, vf, sizeof(LusterEngDraw), setLayout,
                                  layout)) {
    error = "Could not create the G-buffer pipeline layout.";
    return false;
  }

  return buildPipelines(false, true, pipeline, error) && buildPipelines(false, false, leanPipeline, error) &&
         buildBackground(false, error);
}

std::unique_ptr<GBufferPass> GBufferPass::create(Device& device, const Scene& scene, std::string& error,
                                                 VkFormat forwardFormat) {
  if (forwardFormat != kForwardFormat && forwardFormat != VK_FORMAT_B10G11R11_UFLOAT_PACK32) {
    error = "GBufferPass::create: forwardFormat must be R16G16B16A16_SFLOAT or B10G11R11_UFLOAT_PACK32";
    return nullptr;
  }
  // The forward targets are blended over (the transparent draws) and also written by compute.
  if (!formatSupports(device, forwardFormat,
                      VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BLEND_BIT | VK_FORMAT_FEATURE_STORAGE_IMAGE_BIT |
                          VK_FORMAT_FEATURE_TRANSFER_SRC_BIT)) {
    error = "GBufferPass::create: the device cannot blend into, store to and copy from the forward format " +
            std::string(forwardFormat == kForwardFormat ? "R16G16B16A16_SFLOAT" : "B10G11R11_UFLOAT_PACK32");
    return nullptr;
  }
  std::unique_ptr<GBufferPass> pass(new GBufferPass());
  pass->impl_ = std::make_unique<Impl>();
  Impl& p = *pass->impl_;
  p.device = &device;
  p.forwardColor = forwardFormat;
  // B10G11R11 is 4 bytes per pixel instead of 8; it must render, be sampled and be filtered.
  const VkFormatFeatureFlags need = VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BIT | VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT |
                                    VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT |
                                    VK_FORMAT_FEATURE_TRANSFER_SRC_BIT;
  if (!formatSupports(device, VK_FORMAT_B10G11R11_UFLOAT_PACK32, need)) p.radiance = VK_FORMAT_R16G16B16A16_SFLOAT;
  if (!formatSupports(device, kNormalFormat,
                      VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BIT | VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT)) {
    error = "The device cannot render to R16G16_SNORM, which the G-buffer's normal target needs.";
    return nullptr;
  }
  if (scene.environment.enabled) {
    EnvironmentImage env;
    if (!loadEnvironment(scene.environment, env, error) || !buildEnvironmentGpu(device, env, p.environment, error))
      return nullptr;
    p.hasEnvironment = true;
  }
  if (!p.uploadMaterials(scene, error) || !p.uploadGeometry(scene, error) || !p.buildPipeline(error)) return nullptr;
  p.setLights(scene);
  return pass;
}

GBufferPass::~GBufferPass() = default;

VkFormat GBufferPass::radianceFormat() const { return impl_->radiance; }
VkFormat GBufferPass::forwardFormat() const { return impl_->forwardColor; }

const EnvironmentGpu* GBufferPass::environment() const { return impl_->hasEnvironment ? &impl_->environment : nullptr; }

GBufferTargets GBufferPass::createTargets(uint32_t width, uint32_t height) {
  Device& dev = *impl_->device;
  GBufferTargets t;
  t.width = width;
  t.height = height;
  const VkImageUsageFlags read = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
  t.depth = createImage(dev, width, height, kDepthFormat, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | read);
  t.normal = createImage(dev, width, height, kNormalFormat, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | read);
  t.diffuse = createImage(dev, width, height, impl_->radiance, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | read);
  t.specular = createImage(dev, width, height, impl_->radiance, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | read);
  t.roughness = createImage(dev, width, height, kRoughnessFormat, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | read);
  t.firstPersonMask =
      createImage(dev, width, height, kFirstPersonMaskFormat, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | read);
  t.viewParams = createBuffer(dev, sizeof(LusterEngView),
                              VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT, false);
  return t;
}

void GBufferPass::destroyTargets(GBufferTargets& t) {
  Device& dev = *impl_->device;
  vkDeviceWaitIdle(dev.device());
  destroyImage(dev, t.depth);
  destroyImage(dev, t.normal);
  destroyImage(dev, t.diffuse);
  destroyImage(dev, t.specular);
  destroyImage(dev, t.roughness);
  destroyImage(dev, t.firstPersonMask);
  destroyBuffer(dev, t.viewParams);
  t = GBufferTargets{};
}

namespace {

VkDescriptorImageInfo sampled(VkSampler s, const Image& img) {
  return {s, img.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
}

// Stages that may read the targets and the uniform buffer after a previous record.
constexpr VkPipelineStageFlags2 kReaders = VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT |
                                           VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT |
                                           VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT;
constexpr VkAccessFlags2 kReadAccess = VK_ACCESS_2_SHADER_SAMPLED_READ_BIT | VK_ACCESS_2_TRANSFER_READ_BIT;
constexpr VkAccessFlags2 kColorRW = VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT;
constexpr VkPipelineStageFlags2 kDepthStages =
    VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;

VkRenderingAttachmentInfo clearedAttachment(const Image& img, VkImageLayout layout, VkClearValue clear) {
  VkRenderingAttachmentInfo a{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  a.imageView = img.view;
  a.imageLayout = layout;
  a.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  a.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  a.clearValue = clear;
  return a;
}

// Depth: contents discarded (UNDEFINED, cleared), after earlier readers (WAR); after the draws
// it is handed to sampled and transfer reads like every target.
void depthToAttachment(VkCommandBuffer cmd, const Image& depth) {
  imageBarrier(cmd, depth, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, kReaders,
               VK_ACCESS_2_NONE, kDepthStages,
               VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT);
}
void depthToReaders(VkCommandBuffer cmd, const Image& depth) {
  imageBarrier(cmd, depth, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
               kDepthStages, VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT, kReaders, kReadAccess);
}

}  // namespace

void GBufferPass::Impl::updateView(VkCommandBuffer cmd, const Buffer& buffer, const ViewParams& params) const {
  const VkPipelineStageFlags2 uniformReaders =
      VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT;
  LusterEngView v = viewTemplate;
  v.view = params.view;
  v.viewProj = params.projection * params.view;
  v.shadingEye = glm::vec4(params.shadingEye, 1.0f);
  v.invViewProj = glm::inverse(v.viewProj);
  bufferBarrier(cmd, buffer.buffer, uniformReaders, VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                VK_ACCESS_2_TRANSFER_WRITE_BIT);
  vkCmdUpdateBuffer(cmd, buffer.buffer, 0, sizeof(v), &v);
  bufferBarrier(cmd, buffer.buffer, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                uniformReaders, VK_ACCESS_2_UNIFORM_READ_BIT);
}

// The whole descriptor set for one material's draws (push descriptors: 11 writes, cheap, no pools).
void GBufferPass::Impl::pushMaterialSet(VkCommandBuffer cmd, const Buffer& viewBuffer, size_t m,
                                        const VkDescriptorImageInfo& sceneDepth) const {
  const VkDescriptorBufferInfo viewInfo{viewBuffer.buffer, 0, VK_WHOLE_SIZE};
  const VkDescriptorBufferInfo matInfo{materials.buffer, 0, VK_WHOLE_SIZE};
  // Without an environment its slots hold the 1x1 white texture (the shader does not read them).
  const VkDescriptorImageInfo images[8] = {
      sampled(sampler, texture(baseTex[m], white)),
      sampled(sampler, texture(mrTex[m], white)),
      sampled(sampler, texture(normalTex[m], flatNormal)),
      sampled(sampler, texture(emissiveTex[m], white)),
      hasEnvironment ? sampled(environment.equirect, environment.chain) : sampled(sampler, white),
      hasEnvironment ? sampled(environment.clamped, environment.lut) : sampled(sampler, white),
      sampled(sampler, texture(clearcoatTex[m], white)),
      sampled(sampler, texture(clearcoatRoughTex[m], white))};
  VkWriteDescriptorSet w[shader::LUSTER_ENG_BINDING_COUNT] = {};
  for (uint32_t i = 0; i < shader::LUSTER_ENG_BINDING_COUNT; ++i) {
    w[i].sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET;
    w[i].dstBinding = i;
    w[i].descriptorCount = 1;
  }
  w[0].descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
  w[0].pBufferInfo = &viewInfo;
  w[1].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
  w[1].pBufferInfo = &matInfo;
  for (int i = 0; i < 8; ++i) {
    w[2 + i].descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    w[2 + i].pImageInfo = &images[i];
  }
  w[shader::LUSTER_ENG_BIND_SCENE_DEPTH].descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
  w[shader::LUSTER_ENG_BIND_SCENE_DEPTH].pImageInfo = &sceneDepth;
  pushDescriptorSet(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout, 0, shader::LUSTER_ENG_BINDING_COUNT, w);
}

// Every draw of the scene with `pipes`, then the background (when there is an environment),
// inside a rendering scope the caller began. All variants share the layout, the descriptors and
// the draw list.
void GBufferPass::Impl::drawAll(VkCommandBuffer cmd, const std::vector<DrawItem>& list, const VkPipeline (&pipes)[2],
                                VkPipeline backgroundPipe, const Buffer& viewBuffer, uint32_t width, uint32_t height,
                                const glm::mat4* cameraWorld, const VkDescriptorImageInfo* sceneDepth) const {
  VkViewport viewport{0.0f, 0.0f, float(width), float(height), 0.0f, 1.0f};
  VkRect2D scissor{{0, 0}, {width, height}};
  vkCmdSetViewport(cmd, 0, 1, &viewport);
  vkCmdSetScissor(cmd, 0, 1, &scissor);
  VkDeviceSize zero = 0;
  vkCmdBindVertexBuffers(cmd, 0, 1, &vertices.buffer, &zero);
  vkCmdBindIndexBuffer(cmd, indices.buffer, 0, VK_INDEX_TYPE_UINT32);

  int currentMaterial = -1, currentPipeline = -1;
  const VkDescriptorImageInfo depthInfo = sceneDepth ? *sceneDepth : sampled(nearest, white);
  for (const DrawItem& d : list) {
    if (d.firstPerson && !cameraWorld) continue;
    if (int(d.masked) != currentPipeline) {
      currentPipeline = int(d.masked);
      vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipes[currentPipeline]);
    }
    if (d.material != currentMaterial) {
      pushMaterialSet(cmd, viewBuffer, size_t(d.material), depthInfo);
      currentMaterial = d.material;
    }
    // glTF fronts are counter-clockwise; the projection's y flip keeps that on screen.
    vkCmdSetCullMode(cmd, d.doubleSided ? VK_CULL_MODE_NONE : VK_CULL_MODE_BACK_BIT);
    vkCmdSetFrontFace(cmd, d.flip ? VK_FRONT_FACE_CLOCKWISE : VK_FRONT_FACE_COUNTER_CLOCKWISE);
    LusterEngDraw push = d.push;
    if (d.firstPerson) {  // held by the camera: object to camera, then camera to world
      push.model = *cameraWorld * d.push.model;
      const glm::mat3 n = glm::inverseTranspose(glm::mat3(push.model));
      push.normal0 = glm::vec4(n[0], d.push.normal0.w);  // w: the first-person flag
      push.normal1 = glm::vec4(n[1], 0.0f);
      push.normal2 = glm::vec4(n[2], 0.0f);
    }
    vkCmdPushConstants(cmd, layout, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(LusterEngDraw),
                       &push);
    vkCmdDrawIndexed(cmd, d.indexCount, 1, d.firstIndex, d.vertexOffset, 0);
  }
  if (!backgroundPipe) return;
  // The sky: after the scene, where the depth is still the cleared 0.
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, backgroundPipe);
  if (currentMaterial < 0) pushMaterialSet(cmd, viewBuffer, baseTex.size() - 1, depthInfo);
  vkCmdSetCullMode(cmd, VK_CULL_MODE_NONE);
  vkCmdSetFrontFace(cmd, VK_FRONT_FACE_COUNTER_CLOCKWISE);
  vkCmdDraw(cmd, 3, 1, 0, 0);
}

void GBufferPass::record(VkCommandBuffer cmd, GBufferTargets& t, const ViewParams& params, bool writeRoughness) {
  Impl& p = *impl_;
  p.updateView(cmd, t.viewParams, params);
  // The colour targets this record writes: the roughness target only when asked for (the lean
  // pipelines otherwise: no clear and no store of it), the first-person mask only in views that use
  // the layer. A target not written keeps its slot with a VK_NULL_HANDLE view (the shader's writes
  // to it are discarded, the image keeps whatever it held): see createGBufferPipeline.
  Image* roughness = writeRoughness ? &t.roughness : nullptr;
  Image* mask = params.firstPerson ? &t.firstPersonMask : nullptr;
  // Contents are discarded (UNDEFINED): everything is cleared. Waits for earlier readers (WAR).
  for (Image* img : {&t.normal, &t.diffuse, &t.specular, roughness, mask})
    if (img)
      imageBarrier(cmd, *img, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, kReaders,
                   VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, kColorRW);
  depthToAttachment(cmd, t.depth);

  VkClearValue black{};
  black.color = {{0.0f, 0.0f, 0.0f, 0.0f}};
  VkClearValue far{};
  far.depthStencil = {0.0f, 0};  // reversed-Z: 0 is infinitely far
  const VkImageLayout attachment = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  VkRenderingAttachmentInfo color[5] = {
      clearedAttachment(t.normal, attachment, black), clearedAttachment(t.diffuse, attachment, black),
      clearedAttachment(t.specular, attachment, black), clearedAttachment(t.roughness, attachment, black),
      clearedAttachment(t.firstPersonMask, attachment, black)};
  if (!roughness) color[3].imageView = VK_NULL_HANDLE;
  if (!mask) color[4].imageView = VK_NULL_HANDLE;
  VkRenderingAttachmentInfo depth = clearedAttachment(t.depth, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, far);
  VkRenderingInfo ri{VK_STRUCTURE_TYPE_RENDERING_INFO};
  ri.renderArea = {{0, 0}, {t.width, t.height}};
  ri.layerCount = 1;
  ri.colorAttachmentCount = 5;
  ri.pColorAttachments = color;
  ri.pDepthAttachment = &depth;
  vkCmdBeginRendering(cmd, &ri);
  const glm::mat4 cameraWorld = glm::inverse(params.view);
  p.drawAll(cmd, p.draws, writeRoughness ? p.pipeline : p.leanPipeline, p.background[0], t.viewParams, t.width,
            t.height, params.firstPerson ? &cameraWorld : nullptr);
  vkCmdEndRendering(cmd);

  // Hand over: sampled reads in compute/fragment shaders, and transfer reads (readback, blits).
  for (Image* img : {&t.normal, &t.diffuse, &t.specular, roughness, mask})
    if (img)
      imageBarrier(cmd, *img, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                   VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, kReaders,
                   kReadAccess);
  depthToReaders(cmd, t.depth);
}

bool GBufferPass::recordForward(VkCommandBuffer cmd, GBufferTargets& t, const Image& color, const ViewParams& params,
                                std::string& error) {
  Impl& p = *impl_;
  if (color.format != p.forwardColor || color.width != t.width || color.height != t.height) {
    error = "recordForward: the colour target must be " + std::to_string(t.width) + "x" + std::to_string(t.height) +
            " in the pass's forward format (GBufferPass::create), like the depth it is drawn with";
    return false;
  }
  if (!p.buildPipelines(true, false, p.forwardPipeline, error) || !p.buildBackground(true, error)) return false;
  p.updateView(cmd, t.viewParams, params);
  // The colour target stays in GENERAL (an application's presentable image, also written by
  // compute elsewhere): order the draws after any earlier access, cleared like the G-buffer.
  const VkAccessFlags2 earlier = VK_ACCESS_2_SHADER_SAMPLED_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_READ_BIT |
                                 VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT | VK_ACCESS_2_TRANSFER_READ_BIT | kColorRW;
  imageBarrier(cmd, color, VK_IMAGE_LAYOUT_GENERAL, VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
               earlier, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, kColorRW);
  depthToAttachment(cmd, t.depth);

  VkClearValue sky{};
  sky.color = {{0.0f, 0.0f, 0.0f, 1.0f}};  // alpha 1: sky is no hole, as in the passes' outputs
  VkClearValue far{};
  far.depthStencil = {0.0f, 0};
  VkRenderingAttachmentInfo colorAttachment = clearedAttachment(color, VK_IMAGE_LAYOUT_GENERAL, sky);
  VkRenderingAttachmentInfo depth = clearedAttachment(t.depth, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, far);
  VkRenderingInfo ri{VK_STRUCTURE_TYPE_RENDERING_INFO};
  ri.renderArea = {{0, 0}, {t.width, t.height}};
  ri.layerCount = 1;
  ri.colorAttachmentCount = 1;
  ri.pColorAttachments = &colorAttachment;
  ri.pDepthAttachment = &depth;
  vkCmdBeginRendering(cmd, &ri);
  p.drawAll(cmd, p.draws, p.forwardPipeline, p.background[1], t.viewParams, t.width, t.height, nullptr);
  vkCmdEndRendering(cmd);

  imageBarrier(cmd, color, VK_IMAGE_LAYOUT_GENERAL, VK_IMAGE_LAYOUT_GENERAL,
               VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, kReaders,
               kReadAccess | VK_ACCESS_2_SHADER_STORAGE_READ_BIT);
  depthToReaders(cmd, t.depth);
  return true;
}

ViewParams cyclopeanView(const CameraPath& path, float t, uint32_t width, uint32_t height, float znear) {
  const CameraPose pose = path.at(t);
  const glm::mat4 world = pose.world();
  ViewParams v;
  v.view = glm::inverse(world);
  v.projection = perspectiveReversedZ(path.yfov, float(width) / float(height), znear);
  v.shadingEye = glm::vec3(world[3]);
  return v;
}

}  // namespace luster::engine
