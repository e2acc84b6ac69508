// Scene tests: the glTF loader on small generated files, valid and broken. Every broken
// file must be refused with a message naming the file and the fault, never crash.
#include "scene/gltf_loader.h"
#include "scene_test_util.h"

#include <cmath>
#include <cstring>
#include <limits>

using namespace luster::engine;
using luster::test::TinyGltf;
namespace fs = std::filesystem;

namespace {

// Loads and expects failure whose message contains every needle.
void expectRefused(const fs::path& file, std::initializer_list<const char*> needles) {
  Scene s;
  std::string err;
  EXPECT_FALSE(loadGltf(file.string(), s, err)) << file;
  EXPECT_NE(err.find(file.filename().string()), std::string::npos) << "error does not name the file: " << err;
  for (const char* n : needles) EXPECT_NE(err.find(n), std::string::npos) << "missing '" << n << "' in: " << err;
}

Scene expectLoads(const fs::path& file, std::vector<std::string>* warnings = nullptr) {
  Scene s;
  std::string err;
  EXPECT_TRUE(loadGltf(file.string(), s, err, warnings)) << err;
  return s;
}

}  // namespace

TEST(SceneGltfGenerated, ValidTriangleLoadsWithFlatNormals) {
  const fs::path dir = luster::test::freshDir();
  TinyGltf g;
  const Scene s = expectLoads(g.writeGltf(dir, "tri"));
  ASSERT_EQ(s.meshes.size(), 1u);
  ASSERT_EQ(s.instances.size(), 1u);
  EXPECT_EQ(s.triangleCount(), 1u);
  EXPECT_EQ(s.name, "tri");
  for (const Vertex& v : s.meshes[0].vertices) {
    EXPECT_NEAR(v.normal.z, 1.0f, 1e-6f);  // generated: CCW in the xy plane faces +Z
    EXPECT_NEAR(glm::dot(glm::vec3(v.tangent), v.normal), 0.0f, 1e-5f);
  }
  EXPECT_FALSE(s.instances[0].flipWinding);
  EXPECT_EQ(s.boundsMax, glm::vec3(1, 1, 0));
}

TEST(SceneGltfGenerated, GlbLoadsAndNonIndexedGetsIndices) {
  const fs::path dir = luster::test::freshDir();
  TinyGltf g;
  g.json["meshes"][0]["primitives"][0].erase("indices");
  const auto glb = g.glb();
  luster::test::writeBytes(dir / "tri.glb", glb.data(), glb.size());
  const Scene s = expectLoads(dir / "tri.glb");
  ASSERT_EQ(s.meshes.size(), 1u);
  EXPECT_EQ(s.meshes[0].indices.size(), 3u);
}

TEST(SceneGltfGenerated, TransformsLightsAndCameras) {
  const fs::path dir = luster::test::freshDir();
  TinyGltf g;
  g.json["extensionsUsed"] = {"KHR_lights_punctual"};
  g.json["extensionsRequired"] = {"KHR_lights_punctual"};
  g.json["extensions"]["KHR_lights_punctual"]["lights"] = {
      {{"type", "spot"},
       {"intensity", 5.0},
       {"color", {1, 0.5, 0.25}},
       {"spot", {{"innerConeAngle", 0.1}, {"outerConeAngle", 0.5}}}}};
  g.json["cameras"] = {{{"type", "perspective"}, {"perspective", {{"yfov", 0.7}, {"znear", 0.1}}}}};
  // node 0: mirrored parent (scale -1 on x) with the mesh; child 1 carries the light, rotated
  // 90 degrees about +Y so its -Z direction becomes -X (then mirrored to +X); node 2: camera by matrix.
  const double s = std::sqrt(0.5);
  g.json["nodes"] = {{{"mesh", 0}, {"translation", {1, 2, 3}}, {"scale", {-1, 1, 1}}, {"children", {1}}},
                     {{"rotation", {0, s, 0, s}}, {"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}},
                     {{"camera", 0}, {"matrix", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 4, 5, 6, 1}}}};
  g.json["scenes"][0]["nodes"] = {0, 2};
  const Scene sc = expectLoads(g.writeGltf(dir, "lit"));
  ASSERT_EQ(sc.instances.size(), 1u);
  EXPECT_TRUE(sc.instances[0].flipWinding);
  EXPECT_EQ(glm::vec3(sc.instances[0].transform[3]), glm::vec3(1, 2, 3));
  ASSERT_EQ(sc.lights.size(), 1u);
  EXPECT_EQ(sc.lights[0].type, Light::Type::Spot);
  EXPECT_FLOAT_EQ(sc.lights[0].intensity, 5.0f);
  EXPECT_NEAR(sc.lights[0].direction.x, 1.0f, 1e-5f);
  EXPECT_NEAR(sc.lights[0].position.x, 1.0f, 1e-5f);
  EXPECT_NEAR(sc.lights[0].outerConeAngle, 0.5f, 1e-6f);
  ASSERT_EQ(sc.cameras.size(), 1u);
  EXPECT_NEAR(sc.cameras[0].yfov, 0.7f, 1e-6f);
  EXPECT_EQ(sc.cameras[0].zfar, 0.0f);
  EXPECT_EQ(glm::vec3(sc.cameras[0].world[3]), glm::vec3(4, 5, 6));
}

TEST(SceneGltfGenerated, NonTrianglePrimitivesAreSkippedWithAWarning) {
  const fs::path dir = luster::test::freshDir();
  TinyGltf g;
  // A second primitive on the same data, drawn as LINES: dropped, the triangle stays.
  nlohmann::json lines = g.json["meshes"][0]["primitives"][0];
  lines["mode"] = 1;
  g.json["meshes"][0]["primitives"].push_back(lines);
  std::vector<std::string> warnings;
  const Scene s = expectLoads(g.writeGltf(dir, "lines"), &warnings);
  EXPECT_EQ(s.meshes.size(), 1u);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("primitive 1: LINES primitive dropped"), std::string::npos) << warnings[0];
}

