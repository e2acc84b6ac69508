// Scene tests: KHR_draco_mesh_compression on generated files: a triangle encoded by Draco loads
// with its exact positions, UVs and indices; a broken Draco buffer or a missing Draco attribute
// is refused with a message naming it.
#include "scene/gltf_loader.h"
#include "scene_test_util.h"

using namespace luster::engine;
namespace fs = std::filesystem;

namespace {

const float kPos[3][3] = {{0, 0, 0}, {2, 0, 0}, {0, 3, -1}};
const float kUv[3][2] = {{0, 0}, {1, 0}, {0.25f, 0.75f}};

// That triangle (POSITION as Draco attribute 0, TEXCOORD_0 as 1), encoded once by libdraco 1.5.5
// (TriangleSoupMeshBuilder, MESH_SEQUENTIAL_ENCODING, no quantisation: lossless). Kept as bytes:
// the tests do not link libdraco (see engine/scene/draco_decode.h for why).
const std::vector<uint8_t> kDracoTriangle = {
    0x44, 0x52, 0x41, 0x43, 0x4f, 0x02, 0x02, 0x01, 0x00, 0x00, 0x00, 0x01, 0x03, 0x01, 0x00, 0x01, 0x02, 0x01, 0x02,
    0x00, 0x09, 0x03, 0x00, 0x00, 0x03, 0x09, 0x02, 0x00, 0x01, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,
    0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x40, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,
    0x00, 0x00, 0x00, 0x00, 0x40, 0x40, 0x00, 0x00, 0x80, 0xbf, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,
    0x00, 0x80, 0x3f, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x80, 0x3e, 0x00, 0x00, 0x40, 0x3f};
constexpr int kPosId = 0, kUvId = 1;

// The glTF of a Draco-compressed triangle: accessors without buffer views, as exporters write.
nlohmann::json dracoGltf(size_t bytes, int posId, int uvId) {
  return {
      {"asset", {{"version", "2.0"}}},
      {"extensionsUsed", {"KHR_draco_mesh_compression"}},
      {"extensionsRequired", {"KHR_draco_mesh_compression"}},
      {"scene", 0},
      {"scenes", {{{"nodes", {0}}}}},
      {"nodes", {{{"mesh", 0}}}},
      {"meshes",
       {{{"primitives",
          {{{"attributes", {{"POSITION", 0}, {"TEXCOORD_0", 1}}},
            {"indices", 2},
            {"extensions",
             {{"KHR_draco_mesh_compression",
               {{"bufferView", 0}, {"attributes", {{"POSITION", posId}, {"TEXCOORD_0", uvId}}}}}}}}}}}}},
      {"buffers", {{{"byteLength", bytes}, {"uri", "tri.bin"}}}},
      {"bufferViews", {{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", bytes}}}},
      {"accessors",
       {{{"componentType", 5126}, {"count", 3}, {"type", "VEC3"}, {"min", {0, 0, -1}}, {"max", {2, 3, 0}}},
        {{"componentType", 5126}, {"count", 3}, {"type", "VEC2"}},
        {{"componentType", 5123}, {"count", 3}, {"type", "SCALAR"}}}},
  };
}

fs::path write(const fs::path& dir, const std::string& name, const nlohmann::json& j, const std::vector<uint8_t>& bin) {
  luster::test::writeBytes(dir / "tri.bin", bin.data(), bin.size());
  luster::test::writeText(dir / (name + ".gltf"), j.dump());
  return dir / (name + ".gltf");
}

}  // namespace

TEST(SceneGltfDraco, AnEncodedTriangleLoadsExactly) {
  const fs::path dir = luster::test::freshDir();
  const std::vector<uint8_t>& bin = kDracoTriangle;
  const int posId = kPosId, uvId = kUvId;
  Scene s;
  std::string err;
  std::vector<std::string> warnings;
  ASSERT_TRUE(loadGltf(write(dir, "tri", dracoGltf(bin.size(), posId, uvId), bin).string(), s, err, &warnings)) << err;
  EXPECT_TRUE(warnings.empty()) << warnings.front();
  ASSERT_EQ(s.meshes.size(), 1u);
  ASSERT_EQ(s.triangleCount(), 1u);
  const Mesh& m = s.meshes[0];
  // Every corner of the decoded triangle is one of the encoded ones, with its own UV, in the
  // same winding (the flat normal of a CCW (p0, p1, p2) is cross(p1 - p0, p2 - p0)).
  for (int k = 0; k < 3; ++k) {
    const Vertex& v = m.vertices[m.indices[size_t(k)]];
    bool found = false;
    for (int i = 0; i < 3; ++i)
      if (v.position == glm::vec3(kPos[i][0], kPos[i][1], kPos[i][2])) {
        found = true;
        EXPECT_EQ(v.uv, glm::vec2(kUv[i][0], kUv[i][1])) << "corner " << i;
      }
    EXPECT_TRUE(found) << "decoded corner " << k << " is not an encoded one";
  }
  const glm::vec3 n = glm::normalize(glm::cross(glm::vec3(2, 0, 0), glm::vec3(0, 3, -1)));
  EXPECT_NEAR(glm::dot(m.vertices[m.indices[0]].normal, n), 1.0f, 1e-5f);
}

TEST(SceneGltfDraco, BrokenDracoDataIsRefusedByName) {
  const fs::path dir = luster::test::freshDir();
  const std::vector<uint8_t>& bin = kDracoTriangle;
  const int posId = kPosId, uvId = kUvId;
  Scene s;
  std::string err;
  // A Draco id that the mesh does not have.
  EXPECT_FALSE(loadGltf(write(dir, "id", dracoGltf(bin.size(), posId, 7), bin).string(), s, err));
  EXPECT_NE(err.find("attribute id 7 is not in the Draco mesh (TEXCOORD_0)"), std::string::npos) << err;
  // A point count that differs from the accessor's.
  nlohmann::json count = dracoGltf(bin.size(), posId, uvId);
  count["accessors"][0]["count"] = 4;
  EXPECT_FALSE(loadGltf(write(dir, "count", count, bin).string(), s, err));
  EXPECT_NE(err.find("3 points"), std::string::npos) << err;
  // Not Draco at all, and truncated: refused, never a crash.
  std::vector<uint8_t> junk(bin.size(), 0x5A);
  EXPECT_FALSE(loadGltf(write(dir, "junk", dracoGltf(junk.size(), posId, uvId), junk).string(), s, err));
  EXPECT_NE(err.find("not a Draco mesh"), std::string::npos) << err;
  for (size_t cut = 1; cut < bin.size(); cut += 3) {
    const std::vector<uint8_t> part(bin.begin(), bin.begin() + std::ptrdiff_t(cut));
    Scene t;
    EXPECT_FALSE(loadGltf(write(dir, "cut", dracoGltf(part.size(), posId, uvId), part).string(), t, err)) << cut;
  }
}
