// luster-demo viewer: what each frame shows (camera, rig, constraints, display parameters) and
// what the loop reads back after it (probe visibility, the click's anchor), plus the start-up state.
#include "viewer_loop.h"

#include "hud.h"
#include "io/image_io.h"

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>

namespace luster::demo {

void applyOptions(const Options& o, const engine::Scene& scene, const engine::CameraPath& path, ViewerState& s) {
  s.view = engine::DisplayView(o.view);
  s.mapPlane = o.mapPlane;
  s.stereo = o.stereo;
  s.rigAuto = o.rig.mode == engine::RigMode::Auto;
  s.exposure = o.exposure;
  s.ui = o.ui;
  s.freeWalk = o.freeWalk;
  s.paused = o.paused;
  s.walkFrames = std::max(1, o.frames);
  s.twoView = o.method != engine::Method::Performance;
  s.highlight = o.method == engine::Method::TwoViewPhysical    ? Highlight::Physical
                : o.method == engine::Method::TwoViewOnSurface ? Highlight::OnSurface
                : o.method == engine::Method::Performance && o.stereo.specular == SpecularMode::OnSurface
                    ? Highlight::OnSurface
                    : Highlight::Microdisparity;
  s.moveSpeed = std::max(0.5f, 0.15f * glm::length(scene.boundsMax - scene.boundsMin));
  s.camera.lookFrom(path.at(0.0f).world());
  s.constraintsPath = o.constraints.empty() ? defaultConstraintsPath(o.scene) : o.constraints;
}

bool loadStartupConstraints(const Options& o, ViewerState& s, std::string& error) {
  if (!std::filesystem::exists(s.constraintsPath)) return true;
  std::vector<Anchor> loaded;
  if (!loadConstraints(s.constraintsPath, loaded, error)) {
    error = "refused " + error;
    if (!o.constraints.empty()) return false;  // asked for explicitly: do not go on without it
    s.say(error);
    return true;
  }
  s.constraints.replace(loaded);
  s.say("loaded " + std::to_string(loaded.size()) + " constraints from " + s.constraintsPath);
  return true;
}

// The rig controller, primed on the first frame's view as luster-demo --headless does, so that
// frame k of the viewer has the rig of headless frame k.
bool Viewer::startRig(std::string& error) {
  rig_ = engine::RigController::create(*dev_, o_.width * 2, o_.rig.mode, o_.rig.budget, o_.stereo.rig, error);
  if (!rig_) return false;
  hfov_ = engine::horizontalFov(path_.yfov, o_.width, o_.height);
  if (o_.rig.mode == engine::RigMode::Auto) {
    const glm::mat4 world = s_.freeWalk ? s_.camera.world() : path_.at(0.0f).world();
    bool ok = true;
    dev_->submitAndWait([&](VkCommandBuffer cmd) {
      ok = renderer_->record(cmd, engine::Method::OneViewGBuffer, world, path_.yfov, s_.stereo, error);
      if (ok)
        rig_->record(cmd, renderer_->lastDepth(), renderer_->lastFirstPersonMask(), o_.width * s_.stereo.supersample);
    });
    if (!ok) return false;
    rig_->prime(renderer_->nearPlane(), hfov_);
  }
  s_.rig = rig_->state();
  return true;
}

// The panel's or R's auto/manual switch; manual starts from the values auto had (no jump).
void Viewer::applyRigSwitch() {
  const engine::RigMode want = s_.rigAuto ? engine::RigMode::Auto : engine::RigMode::Manual;
  if (want != rig_->state().mode) {
    rig_->setMode(want);
    if (want == engine::RigMode::Manual) {
      s_.stereo.rig.interaxial = rig_->state().values.interaxial;
      s_.stereo.rig.zeroParallaxDistance = rig_->state().values.zeroParallax;
    }
  }
  if (want == engine::RigMode::Manual) rig_->setManual(s_.stereo.rig);
  s_.rig = rig_->state();
}

void Viewer::planFrame(GLFWwindow* gw, const ImGuiIO& io, float dt, double scroll, FramePlan& plan) {
  plan.ss = s_.stereo.supersample;
  const glm::mat4 walkPose =
      path_.at(s_.walkFrames == 1 ? 0.0f : float(s_.walkFrame) / float(s_.walkFrames - 1)).world();
  walkWithKeysAndMouse(gw, io.WantCaptureKeyboard, io.WantCaptureMouse, walkPose, dt, s_, mouse_);
  plan.cameraWorld = s_.freeWalk ? s_.camera.world() : walkPose;
  plan.proj = renderer_->projection(path_.yfov);
  if (scroll != 0.0 && !io.WantCaptureMouse) s_.constraints.changeStrength(float(scroll) * 0.25f);

  constraintsOnScreen(s_.constraints, visibility_, plan.cameraWorld, plan.proj, o_, plan.active, plan.probes);
  stats_.activeConstraints = plan.active.size();
  plan.perf = !s_.twoView;
  plan.st = s_.stereo;
  applyRigSwitch();
  plan.st.rig.interaxial = s_.rig.values.interaxial;
  plan.st.rig.zeroParallaxDistance = s_.rig.values.zeroParallax;
  plan.st.specular = s_.highlight == Highlight::OnSurface ? SpecularMode::OnSurface : SpecularMode::Microdisparity;
  plan.st.rig.microdisparity.constraints = plan.active.data();
  plan.st.rig.microdisparity.constraintCount = uint32_t(plan.active.size());
  plan.wantMaps = s_.view == engine::DisplayView::Map && plan.perf;
  if (plan.wantMaps && res_.mapsSs != plan.ss) {  // the planes are at the supersampled input size
    vkDeviceWaitIdle(dev_->device());
    if (res_.maps.buffer) engine::destroyBuffer(*dev_, res_.maps);
    res_.maps =
        engine::createBuffer(*dev_, debugMapsSize((o_.width + 2 * plan.st.guardBandPx) * plan.ss, o_.height * plan.ss),
                             VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, false);
    res_.mapsSs = plan.ss;
  }
  const engine::Image* layers[4] = {&renderer_->layer(0), &renderer_->layer(1), &renderer_->layer(2),
                                    &renderer_->layer(3)};
  present_->setInputs(layers, res_.maps.buffer, res_.maps.size, ui_->image());
  plan.st.debugMaps = plan.wantMaps ? res_.maps.buffer : VK_NULL_HANDLE;

  setDisplayParams(plan);
  if (ImGui::IsMouseClicked(ImGuiMouseButton_Left) && !io.WantCaptureMouse)
    plan.pick = cursorToOutput(gw, pp_, plan.pickX, plan.pickY);
  if (int(presented_) == o_.clickAt && o_.clickX < float(o_.width) && o_.clickY < float(o_.height))
    plan.pick = true, plan.pickX = o_.clickX, plan.pickY = o_.clickY;
}

void Viewer::setDisplayParams(const FramePlan& plan) {
  const uint32_t ss = plan.ss;
  const VkExtent2D ext = window_->extent();
  pp_.view = int(s_.view);
  pp_.plane = int(kMapPlanes[s_.mapPlane % kMapCount]);
  pp_.outW = int(o_.width), pp_.outH = int(o_.height);
  pp_.inW = int(o_.width * ss), pp_.inH = int(o_.height * ss);
  pp_.mapStride = int((o_.width + 2 * plan.st.guardBandPx) * ss);  // the maps' planes cover the guard band
  pp_.hasMaps = plan.wantMaps ? 1 : 0;
  pp_.exposure = s_.exposure;
  pp_.shiftScale = kMaxShiftPx * float(ss);
  // The HUD per eye at --hud-depth (demo/hud.h), drawn by the display pass after the reprojection:
  // the crosshair (--hud) and the UI layer (the panel, H / --no-ui), both shifted by +-hudShift.
  pp_.hud = o_.hud.enabled ? 1 : 0;
  pp_.ui = s_.ui ? 1 : 0;
  pp_.hudShift = hudShiftPx(renderer_->projection(path_.yfov)[0][0], o_.width, plan.st.rig.interaxial,
                            plan.st.rig.zeroParallaxDistance, hudDepthOf(o_.hud, plan.st.rig.zeroParallaxDistance));
  uint32_t cw = 0, ch = 0;
  engine::canvasSize(s_.view, o_.width, o_.height, o_.width * ss, o_.height * ss, cw, ch);
  engine::letterbox(cw, ch, ext.width, ext.height, pp_);
}

void Viewer::readProbeVisibility(const FramePlan& plan) {
  if (!(plan.perf && !plan.probes.empty())) {
    visibility_.clear();
    return;
  }
  const auto& anchors = s_.constraints.anchors();
  visibility_.assign(anchors.size(), {glm::vec3(NAN), true});
  const float* d = static_cast<const float*>(res_.probes.mapped);
  for (size_t k = 0; k < plan.probes.size(); ++k) {
    const size_t i = size_t(plan.probes[k].first);
    visibility_[i] = {anchors[i].position, anchorVisible(plan.probes[k].second, d[k], renderer_->nearPlane())};
  }
}

void Viewer::selectOrPlaceAnchor(const FramePlan& plan) {
  // Select an anchor near the click; otherwise read the cyclopean depth and place one there.
  int nearest = -1;
  for (const auto& [i, p] : plan.probes)
    if (std::hypot(p.x - plan.pickX, p.y - plan.pickY) < 10.0f) nearest = i;
  if (nearest >= 0) {
    s_.constraints.select(nearest);
    return;
  }
  const uint32_t ss = plan.ss;
  if (!plan.perf) {  // the references keep no cyclopean G-buffer: render one for the pick
    engine::StereoSettings ps = plan.st;
    ps.debugMaps = VK_NULL_HANDLE;
    dev_->submitAndWait([&](VkCommandBuffer c) {
      renderer_->record(c, engine::Method::Performance, plan.cameraWorld, path_.yfov, ps, error_);
    });
  }
  // With a guard band output pixel x is the centre view's column s (x + G).
  const uint32_t band = plan.st.guardBandPx * ss;
  engine::Image& depth = renderer_->cyclopean(ss, plan.st.guardBandPx).depth;
  std::vector<uint8_t> bytes;
  const uint32_t px = std::min(uint32_t(plan.pickX * float(ss)) + band, depth.width - 1);
  const uint32_t py = std::min(uint32_t(plan.pickY * float(ss)), depth.height - 1);
  if (!engine::readbackImage(*dev_, depth, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, bytes)) return;
  float z = 0;
  std::memcpy(&z, &bytes[(size_t(py) * depth.width + px) * 4], 4);
  const float ox = (float(px - band) + 0.5f) / float(ss), oy = (float(py) + 0.5f) / float(ss);
  if (!(z > 0.0f)) {
    s_.say("no surface under the cursor (sky)");
  } else if (!s_.constraints.add(
                 {unprojectPixel(ox, oy, z, plan.cameraWorld, plan.proj, o_.width, o_.height), 1.0f, 1e-3f})) {
    s_.say("at most 256 constraints");
  }
}

void Viewer::advanceWalkthroughAndAutomation(GLFWwindow* gw) {
  if (!s_.freeWalk && (!s_.paused || s_.stepOnce)) s_.walkFrame = (s_.walkFrame + 1) % s_.walkFrames;
  s_.stepOnce = false;
  if (o_.viewCycle > 0 && presented_ % uint32_t(o_.viewCycle) == 0) nextViewInCycle(s_);
  if (o_.rigToggleAt >= 0 && presented_ == uint32_t(o_.rigToggleAt) + 1) s_.rigAuto = !s_.rigAuto;
  if (o_.resizeAt >= 0 && presented_ == uint32_t(o_.resizeAt) + 1)
    glfwSetWindowSize(gw, int(o_.resizeWidth), int(o_.resizeHeight));
}

}  // namespace luster::demo