TEST(SceneGltfGenerated, AFileWithNothingToDrawIsRefusedSayingWhy) {
  const fs::path dir = luster::test::freshDir();
  TinyGltf g;
  g.json["meshes"][0]["primitives"][0]["mode"] = 1;  // LINES: the only primitive
  expectRefused(g.writeGltf(dir, "lines"), {"nothing to draw", "no triangles", "points or lines dropped"});
  TinyGltf empty;
  empty.json["nodes"][0].erase("mesh");  // a scene of one empty node
  expectRefused(empty.writeGltf(dir, "empty"), {"nothing to draw", "no node"});
}

TEST(SceneGltfGenerated, SparseAccessorOverridesBaseValues) {
  const fs::path dir = luster::test::freshDir();
  TinyGltf g;
  // Sparse: vertex 2 becomes (0, 3, 0). Indices (uint8) and values appended to the buffer.
  const size_t at = g.bin.size();
  g.bin.insert(g.bin.end(), {2, 0, 0, 0});
  const float v[3] = {0, 3, 0};
  g.bin.insert(g.bin.end(), reinterpret_cast<const uint8_t*>(v), reinterpret_cast<const uint8_t*>(v) + 12);
  g.json["buffers"][0]["byteLength"] = g.bin.size();
  g.json["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", at}, {"byteLength", 1}});
  g.json["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", at + 4}, {"byteLength", 12}});
  g.json["accessors"][0]["sparse"] = {
      {"count", 1}, {"indices", {{"bufferView", 2}, {"componentType", 5121}}}, {"values", {{"bufferView", 3}}}};
  const Scene s = expectLoads(g.writeGltf(dir, "sparse"));
  ASSERT_EQ(s.meshes.size(), 1u);
  EXPECT_FLOAT_EQ(s.meshes[0].boundsMax.y, 3.0f);
}

TEST(SceneGltfGenerated, BrokenNormalsAreRepairedWithAWarning) {
  const fs::path dir = luster::test::freshDir();
  TinyGltf g;
  // NORMAL accessor appended: vertex 1 NaN (as exporters write for degenerate faces).
  const float n[9] = {0, 0, 1, std::numeric_limits<float>::quiet_NaN(), 0, 1, 0, 0, 1};
  const size_t at = g.bin.size();
  g.bin.insert(g.bin.end(), reinterpret_cast<const uint8_t*>(n), reinterpret_cast<const uint8_t*>(n) + sizeof(n));
  g.json["buffers"][0]["byteLength"] = g.bin.size();
  g.json["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", at}, {"byteLength", sizeof(n)}});
  g.json["accessors"].push_back({{"bufferView", 2}, {"componentType", 5126}, {"count", 3}, {"type", "VEC3"}});
  g.json["meshes"][0]["primitives"][0]["attributes"]["NORMAL"] = 2;
  std::vector<std::string> warnings;
  const Scene s = expectLoads(g.writeGltf(dir, "nannormal"), &warnings);
  ASSERT_EQ(s.meshes.size(), 1u);
  EXPECT_NEAR(s.meshes[0].vertices[1].normal.z, 1.0f, 1e-6f);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("normals replaced"), std::string::npos) << warnings[0];
}

