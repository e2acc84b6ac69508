// luster-demo: walks through a scene in stereo. With a display: the interactive viewer
// (demo/viewer.cpp). With --headless: renders the walkthrough offscreen with luster::passes and
// writes the stereo images and frame times.
#include "options.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace luster::demo {

const char* kHelp =
    "usage: luster-demo [--headless] [options]\n"
    "  --headless              render without a window (default: the interactive viewer)\n"
    "  --frames N              frames along the walkthrough (default 60; the viewer loops over them)\n"
    "  --out DIR               output folder (default luster-out): per frame anaglyph + side-by-side PNG,\n"
    "                          last frame left/right PNG + EXR, frametimes.json, summary.txt\n"
    "  --scene FILE            .gltf, .glb or scene description .json (default: the built-in scene)\n"
    "  --environment FILE      equirectangular .hdr/.exr lighting the scene (default: the procedural studio)\n"
    "  --size WxH              output size per eye (default 1280x720)\n"
    "  --dump DIR              write the last frame's inputs (depth, normal, diffuse, specular) and maps\n"
    "                          (w_c, w_e, w_a, w, wbar_L, wbar_R, hole_L, hole_R, w_g, w_z) as float EXR,\n"
    "                          and the roughness target as roughness.exr\n"
    "  --device cpu|gpu        lavapipe or a GPU (default: $LUSTER_DEVICE, else a GPU if any)\n"
    "  --method M              perf (default) | two-view-physical | two-view-on-surface | two-view-microdisparity\n"
    "  --mode fast|search|exact  DIBR mode of the performance path (default exact)\n"
    "  --steps N               search steps (default 8)\n"
    "  --specular on-surface|microdisparity  (default microdisparity)\n"
    "  --supersample 1|2       render the cyclopean view at 2x2 and filter in the pass (default 1)\n"
    "  --guard-band PX         render the cyclopean view PX output pixels wider on each side (same focal\n"
    "                          length) and crop the eyes to its middle: the screen-edge disocclusions get\n"
    "                          real content (performance path; 0..512, default 0; the rig measures the middle)\n"
    "  --rig auto|manual       stereo rig: auto (default) sets the zero-parallax distance and interaxial from\n"
    "                          each frame's depth range within the comfort budget; manual uses the two below\n"
    "  --comfort-crossed PCT   auto rig: largest crossed (in front of the screen) parallax, % of the image\n"
    "                          width (default 2, in (0, 10])\n"
    "  --comfort-uncrossed PCT auto rig: largest uncrossed (behind the screen, sky included) parallax, % of the\n"
    "                          width (default 1, in (0, 10])\n"
    "  --interaxial B          manual rig: eye separation, scene units (default 0.065); implies --rig manual\n"
    "  --zero-parallax Z       manual rig: zero-parallax distance, scene units (default 3); implies --rig manual\n"
    "  --wb PX --cmax C --edge-threshold T   microdisparity settings (defaults 1.5, 0.03, 0.02)\n"
    "  --gloss                 hand the G-buffer's roughness to the passes: glossiness term w_g\n"
    "  --gloss-roughness R --gloss-floor F   its knee and floor (defaults 0.3, 0.25)\n"
    "  --fade                  distance fade w_z from 4 x the zero-parallax distance (to 8 x)\n"
    "  --fade-distance Z       distance fade from Z scene units (to 2 Z); implies --fade\n"
    "  --exposure X            linear scale before tonemapping the PNGs (default 1)\n"
    "  --t T                   headless --frames 1: the walkthrough time in [0,1] it renders (default 0)\n"
    "  --png-every N           per-frame PNGs only every N frames (default 1)\n"
    "  --first-person on|off   the scene's held tool (first-person layer, performance path) with its own rig\n"
    "                          (default on; the other methods and luster-bench never draw it)\n"
    "  --fp-interaxial B       the first-person layer's eye separation, scene units (default 0.03)\n"
    "  --fp-zero-parallax Z    its zero-parallax distance, scene units (default 0.5: the tool near the screen)\n"
    "  --hud on|off            headless: a crosshair drawn into each eye after the reprojection (default on)\n"
    "  --hud-depth Z|auto      view distance the HUD appears at, scene units (default auto: 0.75 x the\n"
    "                          zero-parallax distance): each eye shifts it by +-(f_px b / 2)(1/Z - 1/z_c) px\n"
    "  --help                  this text\n"
    "Viewer options:\n"
    "  --view V                anaglyph (default) | sbs | tb | left | right | w_c | w_e | w_a | w | wbar_L | wbar_R\n"
    "                          | hole_L | hole_R | w_g | w_z (maps: performance path only)\n"
    "  --constraints FILE      artistic constraints (default <scene>.constraints.json beside the scene)\n"
    "  --free                  start walking freely       --pause   start paused\n"
    "  --no-ui                 hide the control panel     --no-vsync  MAILBOX/IMMEDIATE if offered\n"
    "  --quit-after N          exit after N presented frames (automation)\n"
    "  --screenshot FILE       PNG of the last presented frame, read back from the swapchain\n"
    "  --view-cycle N          next view mode every N presented frames (automation)\n"
    "  --resize-at K WxH       resize the window after presented frame K (automation)\n"
    "  --click-at K X,Y        left click on output pixel (X, Y) during frame K (automation)\n"
    "  --save-at-exit          save the constraints file when the viewer exits (automation)\n"
    "  --rig-toggle-at K       switch auto <-> manual rig (as R does) after presented frame K (automation)\n"
    "Viewer keys:\n"
    "  1-6 anaglyph / side-by-side / top-bottom / left / right / map;  M next map (w_c w_e w_a w wbar_L wbar_R hole_L "
    "hole_R w_g w_z)\n"
    "  G highlight: physical / on-surface / microdisparity;  T two-view reference <-> performance path\n"
    "  B DIBR fast / search / exact;  X supersampling 1 <-> 2;  R automatic <-> manual rig;  H panel;  P screenshot;\n"
    "  Esc quit\n"
    "  F free walk <-> walkthrough;  W A S D Q E move (Shift faster), right mouse button held: look\n"
    "  Space pause;  N step one frame\n"
    "  Left click a surface: place a constraint (or select one near the cursor);  Tab select next\n"
    "  Mouse wheel: h of the selected constraint;  [ ] its eps;  Delete remove;  Ctrl+Z undo\n"
    "  Ctrl+S save constraints;  Ctrl+L load them again\n"
    "Environment: LUSTER_VALIDATION=1 enables the Khronos validation layer (exit code 3 on errors).\n";

