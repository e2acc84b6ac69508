// Fuzz target: the glTF loading path (luster::engine::loadGltf) on bytes written to a file in a
// private temporary folder. Inputs starting with the GLB magic "glTF" are written as x.glb,
// everything else as x.gltf (JSON). The folder also holds b.bin (44 bytes: a triangle) and t.png (a 2x2 PNG)
// so that .gltf inputs can reach external buffers and images; any other URI misses.
// A successful load must satisfy the scene invariants (fuzz_common.h: checkScene).
#include "fuzz_common.h"
#include "scene/gltf_loader.h"

#include <memory>
#include <vector>

namespace {

luster::fuzz::TempDir& dir() { return luster::fuzz::processDir("gltf"); }

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  // b.bin: three float positions (a triangle) then three uint16 indices, 44 bytes in all.
  const float pos[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  const uint16_t idx[4] = {0, 1, 2, 0};
  std::vector<uint8_t> bin(44, 0);
  std::memcpy(bin.data(), pos, sizeof(pos));
  std::memcpy(bin.data() + sizeof(pos), idx, sizeof(idx));
  luster::fuzz::writeFile(dir().file("b.bin"), bin.data(), bin.size());
  // t.png: 2x2 RGBA8 (stored, zlib level 0), valid CRCs.
  static const uint8_t png[] = {
      0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x48, 0x44, 0x52, 0x00, 0x00, 0x00,
      0x02, 0x00, 0x00, 0x00, 0x02, 0x08, 0x06, 0x00, 0x00, 0x00, 0x72, 0xb6, 0x0d, 0x24, 0x00, 0x00, 0x00, 0x10, 0x49,
      0x44, 0x41, 0x54, 0x78, 0x9c, 0x63, 0xf8, 0xcf, 0xc0, 0xf0, 0x1f, 0x0a, 0x21, 0x14, 0x00, 0x45, 0xcc, 0x07, 0xf9,
      0x66, 0xcb, 0xff, 0x39, 0x00, 0x00, 0x00, 0x00, 0x49, 0x45, 0x4e, 0x44, 0xae, 0x42, 0x60, 0x82};
  luster::fuzz::writeFile(dir().file("t.png"), png, sizeof(png));
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const bool glb = size >= 4 && std::memcmp(data, "glTF", 4) == 0;
  const std::string path = luster::fuzz::writeInput("gltf", glb ? "x.glb" : "x.gltf", data, size);
  luster::engine::Scene scene;
  std::string error;
  std::vector<std::string> warnings;
  const bool ok = luster::engine::loadGltf(path, scene, error, &warnings);
  luster::fuzz::countResult(ok, error);
  if (ok) {
    luster::fuzz::checkScene(scene);
  } else {
    LUSTER_FUZZ_CHECK(!error.empty());
  }
  return 0;
}