TEST(SceneGltfMalformed, BadJson) {
  const fs::path dir = luster::test::freshDir();
  luster::test::writeText(dir / "bad.gltf", "{\"asset\": {\"version\": \"2.0\"}, \"nodes\": [ {");
  expectRefused(dir / "bad.gltf", {"bad JSON"});
}

TEST(SceneGltfMalformed, TruncatedGlbAtManyLengths) {
  const fs::path dir = luster::test::freshDir();
  const auto glb = TinyGltf().glb();
  for (size_t cut : {size_t(0), size_t(3), size_t(11), size_t(12), size_t(19), size_t(20), size_t(40), glb.size() / 2,
                     glb.size() - 20, glb.size() - 1}) {
    const fs::path f = dir / ("cut" + std::to_string(cut) + ".glb");
    luster::test::writeBytes(f, glb.data(), cut);
    expectRefused(f, {});
  }
  luster::test::writeBytes(dir / "cutlast.glb", glb.data(), glb.size() - 1);
  expectRefused(dir / "cutlast.glb", {"truncated"});
  // A whole file whose header states a length below 20 bytes (0: found by fuzz_gltf, which then
  // read past the file, since the JSON chunk's bound is the length minus 20).
  const std::pair<uint32_t, const char*> stated[] = {
      {0u, "GLB header says 0 bytes, less than a header and a chunk header"},
      {19u, "GLB header says 19 bytes, less than a header and a chunk header"}};
  for (const auto& [length, message] : stated) {
    auto b = glb;
    std::memcpy(b.data() + 8, &length, 4);
    const fs::path f = dir / ("short" + std::to_string(length) + ".glb");
    luster::test::writeBytes(f, b.data(), b.size());
    expectRefused(f, {message});
  }
}

TEST(SceneGltfMalformed, RandomByteCorruptionNeverCrashes) {
  // Deterministic mutations of a valid GLB (header, JSON and BIN alike): every load either
  // succeeds or fails with a message; under the sanitizer build it must also stay clean.
  const fs::path dir = luster::test::freshDir();
  TinyGltf g;
  g.json["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_0"] = 0;  // wrong type: refused, exercises paths
  const auto base = TinyGltf().glb();
  uint32_t rng = 12345u;
  auto next = [&rng]() { return rng = rng * 1664525u + 1013904223u; };
  for (int iter = 0; iter < 300; ++iter) {
    auto bytes = base;
    const int flips = 1 + static_cast<int>(next() % 4);
    for (int k = 0; k < flips; ++k) bytes[next() % bytes.size()] = static_cast<uint8_t>(next() >> 24);
    const fs::path f = dir / "mutant.glb";
    luster::test::writeBytes(f, bytes.data(), bytes.size());
    Scene s;
    std::string err;
    if (!loadGltf(f.string(), s, err)) {
      EXPECT_FALSE(err.empty()) << "iteration " << iter;
    }
  }
  const auto wrong = g.glb();
  luster::test::writeBytes(dir / "texcoord.glb", wrong.data(), wrong.size());
  expectRefused(dir / "texcoord.glb", {"TEXCOORD_0", "expected 2"});
}

TEST(SceneGltfMalformed, TruncatedRealGlb) {
  LUSTER_REQUIRE_ASSETS(assets);
  const auto real = luster::test::readBytes(fs::path(assets) / "specular-test" / "SpecularTest.glb");
  ASSERT_GT(real.size(), 1000u);
  const fs::path dir = luster::test::freshDir();
  for (size_t cut : {size_t(16), size_t(100), real.size() / 3, real.size() - 4}) {
    const fs::path f = dir / ("specular" + std::to_string(cut) + ".glb");
    luster::test::writeBytes(f, real.data(), cut);
    expectRefused(f, {"truncated"});
  }
}

