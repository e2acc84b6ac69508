// G-buffer tests for what loaded glTF scenes bring: alphaMode MASK (cut-out pixels show what is
// behind), KHR_texture_transform and emission on the GPU, and the generated lights and framing of
// a scene without lights or cameras (a lone object is lit from the front and fills the frame at
// any size).
#include "engine_test_util.h"

#include "scene/mesh_utils.h"
#include "scene/scene_description.h"
#include "stereo.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

using namespace luster::engine;
using namespace luster::test;

namespace {

constexpr uint32_t kW = 96, kH = 64;
constexpr float kZNear = 0.05f;

// A unit quad in the z = z0 plane facing +Z, UV (0,0) at its top-left, with material `material`.
Mesh quad(float z0, float half, int material) {
  Mesh m;
  const glm::vec2 c[4] = {{-1, 1}, {1, 1}, {1, -1}, {-1, -1}};  // top-left, clockwise on screen
  for (const glm::vec2& p : c) {
    Vertex v;
    v.position = glm::vec3(p * half, z0);
    v.normal = glm::vec3(0, 0, 1);
    v.tangent = glm::vec4(1, 0, 0, 1);
    v.uv = glm::vec2(0.5f * (p.x + 1.0f), 0.5f * (1.0f - p.y));
    v.uv1 = v.uv;
    m.vertices.push_back(v);
  }
  m.indices = {0, 3, 2, 0, 2, 1};  // counter-clockwise seen from +Z
  m.material = material;
  computeMeshBounds(m);
  return m;
}

// A width x 1 sRGB texture: the left half `left`, the right half `right` (RGBA8).
Texture halves(uint32_t width, glm::u8vec4 left, glm::u8vec4 right) {
  Texture t;
  t.width = width;
  t.height = 1;
  t.srgb = true;
  for (uint32_t x = 0; x < width; ++x) {
    const glm::u8vec4 c = x < width / 2 ? left : right;
    t.rgba8.insert(t.rgba8.end(), {c.r, c.g, c.b, c.a});
  }
  return t;
}

Material matte(const glm::vec3& colour) {
  Material m;
  m.baseColorFactor = glm::vec4(colour, 1.0f);
  m.metallicFactor = 0.0f;
  m.roughnessFactor = 1.0f;
  return m;
}

// Looks at the origin from +Z: the quads (half size 1 at z = 0) fill the middle of the view.
ViewParams frontView() {
  CameraPose pose{glm::vec3(0, 0, 3), glm::vec3(0)};
  ViewParams v;
  v.view = glm::inverse(pose.world());
  v.projection = perspectiveReversedZ(0.9f, float(kW) / float(kH), kZNear);
  v.shadingEye = pose.position;
  return v;
}

bool render(Device& dev, const Scene& scene, const ViewParams& view, GBufferImages& g, uint32_t w = kW,
            uint32_t h = kH) {
  std::string err;
  auto pass = GBufferPass::create(dev, scene, err);
  if (!pass) {
    ADD_FAILURE() << err;
    return false;
  }
  GBufferTargets targets = pass->createTargets(w, h);
  const bool ok = renderAndRead(dev, *pass, targets, view, g);
  pass->destroyTargets(targets);
  return ok;
}

// The front quad (z = 0) is red with alpha from an 8x1 texture (left half 0, right half 1) and
// `mode`; the background quad (z = -1, larger) is green. Lit head-on by a directional light.
Scene maskedScene(AlphaMode mode, float factorAlpha) {
  Scene s;
  Material front = matte(glm::vec3(1, 0, 0));
  front.baseColorFactor.a = factorAlpha;
  front.baseColorTexture = 0;
  front.alphaMode = mode;
  s.materials = {front, matte(glm::vec3(0, 1, 0))};
  s.textures = {halves(8, {255, 255, 255, 0}, {255, 255, 255, 255})};
  s.meshes = {quad(0.0f, 1.0f, 0), quad(-1.0f, 4.0f, 1)};
  s.instances = {Instance{0, glm::mat4(1.0f), false}, Instance{1, glm::mat4(1.0f), false}};
  Light sun;
  sun.type = Light::Type::Directional;
  sun.direction = glm::vec3(0, 0, -1);
  sun.intensity = 3.0f;
  s.lights = {sun};
  s.updateBounds();
  return s;
}

}  // namespace

