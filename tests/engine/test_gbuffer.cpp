// The G-buffer pass on a small analytic scene (a sphere on a plane, two lights), checked
// against ray casting (depth, normals) and against the CPU BRDF (diffuse, specular).
#include "gbuffer_test_scene.h"

#include "gbuffer/brdf_cpu.h"
#include "stereo.h"

#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

using namespace luster::engine;
using namespace luster::test;
using namespace luster::test::gbuffer_scene;

namespace {

/// World-space ray through the centre of pixel (x, y).
glm::vec3 pixelRay(const TestCamera& c, uint32_t x, uint32_t y) {
  const float nx = (float(x) + 0.5f) / float(kW) * 2.0f - 1.0f, ny = (float(y) + 0.5f) / float(kH) * 2.0f - 1.0f;
  const glm::vec3 dirView(nx / c.proj[0][0], ny / c.proj[1][1], -1.0f);  // proj[1][1] < 0: y down
  return glm::normalize(glm::vec3(c.world * glm::vec4(dirView, 0.0f)));
}

enum class Hit { None, Sphere, Plane };

/// Nearest analytic hit: 0 none, else the distance along the ray.
Hit castRay(const glm::vec3& o, const glm::vec3& d, float& t) {
  Hit hit = Hit::None;
  t = 1e30f;
  const glm::vec3 oc = o - kSphereCentre;
  const float b = glm::dot(oc, d), cc = glm::dot(oc, oc) - kSphereRadius * kSphereRadius, disc = b * b - cc;
  if (disc > 0.0f && -b - std::sqrt(disc) > 0.0f) {
    t = -b - std::sqrt(disc);
    hit = Hit::Sphere;
  }
  if (d.y < 0.0f) {
    const float tp = -o.y / d.y;
    const glm::vec3 p = o + tp * d;
    if (tp < t && std::abs(p.x) <= kPlaneHalf && std::abs(p.z) <= kPlaneHalf) {
      t = tp;
      hit = Hit::Plane;
    }
  }
  return hit;
}

/// World position reconstructed from the stored depth (reversed-Z: depth = znear / distance).
glm::vec3 worldFromDepth(const TestCamera& c, uint32_t x, uint32_t y, float depth) {
  const float zDist = kZNear / depth;
  const float nx = (float(x) + 0.5f) / float(kW) * 2.0f - 1.0f, ny = (float(y) + 0.5f) / float(kH) * 2.0f - 1.0f;
  const glm::vec3 pv(nx / c.proj[0][0] * zDist, ny / c.proj[1][1] * zDist, -zDist);
  return glm::vec3(c.world * glm::vec4(pv, 1.0f));
}

/// Same analytic object at the pixel and its 8 neighbours: away from silhouettes.
bool interior(const TestCamera& c, uint32_t x, uint32_t y, Hit& hit) {
  float t;
  hit = castRay(glm::vec3(c.world[3]), pixelRay(c, x, y), t);
  if (x == 0 || y == 0 || x + 1 >= kW || y + 1 >= kH) return false;
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx)
      if (castRay(glm::vec3(c.world[3]), pixelRay(c, uint32_t(int(x) + dx), uint32_t(int(y) + dy)), t) != hit)
        return false;
  return true;
}

}  // namespace

