// luster-demo's command line.
#pragma once

#include "stereo/stereo_renderer.h"
#include "vk/device.h"

#include <string>

namespace luster::demo {

struct Options {
  bool headless = false;
  int frames = 60;
  std::string out = "luster-out";
  std::string scene;  ///< empty: the built-in default scene
  uint32_t width = 1280, height = 720;
  std::string dump;   ///< empty: no dump of the last frame
  engine::DevicePreference device = engine::DevicePreference::Auto;
  float exposure = 1.0f;
  engine::Method method = engine::Method::Performance;
  engine::StereoSettings stereo;
  int pngEvery = 1;   ///< write the per-frame PNGs every N frames (the last frame always)
};

extern const char* kHelp;

/// Parses argv; false with `error` set (error empty: --help was asked for).
bool parseOptions(int argc, char** argv, Options& o, std::string& error);

/// Renders the walkthrough offscreen and writes images and frame times. Returns the exit code.
int runHeadless(const Options& o);

}  // namespace luster::demo