TEST(GBufferMaterials, MaskedQuadShowsTheBackgroundWhereAlphaIsBelowTheCutoff) {
  auto dev = makeValidatedDevice();
  ASSERT_TRUE(dev);
  const ViewParams view = frontView();
  // Pixels well inside the quad's left and right halves (away from the filtered middle texel).
  const glm::vec4 inLeft = view.projection * view.view * glm::vec4(-0.6f, 0.0f, 0.0f, 1.0f);
  const glm::vec4 inRight = view.projection * view.view * glm::vec4(0.6f, 0.0f, 0.0f, 1.0f);
  auto pixel = [](const glm::vec4& clip) {
    return glm::uvec2(uint32_t((clip.x / clip.w * 0.5f + 0.5f) * kW), uint32_t((clip.y / clip.w * 0.5f + 0.5f) * kH));
  };
  const glm::uvec2 left = pixel(inLeft), right = pixel(inRight);
  const float frontDepth = kZNear / 3.0f, backDepth = kZNear / 4.0f;  // reversed-Z: znear / distance
  struct Case {
    AlphaMode mode;
    float factorAlpha;
    bool leftCut, rightCut;
  };
  const Case cases[] = {
      {AlphaMode::Mask, 1.0f, true, false},     // texture alpha 0 < 0.5 cut, 1 kept
      {AlphaMode::Mask, 0.4f, true, true},      // factor alpha * texture alpha: 0.4 < 0.5 everywhere
      {AlphaMode::Mask, 0.6f, true, false},     // 0.6 >= 0.5 where the texture is opaque
      {AlphaMode::Opaque, 1.0f, false, false},  // OPAQUE ignores alpha: the control
      {AlphaMode::Blend, 0.4f, true, true},     // BLEND is not in the G-buffer (drawn per eye after the passes)
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(::testing::Message() << "mode " << int(c.mode) << " factor alpha " << c.factorAlpha);
    GBufferImages g;
    ASSERT_TRUE(render(*dev, maskedScene(c.mode, c.factorAlpha), view, g));
    for (const auto& [px, cut] : {std::pair{left, c.leftCut}, std::pair{right, c.rightCut}}) {
      SCOPED_TRACE(::testing::Message() << "pixel " << px.x << "," << px.y);
      const float depth = g.depth.at(px.x, px.y, 0);
      const glm::vec3 diffuse(g.diffuse.at(px.x, px.y, 0), g.diffuse.at(px.x, px.y, 1), g.diffuse.at(px.x, px.y, 2));
      // Depth to 1e-3 relative (D32F, exact plane), colour: which of red or green dominates.
      EXPECT_NEAR(depth, cut ? backDepth : frontDepth, 1e-3f * frontDepth);
      if (cut)
        EXPECT_GT(diffuse.g, 10.0f * diffuse.r) << "the background (green) must show through";
      else
        EXPECT_GT(diffuse.r, 10.0f * diffuse.g) << "the front quad (red) must be drawn";
    }
  }
  expectNoValidationErrors(*dev);
}

TEST(GBufferMaterials, TextureTransformAndEmissionReachTheShader) {
  auto dev = makeValidatedDevice();
  ASSERT_TRUE(dev);
  // Left half red, right half blue; emission only (no light, no ambient): diffuse = emission.
  Scene s;
  Material m = matte(glm::vec3(0));
  m.emissiveFactor = glm::vec3(2.0f);
  m.emissiveTexture = 0;
  s.textures = {halves(16, {255, 0, 0, 255}, {0, 0, 255, 255})};
  s.meshes = {quad(0.0f, 1.0f, 0)};
  s.instances = {Instance{0, glm::mat4(1.0f), false}};
  s.ambient = glm::vec3(0.0f);
  const ViewParams view = frontView();
  const uint32_t cx = kW / 2 - kW / 8, cy = kH / 2;  // on the quad, left of the middle (u ~ 0.3)
  struct Case {
    TextureTransform t;
    glm::vec3 expected;  // emissive 2 * the texel's linear colour
  };
  TextureTransform identity, shifted, flipped, secondSet;
  shifted.offset = glm::vec2(0.5f, 0.0f);  // u' = u * 0.5 + 0.5: always the right (blue) half
  shifted.scale = glm::vec2(0.5f, 1.0f);
  flipped.rotation = 3.14159265f;  // u' = -u: u ~ 0.3 reads 0.7 (REPEAT), the blue half
  secondSet.texCoord = 1;          // TEXCOORD_1 = TEXCOORD_0 here, with its own transform
  secondSet.offset = glm::vec2(0.5f, 0.0f);
  for (const Case& c :
       {Case{identity, {2, 0, 0}}, Case{shifted, {0, 0, 2}}, Case{flipped, {0, 0, 2}}, Case{secondSet, {0, 0, 2}}}) {
    SCOPED_TRACE(::testing::Message() << "offset " << c.t.offset.x << " rotation " << c.t.rotation << " set "
                                      << c.t.texCoord);
    m.uvTransform[kSlotEmissive] = c.t;
    s.materials = {m};
    s.updateBounds();
    GBufferImages g;
    ASSERT_TRUE(render(*dev, s, view, g));
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(g.diffuse.at(cx, cy, uint32_t(k)), c.expected[k], 0.05f) << "channel " << k;  // B10G11R11
  }
  expectNoValidationErrors(*dev);
}