TEST_F(EngineGBuffer, DepthAndNormalsMatchRayCasting) {
  const TestCamera cam = makeCamera({0.0f, 1.6f, 4.5f}, {0.0f, 0.8f, 0.0f});
  GBufferImages g;
  ASSERT_TRUE(renderAndRead(*dev, *pass, targets, cam.params(), g));
  const glm::mat3 viewRot(cam.view);
  int checked = 0, sky = 0, sphere = 0;
  float maxDepthErr = 0.0f, maxAngle = 0.0f;
  for (uint32_t y = 0; y < kH; ++y)
    for (uint32_t x = 0; x < kW; ++x) {
      Hit hit;
      if (!interior(cam, x, y, hit)) continue;
      const float d = g.depth.at(x, y, 0);
      const glm::vec3 n = rgb(g.normal, x, y);
      if (hit == Hit::None) {
        EXPECT_EQ(d, 0.0f) << "sky pixel " << x << "," << y;  // sky is depth 0, whatever the normal says
        ++sky;
        continue;
      }
      float t;
      const glm::vec3 dir = pixelRay(cam, x, y);
      castRay(glm::vec3(cam.world[3]), dir, t);
      // Expected reversed-Z depth: znear / view-axis distance.
      const float zDist = t * glm::dot(dir, -glm::vec3(cam.world[2]));
      const float expected = kZNear / zDist;
      // 64x32 sphere: chord sag r(1 - cos(pi/64)) = 1.2e-3 at ~3.5 m: < 0.1 % of depth; allow 0.5 %.
      maxDepthErr = std::max(maxDepthErr, std::abs(d - expected) / expected);
      EXPECT_NEAR(d, expected, 5e-3f * expected) << "pixel " << x << "," << y;
      EXPECT_NEAR(glm::length(n), 1.0f, 1e-3f);
      // Facing the camera: towards the viewer in view space (both n_z and n . v).
      const glm::vec3 pView = glm::vec3(cam.view * glm::vec4(glm::vec3(cam.world[3]) + t * dir, 1.0f));
      EXPECT_GT(glm::dot(n, -glm::normalize(pView)), -0.02f);
      EXPECT_GT(n.z, -0.1f);
      const glm::vec3 p = glm::vec3(cam.world[3]) + t * dir;
      const glm::vec3 exact = hit == Hit::Sphere ? glm::normalize(p - kSphereCentre) : glm::vec3(0, 1, 0);
      const float angle = std::acos(std::clamp(glm::dot(n, glm::normalize(viewRot * exact)), -1.0f, 1.0f));
      maxAngle = std::max(maxAngle, angle);
      EXPECT_LT(angle, 0.03f) << "normal off by " << angle << " rad at " << x << "," << y;  // interpolation
      ++checked;
      sphere += hit == Hit::Sphere;
    }
  EXPECT_GT(checked, int(kW * kH / 2));
  EXPECT_GT(sphere, 1000);
  EXPECT_GT(sky, 100);
  std::printf("checked %d pixels (%d sphere, %d sky): max depth error %.2e, max normal error %.4f rad\n", checked,
              sphere, sky, double(maxDepthErr), double(maxAngle));
}

