// StereoRenderer's private state and the helpers its two source files share: stereo_renderer.cpp
// (creation, the per-frame barriers and the method switch, readback, timestamps) and
// stereo_renderer_methods.cpp (what each method records). Not part of the engine's interface.
#pragma once

#include "gbuffer/gbuffer.h"
#include "stereo/peer_reproject.h"
#include "stereo/stereo_renderer.h"

#include <memory>
#include <string>

namespace luster::engine {
namespace stereo_detail {

constexpr VkFormat kEyeDepthFormat = VK_FORMAT_R32_SFLOAT;  // the library's per-eye depth output
constexpr uint32_t kQueries = 2 * kTimestampCount;
constexpr float kMaxDisparityPx = 128.0f;  // the library context's clamp, which the peers share

inline void layerBarrier(VkCommandBuffer cmd, const Image& img, VkImageLayout from, VkPipelineStageFlags2 srcStage,
                         VkAccessFlags2 srcAccess, VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess) {
  imageBarrier(cmd, img, from, VK_IMAGE_LAYOUT_GENERAL, srcStage, srcAccess, dstStage, dstAccess);
}

inline ImageRef ref(const Image& img) { return {img.view, img.format, img.width, img.height}; }

/// `proj` widened by a guard band of `guard` output px on each side of a `width`-px image: m[0][0]
/// and m[2][0] scaled by W / (W + 2G), x_ndc = (m00 x + m20 z) / -z, so the same pixels per unit
/// over the wider target (and the same vertical field of view). guard = 0: `proj` unchanged.
inline glm::mat4 widenedProjection(glm::mat4 proj, uint32_t width, uint32_t guard) {
  if (guard == 0) return proj;
  const float k = float(width) / float(width + 2 * guard);
  proj[0][0] *= k;
  proj[2][0] *= k;
  return proj;
}

}  // namespace stereo_detail

struct StereoRenderer::Impl {
  Device* device = nullptr;
  uint32_t width = 0, height = 0;
  float znear = kMaxNearPlane;
  const Image* lastDepth = nullptr;
  const Image* lastFirstPersonMask = nullptr;  ///< set with lastDepth when the frame used the layer
  std::unique_ptr<GBufferPass> gbuffer;
  GBufferTargets cyclopean[2];  // [0] W x H, [1] 2W x 2H (created on first use)
  // With a guard band G: [0] (W + 2G) x H, [1] 2(W + 2G) x 2H, remade when G changes.
  GBufferTargets guarded[2];
  uint32_t maxGuardBand = 0;  // StereoRenderer::create's maxGuardBandPx: the context covers it
  GBufferTargets eyes[2];
  GBufferTargets eyesAA[2];  // 4W x 4H, for the anti-aliased references (created on first use)
  VkFormat layerFormat = VK_FORMAT_R16G16B16A16_SFLOAT;  // create's: layers, scratch and warpedSpecular
  Image layers[4];
  Image scratch[2];         // outputs a reference dispatch must have but does not keep
  Image warpedSpecular[2];  // peers with microdisparity: each eye's centre-space warped specular
  // Scenes with transparent draws: every dispatch writes the per-eye depth outputs (the contexts
  // declare them); eyeDepth holds each eye's, scratchDepth takes the slot a dispatch does not keep.
  bool transparent = false;
  Image eyeDepth[2], scratchDepth[2];
  std::unique_ptr<PeerReprojectPass> peers;
  bool layersReady = false;
  luster::Context* passes = nullptr;
  // Inputs up to 4W x 4H (anti-aliased references only): a second context so that the performance
  // path's intermediates stay sized for 2W x 2H. Created on first use.
  luster::Context* passesAA = nullptr;
  VkQueryPool queries = VK_NULL_HANDLE;
  uint32_t lastStampSets = 0;  // how many timestamp sets the last frame wrote
  std::string message;

  static void onMessage(Result, const char* text, void* user) { static_cast<Impl*>(user)->message = text; }

  GBufferTargets& centreTargets(uint32_t ss, uint32_t guard = 0) {
    if (guard > 0) {
      GBufferTargets& g = guarded[ss == 2 ? 1 : 0];
      const uint32_t w = (width + 2 * guard) * ss;
      if (g.width != w) {
        if (g.width) {  // another band: the old targets may still be read by a frame in flight
          vkDeviceWaitIdle(device->device());
          gbuffer->destroyTargets(g);
        }
        g = gbuffer->createTargets(w, height * ss);
      }
      return g;
    }
    GBufferTargets& t = cyclopean[ss == 2 ? 1 : 0];
    if (!t.width) t = gbuffer->createTargets(width * ss, height * ss);
    return t;
  }

  GBufferTargets& eyeTargets(int e, uint32_t ss) {
    if (ss != 4) return eyes[e];
    GBufferTargets& t = eyesAA[e];
    if (!t.width) t = gbuffer->createTargets(width * 4, height * 4);
    return t;
  }

