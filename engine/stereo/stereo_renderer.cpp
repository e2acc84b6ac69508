#include "stereo/stereo_renderer.h"

#include "io/image_io.h"
#include "stereo/peer_reproject.h"

#include <glm/gtc/matrix_inverse.hpp>

#include <cstring>

namespace luster::engine {
namespace {

constexpr VkFormat kLayerFormat = VK_FORMAT_R16G16B16A16_SFLOAT;
constexpr VkFormat kEyeDepthFormat = VK_FORMAT_R32_SFLOAT;  // the library's per-eye depth output
constexpr uint32_t kQueries = 2 * kTimestampCount;
constexpr float kMaxDisparityPx = 128.0f;  // the library context's clamp, which the peers share

void layerBarrier(VkCommandBuffer cmd, const Image& img, VkImageLayout from, VkPipelineStageFlags2 srcStage,
                  VkAccessFlags2 srcAccess, VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess) {
  imageBarrier(cmd, img, from, VK_IMAGE_LAYOUT_GENERAL, srcStage, srcAccess, dstStage, dstAccess);
}

ImageRef ref(const Image& img) { return {img.view, img.format, img.width, img.height}; }

}  // namespace

struct StereoRenderer::Impl {
  Device* device = nullptr;
  uint32_t width = 0, height = 0;
  float znear = kMaxNearPlane;
  const Image* lastDepth = nullptr;
  const Image* lastFirstPersonMask = nullptr;  ///< set with lastDepth when the frame used the layer
  std::unique_ptr<GBufferPass> gbuffer;
  GBufferTargets cyclopean[2];  // [0] W x H, [1] 2W x 2H (created on first use)
  GBufferTargets eyes[2];
  GBufferTargets eyesAA[2];  // 4W x 4H, for the anti-aliased references (created on first use)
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

