// Transparency drawn per eye after the passes (issue 12): a glass pane (alphaMode BLEND, or
// KHR_materials_transmission) in front of a glossy sphere and a wall, with a thin opaque post in
// front of the pane.
//   * The performance path (one cyclopean G-buffer, the library's per-eye depth output) against the
//     two-view reference (each eye's own G-buffer and depth): per row, every edge of the pane's
//     visible region (its outline and the post's shadow in it) lands within 1 px, in both eyes.
//     The region is found by thresholding the difference from the same method's image without the
//     pane, so the opaque reprojection's own errors do not enter: the comparison measures where the
//     transparent pass drew. 1 px: the pane's outline is rasterised with the eye's camera in both
//     methods (identical); the post's edges come from the reprojected depth, whose silhouettes the
//     library places within a pixel (tests/passes silhouette tests).
//   * The depth test works per eye: in each eye the pane is hidden exactly where that eye sees the
//     post, and shows where only the other eye sees it.
//   * Layers form: D + S of each eye equals the StereoPair composite (the specular layer is faded
//     by the pane's alpha, the pane's radiance goes with the diffuse).
//   * The two-view-render baseline draws the pane the same way: it equals the reference within the
//     storage rounding of its opaque part.
//   * B10G11R11 layers blend the pane as the RGBA16F ones do, within the smaller format's rounding.
#include "engine_test_util.h"

#include "scene/mesh_utils.h"
#include "stereo/stereo_renderer.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

using namespace luster;
using namespace luster::engine;
using namespace luster::test;