namespace {

bool parseFloat(const char* v, float& out) {
  char* end = nullptr;
  out = std::strtof(v, &end);
  return end && *end == '\0' && end != v;
}

}  // namespace

bool parseOptions(int argc, char** argv, Options& o, std::string& error) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const char* v = nullptr;
    auto value = [&]() {
      if (i + 1 >= argc) {
        error = a + " needs a value.";
        return false;
      }
      v = argv[++i];
      return true;
    };
    auto number = [&](float& out, float lo, float hi) {
      if (!value()) return false;
      if (!parseFloat(v, out) || !(out >= lo && out <= hi)) {
        error = a + " must be a number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], not '" + v + "'.";
        return false;
      }
      return true;
    };
    float f = 0;
    if (a == "--help" || a == "-h") {
      error.clear();
      return false;
    } else if (a == "--headless") {
      o.headless = true;
    } else if (a == "--frames" || a == "--steps" || a == "--supersample" || a == "--png-every") {
      if (!number(f, 1, a == "--frames" ? 100000 : a == "--steps" ? 64 : a == "--supersample" ? 2 : 1000)) return false;
      const int n = int(f);
      if (a == "--frames") o.frames = n;
      if (a == "--steps") o.stereo.searchSteps = uint32_t(n);
      if (a == "--supersample") o.stereo.supersample = uint32_t(n);
      if (a == "--png-every") o.pngEvery = n;
    } else if (a == "--guard-band") {
      if (!value()) return false;
      char* end = nullptr;
      const long g = std::strtol(v, &end, 10);
      if (end == v || *end != '\0' || g < 0 || g > long(luster::kMaxGuardBandPx)) {
        error = "--guard-band must be an integer in 0.." + std::to_string(luster::kMaxGuardBandPx) +
                " (output pixels on each side), not '" + std::string(v) + "'.";
        return false;
      }
      o.stereo.guardBandPx = uint32_t(g);
    } else if (a == "--out" || a == "--scene" || a == "--dump" || a == "--environment") {
      if (!value()) return false;
      (a == "--out" ? o.out : a == "--scene" ? o.scene : a == "--dump" ? o.dump : o.environment) = v;
    } else if (a == "--size") {
      if (!value()) return false;
      unsigned w = 0, h = 0;
      if (std::sscanf(v, "%ux%u", &w, &h) != 2 || w < 8 || h < 8 || w > 8192 || h > 8192) {
        error = "--size must be WxH with each side in 8..8192, not '" + std::string(v) + "'.";
        return false;
      }
      o.width = w;
      o.height = h;
    } else if (a == "--device") {
      if (!value()) return false;
      if (std::strcmp(v, "cpu") == 0)
        o.device = engine::DevicePreference::Cpu;
      else if (std::strcmp(v, "gpu") == 0)
        o.device = engine::DevicePreference::Gpu;
      else
        return error = "--device must be cpu or gpu, not '" + std::string(v) + "'.", false;
    } else if (a == "--method") {
      if (!value()) return false;
      const std::string m = v;
      if (m == "perf")
        o.method = engine::Method::Performance;
      else if (m == "two-view-physical")
        o.method = engine::Method::TwoViewPhysical;
      else if (m == "two-view-on-surface")
        o.method = engine::Method::TwoViewOnSurface;
      else if (m == "two-view-microdisparity")
        o.method = engine::Method::TwoViewMicrodisparity;
      else
        return error = "--method must be perf, two-view-physical, two-view-on-surface or two-view-microdisparity.",
               false;
    } else if (a == "--mode") {
      if (!value()) return false;
      const std::string m = v;
      if (m == "fast")
        o.stereo.mode = DibrMode::Fast;
      else if (m == "search")
        o.stereo.mode = DibrMode::Search;
      else if (m == "exact")
        o.stereo.mode = DibrMode::Exact;
      else
        return error = "--mode must be fast, search or exact, not '" + m + "'.", false;
    } else if (a == "--specular") {
      if (!value()) return false;
      const std::string m = v;
      if (m == "on-surface")
        o.stereo.specular = SpecularMode::OnSurface;
      else if (m == "microdisparity")
        o.stereo.specular = SpecularMode::Microdisparity;
      else
        return error = "--specular must be on-surface or microdisparity, not '" + m + "'.", false;
    } else if (a == "--interaxial") {
      if (!number(o.stereo.rig.interaxial, 0.0f, 1e6f)) return false;
      o.rig.manualGiven = true;
    } else if (a == "--zero-parallax") {
      if (!number(o.stereo.rig.zeroParallaxDistance, 1e-6f, 1e9f)) return false;
      o.rig.manualGiven = true;
    } else if (a == "--rig") {
      if (!value()) return false;
      if (!engine::parseRigMode(v, o.rig.mode))
        return error = "--rig must be auto or manual, not '" + std::string(v) + "'.", false;
      o.rig.modeGiven = true;
    } else if (a == "--comfort-crossed" || a == "--comfort-uncrossed") {
      if (!value()) return false;
      float& pct = a == "--comfort-crossed" ? o.rig.budget.crossedPercent : o.rig.budget.uncrossedPercent;
      if (!parseFloat(v, pct))
        return error = a + " must be a number (percent of the image width), not '" + std::string(v) + "'.", false;
      o.rig.budgetGiven = true;
    } else if (a == "--wb") {
      if (!number(o.stereo.rig.microdisparity.wb, 0.0f, kMaxShiftPx)) return false;
    } else if (a == "--cmax") {
      if (!number(o.stereo.rig.microdisparity.cmax, 1e-6f, 1e6f)) return false;
    } else if (a == "--edge-threshold") {
      if (!number(o.stereo.rig.microdisparity.edgeThreshold, 1e-6f, 1e6f)) return false;
    } else if (a == "--gloss") {
      o.stereo.roughness = true;
    } else if (a == "--gloss-roughness") {
      if (!number(o.stereo.rig.microdisparity.glossRoughness, 1e-3f, 1e3f)) return false;
    } else if (a == "--gloss-floor") {
      if (!number(o.stereo.rig.microdisparity.glossFloor, 0.0f, 1.0f)) return false;
    } else if (a == "--fade") {
      o.stereo.rig.microdisparity.distanceFade = true;
    } else if (a == "--fade-distance") {
      if (!number(o.stereo.rig.microdisparity.fadeDistance, 0.0f, 1e9f)) return false;
      o.stereo.rig.microdisparity.distanceFade = true;
    } else if (a == "--first-person") {
      if (!value()) return false;
      if (std::strcmp(v, "on") != 0 && std::strcmp(v, "off") != 0)
        return error = "--first-person must be on or off, not '" + std::string(v) + "'.", false;
      o.stereo.firstPerson = std::strcmp(v, "on") == 0;
    } else if (a == "--fp-interaxial") {
      if (!number(o.stereo.firstPersonRig.interaxial, 0.0f, 1e6f)) return false;
    } else if (a == "--fp-zero-parallax") {
      if (!number(o.stereo.firstPersonRig.zeroParallaxDistance, 1e-6f, 1e9f)) return false;
    } else if (a == "--hud") {
      if (!value()) return false;
      if (std::strcmp(v, "on") != 0 && std::strcmp(v, "off") != 0)
        return error = "--hud must be on or off, not '" + std::string(v) + "'.", false;
      o.hud.enabled = std::strcmp(v, "on") == 0;
    } else if (a == "--hud-depth") {
      if (i + 1 < argc && std::strcmp(argv[i + 1], "auto") == 0) {
        ++i;
        o.hud.depth = 0.0f;
      } else if (!number(o.hud.depth, 1e-6f, 1e9f)) {
        return false;
      }
    } else if (a == "--exposure") {
      if (!number(o.exposure, 1e-6f, 1e6f)) return false;
    } else if (a == "--t") {
      if (!number(o.t, 0.0f, 1.0f)) return false;
    } else if (a == "--view") {
      if (!value()) return false;
      static const char* const kViews[] = {"anaglyph", "sbs", "tb", "left", "right"};
      bool found = false;
      for (int k = 0; k < 5 && !found; ++k) found = std::strcmp(v, kViews[k]) == 0 && ((o.view = k), true);
      for (int k = 0; k < kMapCount && !found; ++k)
        found = std::strcmp(v, kMapNames[k]) == 0 && ((o.view = 5), (o.mapPlane = k), true);
      if (!found)
        return error = "--view must be anaglyph, sbs, tb, left, right or a map name, not '" + std::string(v) + "'.",
               false;
    } else if (a == "--quit-after" || a == "--view-cycle") {
      if (!number(f, 1, 1e7f)) return false;
      (a == "--quit-after" ? o.quitAfter : o.viewCycle) = int(f);
    } else if (a == "--rig-toggle-at") {
      if (!number(f, 0, 1e7f)) return false;
      o.rigToggleAt = int(f);
    } else if (a == "--resize-at") {
      if (!number(f, 0, 1e7f) || !value()) return false;
      o.resizeAt = int(f);
      if (std::sscanf(v, "%ux%u", &o.resizeWidth, &o.resizeHeight) != 2 || o.resizeWidth < 1 || o.resizeHeight < 1 ||
          o.resizeWidth > 8192 || o.resizeHeight > 8192) {
        return error = "--resize-at K WxH needs a size like 640x360, not '" + std::string(v) + "'.", false;
      }
    } else if (a == "--click-at") {
      if (!number(f, 0, 1e7f) || !value()) return false;
      o.clickAt = int(f);
      if (std::sscanf(v, "%f,%f", &o.clickX, &o.clickY) != 2 || !(o.clickX >= 0) || !(o.clickY >= 0))
        return error = "--click-at K X,Y needs output pixel coordinates like 40,30, not '" + std::string(v) + "'.",
               false;
    } else if (a == "--save-at-exit") {
      o.saveAtExit = true;
    } else if (a == "--screenshot" || a == "--constraints") {
      if (!value()) return false;
      (a == "--screenshot" ? o.screenshot : o.constraints) = v;
    } else if (a == "--no-ui") {
      o.ui = false;
    } else if (a == "--no-vsync") {
      o.vsync = false;
    } else if (a == "--free") {
      o.freeWalk = true;
    } else if (a == "--pause") {
      o.paused = true;
    } else {
      error = "unknown option '" + a + "' (see --help).";
      return false;
    }
  }
  if (!engine::resolveRigOptions(o.rig, error)) {
    error += ".";
    return false;
  }
  return true;
}

}  // namespace luster::demo

int main(int argc, char** argv) {
  luster::demo::Options o;
  std::string error;
  if (!luster::demo::parseOptions(argc, argv, o, error)) {
    if (error.empty()) {
      std::fputs(luster::demo::kHelp, stdout);
      return 0;
    }
    std::fprintf(stderr, "luster-demo: %s\n", error.c_str());
    return 2;
  }
  return o.headless ? luster::demo::runHeadless(o) : luster::demo::runViewer(o);
}
