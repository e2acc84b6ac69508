// luster-gloss-study: measurements behind the glossiness and distance terms (docs/passes.md,
// "Beyond the paper"). Shared pieces of its two studies.
#pragma once

#include "scene/scene.h"
#include "stereo/stereo_renderer.h"
#include "vk/device.h"

#include <memory>
#include <string>
#include <vector>

namespace luster::gloss {

struct Options {
  std::string study;  ///< "highlights" or "temporal"
  std::vector<std::string> scenes;
  std::string environment;  ///< --environment FILE (.hdr/.exr); empty: each scene's
  std::string out = "out/gloss";
  uint32_t width = 640, height = 360;
  engine::DevicePreference device = engine::DevicePreference::Auto;
  int frames = 60;                        ///< temporal: frames along the walkthrough (the demo's default)
  float t = 0.0f;                         ///< highlights: walkthrough time of the frame measured
  MicrodisparitySettings microdisparity;  ///< temporal: the settings measured (--cmax)
};

/// One scene on one device with its renderer and a debug-map buffer.
struct Session {
  engine::Scene scene;
  engine::CameraPath path;
  std::unique_ptr<engine::Device> dev;
  std::unique_ptr<engine::StereoRenderer> renderer;
  engine::Buffer debug{};
  uint32_t width = 0, height = 0;
};

bool openSession(const Options& o, const std::string& scene, Session& s, std::string& error);
void closeSession(Session& s);

/// One frame of `method`, read back: the four layers (RGBA float each) and, for the performance
/// path, the debug planes.
struct Frame {
  std::vector<float> layers[4];
  std::vector<float> debug;
};
bool renderFrame(Session& s, engine::Method method, const engine::StereoSettings& settings, const glm::mat4& world,
                 Frame& out, std::string& error);

/// The cyclopean G-buffer of the last performance frame: depth (reversed-Z) and roughness.
bool readCentre(Session& s, std::vector<float>& depth, std::vector<float>& roughness, std::vector<float>& specularLum,
                std::string& error);

/// Writes one debug plane of `f` as a grey PNG (values clamped to [0, 1]).
bool writePlanePng(const std::string& path, const Frame& f, DebugPlane plane, uint32_t width, uint32_t height);

int runHighlights(const Options& o);
int runTemporal(const Options& o);

}  // namespace luster::gloss