namespace {

constexpr uint32_t kW = 256, kH = 144;
constexpr float kYfov = 0.9f;
// Summed |RGB| difference that counts as "the pane is drawn here": the pane changes the wall and
// the sphere by >= 0.1 (alpha >= 0.4 of a colour far from theirs), rounding (RGBA16F) by < 1e-3.
constexpr float kPaneThreshold = 0.03f;

Mesh quad(float z0, float half, int material) {
  Mesh m;
  const glm::vec2 c[4] = {{-1, 1}, {1, 1}, {1, -1}, {-1, -1}};
  for (const glm::vec2& p : c) {
    Vertex v;
    v.position = glm::vec3(p * half, z0);
    v.normal = glm::vec3(0, 0, 1);
    v.tangent = glm::vec4(1, 0, 0, 1);
    v.uv = glm::vec2(0.5f * (p.x + 1.0f), 0.5f * (1.0f - p.y));
    m.vertices.push_back(v);
  }
  m.indices = {0, 3, 2, 0, 2, 1};
  m.material = material;
  computeMeshBounds(m);
  return m;
}

Material surface(const glm::vec3& colour, float roughness) {
  Material m;
  m.baseColorFactor = glm::vec4(colour, 1.0f);
  m.metallicFactor = 0.0f;
  m.roughnessFactor = roughness;
  return m;
}

enum class Pane { None, Blend, Transmission };

// Camera at (0,0,3) looking down -Z: pane at distance 2.2 (half size 0.6), post at 1.5 (5 cm wide,
// in front of the pane's middle), glossy sphere at 4.2, wall at 6.
Scene paneScene(Pane pane) {
  Scene s;
  Material glass = surface(glm::vec3(0.1f, 0.3f, 1.0f), 0.1f);
  if (pane == Pane::Blend) {
    glass.alphaMode = AlphaMode::Blend;
    glass.baseColorFactor.a = 0.5f;
  } else {
    glass.transmission = 0.6f;  // alpha 0.4
  }
  s.materials = {surface(glm::vec3(0.5f), 1.0f), surface(glm::vec3(0.8f, 0.1f, 0.1f), 0.25f), glass,
                 surface(glm::vec3(0.05f, 0.8f, 0.05f), 1.0f)};
  Mesh sphere = makeUvSphere(0.7f);
  sphere.material = 1;
  Mesh post = makeBox(glm::vec3(0.05f, 3.0f, 0.05f));
  post.material = 3;
  s.meshes = {quad(-3.0f, 6.0f, 0), sphere, post, quad(0.8f, 0.6f, 2)};
  s.instances = {Instance{0, glm::mat4(1.0f), false},
                 Instance{1, glm::translate(glm::mat4(1.0f), glm::vec3(0.2f, 0.0f, -1.2f)), false},
                 Instance{2, glm::translate(glm::mat4(1.0f), glm::vec3(0.05f, 0.0f, 1.5f)), false}};
  if (pane != Pane::None) s.instances.push_back(Instance{3, glm::mat4(1.0f), false});
  Light sun;
  sun.type = Light::Type::Directional;
  sun.direction = glm::normalize(glm::vec3(-0.3f, -0.5f, -1.0f));
  sun.intensity = 3.0f;
  s.lights = {sun};
  s.updateBounds();
  return s;
}

struct Frame {
  std::vector<float> layers[4];
};

bool render(Device& dev, const Scene& scene, Method method, OutputForm form, Frame& out,
            VkFormat layerFormat = VK_FORMAT_R16G16B16A16_SFLOAT) {
  std::string err;
  auto r = StereoRenderer::create(dev, scene, kW, kH, err, 0, layerFormat);
  if (!r) {
    ADD_FAILURE() << err;
    return false;
  }
  StereoSettings s;
  s.form = form;
  s.rig.interaxial = 0.3f;  // post and pane several pixels apart between the eyes at this size
  s.rig.zeroParallaxDistance = 3.0f;
  const CameraPose pose{glm::vec3(0, 0, 3), glm::vec3(0)};
  bool ok = false;
  if (dev.submitAndWait([&](VkCommandBuffer cmd) { ok = r->record(cmd, method, pose.world(), kYfov, s, err); }) < 0.0 ||
      !ok) {
    ADD_FAILURE() << err;
    return false;
  }
  return r->readLayers(out.layers);
}

float diff(const std::vector<float>& a, const std::vector<float>& b, size_t p) {
  return std::fabs(a[p * 4] - b[p * 4]) + std::fabs(a[p * 4 + 1] - b[p * 4 + 1]) +
         std::fabs(a[p * 4 + 2] - b[p * 4 + 2]);
}

// Columns where a row's pane mask switches (x of the first pixel after each change).
std::vector<int> transitions(const std::vector<float>& with, const std::vector<float>& without, uint32_t y) {
  std::vector<int> t;
  bool prev = false;
  for (uint32_t x = 0; x < kW; ++x) {
    const bool on = diff(with, without, size_t(y) * kW + x) > kPaneThreshold;
    if (on != prev) t.push_back(int(x));
    prev = on;
  }
  return t;
}

bool isPost(const std::vector<float>& img, size_t p) {
  return img[p * 4 + 1] > 3.0f * img[p * 4] && img[p * 4 + 1] > 3.0f * img[p * 4 + 2];
}

class Transparency : public ::testing::TestWithParam<Pane> {};

TEST_P(Transparency, PerformancePathEdgesMatchTheTwoViewReferenceAndThePostHidesThePanePerEye) {
  auto dev = makeValidatedDevice();
  ASSERT_TRUE(dev);
  Frame perf, perfBare, ref, refBare;
  ASSERT_TRUE(render(*dev, paneScene(GetParam()), Method::Performance, OutputForm::StereoPair, perf));
  ASSERT_TRUE(render(*dev, paneScene(Pane::None), Method::Performance, OutputForm::StereoPair, perfBare));
  ASSERT_TRUE(render(*dev, paneScene(GetParam()), Method::TwoViewPhysical, OutputForm::StereoPair, ref));
  ASSERT_TRUE(render(*dev, paneScene(Pane::None), Method::TwoViewPhysical, OutputForm::StereoPair, refBare));

  for (int e = 0; e < 2; ++e) {
    SCOPED_TRACE(e == 0 ? "left eye" : "right eye");
    // Edges: rows where the reference shows the pane with the post's gap (4 transitions).
    int rows = 0, worst = 0, exact = 0;
    for (uint32_t y = 0; y < kH; ++y) {
      const std::vector<int> r = transitions(ref.layers[e], refBare.layers[e], y);
      if (r.size() != 4) continue;
      ++rows;
      const std::vector<int> p = transitions(perf.layers[e], perfBare.layers[e], y);
      ASSERT_EQ(p.size(), r.size()) << "row " << y;
      for (size_t i = 0; i < r.size(); ++i) {
        worst = std::max(worst, std::abs(p[i] - r[i]));
        exact += p[i] == r[i] ? 1 : 0;
      }
    }
    EXPECT_GT(rows, 60) << "the pane (80 px tall) with the post's gap should span most of its rows";
    EXPECT_LE(worst, 1) << "an edge of the pane's visible region moved by " << worst << " px";

    // The depth test per eye: where this eye sees the post the pane is hidden; where only the
    // other eye sees it (and this eye sees the pane's area) the pane shows.
    const std::vector<float>& other = perfBare.layers[1 - e];
    size_t hidden = 0, shown = 0, otherOnly = 0;
    for (uint32_t y = kH / 2 - 20; y < kH / 2 + 20; ++y) {
      for (uint32_t x = kW / 2 - 30; x < kW / 2 + 30; ++x) {
        const size_t p = size_t(y) * kW + x;
        const bool drawn = diff(perf.layers[e], perfBare.layers[e], p) > kPaneThreshold;
        if (isPost(perfBare.layers[e], p)) {
          EXPECT_FALSE(drawn) << "pane drawn over the post at " << x << "," << y;
          ++hidden;
        } else if (isPost(other, p)) {
          ++otherOnly;
          shown += drawn ? 1 : 0;
        }
      }
    }
    std::printf(
        "%s eye: %d rows, %d of %d edges at the same pixel, worst offset %d px; post hides the pane at %zu px, other "
        "eye's post "
        "columns %zu px, pane shown at %zu of them\n",
        e == 0 ? "left" : "right", rows, exact, 4 * rows, worst, hidden, otherOnly, shown);
    EXPECT_GT(hidden, 100u) << "the post should cover a column of the pane";
    EXPECT_GT(otherOnly, 100u) << "the post should move between the eyes";
    EXPECT_EQ(shown, otherOnly) << "the pane must show where only the other eye sees the post";
  }

  // LUSTER_TRANSPARENCY_IMAGE=FILE.png: the four eye images for docs (performance | reference, left
  // over right), e.g. docs/images/transparency_pane.png. Nothing is written otherwise.
  if (const char* path = std::getenv("LUSTER_TRANSPARENCY_IMAGE"); path && GetParam() == Pane::Blend) {
    FloatImage sheet;
    sheet.width = 2 * kW;
    sheet.height = 2 * kH;
    sheet.pixels.assign(size_t(sheet.width) * sheet.height * 4, 0.0f);
    for (int e = 0; e < 2; ++e) {
      for (int m = 0; m < 2; ++m) {
        const std::vector<float>& img = (m == 0 ? perf : ref).layers[e];
        for (uint32_t y = 0; y < kH; ++y) {
          std::copy_n(img.begin() + std::ptrdiff_t(size_t(y) * kW * 4), kW * 4,
                      sheet.pixels.begin() + std::ptrdiff_t(((size_t(e) * kH + y) * sheet.width + m * kW) * 4));
        }
      }
    }
    std::string err;
    EXPECT_TRUE(writePngTonemapped(path, sheet, 1.0f, err)) << err;
  }

  // Layers form: D + S per eye is the composite (within RGBA16F rounding of both, relative 2^-10).
  Frame layered;
  ASSERT_TRUE(render(*dev, paneScene(GetParam()), Method::Performance, OutputForm::Layers, layered));
  size_t bad = 0;
  for (int e = 0; e < 2; ++e) {
    for (size_t p = 0; p < size_t(kW) * kH; ++p) {
      for (size_t k = 0; k < 3; ++k) {
        const float sum = layered.layers[e][p * 4 + k] + layered.layers[2 + e][p * 4 + k];
        bad += std::fabs(sum - perf.layers[e][p * 4 + k]) > 2e-3f * sum + 1e-4f ? 1 : 0;
      }
    }
  }
  EXPECT_EQ(bad, 0u);

  // The two-view-render baseline draws the transparents the same way over its forward render: it
  // equals the physical reference within the storage rounding of the opaque part (B10G11R11 layers
  // against one RGBA16F sum, tests/engine/test_two_view_render.cpp; relative 2^-5 on blue, the
  // coarsest channel), faded by 1 - alpha, plus one more RGBA16F rounding of the blend.
  Frame baseline;
  ASSERT_TRUE(render(*dev, paneScene(GetParam()), Method::TwoViewRender, OutputForm::StereoPair, baseline));
  size_t outside = 0;
  for (int e = 0; e < 2; ++e) {
    for (size_t p = 0; p < size_t(kW) * kH; ++p) {
      for (size_t k = 0; k < 3; ++k) {
        const float r = ref.layers[e][p * 4 + k];
        outside += std::fabs(baseline.layers[e][p * 4 + k] - r) > (1.0f / 32 + 2.0f / 2048) * r + 2e-6f ? 1 : 0;
      }
    }
  }
  EXPECT_EQ(outside, 0u);
  expectNoValidationErrors(*dev);
}

// B10G11R11 layers (StereoRenderer's layerFormat): the pane is blended over the smaller format's
// opaque image the same way. The opaque image is rounded once (1 ulp: 2^-6 of red and green, 2^-5
// of blue), faded by 1 - alpha, and the blend rounded once more: 2 ulp of the result, plus the
// RGBA16F rounding of the image compared with (2^-11).
TEST_P(Transparency, B10G11R11LayersBlendThePaneAsRgba16fOnesDo) {
  auto dev = makeValidatedDevice();
  ASSERT_TRUE(dev);
  for (Method method : {Method::Performance, Method::TwoViewRender}) {
    SCOPED_TRACE(method == Method::Performance ? "performance path" : "two-view-render");
    Frame wide, small, bare;
    ASSERT_TRUE(render(*dev, paneScene(GetParam()), method, OutputForm::StereoPair, wide));
    ASSERT_TRUE(
        render(*dev, paneScene(GetParam()), method, OutputForm::StereoPair, small, VK_FORMAT_B10G11R11_UFLOAT_PACK32));
    ASSERT_TRUE(render(*dev, paneScene(Pane::None), method, OutputForm::StereoPair, bare));
    size_t outside = 0, pane = 0;
    for (int e = 0; e < 2; ++e) {
      for (size_t p = 0; p < size_t(kW) * kH; ++p) {
        pane += diff(wide.layers[e], bare.layers[e], p) > kPaneThreshold ? 1 : 0;
        for (size_t k = 0; k < 3; ++k) {
          const double q = small.layers[e][p * 4 + k], h = wide.layers[e][p * 4 + k];
          outside += std::fabs(q - h) > (2.0 * kB10G11R11Ulp[k] + kRgba16fUlp) * std::max(q, h) + 2.0 * kSmallFloatFloor
                         ? 1
                         : 0;
        }
      }
    }
    EXPECT_GT(pane, 2000u) << "the pane should be drawn (80 px tall, in both eyes)";
    EXPECT_EQ(outside, 0u);
  }
  expectNoValidationErrors(*dev);
}

INSTANTIATE_TEST_SUITE_P(Panes, Transparency, ::testing::Values(Pane::Blend, Pane::Transmission),
                         [](const ::testing::TestParamInfo<Pane>& i) {
                           return std::string(i.param == Pane::Blend ? "blend" : "transmission");
                         });

}  // namespace
