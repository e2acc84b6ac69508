// Scene tests: every shared real-world scene loads (the Draco board like its uncompressed twin),
// with triangle counts near the assets README table and sane bounds, materials and textures.
#include "scene/gltf_loader.h"
#include "scene_test_util.h"

#include <cmath>

using namespace luster::engine;
namespace fs = std::filesystem;

namespace {

struct Expected {
  const char* file;
  size_t triangles;  ///< drawn, from /work/shared/assets/README.md (rounded there)
};

// The README rounds to two significant digits; 20% also absorbs what "unique" vs "drawn" means
// for the few files that instance meshes.
const Expected kScenes[] = {
    {"anisotropy-spheres/AnisotropyStrengthTest.glb", 97000},
    {"specular-test/SpecularTest.glb", 45000},
    {"clearcoat-test/ClearCoatTest.glb", 37000},
    {"chess-board/chess-board.nodraco.glb", 179000},
    {"depth-of-field-example/DepthOfFieldExample.glb", 11000},
    {"primitives/primitives.gltf", 3600},
    {"sample-building/subpass_scene_opaque.gltf", 23000},
    {"webxr-garage/garage.gltf", 11000},
};

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

}  // namespace

TEST(SceneGltfAssets, EverySceneLoadsWithExpectedSize) {
  LUSTER_REQUIRE_ASSETS(assets);
  for (const Expected& e : kScenes) {
    SCOPED_TRACE(e.file);
    Scene s;
    std::string err;
    std::vector<std::string> warnings;
    ASSERT_TRUE(loadGltf((fs::path(assets) / e.file).string(), s, err, &warnings)) << err;
    const double ratio = static_cast<double>(s.triangleCount()) / static_cast<double>(e.triangles);
    EXPECT_GT(ratio, 0.8) << s.triangleCount() << " triangles";
    EXPECT_LT(ratio, 1.2) << s.triangleCount() << " triangles";
    EXPECT_TRUE(finite(s.boundsMin) && finite(s.boundsMax));
    EXPECT_TRUE(glm::all(glm::lessThan(s.boundsMin, s.boundsMax)));
    for (const Mesh& m : s.meshes) {
      ASSERT_EQ(m.indices.size() % 3, 0u);
      for (uint32_t i : m.indices) ASSERT_LT(i, m.vertices.size());
      ASSERT_TRUE(m.material >= -1 && m.material < static_cast<int>(s.materials.size()));
    }
    for (const Texture& t : s.textures) ASSERT_EQ(t.rgba8.size(), size_t(t.width) * t.height * 4);
    for (const Material& m : s.materials) {
      if (m.baseColorTexture >= 0) {
        EXPECT_TRUE(s.textures[static_cast<size_t>(m.baseColorTexture)].srgb);
      }
    }
  }
}

TEST(SceneGltfAssets, SampleBuildingHasFlippedWinding) {
  LUSTER_REQUIRE_ASSETS(assets);
  Scene s;
  std::string err;
  ASSERT_TRUE(loadGltf((fs::path(assets) / "sample-building/subpass_scene_opaque.gltf").string(), s, err)) << err;
  size_t flipped = 0;
  for (const Instance& i : s.instances) flipped += i.flipWinding ? 1 : 0;
  EXPECT_GT(flipped, 0u) << "root scale (-1,-1,-1) must flip the winding";
}

TEST(SceneGltfAssets, DepthOfFieldExampleHasLights) {
  LUSTER_REQUIRE_ASSETS(assets);
  Scene s;
  std::string err;
  ASSERT_TRUE(loadGltf((fs::path(assets) / "depth-of-field-example/DepthOfFieldExample.glb").string(), s, err)) << err;
  ASSERT_FALSE(s.lights.empty());
  for (const Light& l : s.lights) {
    EXPECT_TRUE(finite(l.position) && finite(l.direction));
    EXPECT_NEAR(glm::length(l.direction), 1.0f, 1e-4f);
  }
}

TEST(SceneGltfAssets, TexturedScenesDecodeTextures) {
  LUSTER_REQUIRE_ASSETS(assets);
  Scene s;
  std::string err;
  ASSERT_TRUE(loadGltf((fs::path(assets) / "chess-board/chess-board.nodraco.glb").string(), s, err)) << err;
  EXPECT_FALSE(s.textures.empty());
  bool anyNormalMap = false;
  for (const Material& m : s.materials) anyNormalMap = anyNormalMap || m.normalTexture >= 0;
  EXPECT_TRUE(anyNormalMap);
}

TEST(SceneGltfAssets, DracoChessBoardMatchesTheUncompressedOne) {
  LUSTER_REQUIRE_ASSETS(assets);
  Scene draco, plain;
  std::string err;
  ASSERT_TRUE(loadGltf((fs::path(assets) / "chess-board/chess-board.glb").string(), draco, err)) << err;
  ASSERT_TRUE(loadGltf((fs::path(assets) / "chess-board/chess-board.nodraco.glb").string(), plain, err)) << err;
  EXPECT_EQ(draco.triangleCount(), plain.triangleCount());
  ASSERT_EQ(draco.meshes.size(), plain.meshes.size());
  // Draco quantises positions (typically 11-14 bits): the bounds agree to 0.1 % of the extent.
  const float tol = 1e-3f * glm::length(plain.boundsMax - plain.boundsMin);
  EXPECT_LT(glm::length(draco.boundsMin - plain.boundsMin), tol);
  EXPECT_LT(glm::length(draco.boundsMax - plain.boundsMax), tol);
  EXPECT_EQ(draco.textures.size(), plain.textures.size());
}
