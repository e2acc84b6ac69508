// luster-figures: the command line (options, their defaults for the default scene at 640x360, and
// their checks).
#pragma once

#include "panels.h"
#include "stereo.h"
#include "vk/device.h"

#include <luster/passes.h>

#include <cstdint>
#include <string>
#include <vector>

namespace luster::figures {

struct Options {
  std::string out = "out/figures", scene, environment;
  float t = 0.02f;
  uint32_t width = 640, height = 360;
  engine::DevicePreference device = engine::DevicePreference::Auto;
  engine::StereoRig rig;
  float exposure = 1.0f;
  std::vector<Constraint> constraints;
  bool constraintsGiven = false;
  // Crops: defaults are for 640x360 and scaled with --size.
  Rect smallSphere{557, 163, 52, 46}, largeSphere{238, 148, 52, 46}, edge{0, 0, 0, 0}, constraint{0, 0, 0, 0};
  int reduce = 2;  // full-frame images are box-filtered by this factor (crops are not)
};

/// Parses the command line into `o`. Returns -1 to go on, else the exit code (0 after --help).
int parseArguments(int argc, char** argv, Options& o);

/// The default constraints and the sphere crops, placed for 640x360, scaled to --size.
void scaleDefaultsToSize(Options& o);

}  // namespace luster::figures
