// Scene tests: scene descriptions (composition, validation with JSON paths) and loadAnyScene.
#include "scene/default_scene.h"
#include "scene/scene_description.h"
#include "scene_test_util.h"

#include <cmath>

#ifndef LUSTER_SCENE_DESCRIPTIONS_DIR
#error "tests/scene/CMakeLists.txt defines LUSTER_SCENE_DESCRIPTIONS_DIR"
#endif

using namespace luster::engine;
using luster::test::TinyGltf;
namespace fs = std::filesystem;

namespace {

void expectRefused(const fs::path& dir, const std::string& text, std::initializer_list<const char*> needles) {
  luster::test::writeText(dir / "bad.json", text);
  Scene s;
  CameraPath p;
  std::string err;
  EXPECT_FALSE(loadSceneDescription((dir / "bad.json").string(), s, &p, err)) << text;
  EXPECT_NE(err.find("bad.json"), std::string::npos) << err;
  for (const char* n : needles) EXPECT_NE(err.find(n), std::string::npos) << "missing '" << n << "' in: " << err;
}

}  // namespace

TEST(SceneDescription, ComposesGltfBuiltinLightsAndWalkthrough) {
  const fs::path dir = luster::test::freshDir();
  fs::create_directories(dir / "models");
  TinyGltf().writeGltf(dir / "models", "tri");
  luster::test::writeText(dir / "good.json", R"({
    "name": "tri-and-room",
    "items": [{"gltf": "models/tri.gltf", "translate": [10, 0, 0], "rotate_deg": [0, 90, 0], "scale": 2.0},
              {"gltf": "models/tri.gltf", "scale": [1, 1, 3]},
              {"builtin": "default"}],
    "lights": [{"type": "point", "position": [0, 2, 0], "color": [1, 1, 1], "intensity": 20},
               {"type": "spot", "position": [0, 2, 0], "direction": [0, -1, 0], "outer_cone_deg": 30}],
    "walkthrough": {"yfov_deg": 50, "keys": [{"position": [0, 1.6, 3], "target": [0, 1, 0]},
                                             {"position": [1, 1.6, 3], "target": [0, 1, 0]}]},
    "ambient": [0.05, 0.05, 0.05]})");
  Scene s;
  CameraPath p;
  std::string err;
  ASSERT_TRUE(loadSceneDescription((dir / "good.json").string(), s, &p, err)) << err;
  const Scene room = makeDefaultScene();
  EXPECT_EQ(s.name, "tri-and-room");
  EXPECT_EQ(s.instances.size(), room.instances.size() + 2);
  EXPECT_EQ(s.materials.size(), room.materials.size());  // the triangles use the default material
  EXPECT_EQ(s.lights.size(), room.lights.size() + 2);
  EXPECT_EQ(s.ambient, glm::vec3(0.05f));
  ASSERT_EQ(p.keys.size(), 2u);
  EXPECT_NEAR(p.yfov, 50.0f * 3.14159265f / 180.0f, 1e-5f);
  // Item 0: scale 2 then 90 degrees about Y moves vertex (1,0,0) to (0,0,-2), then +10 in x.
  const glm::vec3 v = glm::vec3(s.instances[0].transform * glm::vec4(1, 0, 0, 1));
  EXPECT_NEAR(glm::distance(v, glm::vec3(10, 0, -2)), 0.0f, 1e-5f);
  EXPECT_NEAR(s.boundsMax.x, 10.0f, 1e-4f);
  // The room's materials were rebased onto the composed list.
  for (const Mesh& m : s.meshes) EXPECT_LT(m.material, static_cast<int>(s.materials.size()));
}

TEST(SceneDescription, WithoutLightsOrWalkthroughTheyAreGenerated) {
  const fs::path dir = luster::test::freshDir();
  TinyGltf().writeGltf(dir, "tri");
  luster::test::writeText(dir / "plain.json", R"({"items": [{"gltf": "tri.gltf"}]})");
  Scene s;
  CameraPath p;
  std::string err;
  ASSERT_TRUE(loadSceneDescription((dir / "plain.json").string(), s, &p, err)) << err;
  EXPECT_EQ(s.name, "plain");
  EXPECT_EQ(s.lights.size(), 1u) << "one key light from the bounds (the environment does the rest)";
  EXPECT_TRUE(s.environment.enabled) << "the procedural studio by default";
  EXPECT_TRUE(s.environment.file.empty());
  EXPECT_GE(p.keys.size(), 2u);
  luster::test::writeText(dir / "room.json", R"({"items": [{"builtin": "default", "translate": [0, 0, 5]}]})");
  ASSERT_TRUE(loadSceneDescription((dir / "room.json").string(), s, &p, err)) << err;
  EXPECT_NEAR(p.keys[0].position.z, defaultWalkthrough().keys[0].position.z + 5.0f, 1e-5f);
}