namespace {

// A lone object as a file without lights or cameras gives it: walkthrough and lights generated.
Scene generatedFor(const Mesh& mesh, float scale, CameraPath& path) {
  Scene s;
  s.meshes = {mesh};
  s.materials = {matte(glm::vec3(0.8f))};
  s.meshes[0].material = 0;
  s.instances = {Instance{0, glm::scale(glm::mat4(1.0f), glm::vec3(scale)), false}};
  s.updateBounds();
  path = walkthroughFromScene(s);
  addLightsFromBounds(s, path.at(0.5f));
  return s;
}

}  // namespace

TEST(GBufferGeneratedLights, ALoneObjectIsLitFromTheFront) {
  auto dev = makeValidatedDevice();
  ASSERT_TRUE(dev);
  for (const Mesh& mesh : {makeUvSphere(1.0f), makeBox(glm::vec3(1.0f))}) {
    CameraPath path;
    const Scene s = generatedFor(mesh, 1.0f, path);
    GBufferImages g;
    ASSERT_TRUE(render(*dev, s, cyclopeanView(path, 0.5f, kW, kH, kZNear), g));
    double sum = 0.0;
    int covered = 0, lit = 0;
    for (uint32_t y = 0; y < kH; ++y)
      for (uint32_t x = 0; x < kW; ++x) {
        if (g.depth.at(x, y, 0) == 0.0f) continue;
        const float luminance =
            0.2126f * g.diffuse.at(x, y, 0) + 0.7152f * g.diffuse.at(x, y, 1) + 0.0722f * g.diffuse.at(x, y, 2);
        sum += luminance;
        ++covered;
        lit += luminance > 3.0f * 0.03f * 0.8f;  // more than 3x what the ambient alone gives
      }
    ASSERT_GT(covered, 0);
    const double mean = sum / covered;
    std::printf("lone object: %d px covered, mean diffuse %.3f, %.1f %% directly lit\n", covered, mean,
                100.0 * lit / covered);
    // Albedo 0.8 under ~3 lux of key light: about 0.8 / pi * 3 * cos = 0.5 where it faces the key.
    // A light inside the object (the old placement) leaves only the ambient 0.024.
    EXPECT_GT(mean, 0.25) << "the visible side of a lone object must be lit";
    EXPECT_GT(lit, covered * 9 / 10) << "nearly every visible pixel gets direct light";
  }
  expectNoValidationErrors(*dev);
}

TEST(GBufferGeneratedLights, ALoneObjectFillsTheFrameAtAnyScale) {
  auto dev = makeValidatedDevice();
  ASSERT_TRUE(dev);
  const uint32_t w = 192, h = 108;  // 16:9, the default output's shape
  double reference = -1.0;
  for (float scale : {0.01f, 1.0f, 100.0f}) {
    CameraPath path;
    const Scene s = generatedFor(makeBox(glm::vec3(1.0f)), scale, path);
    GBufferImages g;
    // The near plane scales with the scene (a fixed 5 cm one would clip the 1 cm cube).
    ASSERT_TRUE(render(*dev, s, cyclopeanView(path, 0.5f, w, h, kZNear * scale), g, w, h));
    int covered = 0;
    for (uint32_t y = 0; y < h; ++y)
      for (uint32_t x = 0; x < w; ++x) covered += g.depth.at(x, y, 0) > 0.0f;
    const double coverage = double(covered) / double(w * h);
    std::printf("unit cube at scale %g: %.1f %% of the frame\n", double(scale), 100.0 * coverage);
    // A cube framed to 90 % of the height covers ~48 % of a 16:9 frame (1-20 % before). The
    // scales must agree to 1 % of the frame (rasterisation of the same projected shape: exact).
    EXPECT_GT(coverage, 0.40);
    if (reference < 0.0) reference = coverage;
    EXPECT_NEAR(coverage, reference, 0.01) << "the framing must not depend on the scene's size";
  }
  expectNoValidationErrors(*dev);
}
