// The stereo rig of engine/stereo.h against the library's disparity formula: a point at view
// distance z appears in the left eye shifted by +(f_px b / 2)(1/z - 1/z_c) pixels from the centre
// view and in the right eye by the negative (f_px = m[0][0] W / 2). (a) The eye matrices applied
// to points; (b) the G-buffer pass rendering a fronto-parallel plane from each eye's camera.
#include "engine_test_util.h"

#include "scene/scene.h"
#include "stereo.h"

#include <cmath>
#include <cstdio>
#include <string>

using namespace luster::engine;
using namespace luster::test;

namespace {

constexpr uint32_t kW = 160, kH = 120;
constexpr float kZNear = 0.05f, kYfov = 0.9f;

/// The library's disparity, left eye (the right eye's is the negative), in pixels.
double disparityPx(const glm::mat4& proj, const StereoRig& rig, double z) {
  const double fpx = double(proj[0][0]) * kW / 2.0;
  return fpx * rig.interaxial / 2.0 * (1.0 / z - 1.0 / rig.zeroParallaxDistance);
}

struct Pixel {
  double x, y, depth;
};

/// Pixel position (x right, y down, pixel centres at +0.5) and reversed-Z depth of a world point.
Pixel project(const glm::mat4& viewProj, const glm::vec3& world) {
  const glm::vec4 c = viewProj * glm::vec4(world, 1.0f);
  return {(double(c.x) / c.w * 0.5 + 0.5) * kW, (double(c.y) / c.w * 0.5 + 0.5) * kH, double(c.z) / c.w};
}

}  // namespace

// ---- (a) the matrices ---------------------------------------------------------------------------

TEST(EngineStereoRig, EyeMatricesShiftPointsByTheDisparity) {
  // A centre camera away from the origin and turned, so that the eye offsets act along its own x.
  CameraPose pose;
  pose.position = {0.3f, 1.6f, 2.0f};
  pose.target = {1.0f, 1.2f, -3.0f};
  const glm::mat4 world = pose.world(), view = glm::inverse(world);
  const glm::mat4 proj = perspectiveReversedZ(kYfov, float(kW) / float(kH), kZNear);
  int checked = 0;
  for (const StereoRig rig : {StereoRig{0.065f, 3.0f}, StereoRig{0.3f, 1.2f}}) {
    const glm::mat4 centre = proj * view;
    const glm::mat4 left = eyeProjection(proj, rig, Eye::Left) * eyeView(view, rig, Eye::Left);
    const glm::mat4 right = eyeProjection(proj, rig, Eye::Right) * eyeView(view, rig, Eye::Right);
    for (const double z : {0.2, 0.7, 1.2, 2.9, 3.0, 3.1, 10.0, 100.0}) {
      for (const glm::vec2 dir : {glm::vec2(0.0f), glm::vec2(0.3f, -0.2f), glm::vec2(-0.45f, 0.35f)}) {
        // The point at view distance z in direction dir (view-space x / z, y / z).
        const glm::vec3 p(world * glm::vec4(dir.x * float(z), dir.y * float(z), -float(z), 1.0f));
        const Pixel c = project(centre, p), l = project(left, p), r = project(right, p);
        const double d = disparityPx(proj, rig, z);
        SCOPED_TRACE("b=" + std::to_string(rig.interaxial) + " zc=" + std::to_string(rig.zeroParallaxDistance) +
                     " z=" + std::to_string(z));
        EXPECT_NEAR(l.x - c.x, d, 1e-3) << "left eye";
        EXPECT_NEAR(r.x - c.x, -d, 1e-3) << "right eye";
        EXPECT_NEAR(l.y, c.y, 1e-3) << "no vertical disparity";
        EXPECT_NEAR(r.y, c.y, 1e-3) << "no vertical disparity";
        EXPECT_NEAR(l.depth, c.depth, 1e-6 * c.depth) << "parallel eyes: the same view distance";
        EXPECT_NEAR(r.depth, c.depth, 1e-6 * c.depth);
        ++checked;
      }
    }
    // The eye camera sits where eyePosition says: -b/2 (left) and +b/2 (right) along the camera's x.
    for (const Eye eye : {Eye::Left, Eye::Right}) {
      const glm::vec3 fromView(glm::inverse(eyeView(view, rig, eye))[3]);
      EXPECT_LT(glm::distance(fromView, eyePosition(world, rig, eye)), 1e-5f);
      EXPECT_NEAR(glm::dot(fromView - pose.position, glm::vec3(world[0])), -eyeSign(eye) * 0.5f * rig.interaxial,
                  1e-5f);
    }
  }
  EXPECT_EQ(checked, 2 * 8 * 3);
}

// ---- (b) rendered ---------------------------------------------------------------------------------

