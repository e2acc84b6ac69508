// What each method of StereoRenderer records (the references, the baseline, the performance path
// and the peers); stereo_renderer.cpp orders the layers around them.
#include "stereo/stereo_renderer_impl.h"

#include <cstring>

namespace luster::engine {

using stereo_detail::kMaxDisparityPx;
using stereo_detail::layerBarrier;
using stereo_detail::ref;

bool StereoRenderer::Impl::recordTwoViewRender(VkCommandBuffer cmd, const glm::mat4& view, const glm::mat4& proj,
                                               const glm::mat4& cameraWorld, const StereoSettings& s,
                                               std::string& error) {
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
    if (!gbuffer->recordForward(cmd, eyes[e], layers[e], v, error) ||
        !recordTransparent(cmd, e, s.form, eyes[e].depth, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, view, proj,
                           cameraWorld, s.rig, error))
      return false;
  }
  lastDepth = &eyes[0].depth;
  lastFirstPersonMask = nullptr;
  return true;
}

bool StereoRenderer::Impl::recordPerformance(VkCommandBuffer cmd, bool identity, const glm::mat4& view,
                                             const glm::mat4& proj, const glm::mat4& cameraWorld,
                                             const StereoSettings& s, std::string& error) {
  const glm::vec3 centreEye = glm::vec3(cameraWorld[3]);
  const uint32_t ss = s.supersample == 2 && !identity ? 2 : 1;
  // The guard band: a wider centre view (same focal length in pixels), the eyes cropped to its middle.
  const uint32_t guard = identity ? 0u : s.guardBandPx;
  GBufferTargets& t = centreTargets(ss, guard);
  const glm::mat4 centreProj = stereo_detail::widenedProjection(proj, width, guard);
  // The first-person layer: the held instances drawn into the G-buffer and its mask, their own rig.
  const bool fp = s.firstPerson && !identity;
  gbuffer->record(cmd, t, {view, centreProj, centreEye, fp}, s.roughness || s.roughnessTarget);
  lastDepth = &t.depth;
  lastFirstPersonMask = fp ? &t.firstPersonMask : nullptr;
  DispatchDesc d = baseDesc(cmd, t, s.form, s.roughness);
  d.supersample = ss;
  d.guardBand = guard;
  if (fp) {
    d.firstPersonMask = ref(t.firstPersonMask);
    d.firstPerson = s.firstPersonRig;
  }
  for (int i = 0; i < 4; ++i) d.outputs[i] = ref(layers[i]);
  std::memcpy(d.projection, &centreProj[0][0], sizeof(d.projection));  // the inputs' projection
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
  d.timestamps = queries;
  d.debugMaps = s.debugMaps;
  for (int e = 0; e < 2 && transparent; ++e) d.depthOutputs[e] = ref(eyeDepth[e]);
  lastStampSets = 1;
  if (!dispatch(passes, d, error)) return false;
  StereoRig rig = s.rig;
  if (identity) rig.interaxial = 0.0f;  // the centre view for both eyes, transparents included
  for (int e = 0; e < 2; ++e) {
    if (!recordTransparent(cmd, e, s.form, eyeDepth[e], VK_IMAGE_LAYOUT_GENERAL, view, proj, cameraWorld, rig, error))
      return false;
  }
  return true;
}

bool StereoRenderer::Impl::recordReference(VkCommandBuffer cmd, luster::Context* ctx, Method method,
                                           const glm::mat4& view, const glm::mat4& proj, const glm::mat4& cameraWorld,
                                           const StereoSettings& s, std::string& error) {
  const glm::vec3 centreEye = glm::vec3(cameraWorld[3]);
  for (int e = 0; e < 2; ++e) {
    const Eye eye = e == 0 ? Eye::Left : Eye::Right;
    const glm::mat4 ev = eyeView(view, s.rig, eye), ep = eyeProjection(proj, s.rig, eye);
    const glm::vec3 shading = method == Method::TwoViewPhysical ? eyePosition(cameraWorld, s.rig, eye) : centreEye;
    GBufferTargets& t = eyeTargets(e, s.supersample);
    gbuffer->record(cmd, t, {ev, ep, shading}, s.roughness || s.roughnessTarget);
    if (e == 0) {
      lastDepth = &t.depth;
      lastFirstPersonMask = nullptr;
    }
    // The eye's own layers, through the library with b = 0 (an Exact dispatch with d = 0 is the
    // identity through the same colour fetch as the performance path, so b = 0 compares equal);
    // for the microdisparity reference its only other effect is the eye's own w-bar warp.
    DispatchDesc d = baseDesc(cmd, t, s.form, s.roughness);
    d.supersample = s.supersample;
    std::memcpy(d.projection, &ep[0][0], sizeof(d.projection));
    d.stereo = s.rig;
    d.stereo.interaxial = 0.0f;
    const bool micro = method == Method::TwoViewMicrodisparity;
    d.mode = DibrMode::Exact;
    d.specularMode = micro ? SpecularMode::Microdisparity : SpecularMode::OnSurface;
    // The eye's own slots: left eye -> outputs 0 (and 2), right eye -> outputs 1 (and 3).
    d.outputs[0] = ref(e == 0 ? layers[0] : scratch[0]);
    d.outputs[1] = ref(e == 0 ? scratch[0] : layers[1]);
    d.outputs[2] = ref(e == 0 ? layers[2] : scratch[1]);
    d.outputs[3] = ref(e == 0 ? scratch[1] : layers[3]);
    // The eye's own depth slot, through the same b = 0 copy (and s x s rule) as the colour.
    if (transparent) d.depthOutputs[e] = ref(eyeDepth[e]);
    if (micro) {
      d.timestamps = queries;
      d.firstTimestamp = uint32_t(e) * kTimestampCount;
      lastStampSets = uint32_t(e) + 1;
    }
    if (!dispatch(ctx, d, error)) return false;
    // Both dispatches write the scratch images: order the second after the first (WAW).
    for (Image* sc : {&scratch[0], &scratch[1], &scratchDepth[0], &scratchDepth[1]}) {
      if (!sc->image) continue;
      layerBarrier(cmd, *sc, VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                   VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                   VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
    }
  }
  for (int e = 0; e < 2; ++e) {
    if (!recordTransparent(cmd, e, s.form, eyeDepth[e], VK_IMAGE_LAYOUT_GENERAL, view, proj, cameraWorld, s.rig, error))
      return false;
  }
  return true;
}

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

}  // namespace luster::engine
