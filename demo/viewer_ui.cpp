// luster-demo viewer: keyboard shortcuts, walking with keys and mouse, and the Dear ImGui control panel.
#include "viewer.h"

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace luster::demo {

glm::vec3 FreeCamera::forward() const {
  return {std::sin(yaw) * std::cos(pitch), std::sin(pitch), -std::cos(yaw) * std::cos(pitch)};
}

glm::mat4 FreeCamera::world() const { return engine::CameraPose{position, position + forward()}.world(); }

void FreeCamera::lookFrom(const glm::mat4& cameraWorld) {
  position = glm::vec3(cameraWorld[3]);
  const glm::vec3 f = -glm::normalize(glm::vec3(cameraWorld[2]));
  yaw = std::atan2(f.x, -f.z);
  pitch = std::asin(std::fmax(-1.0f, std::fmin(1.0f, f.y)));
}

engine::Method ViewerState::method() const {
  if (!twoView) return engine::Method::Performance;
  switch (highlight) {
    case Highlight::Physical:
      return engine::Method::TwoViewPhysical;
    case Highlight::OnSurface:
      return engine::Method::TwoViewOnSurface;
    default:
      return engine::Method::TwoViewMicrodisparity;
  }
}

void ViewerState::say(const std::string& text) {
  status = text;
  std::printf("luster-demo: %s\n", text.c_str());
  std::fflush(stdout);
}

const char* viewName(engine::DisplayView v, int plane) {
  static const char* const kViews[] = {"anaglyph", "side-by-side", "top-bottom", "left eye", "right eye"};
  return v == engine::DisplayView::Map ? kMapNames[plane % kMapCount] : kViews[int(v)];
}

void nextViewInCycle(ViewerState& s) {
  if (s.view != engine::DisplayView::Map) {
    s.view = engine::DisplayView(int(s.view) + 1);
    if (s.view == engine::DisplayView::Map) s.mapPlane = 0;
  } else if (++s.mapPlane == kMapCount) {
    s.view = engine::DisplayView::Anaglyph;
    s.mapPlane = 0;
  }
}

namespace {

void setHighlight(ViewerState& s, Highlight h) {
  s.highlight = h;
  if (h == Highlight::Physical && !s.twoView) {
    s.twoView = true;  // physical highlights need each eye shaded from its own position
    s.say("physical highlights need the two-view reference: switched to it");
  }
}

void setTwoView(ViewerState& s, bool on) {
  s.twoView = on;
  if (!on && s.highlight == Highlight::Physical) {
    s.highlight = Highlight::Microdisparity;
    s.say("the performance path has no physical highlights: microdisparity");
  }
}

const char* kHighlightNames[] = {"physical (two views)", "on-surface", "microdisparity"};
const char* kModeNames[] = {"fast", "search", "exact"};

}  // namespace

void handleKey(ViewerState& s, int key, int mods) {
  const bool ctrl = (mods & GLFW_MOD_CONTROL) != 0;
  if (ctrl) {
    if (key == GLFW_KEY_Z && !s.constraints.undo()) s.say("nothing to undo");
    if (key == GLFW_KEY_S) s.saveKey = true;
    if (key == GLFW_KEY_L) s.loadKey = true;
    return;
  }
  if (key >= GLFW_KEY_1 && key <= GLFW_KEY_6) s.view = engine::DisplayView(key - GLFW_KEY_1);
  switch (key) {
    case GLFW_KEY_ESCAPE:
      s.quit = true;
      break;
    case GLFW_KEY_R:
      s.rigAuto = !s.rigAuto;
      s.say(s.rigAuto ? "automatic rig" : "manual rig (the sliders set interaxial and zero parallax)");
      break;
    case GLFW_KEY_M:
      if (s.view == engine::DisplayView::Map) s.mapPlane = (s.mapPlane + 1) % kMapCount;
      s.view = engine::DisplayView::Map;
      break;
    case GLFW_KEY_G:
      setHighlight(s, Highlight((int(s.highlight) + 1) % 3));
      break;
    case GLFW_KEY_T:
      setTwoView(s, !s.twoView);
      break;
    case GLFW_KEY_B:
      s.stereo.mode = DibrMode((uint32_t(s.stereo.mode) + 1) % 3);
      break;
    case GLFW_KEY_X:
      s.stereo.supersample = s.stereo.supersample == 2 ? 1 : 2;
      break;
    case GLFW_KEY_H:
      s.ui = !s.ui;
      break;
    case GLFW_KEY_P:
      s.screenshotKey = true;
      break;
    case GLFW_KEY_F:
      s.freeWalk = !s.freeWalk;
      break;
    case GLFW_KEY_SPACE:
      s.paused = !s.paused;
      break;
    case GLFW_KEY_N:
      s.paused = true, s.stepOnce = true;
      break;
    case GLFW_KEY_TAB:
      if (!s.constraints.anchors().empty())
        s.constraints.select((s.constraints.selected() + 1) % int(s.constraints.anchors().size()));
      break;
    case GLFW_KEY_LEFT_BRACKET:
      s.constraints.scaleFalloff(1.0f / 1.25f);
      break;
    case GLFW_KEY_RIGHT_BRACKET:
      s.constraints.scaleFalloff(1.25f);
      break;
    case GLFW_KEY_DELETE:
    case GLFW_KEY_BACKSPACE:
      s.constraints.removeSelected();
      break;
    default:
      break;
  }
}

namespace {

// The rig: the auto/manual switch, the values in use, the last measurement. In manual mode the
// sliders set interaxial and zero parallax; in auto mode they are shown, not edited.
void drawRigControls(ViewerState& s) {
  ImGui::Checkbox("automatic rig (R)", &s.rigAuto);
  const engine::RigState& r = s.rig;
  if (s.rigAuto) {
    ImGui::Text("interaxial %.4g  zero parallax %.4g", double(r.values.interaxial), double(r.values.zeroParallax));
    ImGui::Text("budget: crossed %.2g %%, uncrossed %.2g %% of the width", double(r.budget.crossedPercent),
                double(r.budget.uncrossedPercent));
  } else {
    const float zc = s.stereo.rig.zeroParallaxDistance;  // slider ranges follow the scene's scale
    ImGui::SliderFloat("interaxial", &s.stereo.rig.interaxial, 0.0f, std::max(0.3f, 0.3f * zc), "%.4g");
    ImGui::SliderFloat("zero parallax", &s.stereo.rig.zeroParallaxDistance, std::min(0.2f, 0.1f * zc),
                       std::max(30.0f, 10.0f * zc), "%.4g", ImGuiSliderFlags_Logarithmic);
  }
  if (r.range.valid)
    ImGui::Text("depth seen: near %.4g  subject %.4g  far %.4g", double(r.range.nearZ), double(r.range.subjectZ),
                double(r.range.farZ));
}

}  // namespace

void drawPanel(ViewerState& s, const FrameStats& st, const std::string& deviceName) {
  ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowBgAlpha(0.8f);
  ImGui::Begin("Luster", nullptr, ImGuiWindowFlags_AlwaysAutoResize);
  ImGui::Text("%s", deviceName.c_str());
  ImGui::Text("frame %.1f ms (GPU+wait), loop %.1f ms", st.frameMs, st.loopMs);
  if (st.havePasses) {
    ImGui::Text("passes: prepare %.2f  warp+tiles %.2f  reproject %.2f  = %.2f ms", st.passes.prepare,
                st.passes.warpTiles, st.passes.reproject, st.passes.total);
  } else {
    ImGui::TextUnformatted("passes: (this method does not dispatch the library)");
  }
  ImGui::Separator();
  int view = int(s.view);
  const char* views[] = {"anaglyph", "side-by-side", "top-bottom", "left", "right", "weight map"};
  ImGui::Combo("view (1-6)", &view, views, 6);
  s.view = engine::DisplayView(view);
  if (s.view == engine::DisplayView::Map) {
    const char* maps[kMapCount] = {
        "w_c",    "w_e",         "w_a (as s = log2)",  "w", "wbar_L (signed)", "wbar_R (signed)", "hole_L",
        "hole_R", "w_g (gloss)", "w_z (distance fade)"};
    ImGui::Combo("map (M)", &s.mapPlane, maps, kMapCount);
    if (!s.mapsAvailable()) ImGui::TextColored(ImVec4(1, 0.6f, 0.3f, 1), "maps need the performance path (T)");
  }
  int h = int(s.highlight);
  if (ImGui::Combo("highlights (G)", &h, kHighlightNames, 3)) setHighlight(s, Highlight(h));
  bool two = s.twoView;
  if (ImGui::Checkbox("two-view reference (T)", &two)) setTwoView(s, two);
  int mode = int(s.stereo.mode);
  ImGui::Combo("DIBR (B)", &mode, kModeNames, 3);
  s.stereo.mode = DibrMode(mode);
  if (s.stereo.mode == DibrMode::Search) {
    int steps = int(s.stereo.searchSteps);
    ImGui::SliderInt("search steps", &steps, 1, 64);
    s.stereo.searchSteps = uint32_t(steps);
  }
  bool ss = s.stereo.supersample == 2;
  ImGui::Checkbox("2x2 supersampling (X)", &ss);
  s.stereo.supersample = ss ? 2 : 1;
  ImGui::SliderFloat("w_b (px)", &s.stereo.rig.microdisparity.wb, 0.0f, kMaxShiftPx);
  ImGui::SliderFloat("c_max", &s.stereo.rig.microdisparity.cmax, 0.001f, 0.3f, "%.4f", ImGuiSliderFlags_Logarithmic);
  ImGui::SliderFloat("edge threshold", &s.stereo.rig.microdisparity.edgeThreshold, 0.001f, 0.3f, "%.4f",
                     ImGuiSliderFlags_Logarithmic);
  ImGui::Checkbox("glossiness term w_g", &s.stereo.roughness);
  if (s.stereo.roughness) {
    ImGui::SliderFloat("gloss knee (roughness)", &s.stereo.rig.microdisparity.glossRoughness, 0.05f, 1.0f, "%.2f");
    ImGui::SliderFloat("gloss floor", &s.stereo.rig.microdisparity.glossFloor, 0.0f, 1.0f, "%.2f");
  }
  ImGui::Checkbox("distance fade w_z", &s.stereo.rig.microdisparity.distanceFade);
  if (s.stereo.rig.microdisparity.distanceFade)
    ImGui::SliderFloat("fade distance (0: 4 z_c)", &s.stereo.rig.microdisparity.fadeDistance, 0.0f, 100.0f, "%.2f");
  drawRigControls(s);
  ImGui::SliderFloat("exposure", &s.exposure, 0.05f, 20.0f, "%.2f", ImGuiSliderFlags_Logarithmic);
  ImGui::Separator();
  ImGui::Checkbox("free walk (F)", &s.freeWalk);
  ImGui::SameLine();
  ImGui::Checkbox("pause (Space)", &s.paused);
  ImGui::SameLine();
  if (ImGui::Button("step (N)")) s.paused = true, s.stepOnce = true;
  ImGui::SliderInt("walkthrough frame", &s.walkFrame, 0, s.walkFrames - 1);
  ImGui::Separator();
  const int sel = s.constraints.selected();
  ImGui::Text("constraints: %zu placed, %zu active", s.constraints.anchors().size(), st.activeConstraints);
  if (sel >= 0) {
    const Anchor& a = s.constraints.anchors()[size_t(sel)];
    ImGui::Text("selected #%d: h %.2f (wheel)  eps %.2e ([ ])", sel, double(a.strength), double(a.falloff));
  }
  ImGui::TextUnformatted(s.constraintsPath.c_str());
  if (ImGui::Button("save (Ctrl+S)")) s.saveKey = true;
  ImGui::SameLine();
  if (ImGui::Button("load (Ctrl+L)")) s.loadKey = true;
  ImGui::SameLine();
  if (ImGui::Button("undo (Ctrl+Z)")) s.constraints.undo();
  if (!s.status.empty()) ImGui::TextWrapped("%s", s.status.c_str());
  if (ImGui::CollapsingHeader("keys")) {
    const char* keys = std::strstr(kHelp, "Viewer keys:");
    const char* end = keys ? std::strstr(keys, "Environment:") : nullptr;
    if (keys && end) ImGui::TextUnformatted(keys, end);
  }
  ImGui::End();
}

void walkWithKeysAndMouse(GLFWwindow* gw, bool uiHasKeyboard, bool uiHasMouse, const glm::mat4& walkPose, float dt,
                          ViewerState& s, MouseLook& mouse) {
  if (!uiHasKeyboard) {
    glm::vec3 move(0.0f);
    const glm::vec3 f = s.camera.forward(), r = glm::normalize(glm::cross(f, glm::vec3(0, 1, 0)));
    if (glfwGetKey(gw, GLFW_KEY_W) == GLFW_PRESS) move += f;
    if (glfwGetKey(gw, GLFW_KEY_S) == GLFW_PRESS) move -= f;
    if (glfwGetKey(gw, GLFW_KEY_D) == GLFW_PRESS) move += r;
    if (glfwGetKey(gw, GLFW_KEY_A) == GLFW_PRESS) move -= r;
    if (glfwGetKey(gw, GLFW_KEY_E) == GLFW_PRESS) move.y += 1.0f;
    if (glfwGetKey(gw, GLFW_KEY_Q) == GLFW_PRESS) move.y -= 1.0f;
    if (glm::length(move) > 0.0f) {
      if (!s.freeWalk) s.camera.lookFrom(walkPose), s.freeWalk = true;
      const bool fast = glfwGetKey(gw, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS;
      s.camera.position += glm::normalize(move) * s.moveSpeed * (fast ? 4.0f : 1.0f) * dt;
    }
  }
  double cx = 0, cy = 0;
  glfwGetCursorPos(gw, &cx, &cy);
  const bool held = glfwGetMouseButton(gw, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS && !uiHasMouse;
  if (held && mouse.held) {
    if (!s.freeWalk) s.camera.lookFrom(walkPose), s.freeWalk = true;
    s.camera.yaw += float(cx - mouse.lastX) * 0.003f;
    s.camera.pitch = std::clamp(s.camera.pitch - float(cy - mouse.lastY) * 0.003f, -1.5f, 1.5f);
  }
  mouse.held = held, mouse.lastX = cx, mouse.lastY = cy;
  if (!s.freeWalk) s.camera.lookFrom(walkPose);  // F then starts walking from here
}

}  // namespace luster::demo