  /// `guard`: the widest guard band its dispatches use (the performance path's context).
  ContextDesc contextDesc(uint32_t maxSupersample, uint32_t guard = 0) {
    ContextDesc cd;
    cd.physicalDevice = device->physicalDevice();
    cd.device = device->device();
    cd.maxInputWidth = maxSupersample * (width + 2 * guard);
    cd.maxInputHeight = maxSupersample * height;
    cd.depthFormat = GBufferPass::kDepthFormat;
    cd.normalFormat = GBufferPass::kNormalFormat;
    cd.normalEncoding = NormalEncoding::Octahedral;
    cd.colorFormat = gbuffer->radianceFormat();
    cd.outputFormat = layerFormat;
    cd.roughnessFormat = GBufferPass::kRoughnessFormat;
    if (transparent) cd.depthOutputFormat = stereo_detail::kEyeDepthFormat;
    cd.firstPersonMaskFormat = GBufferPass::kFirstPersonMaskFormat;  // the first-person layer's mask
    cd.maxDisparityPx = stereo_detail::kMaxDisparityPx;
    cd.onMessage = &Impl::onMessage;
    cd.messageUser = this;
    return cd;
  }

  bool dispatch(luster::Context* ctx, const DispatchDesc& d, std::string& error) {
    message.clear();
    // Variants are created on first use, outside recordDispatch (which never compiles).
    const VariantDesc v = variantOf(d);
    Result r = createVariants(ctx, &v, 1);
    if (r == Result::Success) r = recordDispatch(ctx, d);
    if (r != Result::Success) error = std::string("luster::recordDispatch: ") + toString(r) + ": " + message;
    return r == Result::Success;
  }

  // The scene's transparent draws over eye e's image (after the layers were written), depth-tested
  // against `depth`: each eye's own camera and shading, whatever the method (docs/gbuffer.md).
  bool recordTransparent(VkCommandBuffer cmd, int e, OutputForm form, const Image& depth, VkImageLayout depthLayout,
                         const glm::mat4& view, const glm::mat4& proj, const glm::mat4& cameraWorld,
                         const StereoRig& rig, std::string& error) {
    if (!transparent) return true;
    const Eye eye = e == 0 ? Eye::Left : Eye::Right;
    const ViewParams v{eyeView(view, rig, eye), eyeProjection(proj, rig, eye), eyePosition(cameraWorld, rig, eye)};
    GBufferPass::TransparentTarget t;
    t.color = &layers[e];  // the composite (StereoPair) or the diffuse layer (Layers)
    t.fade = form == OutputForm::StereoPair ? nullptr : &layers[2 + e];
    t.depth = &depth;
    t.depthLayout = depthLayout;
    return gbuffer->recordTransparent(cmd, t, eyes[e].viewParams, v, error);
  }

  bool recordPeer(VkCommandBuffer cmd, PeerKind kind, const glm::mat4& view, const glm::mat4& proj,
                  const glm::vec3& centreEye, const StereoSettings& s, std::string& error);
  /// Method::TwoViewRender: each eye forward-rendered straight into its composite layer.
  bool recordTwoViewRender(VkCommandBuffer cmd, const glm::mat4& view, const glm::mat4& proj,
                           const glm::mat4& cameraWorld, const StereoSettings& s, std::string& error);
  /// Method::Performance and Method::Identity: the cyclopean G-buffer, then one library dispatch.
  bool recordPerformance(VkCommandBuffer cmd, bool identity, const glm::mat4& view, const glm::mat4& proj,
                         const glm::mat4& cameraWorld, const StereoSettings& s, std::string& error);
  /// The two-view references: each eye's own G-buffer through a b = 0 dispatch of `ctx`.
  bool recordReference(VkCommandBuffer cmd, luster::Context* ctx, Method method, const glm::mat4& view,
                       const glm::mat4& proj, const glm::mat4& cameraWorld, const StereoSettings& s,
                       std::string& error);

  DispatchDesc baseDesc(VkCommandBuffer cmd, const GBufferTargets& t, OutputForm form, bool roughness) const {
    DispatchDesc d;
    d.commandBuffer = cmd;
    d.depth = stereo_detail::ref(t.depth);
    d.normal = stereo_detail::ref(t.normal);
    d.diffuse = stereo_detail::ref(t.diffuse);
    d.specular = stereo_detail::ref(t.specular);
    if (roughness) d.roughness = stereo_detail::ref(t.roughness);  // the glossiness term w_g
    for (int e = 0; e < 2 && transparent; ++e) d.depthOutputs[e] = stereo_detail::ref(scratchDepth[e]);
    d.form = form == OutputForm::StereoPair ? OutputForm::StereoPair : OutputForm::Layers;
    return d;
  }
};

}  // namespace luster::engine
