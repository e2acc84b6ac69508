// Synthetic cyclopean frames for the pass tests: an analytic scene ray-cast on the CPU, so depth,
// normals and both layers are known exactly and any size or hard case can be made.
#pragma once

#include <luster/reference.h>

#include <vector>

namespace luster::test {

struct Sphere {
  float cx, cy, cz, r;  ///< view space (camera at the origin looking down -Z)
  float albedo[3];
};

struct SyntheticScene {
  std::vector<Sphere> spheres;
  bool floor = true;  ///< plane y = floorY (slanted in the image)
  float floorY = -1.0f;
  bool backWall = true;  ///< plane z = wallZ (fronto-parallel)
  float wallZ = -9.0f;
  float light[3] = {2.0f, 3.0f, 1.0f};  ///< point light, view space
  float shininess = 300.0f;             ///< Blinn-Phong exponent of the specular layer
};

/// The default test scene: a large, a medium and a small sphere over a floor and a back wall.
SyntheticScene defaultScene();

/// Column-major reversed-Z infinite projection (Vulkan clip), yfov radians, near 0.1.
void projection(float yfov, float aspect, float out[16]);

/// Ray-casts `scene` at width x height with the projection in `settings`.
cpu::Frame render(const SyntheticScene& scene, uint32_t width, uint32_t height, const float proj[16]);

/// Settings with the library's defaults and the given projection.
cpu::Settings defaultSettings(const float proj[16]);

/// PSNR (dB) of two RGBA images over RGB after exposure 1, ACES and sRGB encoding (peak 1).
double psnrSrgb(const std::vector<cpu::Vec4>& a, const std::vector<cpu::Vec4>& b);
/// PSNR over RGB of values already in [0,1].
double psnrUnit(const std::vector<cpu::Vec4>& a, const std::vector<cpu::Vec4>& b);

}  // namespace luster::test

// ---- Helpers added for the behaviour / hard-case tests -------------------------------------------
namespace luster::test {

/// Object id per pixel of `scene` as `render` sees it: sphere index (0..), then
/// kFloorId for the floor, kWallId for the back wall, kSkyId where nothing is hit.
constexpr int kSkyId = -1;
constexpr int kFloorId = 1000;
constexpr int kWallId = 1001;
std::vector<int> objectIds(const SyntheticScene& scene, uint32_t width, uint32_t height, const float proj[16]);

/// The same scene scaled about the camera by `k` (sphere centres and radii, plane offsets, light).
SyntheticScene scaledScene(const SyntheticScene& scene, float k);

/// A fronto-parallel plane at view distance z filling the whole image (normal (0,0,1), reversed-Z
/// infinite depth znear / z for the projection of `projection()`), with deterministic, non-trivial
/// diffuse and specular patterns (values in [0.05, 1]), alpha 1.
cpu::Frame planarFrame(uint32_t width, uint32_t height, float z);

/// A unit normal seen exactly edge-on from input column x (perpendicular to that column's view
/// ray x/-z = u, which w_c measures its slope against): (1, 0, u) / sqrt(1 + u^2).
cpu::Vec3 edgeOnNormal(const cpu::Settings& settings, uint32_t inputWidth, uint32_t x);

/// Largest finite RGB value of an image layer (0 if none).
float maxRadiance(const std::vector<cpu::Vec4>& layer);

}  // namespace luster::test
