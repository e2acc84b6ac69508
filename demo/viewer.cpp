// luster-demo viewer: the frame loop. Per frame, one command buffer holds the stereo frame
// (StereoRenderer::record), the display pass, the UI and, when asked, the screenshot copy; the
// window waits on the fence before presenting, so every read-back below sees finished work.
#include "viewer.h"

#include "io/image_io.h"
#include "scene/scene_description.h"
#include "window/window.h"

#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_vulkan.h>
#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>

namespace luster::demo {
namespace {

ViewerState* gState = nullptr;  // GLFW callbacks carry no user data of ours (the window owns the pointer)
double gScroll = 0.0;

void onKey(GLFWwindow*, int key, int, int action, int mods) {
  if ((action == GLFW_PRESS || action == GLFW_REPEAT) && !ImGui::GetIO().WantCaptureKeyboard)
    handleKey(*gState, key, mods);
}
void onScroll(GLFWwindow*, double, double dy) { gScroll += dy; }

struct Resources {
  engine::Device* dev = nullptr;
  engine::Buffer maps{}, probes{};
  uint32_t mapsSs = 0;
  ~Resources() {
    if (maps.buffer) engine::destroyBuffer(*dev, maps);
    if (probes.buffer) engine::destroyBuffer(*dev, probes);
  }
};

/// The viewer state the command line asks for, before any key is pressed.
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

/// Loads the constraints file when it exists. A refused file named on the command line is an
/// error (false, `error` set); a refused default file is only reported.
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

/// Dear ImGui on the window's render pass; returns the descriptor pool it allocates from.
VkDescriptorPool initImGui(engine::Device& dev, engine::Window& window) {
  // Our callbacks first, so that the GLFW backend chains them.
  glfwSetKeyCallback(window.glfw(), onKey);
  glfwSetScrollCallback(window.glfw(), onScroll);
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini beside the binary
  ImGui::StyleColorsDark();
  VkDescriptorPoolSize poolSize{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 8};
  VkDescriptorPoolCreateInfo dpi{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  dpi.flags = VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT;
  dpi.maxSets = 8;
  dpi.poolSizeCount = 1;
  dpi.pPoolSizes = &poolSize;
  VkDescriptorPool pool = VK_NULL_HANDLE;
  vkCreateDescriptorPool(dev.device(), &dpi, nullptr, &pool);
  ImGui_ImplGlfw_InitForVulkan(window.glfw(), true);
  ImGui_ImplVulkan_InitInfo ii{};
  ii.Instance = dev.instance();
  ii.PhysicalDevice = dev.physicalDevice();
  ii.Device = dev.device();
  ii.QueueFamily = dev.queueFamily();
  ii.Queue = dev.queue();
  ii.DescriptorPool = pool;
  ii.MinImageCount = window.minImageCount();
  ii.ImageCount = std::max(window.imageCount(), window.minImageCount());
  ii.MSAASamples = VK_SAMPLE_COUNT_1_BIT;
  ImGui_ImplVulkan_Init(&ii, window.renderPass());
  dev.submitAndWait([](VkCommandBuffer cmd) { ImGui_ImplVulkan_CreateFontsTexture(cmd); });
  ImGui_ImplVulkan_DestroyFontUploadObjects();
  return pool;
}

void shutdownImGui(engine::Device& dev, VkDescriptorPool pool) {
  ImGui_ImplVulkan_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  vkDestroyDescriptorPool(dev.device(), pool, nullptr);
}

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

/// What one loop iteration decided before recording: camera, constraints, settings, the click.
struct FramePlan {
  glm::mat4 cameraWorld{1.0f}, proj{1.0f};
  std::vector<luster::Constraint> active;  ///< st.rig.microdisparity points into it: never copy a plan
  Probes probes;
  engine::StereoSettings st;
  uint32_t ss = 1;
  bool perf = true, wantMaps = false;
  bool pick = false;
  float pickX = 0, pickY = 0;
  FramePlan() = default;
  FramePlan(const FramePlan&) = delete;
  FramePlan& operator=(const FramePlan&) = delete;
};

/// The window, device and everything the frame loop keeps between frames.
class Viewer {
 public:
  Viewer(const Options& o, const engine::Scene& scene, const engine::CameraPath& path)
      : o_(o), scene_(scene), path_(path) {}

  /// State from the options, constraints file, device, renderer, window, display pass, ImGui.
  bool start(std::string& error);
  /// Frames until the window closes, Esc, --quit-after or an error.
  void run();
  /// Final checks and saves, the summary line, teardown. Returns the exit code.
  int finish();

 private:
  /// One loop iteration; false ends the loop.
  bool frame();
  void planFrame(GLFWwindow* gw, const ImGuiIO& io, float dt, FramePlan& plan);
  void setDisplayParams(const FramePlan& plan);
  /// Records and presents the frame. false: an error ends the loop. A skipped frame (swapchain
  /// rebuilt) leaves `presentedOne` false; `lastFrame` and `shot` are decided once a frame began.
  bool recordAndPresent(FramePlan& plan, bool& presentedOne, bool& lastFrame, bool& shot);
  void readProbeVisibility(const FramePlan& plan);
  void selectOrPlaceAnchor(const FramePlan& plan);
  void takeScreenshotIfAsked(bool shot);
  bool startRig(std::string& error);
  void applyRigSwitch();
  void advanceWalkthroughAndAutomation(GLFWwindow* gw);

  const Options& o_;
  const engine::Scene& scene_;
  const engine::CameraPath& path_;
  std::string error_;
  ViewerState s_;
  std::unique_ptr<engine::Device> dev_;
  std::unique_ptr<engine::StereoRenderer> renderer_;
  std::unique_ptr<engine::RigController> rig_;
  float hfov_ = 0;
  std::unique_ptr<engine::Window> window_;
  std::unique_ptr<engine::PresentPass> present_;
  Resources res_;
  VkDescriptorPool imguiPool_ = VK_NULL_HANDLE;
  FrameStats stats_;
  Visibility visibility_;
  uint32_t presented_ = 0;
  int status_ = 0, shotCount_ = 0;
  MouseLook mouse_;
  double lastTime_ = 0;
  engine::PresentParams pp_;
};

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
  renderer_ = engine::StereoRenderer::create(*dev_, scene_, o_.width, o_.height, error);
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
  imguiPool_ = initImGui(*dev_, *window_);
  lastTime_ = glfwGetTime();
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
      if (ok) rig_->record(cmd, renderer_->lastDepth(), renderer_->lastFirstPersonMask());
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

void Viewer::run() {
  while (!glfwWindowShouldClose(window_->glfw()) && !s_.quit && status_ == 0) {
    if (!frame()) break;
  }
}

void Viewer::planFrame(GLFWwindow* gw, const ImGuiIO& io, float dt, FramePlan& plan) {
  plan.ss = s_.stereo.supersample;
  const glm::mat4 walkPose =
      path_.at(s_.walkFrames == 1 ? 0.0f : float(s_.walkFrame) / float(s_.walkFrames - 1)).world();
  walkWithKeysAndMouse(gw, io.WantCaptureKeyboard, io.WantCaptureMouse, walkPose, dt, s_, mouse_);
  plan.cameraWorld = s_.freeWalk ? s_.camera.world() : walkPose;
  plan.proj = renderer_->projection(path_.yfov);
  if (gScroll != 0.0 && !io.WantCaptureMouse) s_.constraints.changeStrength(float(gScroll) * 0.25f);
  gScroll = 0.0;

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
    res_.maps = engine::createBuffer(*dev_, debugMapsSize(o_.width * plan.ss, o_.height * plan.ss),
                                     VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, false);
    res_.mapsSs = plan.ss;
  }
  const engine::Image* layers[4] = {&renderer_->layer(0), &renderer_->layer(1), &renderer_->layer(2),
                                    &renderer_->layer(3)};
  present_->setInputs(layers, res_.maps.buffer, res_.maps.size);
  plan.st.debugMaps = plan.wantMaps ? res_.maps.buffer : VK_NULL_HANDLE;

  setDisplayParams(plan);
  if (ImGui::IsMouseClicked(ImGuiMouseButton_Left) && !io.WantCaptureMouse)
    plan.pick = cursorToOutput(gw, pp_, s_.view, plan.ss, plan.pickX, plan.pickY);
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
  pp_.hasMaps = plan.wantMaps ? 1 : 0;
  pp_.exposure = s_.exposure;
  pp_.shiftScale = kMaxShiftPx * float(ss);
  // The HUD crosshair per eye at --hud-depth (demo/hud.h), drawn by the display pass after the
  // reprojection. (The ImGui panel is still drawn once, over the composed window.)
  pp_.hud = o_.hud.enabled ? 1 : 0;
  pp_.hudShift = hudShiftPx(renderer_->projection(path_.yfov)[0][0], o_.width, plan.st.rig.interaxial,
                            plan.st.rig.zeroParallaxDistance, o_.hud.depth);
  uint32_t cw = 0, ch = 0;
  engine::canvasSize(s_.view, o_.width, o_.height, o_.width * ss, o_.height * ss, cw, ch);
  engine::letterbox(cw, ch, ext.width, ext.height, pp_);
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
  rig_->record(cmd, renderer_->lastDepth(),
               renderer_->lastFirstPersonMask());  // this frame's depth sets the next frame's rig
  if (maps.buffer)
    engine::bufferBarrier(cmd, maps.buffer, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                          VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                          VK_ACCESS_2_SHADER_STORAGE_READ_BIT);
  // Depth probes at the anchors' pixels (performance path: the cyclopean depth of this frame).
  if (plan.perf && !plan.probes.empty())
    recordDepthProbes(cmd, renderer_->cyclopean(plan.ss).depth, plan.probes, plan.ss, res_.probes);
  window_->beginRenderPass(cmd, VkClearColorValue{{0.0f, 0.0f, 0.0f, 1.0f}});
  present_->record(cmd, window_->extent(), pp_);
  if (s_.ui) ImGui_ImplVulkan_RenderDrawData(ImGui::GetDrawData(), cmd);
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
  engine::Image& depth = renderer_->cyclopean(ss).depth;
  std::vector<uint8_t> bytes;
  const uint32_t px = std::min(uint32_t(plan.pickX * float(ss)), depth.width - 1);
  const uint32_t py = std::min(uint32_t(plan.pickY * float(ss)), depth.height - 1);
  if (!engine::readbackImage(*dev_, depth, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, bytes)) return;
  float z = 0;
  std::memcpy(&z, &bytes[(size_t(py) * depth.width + px) * 4], 4);
  const float ox = (float(px) + 0.5f) / float(ss), oy = (float(py) + 0.5f) / float(ss);
  if (!(z > 0.0f)) {
    s_.say("no surface under the cursor (sky)");
  } else if (!s_.constraints.add(
                 {unprojectPixel(ox, oy, z, plan.cameraWorld, plan.proj, o_.width, o_.height), 1.0f, 1e-3f})) {
    s_.say("at most 256 constraints");
  }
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

void Viewer::advanceWalkthroughAndAutomation(GLFWwindow* gw) {
  if (!s_.freeWalk && (!s_.paused || s_.stepOnce)) s_.walkFrame = (s_.walkFrame + 1) % s_.walkFrames;
  s_.stepOnce = false;
  if (o_.viewCycle > 0 && presented_ % uint32_t(o_.viewCycle) == 0) nextViewInCycle(s_);
  if (o_.rigToggleAt >= 0 && presented_ == uint32_t(o_.rigToggleAt) + 1) s_.rigAuto = !s_.rigAuto;
  if (o_.resizeAt >= 0 && presented_ == uint32_t(o_.resizeAt) + 1)
    glfwSetWindowSize(gw, int(o_.resizeWidth), int(o_.resizeHeight));
}

bool Viewer::frame() {
  glfwPollEvents();
  const double now = glfwGetTime();
  const float dt = float(std::min(0.1, now - lastTime_));
  stats_.loopMs = 0.9 * stats_.loopMs + 0.1 * (now - lastTime_) * 1000.0;
  lastTime_ = now;
  ImGui_ImplVulkan_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
  const ImGuiIO& io = ImGui::GetIO();
  GLFWwindow* gw = window_->glfw();

  FramePlan plan;
  planFrame(gw, io, dt, plan);
  if (s_.ui) {
    drawPanel(s_, stats_, dev_->name());
    drawAnchorMarkers(s_, plan.probes, plan.active, pp_, plan.ss);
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
  shutdownImGui(*dev_, imguiPool_);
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

}  // namespace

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
