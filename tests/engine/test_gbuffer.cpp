// The G-buffer pass on a small analytic scene (a sphere on a plane, two lights), checked
// against ray casting (depth, normals) and against the CPU BRDF (diffuse, specular).
#include "engine_test_util.h"

#include "gbuffer/brdf_cpu.h"
#include "scene/mesh_utils.h"
#include "stereo.h"

#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

using namespace luster::engine;
using namespace luster::test;

namespace {

constexpr uint32_t kW = 160, kH = 120;
constexpr float kZNear = 0.05f;
const glm::vec3 kSphereCentre(0.0f, 1.0f, 0.0f);
constexpr float kSphereRadius = 1.0f;
constexpr float kPlaneHalf = 6.0f;

/// Appends a triangle wound counter-clockwise as seen from the side `outward` points to.
void addTriangle(Mesh& m, uint32_t a, uint32_t b, uint32_t c, const glm::vec3& outward) {
  const glm::vec3 n =
      glm::cross(m.vertices[b].position - m.vertices[a].position, m.vertices[c].position - m.vertices[a].position);
  if (glm::dot(n, outward) >= 0.0f)
    m.indices.insert(m.indices.end(), {a, b, c});
  else
    m.indices.insert(m.indices.end(), {a, c, b});
}

Mesh makeSphere(int segments, int rings) {
  Mesh m;
  for (int r = 0; r <= rings; ++r) {
    const float theta = glm::pi<float>() * float(r) / float(rings);
    for (int s = 0; s <= segments; ++s) {
      const float phi = glm::two_pi<float>() * float(s) / float(segments);
      Vertex v;
      v.normal = glm::vec3(std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi));
      v.position = v.normal * kSphereRadius;
      v.uv = glm::vec2(float(s) / float(segments), float(r) / float(rings));
      m.vertices.push_back(v);
    }
  }
  for (int r = 0; r < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      const uint32_t a = uint32_t(r * (segments + 1) + s), b = a + 1, c = a + uint32_t(segments + 1), d = c + 1;
      const glm::vec3 out = m.vertices[a].normal + m.vertices[d].normal;
      if (r != 0) addTriangle(m, a, c, b, out);  // skip the degenerate pole triangles
      if (r != rings - 1) addTriangle(m, b, c, d, out);
    }
  m.boundsMin = glm::vec3(-kSphereRadius);
  m.boundsMax = glm::vec3(kSphereRadius);
  return m;
}

Mesh makePlane() {
  Mesh m;
  const float h = kPlaneHalf;
  for (glm::vec2 p : {glm::vec2(-h, -h), glm::vec2(h, -h), glm::vec2(h, h), glm::vec2(-h, h)}) {
    Vertex v;
    v.position = glm::vec3(p.x, 0.0f, p.y);
    v.normal = glm::vec3(0, 1, 0);
    m.vertices.push_back(v);
  }
  addTriangle(m, 0, 1, 2, glm::vec3(0, 1, 0));
  addTriangle(m, 0, 2, 3, glm::vec3(0, 1, 0));
  m.boundsMin = glm::vec3(-h, 0, -h);
  m.boundsMax = glm::vec3(h, 0, h);
  return m;
}

Scene makeScene() {
  Scene s;
  s.name = "sphere-on-plane";
  s.meshes = {makeSphere(64, 32), makePlane()};
  s.meshes[0].material = 0;
  s.meshes[1].material = 1;
  Material red;
  red.baseColorFactor = glm::vec4(0.8f, 0.3f, 0.2f, 1.0f);
  red.metallicFactor = 0.0f;
  red.roughnessFactor = 0.35f;
  Material grey;
  grey.baseColorFactor = glm::vec4(0.5f, 0.5f, 0.5f, 1.0f);
  grey.metallicFactor = 0.2f;
  grey.roughnessFactor = 0.7f;
  s.materials = {red, grey};
  Instance sphere;
  sphere.mesh = 0;
  sphere.transform = glm::translate(glm::mat4(1.0f), kSphereCentre);
  Instance plane;
  plane.mesh = 1;
  s.instances = {sphere, plane};
  Light point;
  point.type = Light::Type::Point;
  point.position = glm::vec3(2.0f, 4.0f, 3.0f);
  point.intensity = 40.0f;
  point.range = 20.0f;
  Light sun;
  sun.type = Light::Type::Directional;
  sun.direction = glm::normalize(glm::vec3(-0.5f, -1.0f, -0.3f));
  sun.color = glm::vec3(1.0f, 0.9f, 0.8f);
  sun.intensity = 1.5f;
  s.lights = {point, sun};
  s.ambient = glm::vec3(0.03f);
  s.updateBounds();
  return s;
}

