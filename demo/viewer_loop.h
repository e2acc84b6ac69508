// luster-demo viewer: the frame loop's objects, shared by viewer.cpp (start, record and present,
// teardown) and viewer_plan.cpp (what each frame shows: camera, rig, constraints, display
// parameters, and the read-backs after it).
#pragma once

#include "ui_layer.h"
#include "viewer.h"
#include "window/window.h"

#include <memory>
#include <string>
#include <vector>

struct ImGuiIO;

namespace luster::demo {

/// Buffers the loop keeps between frames: the debug maps (at the supersampling they were made for)
/// and the depth probes at the anchors.
struct Resources {
  engine::Device* dev = nullptr;
  engine::Buffer maps{}, probes{};
  uint32_t mapsSs = 0;
  Resources() = default;
  Resources(const Resources&) = delete;
  Resources& operator=(const Resources&) = delete;
  ~Resources() {
    if (maps.buffer) engine::destroyBuffer(*dev, maps);
    if (probes.buffer) engine::destroyBuffer(*dev, probes);
  }
};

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

/// The viewer state the command line asks for, before any key is pressed.
void applyOptions(const Options& o, const engine::Scene& scene, const engine::CameraPath& path, ViewerState& s);
/// Loads the constraints file when it exists. A refused file named on the command line is an
/// error (false, `error` set); a refused default file is only reported.
bool loadStartupConstraints(const Options& o, ViewerState& s, std::string& error);

/// The window, device and everything the frame loop keeps between frames.
class Viewer {
 public:
  Viewer(const Options& o, const engine::Scene& scene, const engine::CameraPath& path)
      : o_(o), scene_(scene), path_(path) {}

  /// State from the options, constraints file, device, renderer, window, display pass, UI layer.
  bool start(std::string& error);
  /// Frames until the window closes, Esc, --quit-after or an error.
  void run();
  /// Final checks and saves, the summary line, teardown. Returns the exit code.
  int finish();

 private:
  /// One loop iteration; false ends the loop.
  bool frame();
  /// `scroll`: the mouse wheel since the last frame.
  void planFrame(GLFWwindow* gw, const ImGuiIO& io, float dt, double scroll, FramePlan& plan);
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
  std::unique_ptr<UiLayer> ui_;
  Resources res_;
  FrameStats stats_;
  Visibility visibility_;
  uint32_t presented_ = 0;
  int status_ = 0, shotCount_ = 0;
  MouseLook mouse_;
  double lastTime_ = 0;
  engine::PresentParams pp_;  ///< the display parameters of the frame last planned (then shown)
};

}  // namespace luster::demo