  GBufferTargets& centreTargets(uint32_t ss) {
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

  ContextDesc contextDesc(uint32_t maxSupersample) {
    ContextDesc cd;
    cd.physicalDevice = device->physicalDevice();
    cd.device = device->device();
    cd.maxInputWidth = maxSupersample * width;
    cd.maxInputHeight = maxSupersample * height;
    cd.depthFormat = GBufferPass::kDepthFormat;
    cd.normalFormat = GBufferPass::kNormalFormat;
    cd.normalEncoding = NormalEncoding::Octahedral;
    cd.colorFormat = gbuffer->radianceFormat();
    cd.outputFormat = kLayerFormat;
    cd.roughnessFormat = GBufferPass::kRoughnessFormat;
    if (transparent) cd.depthOutputFormat = kEyeDepthFormat;
    cd.firstPersonMaskFormat = GBufferPass::kFirstPersonMaskFormat;  // the first-person layer's mask
    cd.maxDisparityPx = kMaxDisparityPx;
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

  DispatchDesc baseDesc(VkCommandBuffer cmd, const GBufferTargets& t, OutputForm form, bool roughness) const {
    DispatchDesc d;
    d.commandBuffer = cmd;
    d.depth = ref(t.depth);
    d.normal = ref(t.normal);
    d.diffuse = ref(t.diffuse);
    d.specular = ref(t.specular);
    if (roughness) d.roughness = ref(t.roughness);  // the glossiness term w_g
    for (int e = 0; e < 2 && transparent; ++e) d.depthOutputs[e] = ref(scratchDepth[e]);
    d.form = form == OutputForm::StereoPair ? OutputForm::StereoPair : OutputForm::Layers;
    return d;
  }
};

// A peer on the cyclopean G-buffer (1x). With microdisparity, the library's b = 0 dispatch first
// writes each eye's centre-space warped specular spec(sigma + wbar(sigma)); reprojecting that by
// depth composes to what Luster's passes do, so the peer's time includes Luster's warp cost.
// Timestamps: set 0 the peer's passes, set 1 the b = 0 dispatch.
bool StereoRenderer::Impl::recordPeer(VkCommandBuffer cmd, PeerKind kind, const glm::mat4& view, const glm::mat4& proj,
                                      const glm::vec3& centreEye, const StereoSettings& s, std::string& error) {
  if (s.supersample != 1) {
    error = "the peer methods run at 1x only (StereoSettings::supersample must be 1)";
    return false;
  }
  GBufferTargets& t = centreTargets(1);
  gbuffer->record(cmd, t, {view, proj, centreEye}, s.roughness || s.roughnessTarget);
  PeerDispatch pd;
  pd.kind = kind;
  pd.stereoPair = s.form == OutputForm::StereoPair;
  pd.width = width;
  pd.height = height;
  pd.depth = {t.depth.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
  pd.diffuse = {t.diffuse.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
  pd.specular[0] = pd.specular[1] = {t.specular.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
  if (s.specular == SpecularMode::Microdisparity) {
    DispatchDesc d = baseDesc(cmd, t, OutputForm::Layers, s.roughness);
    std::memcpy(d.projection, &proj[0][0], sizeof(d.projection));
    d.stereo = s.rig;
    d.stereo.interaxial = 0.0f;
    d.mode = DibrMode::Exact;
    d.specularMode = SpecularMode::Microdisparity;
    d.outputs[0] = ref(scratch[0]);  // the b = 0 diffuse is the centre view: not kept
    d.outputs[1] = ref(scratch[1]);
    d.outputs[2] = ref(warpedSpecular[0]);
    d.outputs[3] = ref(warpedSpecular[1]);
    d.timestamps = queries;
    d.firstTimestamp = kTimestampCount;
    d.debugMaps = s.debugMaps;
    if (!dispatch(passes, d, error)) return false;
    for (int e = 0; e < 2; ++e) {
      layerBarrier(cmd, warpedSpecular[e], VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                   VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                   VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
      pd.specular[e] = {warpedSpecular[e].view, VK_IMAGE_LAYOUT_GENERAL};
    }
  }
  for (int i = 0; i < 4; ++i) pd.outputs[i] = layers[i].view;
  std::memcpy(pd.projection, &proj[0][0], sizeof(pd.projection));
  pd.rig = s.rig;
  pd.maxDisparityPx = kMaxDisparityPx;
  pd.timestamps = queries;
  pd.firstTimestamp = 0;
  lastStampSets = s.specular == SpecularMode::Microdisparity ? 2 : 1;
  return peers->record(cmd, pd, error);
}

std::unique_ptr<StereoRenderer> StereoRenderer::create(Device& device, const Scene& scene, uint32_t width,
                                                       uint32_t height, std::string& error) {
  std::unique_ptr<StereoRenderer> r(new StereoRenderer());
  r->impl_ = std::make_unique<Impl>();
  Impl& m = *r->impl_;
  m.device = &device;
  m.width = width;
  m.height = height;
  m.znear = scene.nearPlane();
  m.gbuffer = GBufferPass::create(device, scene, error);
  if (!m.gbuffer) return nullptr;
  for (int e = 0; e < 2; ++e) m.eyes[e] = m.gbuffer->createTargets(width, height);
  const VkImageUsageFlags usage =
      VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_SAMPLED_BIT;
  // The composites L and R (layers 0 and 1 in StereoPair form) are also render targets of the
  // two-view-render baseline, which draws each eye straight into them, and every layer is one of
  // the transparent draws (which blend over 0/1 and fade 2/3 in the Layers form).
  static_assert(kLayerFormat == GBufferPass::kForwardFormat, "the baseline renders into the layer images");
  for (int i = 0; i < 4; ++i)
    m.layers[i] = createImage(device, width, height, kLayerFormat, usage | VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT);
  for (Image& s : m.scratch) s = createImage(device, width, height, kLayerFormat, usage);
  for (Image& s : m.warpedSpecular) s = createImage(device, width, height, kLayerFormat, usage);
  m.transparent = m.gbuffer->hasTransparent();
  for (int e = 0; e < 2 && m.transparent; ++e) {
    m.eyeDepth[e] = createImage(device, width, height, kEyeDepthFormat, usage);
    m.scratchDepth[e] = createImage(device, width, height, kEyeDepthFormat, usage);
  }
  m.peers = PeerReprojectPass::create(device, error);
  if (!m.peers) return nullptr;

  const ContextDesc cd = m.contextDesc(2);
  const Result res = createContext(cd, &m.passes);
  if (res != Result::Success) {
    error = std::string("luster::createContext: ") + toString(res) + ": " + m.message;
    return nullptr;
  }
  VkQueryPoolCreateInfo qi{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
  qi.queryType = VK_QUERY_TYPE_TIMESTAMP;
  qi.queryCount = kQueries;
  if (vkCreateQueryPool(device.device(), &qi, nullptr, &m.queries) != VK_SUCCESS) {
    error = "creating the timestamp query pool failed";
    return nullptr;
  }
  return r;
}

StereoRenderer::~StereoRenderer() {
  if (!impl_) return;
  Impl& m = *impl_;
  vkDeviceWaitIdle(m.device->device());
  destroyContext(m.passes);
  if (m.passesAA) destroyContext(m.passesAA);
  if (m.queries) vkDestroyQueryPool(m.device->device(), m.queries, nullptr);
  for (Image& l : m.layers) destroyImage(*m.device, l);
  for (Image& s : m.scratch) destroyImage(*m.device, s);
  for (Image& s : m.warpedSpecular) destroyImage(*m.device, s);
  for (int e = 0; e < 2 && m.transparent; ++e) {
    destroyImage(*m.device, m.eyeDepth[e]);
    destroyImage(*m.device, m.scratchDepth[e]);
  }
  m.peers.reset();
  if (m.gbuffer) {
    for (GBufferTargets& t : m.cyclopean) {
      if (t.width) m.gbuffer->destroyTargets(t);
    }
    for (GBufferTargets& t : m.eyes) m.gbuffer->destroyTargets(t);
    for (GBufferTargets& t : m.eyesAA) {
      if (t.width) m.gbuffer->destroyTargets(t);
    }
  }
}

bool StereoRenderer::record(VkCommandBuffer cmd, Method method, const glm::mat4& cameraWorld, float yfov,
                            const StereoSettings& s, std::string& error) {
  Impl& m = *impl_;
  const glm::mat4 view = glm::inverse(cameraWorld);
  const glm::mat4 proj = projection(yfov);
  const bool reference = method == Method::TwoViewPhysical || method == Method::TwoViewOnSurface ||
                         method == Method::TwoViewMicrodisparity;
  const bool ssValid = reference ? s.supersample == 1 || s.supersample == 4
                                 : method != Method::Performance || s.supersample == 1 || s.supersample == 2;
  if (!ssValid) {
    error = "StereoSettings.supersample " + std::to_string(s.supersample) +
            (reference ? " for a two-view reference (must be 1 or 4)" : " for the performance path (must be 1 or 2)");
    return false;
  }
  luster::Context* ctx = m.passes;
  if (reference && s.supersample == 4) {
    if (!m.passesAA) {
      const ContextDesc cd = m.contextDesc(4);
      const Result res = createContext(cd, &m.passesAA);
      if (res != Result::Success) {
        error = std::string("luster::createContext (4x4 references): ") + toString(res) + ": " + m.message;
        return false;
      }
    }
    ctx = m.passesAA;
  }
  const glm::vec3 centreEye = glm::vec3(cameraWorld[3]);

  // The layers: first use from UNDEFINED, later frames after the previous frame's readers and
  // writers (compute stores, or the two-view-render baseline's colour attachment writes).
  const VkAccessFlags2 anyRead = VK_ACCESS_2_TRANSFER_READ_BIT | VK_ACCESS_2_SHADER_SAMPLED_READ_BIT;
  const VkAccessFlags2 anyWrite = VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT;
  for (Image* img :
       {&m.layers[0], &m.layers[1], &m.layers[2], &m.layers[3], &m.scratch[0], &m.scratch[1], &m.warpedSpecular[0],
        &m.warpedSpecular[1], &m.eyeDepth[0], &m.eyeDepth[1], &m.scratchDepth[0], &m.scratchDepth[1]}) {
    if (!img->image) continue;  // the depth outputs exist for scenes with transparent draws only
    layerBarrier(cmd, *img, m.layersReady ? VK_IMAGE_LAYOUT_GENERAL : VK_IMAGE_LAYOUT_UNDEFINED,
                 VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, m.layersReady ? anyRead | anyWrite : 0,
                 VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
  }
  m.layersReady = true;
  vkCmdResetQueryPool(cmd, m.queries, 0, kQueries);
  m.lastStampSets = 0;

  auto dispatch = [&](DispatchDesc& d) { return m.dispatch(ctx, d, error); };

  if (method == Method::TwoViewRender || method == Method::OneViewGBuffer) {
    if (method == Method::OneViewGBuffer) {
      m.gbuffer->record(cmd, m.centreTargets(1), {view, proj, centreEye}, s.roughness || s.roughnessTarget);
      m.lastDepth = &m.centreTargets(1).depth;
      m.lastFirstPersonMask = nullptr;
      return true;  // the layers keep what they held: only the raster is measured
    }
    if (s.form != OutputForm::StereoPair) {
      error = "two-view-render writes the composite stereo pair only (OutputForm::StereoPair)";
      return false;
    }
    for (int e = 0; e < 2; ++e) {
      const Eye eye = e == 0 ? Eye::Left : Eye::Right;
      const ViewParams v{eyeView(view, s.rig, eye), eyeProjection(proj, s.rig, eye),
                         eyePosition(cameraWorld, s.rig, eye)};
      // recordForward orders the layer after the barrier above and hands it to every reader; the
      // transparent draws then test against the eye's own depth.
      if (!m.gbuffer->recordForward(cmd, m.eyes[e], m.layers[e], v, error) ||
          !m.recordTransparent(cmd, e, s.form, m.eyes[e].depth, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, view, proj,
                               cameraWorld, s.rig, error))
        return false;
    }
    m.lastDepth = &m.eyes[0].depth;
    m.lastFirstPersonMask = nullptr;
    return true;
  }
  if (method == Method::PeerCryEngine || method == Method::PeerInsomniac16) {
    if (!m.recordPeer(cmd, method == Method::PeerCryEngine ? PeerKind::CryEngine : PeerKind::Insomniac16, view, proj,
                      centreEye, s, error))
      return false;
    m.lastDepth = &m.centreTargets(1).depth;
    m.lastFirstPersonMask = nullptr;
  } else if (method == Method::Performance || method == Method::Identity) {
    const bool identity = method == Method::Identity;
    const uint32_t ss = s.supersample == 2 && !identity ? 2 : 1;
    GBufferTargets& t = m.centreTargets(ss);
    // The first-person layer: the held instances drawn into the G-buffer and its mask, their own rig.
    const bool fp = s.firstPerson && !identity;
    m.gbuffer->record(cmd, t, {view, proj, centreEye, fp}, s.roughness || s.roughnessTarget);
    m.lastDepth = &t.depth;
    m.lastFirstPersonMask = fp ? &t.firstPersonMask : nullptr;
    DispatchDesc d = m.baseDesc(cmd, t, s.form, s.roughness);
    d.supersample = ss;
    if (fp) {
      d.firstPersonMask = ref(t.firstPersonMask);
      d.firstPerson = s.firstPersonRig;
    }
    for (int i = 0; i < 4; ++i) d.outputs[i] = ref(m.layers[i]);
    std::memcpy(d.projection, &proj[0][0], sizeof(d.projection));
    d.stereo = s.rig;
    d.mode = s.mode;
    d.searchSteps = s.searchSteps;
    d.specularMode = s.specular;
    if (identity) {
      // b = 0, on-surface: the library writes the centre view's layers to both eyes unchanged.
      d.stereo.interaxial = 0.0f;
      d.mode = DibrMode::Exact;
      d.specularMode = SpecularMode::OnSurface;
    }
    d.timestamps = m.queries;
    d.debugMaps = s.debugMaps;
    for (int e = 0; e < 2 && m.transparent; ++e) d.depthOutputs[e] = ref(m.eyeDepth[e]);
    m.lastStampSets = 1;
    if (!dispatch(d)) return false;
    StereoRig rig = s.rig;
    if (identity) rig.interaxial = 0.0f;  // the centre view for both eyes, transparents included
    for (int e = 0; e < 2; ++e) {
      if (!m.recordTransparent(cmd, e, s.form, m.eyeDepth[e], VK_IMAGE_LAYOUT_GENERAL, view, proj, cameraWorld, rig,
                               error))
        return false;
    }
  } else {
    for (int e = 0; e < 2; ++e) {
      const Eye eye = e == 0 ? Eye::Left : Eye::Right;
      const glm::mat4 ev = eyeView(view, s.rig, eye), ep = eyeProjection(proj, s.rig, eye);
      const glm::vec3 shading = method == Method::TwoViewPhysical ? eyePosition(cameraWorld, s.rig, eye) : centreEye;
      GBufferTargets& t = m.eyeTargets(e, s.supersample);
      m.gbuffer->record(cmd, t, {ev, ep, shading}, s.roughness || s.roughnessTarget);
      if (e == 0) {
        m.lastDepth = &t.depth;
        m.lastFirstPersonMask = nullptr;
      }
      // The eye's own layers, through the library with b = 0 (an Exact dispatch with d = 0 is the
      // identity through the same colour fetch as the performance path, so b = 0 compares equal);
      // for the microdisparity reference its only other effect is the eye's own w-bar warp.
      DispatchDesc d = m.baseDesc(cmd, t, s.form, s.roughness);
      d.supersample = s.supersample;
      std::memcpy(d.projection, &ep[0][0], sizeof(d.projection));
      d.stereo = s.rig;
      d.stereo.interaxial = 0.0f;
      const bool micro = method == Method::TwoViewMicrodisparity;
      d.mode = DibrMode::Exact;
      d.specularMode = micro ? SpecularMode::Microdisparity : SpecularMode::OnSurface;
      // The eye's own slots: left eye -> outputs 0 (and 2), right eye -> outputs 1 (and 3).
      d.outputs[0] = ref(e == 0 ? m.layers[0] : m.scratch[0]);
      d.outputs[1] = ref(e == 0 ? m.scratch[0] : m.layers[1]);
      d.outputs[2] = ref(e == 0 ? m.layers[2] : m.scratch[1]);
      d.outputs[3] = ref(e == 0 ? m.scratch[1] : m.layers[3]);
      // The eye's own depth slot, through the same b = 0 copy (and s x s rule) as the colour.
      if (m.transparent) d.depthOutputs[e] = ref(m.eyeDepth[e]);
      if (micro) {
        d.timestamps = m.queries;
        d.firstTimestamp = uint32_t(e) * kTimestampCount;
        m.lastStampSets = uint32_t(e) + 1;
      }
      if (!dispatch(d)) return false;
      // Both dispatches write the scratch images: order the second after the first (WAW).
      for (Image* sc : {&m.scratch[0], &m.scratch[1], &m.scratchDepth[0], &m.scratchDepth[1]}) {
        if (!sc->image) continue;
        layerBarrier(cmd, *sc, VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                     VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                     VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
      }
    }
    for (int e = 0; e < 2; ++e) {
      if (!m.recordTransparent(cmd, e, s.form, m.eyeDepth[e], VK_IMAGE_LAYOUT_GENERAL, view, proj, cameraWorld, s.rig,
                               error))
        return false;
    }
  }
  for (Image& l : m.layers) {
    layerBarrier(cmd, l, VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                 VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                 VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT |
                     VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                 anyRead);
  }
  return true;
}

bool StereoRenderer::readLayers(std::vector<float> out[4]) {
  Impl& m = *impl_;
  for (int i = 0; i < 4; ++i) {
    std::vector<uint8_t> bytes;
    if (!readbackImage(*m.device, m.layers[i], VK_IMAGE_LAYOUT_GENERAL, bytes)) return false;
    const size_t n = size_t(m.width) * m.height * 4;
    out[i].resize(n);
    const uint16_t* h = reinterpret_cast<const uint16_t*>(bytes.data());
    for (size_t k = 0; k < n; ++k) out[i][k] = halfToFloat(h[k]);
  }
  return true;
}

bool StereoRenderer::passTimes(PassTimes& out) const {
  const Impl& m = *impl_;
  out = {};
  if (m.lastStampSets == 0) return false;
  uint64_t t[kQueries] = {};
  const uint32_t n = m.lastStampSets * kTimestampCount;
  if (vkGetQueryPoolResults(m.device->device(), m.queries, 0, n, sizeof(t), t, sizeof(uint64_t),
                            VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT) != VK_SUCCESS) {
    return false;
  }
  const double period = double(m.device->properties().limits.timestampPeriod) * 1e-6;  // ms per tick
  for (uint32_t s = 0; s < m.lastStampSets; ++s) {
    const uint64_t* q = t + s * kTimestampCount;
    out.prepare += double(q[1] - q[0]) * period;
    out.warpTiles += double(q[2] - q[1]) * period;
    out.reproject += double(q[3] - q[2]) * period;
    out.total += double(q[3] - q[0]) * period;
  }
  return true;
}

const Image& StereoRenderer::layer(int i) const { return impl_->layers[i]; }
GBufferTargets& StereoRenderer::cyclopean(uint32_t supersample) { return impl_->centreTargets(supersample); }
GBufferTargets& StereoRenderer::eyeTargets(int eye, uint32_t supersample) {
  return impl_->eyeTargets(eye, supersample);
}
glm::mat4 StereoRenderer::projection(float yfov) const {
  return perspectiveReversedZ(yfov, float(impl_->width) / float(impl_->height), impl_->znear);
}
float StereoRenderer::nearPlane() const { return impl_->znear; }
const Image* StereoRenderer::lastDepth() const { return impl_->lastDepth; }
const Image* StereoRenderer::lastFirstPersonMask() const { return impl_->lastFirstPersonMask; }
luster::Context* StereoRenderer::passes() const { return impl_->passes; }
const Image* StereoRenderer::eyeDepth(int eye) const { return impl_->transparent ? &impl_->eyeDepth[eye] : nullptr; }
uint32_t StereoRenderer::width() const { return impl_->width; }
uint32_t StereoRenderer::height() const { return impl_->height; }

}  // namespace luster::engine
