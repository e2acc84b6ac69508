// Scene tests: what real users' glTF files need beyond the core: asset.version checks, the
// supported extensions (KHR_texture_transform, KHR_materials_emissive_strength), alphaMode,
// TEXCOORD_1, and the warnings for what is dropped or replaced.
#include "scene/gltf_loader.h"
#include "scene/scene_description.h"
#include "scene_test_util.h"

#include <glm/gtc/constants.hpp>

#include <algorithm>

using namespace luster::engine;
using luster::test::TinyGltf;
namespace fs = std::filesystem;

namespace {

bool load(const fs::path& file, Scene& s, std::string& err, std::vector<std::string>* warnings = nullptr) {
  return loadGltf(file.string(), s, err, warnings);
}

// True when some warning contains every needle.
bool warned(const std::vector<std::string>& warnings, std::initializer_list<const char*> needles) {
  return std::any_of(warnings.begin(), warnings.end(), [&](const std::string& w) {
    return std::all_of(needles.begin(), needles.end(), [&](const char* n) { return w.find(n) != std::string::npos; });
  });
}

std::string joined(const std::vector<std::string>& warnings) {
  std::string s;
  for (const std::string& w : warnings) s += "\n  " + w;
  return s;
}

// A TinyGltf with one material on its primitive and one texture whose image is a file that
// does not exist (the loader warns and uses the default texture; the material still loads).
TinyGltf withMaterial(const nlohmann::json& material) {
  TinyGltf g;
  g.json["materials"] = nlohmann::json::array({material});
  g.json["meshes"][0]["primitives"][0]["material"] = 0;
  g.json["images"] = {{{"uri", "missing.png"}}};
  g.json["textures"] = {{{"source", 0}}};
  return g;
}

}  // namespace

TEST(SceneGltfVersion, OnlyMajorVersion2AndAMetMinVersionLoad) {
  const fs::path dir = luster::test::freshDir();
  struct Case {
    nlohmann::json asset;
    bool loads;
    std::vector<const char*> needles;
  };
  const Case cases[] = {
      {{{"version", "2.0"}}, true, {}},
      {{{"version", "2.1"}}, true, {}},  // a later minor version is backwards compatible (spec 3.2)
      {{{"version", "2.0"}, {"minVersion", "2.0"}}, true, {}},
      {{{"version", "3.0"}}, false, {"asset.version 3.0", "no asset.minVersion", "major version 2"}},
      {{{"version", "1.0"}}, false, {"asset.version 1.0", "major version 2"}},
      {{{"version", "3.0"}, {"minVersion", "3.0"}}, false, {"asset.version 3.0", "asset.minVersion 3.0"}},
      {{{"version", "2.1"}, {"minVersion", "2.1"}}, false, {"asset.version 2.1", "asset.minVersion 2.1", "2.0"}},
      {{{"version", "two"}}, false, {"asset.version \"two\"", "major.minor"}},
      {{{"version", 2}}, false, {"asset.version 2", "major.minor"}},
      {{{"generator", "x"}}, false, {"asset.version is missing"}},
  };
  int i = 0;
  for (const Case& c : cases) {
    SCOPED_TRACE(c.asset.dump());
    TinyGltf g;
    g.json["asset"] = c.asset;
    const fs::path file = g.writeGltf(dir, "v" + std::to_string(i++));
    Scene s;
    std::string err;
    EXPECT_EQ(load(file, s, err), c.loads) << err;
    if (c.loads) continue;
    EXPECT_NE(err.find(file.filename().string()), std::string::npos) << err;
    for (const char* n : c.needles) EXPECT_NE(err.find(n), std::string::npos) << "missing '" << n << "' in " << err;
  }
}

