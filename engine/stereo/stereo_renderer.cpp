#include "stereo/stereo_renderer.h"

#include "io/image_io.h"
#include "stereo/stereo_renderer_impl.h"

#include <glm/gtc/matrix_inverse.hpp>

#include <cstring>
#include <utility>

namespace luster::engine {

using stereo_detail::kEyeDepthFormat;
using stereo_detail::kQueries;
using stereo_detail::layerBarrier;

std::unique_ptr<StereoRenderer> StereoRenderer::create(Device& device, const Scene& scene, uint32_t width,
                                                       uint32_t height, std::string& error, uint32_t maxGuardBandPx,
                                                       VkFormat layerFormat) {
  if (maxGuardBandPx > kMaxGuardBandPx) {
    error = "StereoRenderer::create: maxGuardBandPx " + std::to_string(maxGuardBandPx) + " exceeds kMaxGuardBandPx (" +
            std::to_string(kMaxGuardBandPx) + ")";
    return nullptr;
  }
  std::unique_ptr<StereoRenderer> r(new StereoRenderer());
  r->impl_ = std::make_unique<Impl>();
  Impl& m = *r->impl_;
  m.device = &device;
  m.width = width;
  m.height = height;
  m.znear = scene.nearPlane();
  m.maxGuardBand = maxGuardBandPx;
  m.layerFormat = layerFormat;  // GBufferPass::create refuses what the layers cannot be
  m.gbuffer = GBufferPass::create(device, scene, error, layerFormat);
  if (!m.gbuffer) return nullptr;
  for (int e = 0; e < 2; ++e) m.eyes[e] = m.gbuffer->createTargets(width, height);
  const VkImageUsageFlags usage =
      VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_SAMPLED_BIT;
  // The composites L and R (layers 0 and 1 in StereoPair form) are also render targets of the
  // two-view-render baseline, which draws each eye straight into them, and every layer is one of
  // the transparent draws (which blend over 0/1 and fade 2/3 in the Layers form).
  for (int i = 0; i < 4; ++i)
    m.layers[i] = createImage(device, width, height, layerFormat, usage | VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT);
  for (Image& s : m.scratch) s = createImage(device, width, height, layerFormat, usage);
  for (Image& s : m.warpedSpecular) s = createImage(device, width, height, layerFormat, usage);
  m.transparent = m.gbuffer->hasTransparent();
  for (int e = 0; e < 2 && m.transparent; ++e) {
    m.eyeDepth[e] = createImage(device, width, height, kEyeDepthFormat, usage);
    m.scratchDepth[e] = createImage(device, width, height, kEyeDepthFormat, usage);
  }
  m.peers = PeerReprojectPass::create(device, error);
  if (!m.peers) return nullptr;

  const ContextDesc cd = m.contextDesc(2, maxGuardBandPx);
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
    for (GBufferTargets& t : m.guarded) {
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
  if (s.guardBandPx > m.maxGuardBand) {
    error = "StereoSettings.guardBandPx " + std::to_string(s.guardBandPx) + " exceeds the renderer's maxGuardBandPx " +
            std::to_string(m.maxGuardBand) + " (StereoRenderer::create)";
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

  if (method == Method::OneViewGBuffer) {
    // The raster the performance path would run, its guard band included.
    GBufferTargets& t = m.centreTargets(1, s.guardBandPx);
    m.gbuffer->record(cmd, t, {view, guardedProjection(yfov, s.guardBandPx), centreEye},
                      s.roughness || s.roughnessTarget);
    m.lastDepth = &t.depth;
    m.lastFirstPersonMask = nullptr;
    return true;  // the layers keep what they held: only the raster is measured
  }
  // The baseline's forward renders hand each layer to every reader themselves.
  if (method == Method::TwoViewRender) return m.recordTwoViewRender(cmd, view, proj, cameraWorld, s, error);
  bool ok = false;
  if (method == Method::PeerCryEngine || method == Method::PeerInsomniac16) {
    ok = m.recordPeer(cmd, method == Method::PeerCryEngine ? PeerKind::CryEngine : PeerKind::Insomniac16, view, proj,
                      centreEye, s, error);
    m.lastDepth = &m.centreTargets(1).depth;
    m.lastFirstPersonMask = nullptr;
  } else if (method == Method::Performance || method == Method::Identity) {
    ok = m.recordPerformance(cmd, method == Method::Identity, view, proj, cameraWorld, s, error);
  } else {
    ok = m.recordReference(cmd, ctx, method, view, proj, cameraWorld, s, error);
  }
  if (!ok) return false;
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
    FloatImage image;
    std::string error;
    // decodeToRgba knows both layer formats (B10G11R11's alpha reads 1).
    if (!readbackImage(*m.device, m.layers[i], VK_IMAGE_LAYOUT_GENERAL, bytes) ||
        !decodeToRgba(m.layers[i].format, m.width, m.height, bytes, image, error))
      return false;
    out[i] = std::move(image.pixels);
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
GBufferTargets& StereoRenderer::cyclopean(uint32_t supersample, uint32_t guardBandPx) {
  return impl_->centreTargets(supersample, guardBandPx);
}
glm::mat4 StereoRenderer::guardedProjection(float yfov, uint32_t guardBandPx) const {
  return stereo_detail::widenedProjection(projection(yfov), impl_->width, guardBandPx);
}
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
