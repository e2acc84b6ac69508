// Fuzz target: scene descriptions (luster::engine::loadSceneDescription) on bytes written to
// x.json in a private temporary folder. The folder also holds a.gltf, a valid one-triangle glTF
// with an embedded (data URI) buffer, so descriptions can compose real items. LUSTER_ASSETS_DIR
// is pointed at the (asset-free) folder so "${LUSTER_ASSETS_DIR}/..." items stay cheap and
// deterministic instead of loading the multi-megabyte shared scenes on every execution.
#include "fuzz_common.h"
#include "scene/scene_description.h"

#include <cstdlib>

namespace {

luster::fuzz::TempDir& dir() { return luster::fuzz::processDir("scene"); }

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  // 3 float3 positions + 3 uint16 indices (+2 padding) = 44 bytes, base64.
  static const char gltf[] =
      R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],)"
      R"("meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1}]}],)"
      R"("buffers":[{"byteLength":44,"uri":"data:application/octet-stream;base64,)"
      R"(AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAAAAABAAIAAAA="}],)"
      R"("bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":36},{"buffer":0,"byteOffset":36,"byteLength":6}],)"
      R"("accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]},)"
      R"({"bufferView":1,"componentType":5123,"count":3,"type":"SCALAR"}]})";
  luster::fuzz::writeFile(dir().file("a.gltf"), gltf, sizeof(gltf) - 1);
  ::setenv("LUSTER_ASSETS_DIR", dir().path().c_str(), 1);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = luster::fuzz::writeInput("scene", "x.json", data, size);
  luster::engine::Scene scene;
  luster::engine::CameraPath walk;
  std::string error;
  const bool ok = luster::engine::loadSceneDescription(path, scene, &walk, error);
  luster::fuzz::countResult(ok, error);
  if (ok) {
    luster::fuzz::checkScene(scene);
    for (const auto& k : walk.keys)
      LUSTER_FUZZ_CHECK(luster::fuzz::finite3(k.position) && luster::fuzz::finite3(k.target));
  } else {
    LUSTER_FUZZ_CHECK(!error.empty());
  }
  return 0;
}