TEST(SceneGltfExtensions, RequiredAreSupportedOrRefusedByNameOptionalAreWarned) {
  const fs::path dir = luster::test::freshDir();
  TinyGltf ok;
  ok.json["extensionsRequired"] = {"KHR_texture_transform", "KHR_materials_emissive_strength", "KHR_mesh_quantization"};
  ok.json["extensionsUsed"] = {"KHR_texture_transform", "KHR_materials_emissive_strength",
                               "KHR_mesh_quantization", "KHR_materials_clearcoat",
                               "KHR_materials_sheen",   "EXT_meshopt_compression_not_required"};
  Scene s;
  std::string err;
  std::vector<std::string> warnings;
  ASSERT_TRUE(load(ok.writeGltf(dir, "ok"), s, err, &warnings)) << err;
  EXPECT_TRUE(warned(warnings, {"optional extension KHR_materials_sheen", "not supported"})) << joined(warnings);
  EXPECT_FALSE(warned(warnings, {"KHR_materials_clearcoat"})) << "clearcoat is supported";
  EXPECT_TRUE(warned(warnings, {"optional extension EXT_meshopt_compression_not_required"})) << joined(warnings);
  EXPECT_FALSE(warned(warnings, {"KHR_texture_transform"})) << "a supported extension is not a warning";
  EXPECT_EQ(warnings.size(), 2u) << joined(warnings);

  TinyGltf meshopt;
  meshopt.json["extensionsRequired"] = {"KHR_texture_transform", "EXT_meshopt_compression"};
  EXPECT_FALSE(load(meshopt.writeGltf(dir, "meshopt"), s, err));
  EXPECT_NE(err.find("required extension EXT_meshopt_compression is not supported"), std::string::npos) << err;
}

TEST(SceneGltfExtensions, ClearcoatFactorsAndTexturesAreRead) {
  const fs::path dir = luster::test::freshDir();
  const nlohmann::json coat = {
      {"clearcoatFactor", 0.8},
      {"clearcoatRoughnessFactor", 0.2},
      {"clearcoatTexture", {{"index", 0}, {"extensions", {{"KHR_texture_transform", {{"scale", {2, 3}}}}}}}},
      {"clearcoatRoughnessTexture", {{"index", 0}, {"texCoord", 1}}},
      {"clearcoatNormalTexture", {{"index", 0}}}};
  TinyGltf g = withMaterial({{"extensions", {{"KHR_materials_clearcoat", coat}}}});
  Scene s;
  std::string err;
  std::vector<std::string> warnings;
  ASSERT_TRUE(load(g.writeGltf(dir, "coat"), s, err, &warnings)) << err;
  ASSERT_EQ(s.materials.size(), 1u);
  const Material& m = s.materials[0];
  EXPECT_FLOAT_EQ(m.clearcoatFactor, 0.8f);
  EXPECT_FLOAT_EQ(m.clearcoatRoughnessFactor, 0.2f);
  // The textures are read like the core ones (here their image is missing: the default, warned).
  EXPECT_TRUE(warned(warnings, {"clearcoatTexture: image 0 could not be loaded"})) << joined(warnings);
  EXPECT_TRUE(warned(warnings, {"clearcoatRoughnessTexture: image 0 could not be loaded"})) << joined(warnings);
  EXPECT_EQ(m.uvTransform[kSlotClearcoat].scale, glm::vec2(2, 3));
  EXPECT_EQ(m.uvTransform[kSlotClearcoatRoughness].texCoord, 1);
  EXPECT_TRUE(warned(warnings, {"clearcoatNormalTexture is not supported"})) << joined(warnings);
  TinyGltf plain = withMaterial({{"pbrMetallicRoughness", {{"roughnessFactor", 0.5}}}});
  ASSERT_TRUE(load(plain.writeGltf(dir, "plain"), s, err)) << err;
  EXPECT_EQ(s.materials[0].clearcoatFactor, 0.0f) << "no extension: no coat";
}