TEST(SceneDescription, MalformedDescriptionsNameTheJsonPath) {
  const fs::path dir = luster::test::freshDir();
  TinyGltf().writeGltf(dir, "tri");
  expectRefused(dir, R"({"items": [{"gltf": "tri.gltf", "scael": 2}]})", {"items[0]", "unknown key 'scael'"});
  expectRefused(dir, R"({"items": [{"builtin": "default"}], "colour": 1})", {"unknown key 'colour'"});
  expectRefused(dir, R"({"items": [{"gltf": "tri.gltf", "scale": -1}]})", {"items[0].scale", "> 0"});
  expectRefused(dir, R"({"items": [{"gltf": "tri.gltf", "translate": [0, "1", 0]}]})",
                {"items[0].translate[1]", "number"});
  expectRefused(dir, R"({"items": [{"builtin": "default"}, {"gltf": "missing.gltf"}]})",
                {"items[1].gltf", "missing.gltf"});
  expectRefused(dir, R"({"items": [{"builtin": "default"}], "lights": [{"type": "point"}]})",
                {"lights[0]", "position"});
  expectRefused(dir, R"({"items": [{"builtin": "default"}], "lights": [{"type": "laser", "position": [0,0,0]}]})",
                {"lights[0].type", "laser"});
  expectRefused(dir, R"({"items": [{"builtin": "default"}], "walkthrough": {"keys": [{"position": [0,1,0]}]}})",
                {"walkthrough.keys[0]", "target"});
  expectRefused(dir, R"({"items": [{"builtin": "default"}], "walkthrough": {"yfov_deg": 500, "keys": []}})",
                {"walkthrough.yfov_deg"});
  expectRefused(dir, R"({"items": []})", {"items", "1 to"});
  expectRefused(dir, R"({"items": [{"builtin": "default", "gltf": "tri.gltf"}]})", {"exactly one"});
  expectRefused(dir, R"({"items": [{"builtin": "castle"}]})",
                {"items[0].builtin", "'castle'", "known: default, heavy"});
  expectRefused(dir, R"({"items": [{"gltf": "${HOME}/x.gltf"}]})", {"unknown variable"});
  expectRefused(dir, R"({"items": [ )", {"bad JSON"});
  expectRefused(dir, R"({"items": [{"builtin": "default"}], "environment": 3})", {"environment", "must be false"});
  expectRefused(dir, R"({"items": [{"builtin": "default"}], "environment": "nowhere.hdr"})",
                {"environment", "file not found", "nowhere.hdr"});
}

TEST(SceneDescription, EnvironmentKeyTurnsItOffOrNamesAFile) {
  const fs::path dir = luster::test::freshDir();
  TinyGltf().writeGltf(dir, "tri");
  luster::test::writeText(dir / "sky.hdr", "a file; its contents are checked when the G-buffer pass loads it");
  fs::create_directories(dir / "sub");
  luster::test::writeText(dir / "sub" / "off.json", R"({"items": [{"gltf": "../tri.gltf"}], "environment": false})");
  luster::test::writeText(dir / "sub" / "file.json",
                          R"({"items": [{"gltf": "../tri.gltf"}], "environment": "../sky.hdr"})");
  Scene s;
  CameraPath p;
  std::string err;
  ASSERT_TRUE(loadSceneDescription((dir / "sub" / "off.json").string(), s, &p, err)) << err;
  EXPECT_FALSE(s.environment.enabled);
  EXPECT_EQ(s.lights.size(), 1u);  // the generated key light all the same
  ASSERT_TRUE(loadSceneDescription((dir / "sub" / "file.json").string(), s, &p, err)) << err;
  EXPECT_TRUE(s.environment.enabled);
  EXPECT_TRUE(fs::equivalent(s.environment.file, dir / "sky.hdr")) << "relative to the description";
  setEnvironmentFile(s, "other.exr");
  EXPECT_EQ(s.environment.file, "other.exr");
}

TEST(SceneDescription, LoadAnySceneDispatchesOnTheExtension) {
  Scene s;
  CameraPath p;
  std::string err;
  ASSERT_TRUE(loadAnyScene("", s, p, err)) << err;
  EXPECT_EQ(s.name, "default");
  EXPECT_TRUE(s.environment.enabled);
  EXPECT_EQ(p.keys.size(), defaultWalkthrough().keys.size());
  const fs::path dir = luster::test::freshDir();
  TinyGltf().writeGltf(dir, "tri");
  ASSERT_TRUE(loadAnyScene((dir / "tri.gltf").string(), s, p, err)) << err;
  EXPECT_EQ(s.lights.size(), 1u) << "an unlit glTF gets one key light from its bounds";
  EXPECT_TRUE(s.environment.enabled) << "and the environment";
  for (const Light& l : s.lights) EXPECT_TRUE(std::isfinite(l.intensity) && l.intensity > 0.0f);
  EXPECT_GE(p.keys.size(), 2u);
  EXPECT_FALSE(loadAnyScene((dir / "tri.obj").string(), s, p, err));
  EXPECT_NE(err.find("unknown scene type"), std::string::npos) << err;
}

TEST(SceneDescription, ReadyMadeDescriptionsLoad) {
  LUSTER_REQUIRE_ASSETS(assets);
  for (const char* name : {"real-walkthrough.json", "garage-and-spheres.json"}) {
    SCOPED_TRACE(name);
    Scene s;
    CameraPath p;
    std::string err;
    ASSERT_TRUE(loadAnyScene((fs::path(LUSTER_SCENE_DESCRIPTIONS_DIR) / name).string(), s, p, err)) << err;
    EXPECT_GT(s.triangleCount(), 10000u);
    EXPECT_FALSE(s.lights.empty());
    EXPECT_GE(p.keys.size(), 4u);
  }
}