struct TestCamera {
  glm::mat4 world, view, proj;
  ViewParams params() const { return {view, proj, glm::vec3(world[3])}; }
};

TestCamera makeCamera(const glm::vec3& position, const glm::vec3& target) {
  TestCamera c;
  CameraPose pose;
  pose.position = position;
  pose.target = target;
  c.world = pose.world();
  c.view = glm::inverse(c.world);
  c.proj = perspectiveReversedZ(0.9f, float(kW) / float(kH), kZNear);
  return c;
}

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

glm::vec3 rgb(const FloatImage& img, uint32_t x, uint32_t y) {
  return {img.at(x, y, 0), img.at(x, y, 1), img.at(x, y, 2)};
}

class EngineGBuffer : public ValidatedDeviceTest {
 protected:
  void SetUp() override {
    ValidatedDeviceTest::SetUp();
    if (HasFatalFailure()) return;
    scene = makeScene();
    std::string err;
    pass = GBufferPass::create(*dev, scene, err);
    ASSERT_TRUE(pass) << err;
    targets = pass->createTargets(kW, kH);
    ASSERT_TRUE(targets.depth.image && targets.specular.image);
  }
  void TearDown() override {
    if (pass) pass->destroyTargets(targets);
    pass.reset();
    ValidatedDeviceTest::TearDown();
  }
  Scene scene;
  std::unique_ptr<GBufferPass> pass;
  GBufferTargets targets;
};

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

TEST_F(EngineGBuffer, MirroredInstanceRendersItsFrontFaces) {
  const TestCamera cam = makeCamera({0.0f, 1.6f, 4.5f}, {0.0f, 0.8f, 0.0f});
  GBufferImages plain, mirrored;
  ASSERT_TRUE(renderAndRead(*dev, *pass, targets, cam.params(), plain));
  // The same sphere through a mirroring transform (det < 0): its winding is reversed.
  Scene s = scene;
  s.instances[0].transform = glm::scale(s.instances[0].transform, glm::vec3(-1.0f, 1.0f, 1.0f));
  s.instances[0].flipWinding = true;
  std::string err;
  auto pass2 = GBufferPass::create(*dev, s, err);
  ASSERT_TRUE(pass2) << err;
  GBufferTargets t2 = pass2->createTargets(kW, kH);
  ASSERT_TRUE(renderAndRead(*dev, *pass2, t2, cam.params(), mirrored));
  pass2->destroyTargets(t2);
  int differ = 0;
  for (uint32_t y = 0; y < kH; ++y)
    for (uint32_t x = 0; x < kW; ++x)
      differ += std::abs(plain.depth.at(x, y, 0) - mirrored.depth.at(x, y, 0)) > 1e-3f * plain.depth.at(x, y, 0);
  // Back faces would be ~2 m farther over the whole sphere; a few silhouette pixels may differ.
  EXPECT_LT(differ, 40);
}