TEST(SceneGltfMalformed, AccessorOverrunsItsBufferView) {
  const fs::path dir = luster::test::freshDir();
  TinyGltf g;
  g.json["accessors"][0]["count"] = 4;
  expectRefused(g.writeGltf(dir, "overrun"), {"mesh 0 'tri' primitive 0", "POSITION", "accessor 0", "overrun"});
}

TEST(SceneGltfMalformed, BufferViewOverrunsBuffer) {
  const fs::path dir = luster::test::freshDir();
  TinyGltf g;
  g.json["bufferViews"][1]["byteOffset"] = 40;  // 40 + 6 > 44 bytes
  expectRefused(g.writeGltf(dir, "bvoverrun"), {"indices", "bufferView 1", "overruns buffer 0"});
}

TEST(SceneGltfMalformed, IndexBeyondVertexCount) {
  const fs::path dir = luster::test::freshDir();
  TinyGltf g;
  g.setIndex(2, 3);
  expectRefused(g.writeGltf(dir, "badindex"), {"mesh 0 'tri' primitive 0", "index 2 = 3 >= vertex count 3"});
}

TEST(SceneGltfMalformed, MissingBin) {
  const fs::path dir = luster::test::freshDir();
  TinyGltf g;
  expectRefused(g.writeGltf(dir, "nobin", false), {"nobin.bin"});
}

TEST(SceneGltfMalformed, UriLeavingTheFolder) {
  const fs::path dir = luster::test::freshDir();
  fs::create_directories(dir / "scene");
  TinyGltf g;
  luster::test::writeBytes(dir / "outside.bin", g.bin.data(), g.bin.size());  // exists, must not be read
  g.json["buffers"][0]["uri"] = "../outside.bin";
  expectRefused(g.writeGltf(dir / "scene", "dotdot", false), {"'..'", "outside.bin"});
  TinyGltf a;
  a.json["buffers"][0]["uri"] = (dir / "outside.bin").string();
  expectRefused(a.writeGltf(dir / "scene", "absolute", false), {"absolute"});
}

TEST(SceneGltfMalformed, NanPosition) {
  const fs::path dir = luster::test::freshDir();
  TinyGltf g;
  g.setFloat(4, std::numeric_limits<float>::quiet_NaN());
  expectRefused(g.writeGltf(dir, "nan"), {"POSITION", "accessor 0", "not finite"});
}

TEST(SceneGltfMalformed, UnsupportedRequiredExtension) {
  const fs::path dir = luster::test::freshDir();
  TinyGltf g;
  g.json["extensionsUsed"] = {"EXT_made_up"};
  g.json["extensionsRequired"] = {"EXT_made_up"};
  expectRefused(g.writeGltf(dir, "ext"), {"required extension EXT_made_up is not supported"});
}

TEST(SceneGltfMalformed, MaterialAndTextureIndicesOutOfRange) {
  const fs::path dir = luster::test::freshDir();
  TinyGltf g;
  g.json["meshes"][0]["primitives"][0]["material"] = 3;
  expectRefused(g.writeGltf(dir, "mat"), {"material 3 does not exist"});
  TinyGltf t;
  t.json["materials"] = {{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 7}}}}}}};
  expectRefused(t.writeGltf(dir, "tex"), {"material 0 baseColorTexture", "texture 7 does not exist"});
}

TEST(SceneGltfMalformed, NodeCycleAndDepthLimit) {
  const fs::path dir = luster::test::freshDir();
  TinyGltf g;
  g.json["nodes"] = {{{"children", {1}}}, {{"children", {0}}, {"mesh", 0}}};
  expectRefused(g.writeGltf(dir, "cycle"), {"node 0", "reached twice"});
  TinyGltf d;
  nlohmann::json nodes = nlohmann::json::array();
  for (int i = 0; i < 300; ++i)
    nodes.push_back(i + 1 < 300 ? nlohmann::json{{"children", {i + 1}}} : nlohmann::json{{"mesh", 0}});
  d.json["nodes"] = nodes;
  expectRefused(d.writeGltf(dir, "deep"), {"deeper than 256"});
}

TEST(SceneGltfMalformed, MissingFileAndWrongAttributeType) {
  const fs::path dir = luster::test::freshDir();
  expectRefused(dir / "does-not-exist.gltf", {"cannot open"});
  TinyGltf g;
  g.json["accessors"][0]["type"] = "VEC2";
  expectRefused(g.writeGltf(dir, "vec2pos"), {"POSITION", "expected 3"});
}
