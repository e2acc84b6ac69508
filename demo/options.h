// luster-demo's command line.
#pragma once

#include "hud.h"
#include "stereo/rig_controller.h"
#include "stereo/stereo_renderer.h"
#include "vk/device.h"

#include <string>

namespace luster::demo {

struct Options {
  Options() { stereo.firstPerson = true; }  // the demo shows the held tool (luster-bench keeps it off)
  bool headless = false;
  int frames = 60;
  std::string out = "luster-out";
  std::string scene;        ///< empty: the built-in default scene
  std::string environment;  ///< --environment FILE: an equirectangular .hdr/.exr instead of the scene's
  uint32_t width = 1280, height = 720;
  std::string dump;  ///< empty: no dump of the last frame
  engine::DevicePreference device = engine::DevicePreference::Auto;
  float exposure = 1.0f;
  float t = 0.0f;  ///< --t: the walkthrough time of a --frames 1 run
  engine::Method method = engine::Method::Performance;
  engine::StereoSettings stereo;  ///< stereo.rig: the manual rig (and Auto's microdisparity settings)
  engine::RigOptions rig;         ///< --rig, --comfort-*: auto (default) or manual
  int pngEvery = 1;               ///< write the per-frame PNGs every N frames (the last frame always)
  HudSettings hud;                ///< headless: the crosshair drawn into each eye after the reprojection

  // The interactive viewer (demo/viewer.cpp); ignored by --headless.
  int view = 0;            ///< engine::DisplayView: 0 anaglyph .. 4 right eye, 5 a debug map
  int mapPlane = 0;        ///< index into kMapNames / kMapPlanes of the map shown by view 5
  int quitAfter = 0;       ///< exit after presenting N frames (0: run until closed)
  std::string screenshot;  ///< PNG of the last presented frame (read back from the swapchain)
  int viewCycle = 0;       ///< automation: switch to the next view mode every N presented frames
  int resizeAt = -1;       ///< automation: resize the window after this presented frame
  uint32_t resizeWidth = 0, resizeHeight = 0;
  bool ui = true;  ///< the Dear ImGui panel (H toggles it)
  bool vsync = true;
  bool freeWalk = false;  ///< start walking freely instead of following the walkthrough
  bool paused = false;
  std::string constraints;  ///< empty: <scene>.constraints.json beside the scene
  int clickAt = -1;         ///< automation: a left click on output pixel (clickX, clickY) at this frame
  float clickX = 0, clickY = 0;
  bool saveAtExit = false;  ///< automation: write the constraints file when the viewer exits
  int rigToggleAt = -1;     ///< automation: switch auto <-> manual rig (the R key) after this presented frame
};

/// The debug maps the viewer shows and --view names, in the M key's order, and their DebugPlane.
inline constexpr int kMapCount = 10;
inline constexpr const char* kMapNames[kMapCount] = {"w_c",    "w_e",    "w_a",    "w",   "wbar_L",
                                                     "wbar_R", "hole_L", "hole_R", "w_g", "w_z"};
inline constexpr DebugPlane kMapPlanes[kMapCount] = {
    DebugPlane::Wc,        DebugPlane::We,       DebugPlane::Wa,        DebugPlane::W,  DebugPlane::WbarLeft,
    DebugPlane::WbarRight, DebugPlane::HoleLeft, DebugPlane::HoleRight, DebugPlane::Wg, DebugPlane::Wz};

extern const char* kHelp;

/// Parses argv; false with `error` set (error empty: --help was asked for).
bool parseOptions(int argc, char** argv, Options& o, std::string& error);

/// Opens the window and runs the interactive viewer. Returns the exit code (3: validation errors).
int runViewer(const Options& o);

/// Renders the walkthrough offscreen and writes images and frame times. Returns the exit code.
int runHeadless(const Options& o);

}  // namespace luster::demo