TEST(SceneGltfExtensions, TextureTransformIsReadPerSlotWithTheTexCoordOverride) {
  const fs::path dir = luster::test::freshDir();
  const nlohmann::json transform = {
      {"offset", {0, 1}}, {"rotation", glm::half_pi<float>()}, {"scale", {0.5, 0.5}}, {"texCoord", 1}};
  TinyGltf g =
      withMaterial({{"pbrMetallicRoughness",
                     {{"baseColorTexture", {{"index", 0}, {"extensions", {{"KHR_texture_transform", transform}}}}},
                      {"metallicRoughnessTexture", {{"index", 0}, {"texCoord", 1}}}}},
                    {"normalTexture", {{"index", 0}, {"extensions", {{"KHR_texture_transform", {{"scale", {2, 3}}}}}}}},
                    {"emissiveTexture", {{"index", 0}}}});
  Scene s;
  std::string err;
  std::vector<std::string> warnings;
  ASSERT_TRUE(load(g.writeGltf(dir, "tt"), s, err, &warnings)) << err;
  ASSERT_EQ(s.materials.size(), 1u);
  const Material& m = s.materials[0];
  const TextureTransform& base = m.uvTransform[kSlotBaseColor];
  EXPECT_EQ(base.offset, glm::vec2(0, 1));
  EXPECT_FLOAT_EQ(base.rotation, glm::half_pi<float>());
  EXPECT_EQ(base.scale, glm::vec2(0.5f));
  EXPECT_EQ(base.texCoord, 1) << "KHR_texture_transform's texCoord overrides the textureInfo's";
  EXPECT_EQ(m.uvTransform[kSlotMetallicRoughness].texCoord, 1);
  EXPECT_EQ(m.uvTransform[kSlotNormal].scale, glm::vec2(2, 3));
  EXPECT_EQ(m.uvTransform[kSlotNormal].texCoord, 0);
  EXPECT_EQ(m.uvTransform[kSlotEmissive].scale, glm::vec2(1)) << "no extension: identity";

  // The spec's example (offset (0, 1), rotation pi/2, scale 0.5) maps the unit square onto the
  // lower-left quadrant of the image: corners (0,0) -> (0,1), (1,0) -> (0,0.5), (1,1) -> (0.5,0.5).
  glm::vec3 r0, r1;
  base.rows(r0, r1);
  auto apply = [&](glm::vec2 uv) { return glm::vec2(glm::dot(r0, glm::vec3(uv, 1)), glm::dot(r1, glm::vec3(uv, 1))); };
  const glm::vec2 in[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}}, out[4] = {{0, 1}, {0, 0.5f}, {0.5f, 0.5f}, {0.5f, 1}};
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(apply(in[i]).x, out[i].x, 1e-6f) << i;
    EXPECT_NEAR(apply(in[i]).y, out[i].y, 1e-6f) << i;
  }
  // The missing image is a warning, and every slot that uses it falls back to the default.
  EXPECT_TRUE(warned(warnings, {"image 0", "replaced by the default"})) << joined(warnings);
  EXPECT_EQ(m.baseColorTexture, -1);
}

TEST(SceneGltfExtensions, TexCoord1IsReadIntoUv1) {
  const fs::path dir = luster::test::freshDir();
  TinyGltf g;
  const float uv1[6] = {0.25f, 0.5f, 1, 0, 0, 1};
  const size_t at = g.bin.size();
  g.bin.insert(g.bin.end(), reinterpret_cast<const uint8_t*>(uv1), reinterpret_cast<const uint8_t*>(uv1) + 24);
  g.json["buffers"][0]["byteLength"] = g.bin.size();
  g.json["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", at}, {"byteLength", 24}});
  g.json["accessors"].push_back({{"bufferView", 2}, {"componentType", 5126}, {"count", 3}, {"type", "VEC2"}});
  g.json["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_1"] = 2;
  Scene s;
  std::string err;
  ASSERT_TRUE(load(g.writeGltf(dir, "uv1"), s, err)) << err;
  ASSERT_EQ(s.meshes.size(), 1u);
  // Flat normals unweld the mesh but keep the vertex order of the (0, 1, 2) triangle.
  EXPECT_EQ(s.meshes[0].vertices[0].uv1, glm::vec2(0.25f, 0.5f));
  EXPECT_EQ(s.meshes[0].vertices[1].uv1, glm::vec2(1, 0));
  EXPECT_EQ(s.meshes[0].vertices[0].uv, glm::vec2(0)) << "no TEXCOORD_0: zero";
}

TEST(SceneGltfExtensions, EmissiveStrengthScalesTheEmissiveFactor) {
  const fs::path dir = luster::test::freshDir();
  TinyGltf g = withMaterial({{"emissiveFactor", {1, 0.5, 0}},
                             {"extensions", {{"KHR_materials_emissive_strength", {{"emissiveStrength", 4}}}}}});
  g.json.erase("images");
  g.json.erase("textures");
  Scene s;
  std::string err;
  ASSERT_TRUE(load(g.writeGltf(dir, "emissive"), s, err)) << err;
  ASSERT_EQ(s.materials.size(), 1u);
  EXPECT_EQ(s.materials[0].emissiveFactor, glm::vec3(4, 2, 0));
  EXPECT_EQ(s.materials[0].emissiveTexture, -1);
}