TEST_F(EngineGBuffer, DoubleSidedFacesCameraFromBelow) {
  // Aimed at a point of the plane away from the sphere, which sits on the plane at the origin.
  const TestCamera below = makeCamera({0.5f, -2.0f, 3.0f}, {2.0f, 0.0f, -2.0f});
  GBufferImages single;
  ASSERT_TRUE(renderAndRead(*dev, *pass, targets, below.params(), single));
  Scene s = scene;
  s.materials[1].doubleSided = true;
  std::string err;
  auto pass2 = GBufferPass::create(*dev, s, err);
  ASSERT_TRUE(pass2) << err;
  GBufferTargets t2 = pass2->createTargets(kW, kH);
  GBufferImages both;
  ASSERT_TRUE(renderAndRead(*dev, *pass2, t2, below.params(), both));
  pass2->destroyTargets(t2);
  const uint32_t x = kW / 2, y = kH / 2;  // looking up at the plane's underside
  EXPECT_EQ(single.depth.at(x, y, 0), 0.0f) << "a single-sided back face must be culled";
  EXPECT_GT(both.depth.at(x, y, 0), 0.0f);
  // The flipped normal faces the camera: world -Y, in view space towards the viewer.
  const glm::vec3 nWorld = glm::mat3(below.world) * rgb(both.normal, x, y);
  EXPECT_NEAR(nWorld.y, -1.0f, 1e-2f);
  EXPECT_GT(both.normal.at(x, y, 2), 0.0f);
}

namespace {

TEST_F(EngineGBuffer, FirstPersonInstancesFollowTheCameraAndFillTheMask) {
  // A 0.1 m ball held 1 m ahead of the camera (Instance::firstPerson: camera-space transform).
  Scene s = scene;
  Mesh ball = makeUvSphere(0.1f, 32, 16);
  ball.material = s.meshes[size_t(s.instances[0].mesh)].material;
  s.meshes.push_back(ball);
  Instance held;
  held.mesh = int(s.meshes.size()) - 1;
  held.transform = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 0.0f, -1.0f));
  held.firstPerson = true;
  s.instances.push_back(held);
  std::string err;
  auto pass2 = GBufferPass::create(*dev, s, err);
  ASSERT_TRUE(pass2) << err;
  GBufferTargets t2 = pass2->createTargets(kW, kH);
  for (const TestCamera& cam :
       {makeCamera({0.0f, 1.6f, 4.5f}, {0.0f, 0.8f, 0.0f}), makeCamera({2.0f, 1.0f, 3.0f}, {-1.0f, 0.5f, -2.0f})}) {
    // Without the layer the held ball is not drawn: the same depth as the scene without it.
    GBufferImages plain, off, on;
    ASSERT_TRUE(renderAndRead(*dev, *pass, targets, cam.params(), plain));
    ASSERT_TRUE(renderAndRead(*dev, *pass2, t2, cam.params(), off));
    EXPECT_EQ(plain.depth.pixels, off.depth.pixels);
    ViewParams v = cam.params();
    v.firstPerson = true;
    ASSERT_TRUE(renderAndRead(*dev, *pass2, t2, v, on));
    std::vector<uint8_t> mask;
    ASSERT_TRUE(readbackImage(*dev, t2.firstPersonMask, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, mask));
    ASSERT_EQ(mask.size(), size_t(kW) * kH);
    // With it the ball sits at the image centre whatever the camera does, 0.9 m away (reversed-Z:
    // depth = near / distance), and the mask is 1 exactly where it is the front-most surface.
    EXPECT_NEAR(on.depth.at(kW / 2, kH / 2, 0), kZNear / 0.9f, 1e-4f);
    size_t marked = 0, wrong = 0;
    for (uint32_t y = 0; y < kH; ++y)
      for (uint32_t x = 0; x < kW; ++x) {
        const bool onBall = on.depth.at(x, y, 0) > kZNear / 1.1f;  // nearer than 1.1 m: only the ball is
        marked += mask[size_t(y) * kW + x] == 255 ? 1 : 0;
        wrong += (mask[size_t(y) * kW + x] == 255) != onBall ? 1 : 0;
      }
    EXPECT_EQ(wrong, 0u);
    // The ball's disc: a sphere of radius 0.1 at distance 1 subtends tan(asin(0.1)), i.e. a disc of
    // f * 0.1 / sqrt(1 - 0.01) px with f = (kH / 2) / tan(0.45); 5 % for the pixelated outline.
    const double r = (kH / 2.0) / std::tan(0.45) * 0.1 / std::sqrt(1.0 - 0.01);
    EXPECT_NEAR(double(marked), 3.14159 * r * r, 0.05 * 3.14159 * r * r);
  }
  pass2->destroyTargets(t2);
}

}  // namespace
