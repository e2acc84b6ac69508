// Luster engine: the procedural heavy scene, a benchmark load of game-like cost.
//
// The default scene (40 k triangles, 4 lights) is light enough that lavapipe's per-frame
// overheads dominate the raster; this one is not: about 680 k drawn triangles and 10 point lights
// in a hall 16 m wide (x in [-8, 8]), 6 m high and 32 m long (z in [-32, 0]), built in code
// (no files to load, generation in tens of milliseconds):
//   * 20 tessellated marble columns (two rows at x = +-6) with metal rings at foot and head;
//   * 40 glossy spheres of radii 0.25 to 0.55 m, on the floor and on plinths, in four rows
//     beside the central aisle, cycling through 12 materials (metal and dielectric, roughness
//     0.05 to 0.7);
//   * 8 large upright tori facing the aisle at x = +-5;
//   * 10 point lights at y = 5 m over the aisle, clear of every object.
// docs/scenes.md lists the counts; tests/scene checks them.
#pragma once

#include "scene/scene.h"

namespace luster::engine {

/// Hall extents of the heavy scene (inner faces of the walls), for tests and tools.
struct HeavyHall {
  static constexpr float kMinX = -8.0f, kMaxX = 8.0f;
  static constexpr float kMinY = 0.0f, kMaxY = 6.0f;
  static constexpr float kMinZ = -32.0f, kMaxZ = 0.0f;
};

/// The scene, named "heavy". Meshes are shared per (shape, material); instances place them.
Scene makeHeavyScene();

/// Eight key poses at eye height 1.6 m down the central aisle, each looking at a group of
/// objects; yfov 60 degrees.
CameraPath heavyWalkthrough();

}  // namespace luster::engine
