// Luster engine: the procedural default scene, built in code so every checkout (and CI
// without ../shared/assets) has a scene that exercises highlight microdisparity.
//
// A corridor room 4 m wide (x in [-2, 2]), 3 m high (y in [0, 3]) and 12 m long
// (z in [-12, 0]; the walkthrough starts near z = 0 looking down -Z), holding glossy spheres
// of radii 0.08 to 0.6 m, sharp-edged glossy boxes, thin metal rods, a near-mirror panel
// and four point lights. docs/scenes.md lists each object and why it is there.
#pragma once

#include "scene/scene.h"

namespace luster::engine {

/// Room extents of the default scene (inner faces of the walls), for tests and tools.
struct DefaultRoom {
  static constexpr float kMinX = -2.0f, kMaxX = 2.0f;
  static constexpr float kMinY = 0.0f, kMaxY = 3.0f;
  static constexpr float kMinZ = -12.0f, kMaxZ = 0.0f;
};

/// The scene, named "default".
Scene makeDefaultScene();

/// Eight key poses at eye height 1.6 m through the corridor, each looking at an object
/// group; yfov 60 degrees.
CameraPath defaultWalkthrough();

}  // namespace luster::engine
