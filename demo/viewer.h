// luster-demo's interactive viewer: the state shared by the frame loop (viewer.cpp, viewer_plan.cpp,
// viewer_loop.h), the control panel / keyboard / walking (viewer_ui.cpp) and the constraints on
// screen (viewer_anchors.cpp).
#pragma once

#include "constraints.h"
#include "options.h"
#include "window/present_pass.h"

#include <string>
#include <utility>
#include <vector>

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
  double frameMs = 0;  ///< submit to fence: stereo frame + display pass + UI
  double loopMs = 0;   ///< whole loop iteration (events, UI, frame, present)
  engine::PassTimes passes;
  bool havePasses = false;
  size_t activeConstraints = 0;
};

struct ViewerState {
  engine::DisplayView view = engine::DisplayView::Anaglyph;
  int mapPlane = 0;
  Highlight highlight = Highlight::Microdisparity;
  bool twoView = false;           ///< two-view reference instead of the performance path
  engine::StereoSettings stereo;  ///< stereo.rig: the manual rig (the sliders edit it in manual mode)
  bool rigAuto = true;            ///< the automatic rig (R toggles); the viewer applies a change before the frame
  engine::RigState rig;           ///< what the rig controller did last (shown in the panel)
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

/// Right-button drag state between frames.
struct MouseLook {
  bool held = false;
  double lastX = 0, lastY = 0;
};
/// WASD/QE or a right-button drag leave the walkthrough at the current pose and walk freely
/// (uiHasKeyboard / uiHasMouse: the panel has them, then they do not walk).
void walkWithKeysAndMouse(GLFWwindow* w, bool uiHasKeyboard, bool uiHasMouse, const glm::mat4& walkPose, float dt,
                          ViewerState& s, MouseLook& mouse);

// ---- constraints on screen (viewer_anchors.cpp)

/// Per anchor, from the previous frame's depth probes: its position then and whether it was visible.
using Visibility = std::vector<std::pair<glm::vec3, bool>>;
using Probes = std::vector<std::pair<int, ProjectedAnchor>>;  ///< anchor index, where it projects

/// Window cursor to output pixel of the cyclopean view (eye views are taken as cyclopean: the
/// click lands within the disparity of the intended point, which the depth read-back absorbs);
/// `pp` the display parameters of the frame on screen. False outside the canvas.
bool cursorToOutput(GLFWwindow* w, const engine::PresentParams& pp, float& x, float& y);
/// The anchors on screen become this frame's constraints (occlusion from the last frame's probes:
/// one frame late while the camera moves, exact when it stands still); each gets a depth probe.
void constraintsOnScreen(const ConstraintSet& set, const Visibility& visibility, const glm::mat4& cameraWorld,
                         const glm::mat4& proj, const Options& o, std::vector<luster::Constraint>& active,
                         Probes& probes);
/// Rings (falloff radius) and dots at the anchors: yellow selected, white active, grey hidden
/// (between ImGui::NewFrame and ImGui::Render). Drawn in the UI layer (eye output px), so each eye
/// shows them at the HUD depth like the panel.
void drawAnchorMarkers(const ViewerState& s, const Probes& probes, const std::vector<luster::Constraint>& active);
/// Copies the cyclopean depth at each probe's pixel into `buffer` (one float each), host-visible
/// once the frame's fence has signalled.
void recordDepthProbes(VkCommandBuffer cmd, engine::Image& depth, const Probes& probes, uint32_t ss, uint32_t guardBand,
                       const engine::Buffer& buffer);
/// Ctrl+S / Ctrl+L: write or read the constraints file.
void saveOrLoadConstraintsOnKey(ViewerState& s, std::string& error);

}  // namespace luster::demo
