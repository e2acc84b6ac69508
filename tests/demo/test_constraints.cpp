// Constraint files: a saved file loads back to the same anchors; malformed files are refused with
// a message and change nothing; anchors project back to the pixel they were placed on.
#include "constraints.h"

#include "scene/scene.h"
#include "stereo.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace luster::demo {
namespace {

std::string tempPath(const std::string& name) {
  return (std::filesystem::path(::testing::TempDir()) / ("luster_demo_" + name)).string();
}

std::vector<Anchor> sample() {
  return {{{1.5f, -0.25f, 3.0f}, 2.0f, 1e-3f}, {{-0.125f, 0.5f, -7.75f}, -16.0f, 0.5f}, {{0, 0, 0}, 16.0f, 1e-6f}};
}

TEST(DemoConstraints, SavedFileLoadsBackTheSame) {
  const std::string path = tempPath("roundtrip.constraints.json");
  std::string error;
  ASSERT_TRUE(saveConstraints(path, sample(), error)) << error;
  std::vector<Anchor> back;
  ASSERT_TRUE(loadConstraints(path, back, error)) << error;
  ASSERT_EQ(back.size(), sample().size());
  for (size_t i = 0; i < back.size(); ++i) {
    EXPECT_EQ(back[i].position, sample()[i].position) << i;  // floats print round-trippably
    EXPECT_EQ(back[i].strength, sample()[i].strength) << i;
    EXPECT_EQ(back[i].falloff, sample()[i].falloff) << i;
  }
  std::vector<Anchor> none;
  ASSERT_TRUE(saveConstraints(path, none, error)) << error;
  ASSERT_TRUE(loadConstraints(path, back, error)) << error;
  EXPECT_TRUE(back.empty());
}

TEST(DemoConstraints, MalformedFilesAreRefusedAndChangeNothing) {
  const std::string entry = R"({"position": [1, 2, 3], "strength": 1, "falloff": 0.001})";
  std::string many = R"({"version": 1, "constraints": [)";
  for (int i = 0; i < 257; ++i) many += (i ? "," : "") + entry;
  many += "]}";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"", "not valid JSON"},
      {"{\"version\": 1, \"constraints\": [", "not valid JSON"},
      {"[]", "top level"},
      {R"({"constraints": []})", "version"},
      {R"({"version": 2, "constraints": []})", "version"},
      {R"({"version": 1})", "array"},
      {R"({"version": 1, "constraints": [], "extra": 0})", "unknown key"},
      {R"({"version": 1, "constraints": [{"position": [1, 2], "strength": 1, "falloff": 0.001}]})", "position"},
      {R"({"version": 1, "constraints": [{"position": [1, 2, "x"], "strength": 1, "falloff": 0.001}]})", "position"},
      {R"({"version": 1, "constraints": [{"position": [1, 2, 1e39], "strength": 1, "falloff": 0.001}]})", "position"},
      {R"({"version": 1, "constraints": [{"position": [1, 2, 3], "strength": 16.5, "falloff": 0.001}]})", "strength"},
      {R"({"version": 1, "constraints": [{"position": [1, 2, 3], "strength": 1e999, "falloff": 0.001}]})", ""},
      {R"({"version": 1, "constraints": [{"position": [1, 2, 3], "strength": 1, "falloff": 0}]})", "falloff"},
      {R"({"version": 1, "constraints": [{"position": [1, 2, 3], "strength": 1, "falloff": -1}]})", "falloff"},
      {R"({"version": 1, "constraints": [{"position": [1, 2, 3], "strength": 1}]})", "falloff"},
      {R"({"version": 1, "constraints": [{"position": [1, 2, 3], "strength": 1, "falloff": 1, "h": 2}]})",
       "unknown key"},
      {R"({"version": 1, "constraints": [3]})", "object"},
      {many, "at most 256"},
  };
  const std::string path = tempPath("malformed.constraints.json");
  for (const auto& [text, why] : cases) {
    std::ofstream(path, std::ios::binary) << text;
    std::vector<Anchor> kept = sample();
    std::string error;
    EXPECT_FALSE(loadConstraints(path, kept, error)) << text.substr(0, 120);
    EXPECT_FALSE(error.empty());
    EXPECT_NE(error.find(why), std::string::npos) << "message '" << error << "' should mention '" << why << "'";
    EXPECT_EQ(kept.size(), sample().size()) << "a refused file must change nothing";
    EXPECT_EQ(kept[1].strength, sample()[1].strength);
  }
  std::vector<Anchor> kept = sample();
  std::string error;
  EXPECT_FALSE(loadConstraints(tempPath("missing.json"), kept, error));
  EXPECT_EQ(kept.size(), 3u);
}

