// Luster engine (internal to the G-buffer pass): GBufferPass's private state, shared by
// gbuffer.cpp (pipelines, targets, recording) and gbuffer_upload.cpp (geometry, materials,
// textures and lights uploaded once by create()).
#pragma once

#include "engine/engine_shared.h"
#include "gbuffer/environment_gpu.h"
#include "gbuffer/gbuffer.h"
#include "gbuffer/gbuffer_pipeline.h"

#include <string>
#include <vector>

namespace luster::engine {

using shader::LusterEngDraw;
using shader::LusterEngView;

namespace gbuffer_detail {

/// One instance's draw: its index range, material and state, and its push constants.
struct DrawItem {
  uint32_t firstIndex = 0, indexCount = 0;
  int32_t vertexOffset = 0;
  int material = 0;
  bool doubleSided = false, flip = false;
  bool masked = false;       // alphaMode MASK: drawn with the alpha-test pipeline, after the opaque draws
  bool transparent = false;  // BLEND or transmission: in Impl::transparentDraws, drawn per eye after the passes
  glm::vec3 centre{0.0f};    // world-space centre of the instance's bounds (back-to-front sort)
  bool firstPerson = false;  // push.model is object to camera: drawn only with ViewParams::firstPerson
  LusterEngDraw push{};
};

inline uint32_t mipCount(uint32_t w, uint32_t h) {
  uint32_t n = 1;
  while ((w | h) >> n) ++n;
  return n;
}

}  // namespace gbuffer_detail

struct GBufferPass::Impl {
  using DrawItem = gbuffer_detail::DrawItem;
  Device* device = nullptr;
  VkFormat radiance = VK_FORMAT_B10G11R11_UFLOAT_PACK32;
  VkFormat forwardColor = GBufferPass::kForwardFormat;  // recordForward's and recordTransparent's targets
  Buffer vertices, indices, materials;
  std::vector<Image> textures;
  Image white, flatNormal;
  std::vector<int> baseTex, mrTex, normalTex, emissiveTex;  // per material: texture image index or -1
  std::vector<int> clearcoatTex, clearcoatRoughTex;
  std::vector<bool> masked;               // per material: alphaMode MASK
  std::vector<bool> transparentMaterial;  // per material: BLEND or transmission
  VkSampler sampler = VK_NULL_HANDLE;
  VkSampler nearest = VK_NULL_HANDLE;  // the scene-depth binding (texelFetch; no filtering of depth)
  VkDescriptorSetLayout setLayout = VK_NULL_HANDLE;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  VkPipeline pipeline[2] = {};                      // [alpha test]: opaque, MASK
  VkPipeline leanPipeline[2] = {};                  // the same without the roughness target (writeRoughness false)
  VkPipeline forwardPipeline[2] = {};               // the same, created on the first recordForward
  VkPipeline transparentPipeline = VK_NULL_HANDLE;  // created on the first recordTransparent
  // The environment (Scene::environment): lighting and the background draw ([forward]).
  bool hasEnvironment = false;
  EnvironmentGpu environment;
  VkPipeline background[2] = {};
  PFN_vkCmdPushDescriptorSetKHR pushDescriptorSet = nullptr;
  std::vector<DrawItem> draws;             // opaque and masked: the G-buffer and the forward baseline
  std::vector<DrawItem> transparentDraws;  // BLEND and transmission, sorted back to front per eye
  LusterEngView viewTemplate{};            // lights and ambient; matrices filled per record

  ~Impl() {
    if (!device) return;
    VkDevice d = device->device();
    vkDeviceWaitIdle(d);
    for (VkPipeline p : {pipeline[0], pipeline[1], leanPipeline[0], leanPipeline[1], forwardPipeline[0],
                         forwardPipeline[1], transparentPipeline, background[0], background[1]})
      if (p) vkDestroyPipeline(d, p, nullptr);
    if (layout) vkDestroyPipelineLayout(d, layout, nullptr);
    if (setLayout) vkDestroyDescriptorSetLayout(d, setLayout, nullptr);
    if (sampler) vkDestroySampler(d, sampler, nullptr);
    if (nearest) vkDestroySampler(d, nearest, nullptr);
    for (auto& t : textures) destroyImage(*device, t);
    destroyEnvironmentGpu(*device, environment);
    destroyImage(*device, white);
    destroyImage(*device, flatNormal);
    destroyBuffer(*device, vertices);
    destroyBuffer(*device, indices);
    destroyBuffer(*device, materials);
  }

  bool uploadGeometry(const Scene& scene, std::string& error);
  bool uploadMaterials(const Scene& scene, std::string& error);
  bool buildPipeline(std::string& error);
  GBufferPipelineDesc pipelineDesc(bool forward, bool alphaTest, bool transparent = false, bool backgroundDraw = false,
                                   bool roughness = true) const {
    return {device->device(),       layout,         forward,      alphaTest,    transparent,
            kNormalFormat,          radiance,       forwardColor, kDepthFormat, kRoughnessFormat,
            kFirstPersonMaskFormat, backgroundDraw, roughness};
  }
  bool buildBackground(bool forward, std::string& error) {
    VkPipeline& b = background[forward ? 1 : 0];
    if (!hasEnvironment || b) return true;
    return (b = createGBufferPipeline(pipelineDesc(forward, false, false, true), error)) != VK_NULL_HANDLE;
  }
  bool buildPipelines(bool forward, bool roughness, VkPipeline (&out)[2], std::string& error) const {
    for (int a = 0; a < 2; ++a)
      if (!out[a] && !(out[a] = createGBufferPipeline(pipelineDesc(forward, a == 1, false, false, roughness), error)))
        return false;
    return true;
  }
  void updateView(VkCommandBuffer cmd, const Buffer& buffer, const ViewParams& params) const;
  /// Every draw of `list`, then (backgroundPipe not null) the environment's background;
  /// `cameraWorld`: camera to world for the first-person draws (object to camera; null: they are
  /// skipped); `sceneDepth` is the LUSTER_ENG_BIND_SCENE_DEPTH image (nullptr: the 1x1 stand-in,
  /// for the variants that never read it).
  void drawAll(VkCommandBuffer cmd, const std::vector<DrawItem>& list, const VkPipeline (&pipes)[2],
               VkPipeline backgroundPipe, const Buffer& viewBuffer, uint32_t width, uint32_t height,
               const glm::mat4* cameraWorld, const VkDescriptorImageInfo* sceneDepth = nullptr) const;
  void pushMaterialSet(VkCommandBuffer cmd, const Buffer& viewBuffer, size_t material,
                       const VkDescriptorImageInfo& sceneDepth) const;
  void setLights(const Scene& scene);
  const Image& texture(int index, const Image& fallback) const {
    return index >= 0 ? textures[size_t(index)] : fallback;
  }
};

}  // namespace luster::engine