namespace {

/// A quad facing +Z (towards a camera at the origin looking down -Z) with corners a, b, c, d
/// counter-clockwise as seen from the camera.
Mesh quad(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c, const glm::vec3& d, int material) {
  Mesh m;
  for (const glm::vec3& p : {a, b, c, d}) {
    Vertex v;
    v.position = p;
    v.normal = glm::vec3(0.0f, 0.0f, 1.0f);
    m.vertices.push_back(v);
  }
  m.indices = {0, 1, 2, 0, 2, 3};
  m.material = material;
  m.boundsMin = glm::min(glm::min(a, b), glm::min(c, d));
  m.boundsMax = glm::max(glm::max(a, b), glm::max(c, d));
  return m;
}

/// A fronto-parallel plane at view distance z filling the view: black left of a slanted edge,
/// white right of it, lit by a white ambient term only (diffuse = albedo: exactly 0 or 1). In the
/// image the edge crosses each row at x = kW / 2 + kEdgeSlope * (row - kH / 2) (from the centre eye).
constexpr double kEdgeSlope = 7.0 / kH;  // 7 px over the image height: 7 and 120 share no factor

Scene stripedPlane(float z, const glm::mat4& proj) {
  const float half = 10.0f * z;  // far beyond the view in every eye
  // World dx/dy of the edge for kEdgeSlope image px per row: x_px = W/2 (1 + m00 X / z) and
  // row = H/2 (1 + m11 Y / z), with m11 < 0 (rows grow downwards).
  const float k = float(kEdgeSlope) * float(kH) * proj[1][1] / (float(kW) * proj[0][0]);
  const float top = k * half, bottom = -k * half;  // edge x at y = +half and y = -half
  Scene s;
  s.name = "striped-plane";
  s.meshes = {quad({-half, -half, -z}, {bottom, -half, -z}, {top, half, -z}, {-half, half, -z}, 0),
              quad({bottom, -half, -z}, {half, -half, -z}, {half, half, -z}, {top, half, -z}, 1)};
  Material black, white;
  black.baseColorFactor = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
  white.baseColorFactor = glm::vec4(1.0f);
  for (Material* m : {&black, &white}) {
    m->metallicFactor = 0.0f;
    m->roughnessFactor = 1.0f;
  }
  s.materials = {black, white};
  s.instances = {{0, glm::mat4(1.0f), false}, {1, glm::mat4(1.0f), false}};
  s.ambient = glm::vec3(1.0f);
  s.updateBounds();
  return s;
}

/// The edge's mean x over all rows, from the diffuse layer: the number of dark pixels in a row is
/// the number of pixel centres left of the edge, ceil(x_edge - 0.5); averaged over rows whose edge
/// positions step by 7/120 px, so that their fractional parts spread evenly over [0, 1), that mean
/// is the mean edge position to within 1/120 px. Fails the test when a row is not dark-then-bright.
double meanEdgeX(const FloatImage& diffuse) {
  double sum = 0.0;
  for (uint32_t y = 0; y < kH; ++y) {
    uint32_t dark = 0;
    while (dark < kW && diffuse.at(dark, y, 1) < 0.5f) ++dark;
    for (uint32_t x = dark; x < kW; ++x) {
      if (diffuse.at(x, y, 1) < 0.5f) {
        ADD_FAILURE() << "row " << y << " is dark again at x=" << x << " after the edge at " << dark;
        return -1.0;
      }
    }
    EXPECT_GT(dark, 0u) << "row " << y << " has no dark side";
    EXPECT_LT(dark, kW) << "row " << y << " has no bright side";
    sum += double(dark);
  }
  return sum / kH;
}

class EngineStereoRigRendered : public ValidatedDeviceTest {};

}  // namespace

TEST_F(EngineStereoRigRendered, FrontoParallelPlaneShiftsByTheDisparityInEachEye) {
  const glm::mat4 proj = perspectiveReversedZ(kYfov, float(kW) / float(kH), kZNear);
  const glm::mat4 cameraWorld(1.0f), view(1.0f);  // the camera at the origin, looking down -Z
  const StereoRig rig{0.2f, 3.0f};
  // In front of the zero-parallax plane (positive disparity in the left eye) and behind it.
  for (const float z : {1.5f, 6.0f}) {
    SCOPED_TRACE("plane at z=" + std::to_string(z));
    const Scene scene = stripedPlane(z, proj);
    std::string err;
    auto pass = GBufferPass::create(*dev, scene, err);
    ASSERT_TRUE(pass) << err;
    GBufferTargets targets = pass->createTargets(kW, kH);
    // The centre view and each eye's camera as the two-view references render them
    // (StereoRenderer, Method::TwoViewPhysical).
    const ViewParams views[3] = {
        {view, proj, glm::vec3(cameraWorld[3])},
        {eyeView(view, rig, Eye::Left), eyeProjection(proj, rig, Eye::Left), eyePosition(cameraWorld, rig, Eye::Left)},
        {eyeView(view, rig, Eye::Right), eyeProjection(proj, rig, Eye::Right),
         eyePosition(cameraWorld, rig, Eye::Right)}};
    double edge[3] = {0.0, 0.0, 0.0};
    for (int v = 0; v < 3; ++v) {
      GBufferImages g;
      ASSERT_TRUE(renderAndRead(*dev, *pass, targets, views[v], g));
      ASSERT_NO_FATAL_FAILURE(edge[v] = meanEdgeX(g.diffuse));
      EXPECT_NEAR(g.depth.at(kW / 2, kH / 2, 0), kZNear / z, 1e-6f * kZNear / z) << "view " << v;
    }
    pass->destroyTargets(targets);
    const double d = disparityPx(proj, rig, z);
    std::printf("z=%.1f: disparity %.4f px; measured left %+.4f px, right %+.4f px (centre edge at %.4f)\n", double(z),
                d, edge[1] - edge[0], edge[2] - edge[0], edge[0]);
    EXPECT_NEAR(edge[0], kW / 2.0, 0.05) << "the centre view's edge is where the scene puts it";
    EXPECT_GT(std::fabs(d), 1.0) << "the disparity must be large enough to mean something";
    EXPECT_NEAR(edge[1] - edge[0], d, 0.05) << "left eye";
    EXPECT_NEAR(edge[2] - edge[0], -d, 0.05) << "right eye";
  }
}
