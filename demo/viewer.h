// luster-demo's interactive viewer: the state shared by the frame loop (viewer.cpp) and the
// control panel / keyboard (viewer_ui.cpp).
#pragma once

#include "constraints.h"
#include "options.h"
#include "window/present_pass.h"

#include <string>

struct GLFWwindow;

namespace luster::demo {

enum class Highlight { Physical, OnSurface, Microdisparity };

/// A free-walk camera: position plus yaw (about +Y) and pitch.
struct FreeCamera {
  glm::vec3 position{0.0f};
  float yaw = 0.0f, pitch = 0.0f;
  glm::vec3 forward() const;
  glm::mat4 world() const;
  void lookFrom(const glm::mat4& cameraWorld);  ///< takes over a walkthrough pose
};

struct FrameStats {
  double frameMs = 0;     ///< submit to fence: stereo frame + display pass + UI
  double loopMs = 0;      ///< whole loop iteration (events, UI, frame, present)
  engine::PassTimes passes;
  bool havePasses = false;
  size_t activeConstraints = 0;
};

struct ViewerState {
  engine::DisplayView view = engine::DisplayView::Anaglyph;
  int mapPlane = 0;
  Highlight highlight = Highlight::Microdisparity;
  bool twoView = false;  ///< two-view reference instead of the performance path
  engine::StereoSettings stereo;
  float exposure = 1.0f;
  bool ui = true, freeWalk = false, paused = false, stepOnce = false, quit = false, screenshotKey = false;
  bool saveKey = false, loadKey = false;
  int walkFrame = 0, walkFrames = 60;
  float moveSpeed = 1.0f;  ///< scene units per second (from the scene's size)
  FreeCamera camera;
  ConstraintSet constraints;
  std::string constraintsPath;
  std::string status;  ///< last message (shown on screen and printed)
  bool mapsAvailable() const { return !twoView; }
  engine::Method method() const;
  void say(const std::string& text);
};

/// Keyboard shortcuts (the list is in kHelp, shown by --help and in the panel).
void handleKey(ViewerState& s, int key, int mods);
/// The Dear ImGui control panel; call between ImGui::NewFrame and ImGui::Render.
void drawPanel(ViewerState& s, const FrameStats& stats, const std::string& deviceName);
/// Next view in the automation cycle: the five image views, then every map plane.
void nextViewInCycle(ViewerState& s);
const char* viewName(engine::DisplayView v, int plane);

}  // namespace luster::demo
