// Luster engine (internal to the glTF loader): everything that touches bytes before
// tinygltf sees them: size-limited file reads, the GLB container check, the JSON pre-check
// (syntax and extensionsRequired), the folder sandbox for external URIs, and an image
// decoder that checks dimensions before decoding.
#pragma once

#include <tiny_gltf.h>
#include <nlohmann/json.hpp>

#include <cstddef>
#include <string>
#include <vector>

namespace luster::engine::gltf_detail {

constexpr size_t kMaxFileBytes = size_t(1) << 30;  ///< any one file (tinygltf lengths are 32-bit)
constexpr int kMaxTextureSize = 8192;              ///< per side

bool readFileLimited(const std::string& path, std::vector<unsigned char>& out, std::string& err);

/// Validates the GLB header and chunk table against the actual byte count (a truncated or
/// padded file is caught here, before tinygltf parses it). Gives the JSON chunk's range.
bool checkGlbContainer(const std::vector<unsigned char>& bytes, size_t& jsonOffset, size_t& jsonSize, std::string& err);

/// Parses the glTF JSON once with nlohmann::json to report syntax errors with a position and
/// to refuse unsupported required extensions before any data is decoded.
bool precheckJson(const char* json, size_t size, const std::vector<std::string>& supported, std::string& err);

/// glTF 2.0 section 3.2: asset.version must be "2.x" (another major version is refused) and an
/// asset.minVersion, when given, must be at most 2.0 (the version this loader implements). The
/// error names both values. Called by precheckJson.
bool checkAssetVersion(const nlohmann::json& gltf, std::string& err);

/// tinygltf 2.7 refuses an indices accessor without a buffer view, which is how
/// KHR_draco_mesh_compression primitives declare theirs (the indices come from the Draco
/// buffer). When some primitive carries that extension and "indices", `bytes` (the whole file;
/// the JSON at [jsonOffset, jsonOffset + jsonSize), a GLB when `glb`) is rewritten without those
/// "indices" members (a GLB keeps its binary chunk as it is) and true is returned.
bool dropDracoIndices(std::vector<unsigned char>& bytes, bool glb, size_t jsonOffset, size_t jsonSize);

/// External URIs may only name files inside `root` (the glTF file's folder): no `..`
/// component, no absolute path, and no symlink leading out of it. The first violation is
/// kept in `violation` so the loader can report it instead of a bare "file not found".
struct Sandbox {
  std::string root;  ///< absolute, normalised, no trailing slash
  std::string violation;
};
tinygltf::FsCallbacks sandboxCallbacks(Sandbox& sandbox);

/// tinygltf image callback: refuses images over kMaxTextureSize before decoding, then
/// decodes with tinygltf's stb-based loader (to 8 or 16 bits per channel, RGBA).
bool limitedImageLoader(tinygltf::Image* image, int imageIndex, std::string* err, std::string* warn, int reqWidth,
                        int reqHeight, const unsigned char* bytes, int size, void* user);

}  // namespace luster::engine::gltf_detail
