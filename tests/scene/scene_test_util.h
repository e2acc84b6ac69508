// Scene tests: helpers to find the shared assets and to write small glTF files (valid or
// deliberately broken) into a temporary folder (folder and file helpers from tests/support).
#pragma once

#include "test_files.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

namespace luster::test {

namespace fs = std::filesystem;

/// The shared assets folder from $LUSTER_ASSETS_DIR (set by ctest), or "" when missing.
inline std::string sharedAssets() {
  const char* env = std::getenv("LUSTER_ASSETS_DIR");
  if (!env || !*env) return {};
  std::error_code ec;
  return fs::is_directory(env, ec) ? std::string(env) : std::string();
}

#define LUSTER_REQUIRE_ASSETS(dir)                                                                  \
  const std::string dir = ::luster::test::sharedAssets();                                           \
  if ((dir).empty())                                                                                \
  GTEST_SKIP() << "shared assets not found: set LUSTER_ASSETS_DIR to the ../shared/assets folder (" \
               << "the CMake cache variable LUSTER_ASSETS_DIR sets it for ctest)"

/// A fresh, empty folder under the gtest temp dir, named after the running test.
inline fs::path freshDir() { return freshTestDir("luster_scene_tests"); }

/// A minimal glTF: one CCW triangle in the z = 0 plane (normal +Z), POSITION only, uint16
/// indices, one node, one scene. Tests edit `json` and `bin` to break it in one place.
struct TinyGltf {
  nlohmann::json json;
  std::vector<uint8_t> bin;

  TinyGltf() {
    const float pos[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    const uint16_t idx[4] = {0, 1, 2, 0};  // last one is padding to 4 bytes
    bin.resize(sizeof(pos) + sizeof(idx));
    std::memcpy(bin.data(), pos, sizeof(pos));
    std::memcpy(bin.data() + sizeof(pos), idx, sizeof(idx));
    json = {
        {"asset", {{"version", "2.0"}}},
        {"scene", 0},
        {"scenes", {{{"nodes", {0}}}}},
        {"nodes", {{{"mesh", 0}}}},
        {"meshes", {{{"name", "tri"}, {"primitives", {{{"attributes", {{"POSITION", 0}}}, {"indices", 1}}}}}}},
        {"buffers", {{{"byteLength", bin.size()}}}},
        {"bufferViews",
         {{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", 36}},
          {{"buffer", 0}, {"byteOffset", 36}, {"byteLength", 6}}}},
        {"accessors",
         {{{"bufferView", 0},
           {"componentType", 5126},
           {"count", 3},
           {"type", "VEC3"},
           {"min", {0, 0, 0}},
           {"max", {1, 1, 0}}},
          {{"bufferView", 1}, {"componentType", 5123}, {"count", 3}, {"type", "SCALAR"}}}},
    };
  }

  void setFloat(size_t floatIndex, float v) { std::memcpy(bin.data() + floatIndex * 4, &v, 4); }
  void setIndex(size_t i, uint16_t v) { std::memcpy(bin.data() + 36 + i * 2, &v, 2); }

  /// Writes <dir>/<name>.gltf and, unless writeBin is false, the buffer <dir>/<name>.bin
  /// (or the buffer's existing "uri" when a test set one).
  fs::path writeGltf(const fs::path& dir, const std::string& name, bool writeBin = true) {
    if (!json["buffers"][0].contains("uri")) json["buffers"][0]["uri"] = name + ".bin";
    if (writeBin) writeBytes(dir / (name + ".bin"), bin.data(), bin.size());
    writeText(dir / (name + ".gltf"), json.dump(1));
    return dir / (name + ".gltf");
  }

  /// The same content as a GLB (buffer 0 in the BIN chunk).
  std::vector<uint8_t> glb() const {
    nlohmann::json j = json;
    j["buffers"][0].erase("uri");
    std::string text = j.dump();
    while (text.size() % 4) text.push_back(' ');
    std::vector<uint8_t> b = bin;
    while (b.size() % 4) b.push_back(0);
    std::vector<uint8_t> out;
    auto u32 = [&out](uint32_t v) {
      out.insert(out.end(), reinterpret_cast<uint8_t*>(&v), reinterpret_cast<uint8_t*>(&v) + 4);
    };
    u32(0x46546C67u);  // "glTF"
    u32(2);
    u32(static_cast<uint32_t>(12 + 8 + text.size() + 8 + b.size()));
    u32(static_cast<uint32_t>(text.size()));
    u32(0x4E4F534Au);  // "JSON"
    out.insert(out.end(), text.begin(), text.end());
    u32(static_cast<uint32_t>(b.size()));
    u32(0x004E4942u);  // "BIN\0"
    out.insert(out.end(), b.begin(), b.end());
    return out;
  }
};

}  // namespace luster::test