TEST(SceneGltfAlpha, MaskKeepsItsCutoffBlendAndTransmissionAreTransparent) {
  const fs::path dir = luster::test::freshDir();
  struct Case {
    nlohmann::json material;
    AlphaMode mode;
    float cutoff;
    float transmission;
    bool transparent;
    const char* warning;  // a warning the load must give (nullptr: none at all)
  };
  const nlohmann::json glass = {{"KHR_materials_transmission", {{"transmissionFactor", 0.75}}}};
  const nlohmann::json over = {{"KHR_materials_transmission", {{"transmissionFactor", 1.5}}}};
  const nlohmann::json textured = {
      {"KHR_materials_transmission", {{"transmissionFactor", 1.0}, {"transmissionTexture", {{"index", 0}}}}}};
  const Case cases[] = {
      {nlohmann::json::object(), AlphaMode::Opaque, 0.5f, 0.0f, false, nullptr},
      {{{"alphaMode", "MASK"}}, AlphaMode::Mask, 0.5f, 0.0f, false, nullptr},  // the spec's default cutoff
      {{{"alphaMode", "MASK"}, {"alphaCutoff", 0.25}}, AlphaMode::Mask, 0.25f, 0.0f, false, nullptr},
      {{{"alphaMode", "BLEND"}}, AlphaMode::Blend, 0.5f, 0.0f, true, nullptr},  // no warning any more
      {{{"extensions", glass}}, AlphaMode::Opaque, 0.5f, 0.75f, true, nullptr},
      {{{"extensions", over}}, AlphaMode::Opaque, 0.5f, 1.0f, true, "clamped to [0, 1]"},
      {{{"extensions", textured}}, AlphaMode::Opaque, 0.5f, 1.0f, true, "transmissionTexture is not read"},
  };
  int i = 0;
  for (const Case& c : cases) {
    SCOPED_TRACE(c.material.dump());
    TinyGltf g;
    g.json["materials"] = nlohmann::json::array({c.material});
    g.json["meshes"][0]["primitives"][0]["material"] = 0;
    Scene s;
    std::string err;
    std::vector<std::string> warnings;
    ASSERT_TRUE(load(g.writeGltf(dir, "a" + std::to_string(i++)), s, err, &warnings)) << err;
    EXPECT_EQ(s.materials[0].alphaMode, c.mode);
    EXPECT_FLOAT_EQ(s.materials[0].alphaCutoff, c.cutoff);
    EXPECT_FLOAT_EQ(s.materials[0].transmission, c.transmission);
    EXPECT_EQ(s.materials[0].transparent(), c.transparent);
    if (c.warning)
      EXPECT_TRUE(warned(warnings, {"material 0", c.warning})) << joined(warnings);
    else
      EXPECT_TRUE(warnings.empty()) << joined(warnings);
  }
  TinyGltf bad;
  bad.json["materials"] = {{{"alphaMode", "GLASS"}}};
  Scene s;
  std::string err;
  EXPECT_FALSE(load(bad.writeGltf(dir, "bad"), s, err));
  EXPECT_NE(err.find("alphaMode 'GLASS'"), std::string::npos) << err;
}

TEST(SceneGltfWarnings, LoadAnySceneHandsTheLoaderWarningsOn) {
  const fs::path dir = luster::test::freshDir();
  TinyGltf g;
  nlohmann::json points = g.json["meshes"][0]["primitives"][0];
  points["mode"] = 0;
  g.json["meshes"][0]["primitives"].push_back(points);
  g.json["extensionsUsed"] = {"KHR_materials_sheen"};
  g.writeGltf(dir, "warn");
  luster::test::writeText(dir / "warn.json", R"({"items": [{"gltf": "warn.gltf"}]})");
  for (const char* file : {"warn.gltf", "warn.json"}) {
    SCOPED_TRACE(file);
    Scene s;
    CameraPath p;
    std::string err;
    std::vector<std::string> warnings;
    ASSERT_TRUE(loadAnyScene((dir / file).string(), s, p, err, &warnings)) << err;
    EXPECT_EQ(warnings.size(), 2u) << joined(warnings);
    EXPECT_TRUE(warned(warnings, {"POINTS primitive dropped"})) << joined(warnings);
    EXPECT_TRUE(warned(warnings, {"KHR_materials_sheen"})) << joined(warnings);
  }
}
