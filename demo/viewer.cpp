// luster-demo viewer: the frame loop. Per frame, one command buffer holds the stereo frame
// (StereoRenderer::record), the UI layer (ui_layer.h), the display pass that composes both and,
// when asked, the screenshot copy; the window waits on the fence before presenting, so every
// read-back (viewer_plan.cpp) sees finished work.
#include "viewer_loop.h"

#include "io/image_io.h"
#include "scene/scene_description.h"

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <cstdio>

namespace luster::demo {
namespace {

ViewerState* gState = nullptr;  // GLFW callbacks carry no user data of ours (the window owns the pointer)
double gScroll = 0.0;

void onKey(GLFWwindow*, int key, int, int action, int mods) {
  if ((action == GLFW_PRESS || action == GLFW_REPEAT) && !ImGui::GetIO().WantCaptureKeyboard)
    handleKey(*gState, key, mods);
}
void onScroll(GLFWwindow*, double, double dy) { gScroll += dy; }

/// Writes the swapchain copy of the last frame as a PNG; false on a write error.
bool writeScreenshot(const engine::Window& window, const std::string& file, ViewerState& s, std::string& error) {
  std::vector<uint8_t> rgba;
  uint32_t w = 0, h = 0;
  window.screenshot(rgba, w, h);
  engine::FloatImage img{w, h, 3, std::vector<float>(size_t(w) * h * 3)};
  for (size_t i = 0; i < size_t(w) * h; ++i)
    for (int c = 0; c < 3; ++c) img.pixels[i * 3 + size_t(c)] = float(rgba[i * 4 + size_t(c)]) / 255.0f;
  if (!engine::writePngDirect(file, img, error)) return false;
  s.say("screenshot " + file + " (" + std::to_string(w) + "x" + std::to_string(h) + ")");
  return true;
}

}  // namespace

bool Viewer::start(std::string& error) {
  gState = &s_;
  applyOptions(o_, scene_, path_, s_);
  if (!loadStartupConstraints(o_, s_, error)) return false;
  engine::DeviceOptions dopt;
  dopt.preference = o_.device;
  dopt.instanceExtensions = engine::Window::requiredInstanceExtensions();
  dopt.swapchain = true;
  dev_ = engine::Device::create(dopt, error);
  if (!dev_) return false;
  renderer_ = engine::StereoRenderer::create(*dev_, scene_, o_.width, o_.height, error, o_.stereo.guardBandPx);
  if (!renderer_) return false;
  if (!startRig(error)) return false;
  uint32_t cw = 0, ch = 0;
  engine::canvasSize(s_.view, o_.width, o_.height, o_.width, o_.height, cw, ch);
  while (cw > 1920 || ch > 1200) cw /= 2, ch /= 2;  // a window that fits a common screen
  engine::WindowDesc wd;
  wd.title = "Luster - " + scene_.name;
  wd.width = int(cw);
  wd.height = int(ch);
  wd.vsync = o_.vsync;
  window_ = engine::Window::create(*dev_, wd, error);
  if (!window_) return false;
  present_ = engine::PresentPass::create(*dev_, window_->renderPass(), error);
  if (!present_) return false;
  res_.dev = dev_.get();
  res_.probes =
      engine::createBuffer(*dev_, (kMaxConstraints + 1) * sizeof(float), VK_BUFFER_USAGE_TRANSFER_DST_BIT, true);
  // Our callbacks first, so that ImGui's GLFW backend chains them.
  glfwSetKeyCallback(window_->glfw(), onKey);
  glfwSetScrollCallback(window_->glfw(), onScroll);
  ui_ = UiLayer::create(*dev_, *window_, o_.width, o_.height, error);
  if (!ui_) return false;
  lastTime_ = glfwGetTime();
  return true;
}

void Viewer::run() {
  while (!glfwWindowShouldClose(window_->glfw()) && !s_.quit && status_ == 0) {
    if (!frame()) break;
  }
}

bool Viewer::recordAndPresent(FramePlan& plan, bool& presentedOne, bool& lastFrame, bool& shot) {
  presentedOne = false;
  VkCommandBuffer cmd = VK_NULL_HANDLE;
  if (!window_->beginFrame(cmd, error_)) {
    if (!error_.empty()) status_ = 1;
    return true;  // skipped (swapchain rebuilt): the walkthrough does not advance
  }
  lastFrame = o_.quitAfter > 0 && presented_ + 1 >= uint32_t(o_.quitAfter);
  shot = (s_.screenshotKey || (lastFrame && !o_.screenshot.empty())) && window_->canScreenshot();
  const engine::Buffer& maps = res_.maps;
  if (maps.buffer)
    engine::bufferBarrier(cmd, maps.buffer, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                          VK_ACCESS_2_SHADER_STORAGE_READ_BIT, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                          VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
  if (!renderer_->record(cmd, s_.method(), plan.cameraWorld, path_.yfov, plan.st, error_)) status_ = 1;
  // This frame's depth sets the next frame's rig (the eyes' middle columns of a guard-banded view).
  rig_->record(cmd, renderer_->lastDepth(), renderer_->lastFirstPersonMask(), o_.width * plan.ss);
  if (maps.buffer)
    engine::bufferBarrier(cmd, maps.buffer, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                          VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                          VK_ACCESS_2_SHADER_STORAGE_READ_BIT);
  // Depth probes at the anchors' pixels (performance path: the cyclopean depth of this frame).
  if (plan.perf && !plan.probes.empty())
    recordDepthProbes(cmd, renderer_->cyclopean(plan.ss, plan.st.guardBandPx).depth, plan.probes, plan.ss,
                      plan.st.guardBandPx, res_.probes);
  // The panel into the UI layer (eye px), then the display pass composites it into each eye.
  ui_->record(cmd, s_.ui);
  window_->beginRenderPass(cmd, VkClearColorValue{{0.0f, 0.0f, 0.0f, 1.0f}});
  present_->record(cmd, window_->extent(), pp_);
  vkCmdEndRenderPass(cmd);
  if (shot) window_->recordScreenshotCopy(cmd);
  const double ms = window_->endFrame(error_);
  if (ms < 0.0 || status_ != 0) {
    status_ = 1;
    return false;
  }
  presentedOne = true;
  ++presented_;
  stats_.frameMs = presented_ == 1 ? ms : 0.9 * stats_.frameMs + 0.1 * ms;
  stats_.havePasses = renderer_->passTimes(stats_.passes);
  return true;
}

void Viewer::takeScreenshotIfAsked(bool shot) {
  if (shot) {
    char name[64];
    std::snprintf(name, sizeof(name), "luster-shot-%03d.png", shotCount_++);
    const std::string file = s_.screenshotKey || o_.screenshot.empty() ? std::string(name) : o_.screenshot;
    s_.screenshotKey = false;
    if (!writeScreenshot(*window_, file, s_, error_)) status_ = 1;
  } else if (s_.screenshotKey) {
    s_.screenshotKey = false;
    s_.say("this swapchain does not allow screenshots (no TRANSFER_SRC)");
  }
}

bool Viewer::frame() {
  glfwPollEvents();
  const double now = glfwGetTime();
  const float dt = float(std::min(0.1, now - lastTime_));
  stats_.loopMs = 0.9 * stats_.loopMs + 0.1 * (now - lastTime_) * 1000.0;
  lastTime_ = now;
  ui_->newFrame(pp_);  // the cursor against the frame on screen (pp_ is still its parameters)
  const ImGuiIO& io = ImGui::GetIO();
  GLFWwindow* gw = window_->glfw();

  FramePlan plan;
  planFrame(gw, io, dt, gScroll, plan);
  gScroll = 0.0;
  if (s_.ui) {
    drawPanel(s_, stats_, dev_->name());
    drawAnchorMarkers(s_, plan.probes, plan.active);
  }
  ImGui::Render();

  bool presentedOne = false, lastFrame = false, shot = false;
  if (!recordAndPresent(plan, presentedOne, lastFrame, shot)) return false;
  if (!presentedOne) return true;  // skipped frame: nothing to read back, the walkthrough waits

  // Read-backs of the finished frame.
  rig_->update(renderer_->nearPlane(), hfov_);
  s_.rig = rig_->state();
  readProbeVisibility(plan);
  if (plan.pick) selectOrPlaceAnchor(plan);
  saveOrLoadConstraintsOnKey(s_, error_);
  takeScreenshotIfAsked(shot);
  // Walkthrough, pause / step, automation.
  advanceWalkthroughAndAutomation(gw);
  return !lastFrame;
}

int Viewer::finish() {
  if (o_.quitAfter > 0 && status_ == 0 && !o_.screenshot.empty() && !window_->canScreenshot()) {
    std::fprintf(stderr, "luster-demo: the swapchain does not allow TRANSFER_SRC: no screenshot\n");
    status_ = 1;
  }
  if (o_.saveAtExit && status_ == 0) {
    if (saveConstraints(s_.constraintsPath, s_.constraints.anchors(), error_))
      s_.say("saved " + std::to_string(s_.constraints.anchors().size()) + " constraints to " + s_.constraintsPath);
    else
      status_ = 1;
  }
  vkDeviceWaitIdle(dev_->device());
  ui_.reset();  // ImGui's GLFW backend gives the window its callbacks back: before the window goes
  const VkExtent2D ext = window_->extent();
  std::printf("luster-demo: presented %u frames, %u swapchain recreations, final window %ux%u\n", presented_,
              window_->recreations(), ext.width, ext.height);
  const engine::RigState& rig = rig_->state();
  std::printf("luster-demo: rig %s, interaxial %.9g, zero parallax %.9g\n", engine::rigModeName(rig.mode),
              double(rig.values.interaxial), double(rig.values.zeroParallax));
  if (status_ != 0 && !error_.empty()) std::fprintf(stderr, "luster-demo: %s\n", error_.c_str());
  present_.reset();
  window_.reset();
  renderer_.reset();
  if (dev_->validationErrorCount() > 0) {
    std::fprintf(stderr, "luster-demo: %u validation errors\n", dev_->validationErrorCount());
    status_ = status_ ? status_ : 3;
  }
  return status_;
}

int runViewer(const Options& o) {
  std::string error;
  engine::Scene scene;
  engine::CameraPath path;
  auto fail = [&](const std::string& why) {
    std::fprintf(stderr, "luster-demo: %s\n", why.c_str());
    return 1;
  };
  std::vector<std::string> warnings;
  if (!engine::loadAnyScene(o.scene, scene, path, error, &warnings)) return fail(error);
  if (!o.environment.empty()) engine::setEnvironmentFile(scene, o.environment);
  if (const size_t n = engine::printSceneWarnings("luster-demo", warnings); n > 0)
    std::printf("luster-demo: %s: %zu triangles, %zu loader warnings\n", scene.name.c_str(), scene.triangleCount(), n);
  if (!engine::Window::initGlfw(error)) return fail(error);
  struct GlfwGuard {
    ~GlfwGuard() { engine::Window::terminateGlfw(); }
  } glfwGuard;
  Viewer viewer(o, scene, path);
  if (!viewer.start(error)) return fail(error);
  viewer.run();
  return viewer.finish();
}

}  // namespace luster::demo