TEST_F(EngineGBuffer, ShadingMatchesCpuBrdf) {
  const TestCamera cam = makeCamera({0.0f, 1.6f, 4.5f}, {0.0f, 0.8f, 0.0f});
  const glm::vec3 eyes[2] = {glm::vec3(cam.world[3]), glm::vec3(cam.world * glm::vec4(0.4f, 0.0f, 0.0f, 1.0f))};
  GBufferImages g[2];
  for (int e = 0; e < 2; ++e) {
    ViewParams v = cam.params();
    v.shadingEye = eyes[e];
    ASSERT_TRUE(renderAndRead(*dev, *pass, targets, v, g[e]));
  }
  const glm::mat3 viewToWorld(cam.world);
  // Tolerance: B10G11R11 keeps 6 (R, G) / 5 (B) mantissa bits: one ulp is 1.6 % / 3.1 % relative,
  // the worst case when the conversion truncates instead of rounding. On top, the GPU shades the
  // interpolated normal and position, the CPU the decoded 16-bit octahedral normal and the position
  // rebuilt from 32-bit depth (~1e-4 rad, ~1e-6 relative): well under 1 % on a roughness-0.35
  // highlight. So one ulp + 1 % per channel, plus 2e-3 absolute for values near zero.
  const float kRelTol[3] = {0.026f, 0.026f, 0.042f};
  int compared = 0;
  float maxRel[2][3] = {};
  for (int e = 0; e < 2; ++e)
    for (uint32_t y = 1; y < kH; y += 3)
      for (uint32_t x = 1; x < kW; x += 3) {
        Hit hit;
        if (!interior(cam, x, y, hit) || hit == Hit::None) continue;
        const Material& m = scene.materials[hit == Hit::Sphere ? 0 : 1];
        ShadingInput in;
        in.position = worldFromDepth(cam, x, y, g[e].depth.at(x, y, 0));
        in.normal = glm::normalize(viewToWorld * rgb(g[e].normal, x, y));
        in.eye = eyes[e];
        in.baseColor = glm::vec3(m.baseColorFactor);
        in.metallic = m.metallicFactor;
        in.roughness = m.roughnessFactor;
        const ShadingResult ref = shadeCpu(in, scene.lights, scene.ambient);
        const glm::vec3 gd = rgb(g[e].diffuse, x, y), gs = rgb(g[e].specular, x, y);
        for (int c = 0; c < 3; ++c) {
          const float rel = kRelTol[c];
          EXPECT_NEAR(gd[c], ref.diffuse[c], rel * ref.diffuse[c] + 2e-3f) << "diffuse " << x << "," << y << " c" << c;
          EXPECT_NEAR(gs[c], ref.specular[c], rel * ref.specular[c] + 2e-3f)
              << "specular " << x << "," << y << " c" << c;
          maxRel[0][c] = std::max(maxRel[0][c], std::abs(gd[c] - ref.diffuse[c]) / (ref.diffuse[c] + 1e-2f));
          maxRel[1][c] = std::max(maxRel[1][c], std::abs(gs[c] - ref.specular[c]) / (ref.specular[c] + 1e-2f));
        }
        ++compared;
      }
  EXPECT_GT(compared, 1000);
  std::printf("compared %d samples: max relative error (r g b) diffuse %.4f %.4f %.4f specular %.4f %.4f %.4f\n",
              compared, double(maxRel[0][0]), double(maxRel[0][1]), double(maxRel[0][2]), double(maxRel[1][0]),
              double(maxRel[1][1]), double(maxRel[1][2]));

  // Moving the shading eye changes the specular layer and nothing else.
  double specDiff = 0.0, specSum = 0.0;
  for (uint32_t y = 0; y < kH; ++y)
    for (uint32_t x = 0; x < kW; ++x) {
      for (int c = 0; c < 3; ++c) {
        ASSERT_EQ(g[0].diffuse.at(x, y, c), g[1].diffuse.at(x, y, c))
            << "diffuse moved with the eye at " << x << "," << y;
        specDiff += std::abs(g[0].specular.at(x, y, c) - g[1].specular.at(x, y, c));
        specSum += g[0].specular.at(x, y, c);
      }
      ASSERT_EQ(g[0].depth.at(x, y, 0), g[1].depth.at(x, y, 0));
    }
  EXPECT_GT(specDiff, 0.05 * specSum) << "the specular layer barely changed when the shading eye moved";
}

TEST_F(EngineGBuffer, LeanVariantWritesTheSameTargetsAndLeavesRoughnessAlone) {
  // Without the roughness target (record's writeRoughness = false, what a frame without w_g runs)
  // the other four targets must be bit for bit those of the full variant: the same shading code,
  // only the fifth store is compiled out. The roughness target keeps what the last full record
  // wrote (the lean record neither clears nor transitions it).
  const TestCamera cam = makeCamera({0.0f, 1.6f, 4.5f}, {0.0f, 0.8f, 0.0f});
  GBufferImages full, lean;
  ASSERT_TRUE(renderAndRead(*dev, *pass, targets, cam.params(), full, true));
  std::vector<uint8_t> roughBefore, roughAfter;
  ASSERT_TRUE(readbackImage(*dev, targets.roughness, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, roughBefore));
  ASSERT_TRUE(renderAndRead(*dev, *pass, targets, cam.params(), lean, false));
  ASSERT_TRUE(readbackImage(*dev, targets.roughness, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, roughAfter));
  EXPECT_EQ(full.depth.pixels, lean.depth.pixels);
  EXPECT_EQ(full.normal.pixels, lean.normal.pixels);
  EXPECT_EQ(full.diffuse.pixels, lean.diffuse.pixels);
  EXPECT_EQ(full.specular.pixels, lean.specular.pixels);
  EXPECT_EQ(roughBefore, roughAfter);
  // The full record did write roughness (the sphere's 0.35 and the plane's own value, not the clear).
  EXPECT_NE(std::count(roughBefore.begin(), roughBefore.end(), uint8_t(0)), std::ptrdiff_t(roughBefore.size()));
}