TEST(DemoConstraints, AnchorsProjectBackToTheirPixel) {
  const glm::mat4 world = engine::CameraPose{{0.5f, 1.2f, 4.0f}, {0.0f, 0.8f, 0.0f}}.world();
  const glm::mat4 proj = engine::perspectiveReversedZ(0.9f, 320.0f / 180.0f, 0.05f);
  for (const auto& [x, y, depth] : {std::tuple{10.5f, 20.5f, 0.02f}, {160.0f, 90.0f, 0.5f}, {319.5f, 179.5f, 0.001f}}) {
    const glm::vec3 p = unprojectPixel(x, y, depth, world, proj, 320, 180);
    const ProjectedAnchor back = projectAnchor(p, world, proj, 320, 180);
    ASSERT_TRUE(back.onScreen);
    EXPECT_NEAR(back.x, x, 1e-2f);
    EXPECT_NEAR(back.y, y, 1e-2f);
    EXPECT_NEAR(back.viewDepth, 0.05f / depth, 1e-3f * back.viewDepth);
    EXPECT_TRUE(anchorVisible(back, depth, 0.05f));          // on the surface it was placed on
    EXPECT_FALSE(anchorVisible(back, depth * 1.5f, 0.05f));  // a surface a third nearer hides it
  }
  // Behind the camera: not on screen.
  EXPECT_FALSE(projectAnchor(glm::vec3(world * glm::vec4(0, 0, 2, 1)), world, proj, 320, 180).onScreen);
}

TEST(DemoConstraints, EditsUndoInSteps) {
  ConstraintSet s;
  ASSERT_TRUE(s.add({{0, 0, 0}, 1.0f, 1e-3f}));
  ASSERT_TRUE(s.add({{1, 0, 0}, 1.0f, 1e-3f}));
  for (int i = 0; i < 100; ++i) s.changeStrength(0.25f);  // one scroll run
  EXPECT_EQ(s.anchors()[1].strength, 16.0f);              // clamped to |h| <= 16
  s.scaleFalloff(1e9f);
  EXPECT_EQ(s.anchors()[1].falloff, kMaxFalloff);
  ASSERT_TRUE(s.undo());  // the eps change
  EXPECT_EQ(s.anchors()[1].falloff, 1e-3f);
  ASSERT_TRUE(s.undo());  // the whole scroll run
  EXPECT_EQ(s.anchors()[1].strength, 1.0f);
  ASSERT_TRUE(s.removeSelected());
  EXPECT_EQ(s.anchors().size(), 1u);
  ASSERT_TRUE(s.undo());
  EXPECT_EQ(s.anchors().size(), 2u);
  for (int i = 0; i < 300; ++i) s.add({{float(i), 0, 0}, 0.0f, 1.0f});
  EXPECT_EQ(s.anchors().size(), size_t(kMaxConstraints));
}

TEST(DemoConstraints, DefaultPathSitsBesideTheScene) {
  EXPECT_EQ(defaultConstraintsPath("scenes/room.gltf"), "scenes/room.constraints.json");
  EXPECT_EQ(defaultConstraintsPath("a/b.scene.json"), "a/b.scene.constraints.json");
  EXPECT_EQ(defaultConstraintsPath(""), "default-scene.constraints.json");
}

}  // namespace
}  // namespace luster::demo
