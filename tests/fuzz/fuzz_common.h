// Shared helpers of the fuzz targets (tests/fuzz): a private temporary folder per process,
// writing the fuzz input to a file in it, a byte reader for structured inputs, and the scene
// invariants every successfully loaded scene must satisfy.
//
// Each target defines LLVMFuzzerTestOneInput (and LLVMFuzzerInitialize where it needs setup).
// The same sources build (a) with libFuzzer (-DLUSTER_FUZZ=ON, clang, tests/fuzz/run.sh) and
// (b) in the normal build with replay_main.cpp, which runs every file of the regression and
// seed folders through the same entry (ctest: fuzz_replay.<target>).
#pragma once

#include "scene/scene.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

namespace luster::fuzz {

namespace fs = std::filesystem;

/// Counts of the inputs an entry accepted (loaded without error) and refused; replay_main
/// prints them so a seed corpus can be checked to reach the deep (successful) paths.
inline uint64_t& acceptedCount() {
  static uint64_t n = 0;
  return n;
}
inline uint64_t& refusedCount() {
  static uint64_t n = 0;
  return n;
}
/// Counts the outcome; with LUSTER_FUZZ_VERBOSE=1 also prints why an input was refused.
inline void countResult(bool ok, const std::string& why = {}) {
  ++(ok ? acceptedCount() : refusedCount());
  static const bool verbose = std::getenv("LUSTER_FUZZ_VERBOSE") != nullptr;
  if (verbose && !ok) std::fprintf(stderr, "refused: %s\n", why.c_str());
}

/// A fresh folder <tmp>/luster-fuzz-<name>-XXXXXX, removed at exit (left behind on a crash).
class TempDir {
 public:
  explicit TempDir(const char* name) {
    std::error_code ec;
    fs::path base = fs::temp_directory_path(ec);
    if (ec) base = "/tmp";
    std::string tmpl = (base / (std::string("luster-fuzz-") + name + "-XXXXXX")).string();
    if (!::mkdtemp(tmpl.data())) {
      std::perror("luster fuzz: mkdtemp");
      std::abort();
    }
    path_ = tmpl;
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const fs::path& path() const { return path_; }
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  fs::path path_;
};

inline void writeFile(const std::string& path, const void* data, size_t size) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (size) out.write(static_cast<const char*>(data), static_cast<std::streamsize>(size));
  if (!out) {
    std::fprintf(stderr, "luster fuzz: cannot write %s\n", path.c_str());
    std::abort();
  }
}

/// This process's temporary folder (each fuzz target is its own binary), made on the first call
/// as <tmp>/luster-fuzz-<target>-XXXXXX; later calls return it whatever `target` they give.
inline TempDir& processDir(const char* target) {
  static TempDir d(target);
  return d;
}

/// Writes the fuzz input to the file `name` of processDir(target) and returns its path.
inline std::string writeInput(const char* target, const char* name, const uint8_t* data, size_t size) {
  std::string path = processDir(target).file(name);
  writeFile(path, data, size);
  return path;
}

/// Reads fixed-size values from the fuzz input; past the end it yields zeros.
class ByteReader {
 public:
  ByteReader(const uint8_t* data, size_t size) : data_(data), size_(size) {}
  template <typename T>
  T get() {
    T v{};
    const size_t n = sizeof(T) < remaining() ? sizeof(T) : remaining();
    if (n) std::memcpy(&v, data_ + pos_, n);
    pos_ += n;
    return v;
  }
  uint8_t byte() { return get<uint8_t>(); }
  uint32_t u32() { return get<uint32_t>(); }
  float f32() { return get<float>(); }
  size_t remaining() const { return size_ - pos_; }

 private:
  const uint8_t* data_;
  size_t size_;
  size_t pos_ = 0;
};

/// A contract violation the fuzzer must report as a crash (a bug, not a refused input).
[[noreturn]] inline void invariantFailed(const char* what) {
  std::fprintf(stderr, "luster fuzz: invariant violated: %s\n", what);
  std::abort();
}
#define LUSTER_FUZZ_CHECK(cond)                          \
  do {                                                   \
    if (!(cond)) ::luster::fuzz::invariantFailed(#cond); \
  } while (0)

inline bool finite3(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

/// What the renderer relies on after a successful load (scene.h documents each of these).
inline void checkScene(const engine::Scene& s) {
  const int materials = int(s.materials.size()), textures = int(s.textures.size()), meshes = int(s.meshes.size());
  for (const engine::Texture& t : s.textures) {
    LUSTER_FUZZ_CHECK(t.width >= 1 && t.height >= 1);
    LUSTER_FUZZ_CHECK(t.rgba8.size() == size_t(t.width) * t.height * 4);
  }
  for (const engine::Material& m : s.materials) {
    for (int t : {m.baseColorTexture, m.metallicRoughnessTexture, m.normalTexture})
      LUSTER_FUZZ_CHECK(t >= -1 && t < textures);
  }
  for (const engine::Mesh& m : s.meshes) {
    LUSTER_FUZZ_CHECK(m.indices.size() % 3 == 0);
    LUSTER_FUZZ_CHECK(m.material >= -1 && m.material < materials);
    for (uint32_t i : m.indices) LUSTER_FUZZ_CHECK(i < m.vertices.size());
    for (const engine::Vertex& v : m.vertices) LUSTER_FUZZ_CHECK(finite3(v.position));
  }
  for (const engine::Instance& i : s.instances) LUSTER_FUZZ_CHECK(i.mesh >= 0 && i.mesh < meshes);
}

}  // namespace luster::fuzz
