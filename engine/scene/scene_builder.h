// Luster engine: what the procedural scenes (default_scene.cpp, heavy_scene.cpp) build alike:
// materials, point lights and their tints, the six slabs that close a room, and the walkthrough's camera.
#pragma once

#include "scene/scene.h"

namespace luster::engine {

/// Degrees to radians.
constexpr float kDegree = 0.01745329252f;
/// Eye height of the built-in walkthroughs (metres above the floor at y = 0).
constexpr float kWalkthroughEyeHeight = 1.6f;
/// Vertical field of view of the built-in walkthroughs.
constexpr float kWalkthroughYfov = 60.0f * kDegree;
/// The light tints of the built-in scenes: warm (tungsten-like) and cool (daylight-like) whites.
const glm::vec3 kWarmWhite(1.0f, 0.92f, 0.80f), kCoolWhite(0.85f, 0.92f, 1.0f);

/// A built-in walkthrough: the key poses `keys`, field of view kWalkthroughYfov.
CameraPath walkthroughPath(std::vector<CameraPose> keys);

/// Appends an opaque metallic-roughness material to `scene`; returns its index.
int addMaterial(Scene& scene, const char* name, glm::vec3 color, float metallic, float roughness);

/// Appends a point light to `scene`.
void addPointLight(Scene& scene, glm::vec3 position, glm::vec3 color, float intensity);

/// One axis-aligned box: full extents and centre.
struct Slab {
  glm::vec3 size, centre;
};

/// The six slabs that close an axis-aligned room from outside, `thickness` thick: floor and
/// ceiling overlap the walls' edges (so no corner shows a gap); the end walls sit at min z (back)
/// and max z (front).
struct RoomSlabs {
  Slab floor, ceiling, left, right, back, front;
};
RoomSlabs roomSlabs(glm::vec3 innerMin, glm::vec3 innerMax, float thickness);

}  // namespace luster::engine
