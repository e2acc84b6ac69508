// Luster engine: byte-level checks around tinygltf (see gltf_files.h).
#include "scene/gltf_files.h"

#include <io/png_check.h>
#include <stb/stb_image.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string_view>

namespace luster::engine::gltf_detail {

namespace fs = std::filesystem;

bool readFileLimited(const std::string& path, std::vector<unsigned char>& out, std::string& err) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) {
    err = "cannot open '" + path + "' (missing or not a regular file)";
    return false;
  }
  const uintmax_t size = fs::file_size(path, ec);
  if (ec || size > kMaxFileBytes) {
    err =
        ec ? "cannot read the size of '" + path + "'"
           : "'" + path + "' is " + std::to_string(size) + " bytes, over the limit of " + std::to_string(kMaxFileBytes);
    return false;
  }
  std::ifstream in(path, std::ios::binary);
  out.resize(static_cast<size_t>(size));
  if (!in || (size > 0 && !in.read(reinterpret_cast<char*>(out.data()), static_cast<std::streamsize>(size)))) {
    err = "cannot read '" + path + "'";
    return false;
  }
  return true;
}

namespace {

uint32_t le32(const std::vector<unsigned char>& b, size_t at) {
  uint32_t v;
  std::memcpy(&v, b.data() + at, 4);
  return v;
}

// Path components, splitting on both separators so a Windows-style URI cannot hide a `..`.
bool hasDotDot(const std::string& rel) {
  size_t start = 0;
  while (start <= rel.size()) {
    const size_t end = rel.find_first_of("/\\", start);
    const std::string part = rel.substr(start, end == std::string::npos ? std::string::npos : end - start);
    if (part == "..") return true;
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return false;
}

bool allowed(const std::string& path, Sandbox& sb) {
  // tinygltf also tries "./<uri>" (the process's working directory): never allowed, and not
  // worth a message since the root attempt comes first and is the one reported.
  if (path.size() <= sb.root.size() + 1 || path.compare(0, sb.root.size(), sb.root) != 0 || path[sb.root.size()] != '/')
    return false;
  const std::string rel = path.substr(sb.root.size() + 1);
  std::string why;
  if (rel[0] == '/' || rel[0] == '\\' || (rel.size() > 1 && rel[1] == ':'))
    why = "is an absolute path";
  else if (hasDotDot(rel))
    why = "contains '..'";
  else {
    // A symlink inside the folder must not lead out of it either.
    std::error_code ec;
    const fs::path real = fs::weakly_canonical(path, ec);
    const fs::path realRoot = fs::weakly_canonical(sb.root, ec);
    const std::string r = real.string(), rr = realRoot.string();
    if (ec || r.size() <= rr.size() || r.compare(0, rr.size(), rr) != 0 || r[rr.size()] != '/')
      why = "resolves outside the scene folder";
  }
  if (why.empty()) return true;
  if (sb.violation.empty())
    sb.violation = "URI '" + rel + "' " + why + "; only files inside the scene's folder may be read";
  return false;
}

bool sbFileExists(const std::string& path, void* user) {
  Sandbox& sb = *static_cast<Sandbox*>(user);
  std::error_code ec;
  return allowed(path, sb) && fs::is_regular_file(path, ec);
}

// The default expands `~` and environment variables (wordexp on POSIX); URIs are data, not
// shell words, so they are used verbatim.
std::string sbExpand(const std::string& path, void*) { return path; }

bool sbRead(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user) {
  Sandbox& sb = *static_cast<Sandbox*>(user);
  std::string e;
  if (!allowed(path, sb))
    e = sb.violation.empty() ? "outside the scene folder" : sb.violation;
  else if (readFileLimited(path, *out, e))
    return true;
  if (err) *err += e;
  return false;
}

bool sbWrite(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
  if (err) *err += "the loader never writes files";
  return false;
}

}  // namespace

bool checkGlbContainer(const std::vector<unsigned char>& b, size_t& jsonOffset, size_t& jsonSize, std::string& err) {
  if (b.size() < 20) {
    err = "GLB is truncated: " + std::to_string(b.size()) + " bytes, less than a header and a chunk header";
    return false;
  }
  if (std::memcmp(b.data(), "glTF", 4) != 0) {
    err = "not a GLB file (bad magic)";
    return false;
  }
  if (le32(b, 4) != 2) {
    err = "GLB version " + std::to_string(le32(b, 4)) + " is not supported (only 2)";
    return false;
  }
  const size_t total = le32(b, 8);
  // The length must hold the header and the JSON chunk's header: every bound below subtracts 20
  // from it (a length of 0 wrapped that to 2^64 - 20 and let the JSON scan read past the file;
  // found by fuzz_gltf).
  if (total < 20) {
    err = "GLB header says " + std::to_string(total) + " bytes, less than a header and a chunk header";
    return false;
  }
  if (total > b.size()) {
    err = "GLB is truncated: header says " + std::to_string(total) + " bytes, file has " + std::to_string(b.size());
    return false;
  }
  const size_t jsonLen = le32(b, 12);
  if (le32(b, 16) != 0x4E4F534Au) {
    err = "GLB's first chunk is not JSON";
    return false;
  }
  if (jsonLen == 0 || jsonLen > total - 20) {
    err = "GLB is truncated: JSON chunk of " + std::to_string(jsonLen) + " bytes overruns the file";
    return false;
  }
  size_t at = 20 + jsonLen;
  // Chunks after JSON: an optional BIN chunk, then any unknown ones; each must fit.
  while (at < total) {
    if (total - at < 8) {
      err = "GLB is truncated: partial chunk header at byte " + std::to_string(at);
      return false;
    }
    const size_t len = le32(b, at);
    if (len > total - at - 8) {
      err = "GLB is truncated: chunk at byte " + std::to_string(at) + " of " + std::to_string(len) +
            " bytes overruns the file";
      return false;
    }
    at += 8 + len;
  }
  jsonOffset = 20;
  jsonSize = jsonLen;
  return true;
}

namespace {

// "major.minor" (glTF 2.0 section 3.2: both integers, no other form) -> the two numbers.
bool parseGltfVersion(const nlohmann::json& v, int& major, int& minor) {
  if (!v.is_string()) return false;
  const std::string s = v.get<std::string>();
  const size_t dot = s.find('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 == s.size() || s.size() > 16) return false;
  for (size_t i = 0; i < s.size(); ++i)
    if (i != dot && !std::isdigit(static_cast<unsigned char>(s[i]))) return false;
  major = std::stoi(s.substr(0, dot));
  minor = std::stoi(s.substr(dot + 1));
  return true;
}

}  // namespace

bool checkAssetVersion(const nlohmann::json& j, std::string& err) {
  const auto asset = j.find("asset");
  if (asset == j.end() || !asset->is_object() || !asset->contains("version")) {
    err = "asset.version is missing (a glTF 2.0 file must state it)";
    return false;
  }
  int major = 0, minor = 0;
  const nlohmann::json& version = (*asset)["version"];
  if (!parseGltfVersion(version, major, minor)) {
    err = "asset.version " + version.dump() + " is not of the form \"major.minor\"";
    return false;
  }
  const auto minIt = asset->find("minVersion");
  int minMajor = 0, minMinor = 0;
  const bool hasMin = minIt != asset->end();
  if (hasMin && !parseGltfVersion(*minIt, minMajor, minMinor)) {
    err = "asset.minVersion " + minIt->dump() + " is not of the form \"major.minor\"";
    return false;
  }
  const std::string both = "asset.version " + version.get<std::string>() +
                           (hasMin ? ", asset.minVersion " + minIt->get<std::string>() : ", no asset.minVersion");
  // glTF 2.0 section 3.2: refuse an unknown major version; minVersion names the lowest version
  // a loader must implement, and this one implements 2.0.
  if (major != 2) {
    err = both + ": only glTF major version 2 is supported";
    return false;
  }
  if (hasMin && (minMajor != 2 || minMinor > 0)) {
    err = both + ": the file needs a glTF " + minIt->get<std::string>() + " loader, this one implements 2.0";
    return false;
  }
  return true;
}

bool precheckJson(const char* json, size_t size, const std::vector<std::string>& supported, std::string& err) {
  // tinygltf converts "extras"/"extensions" values recursively: deep nesting would overflow the
  // stack there (found by tests/robustness), so it is refused first. A text scan (strings
  // skipped) is used because nlohmann's parser callback is quadratic on long arrays.
  constexpr int kMaxJsonDepth = 256;
  int depth = 0;
  bool inString = false;
  for (size_t i = 0; i < size; ++i) {
    const char ch = json[i];
    if (inString) {
      if (ch == '\\')
        ++i;
      else if (ch == '"')
        inString = false;
    } else if (ch == '"') {
      inString = true;
    } else if (ch == '[' || ch == '{') {
      if (++depth > kMaxJsonDepth) {
        err = "bad JSON: nesting is deeper than " + std::to_string(kMaxJsonDepth) + " levels (limit)";
        return false;
      }
    } else if (ch == ']' || ch == '}') {
      --depth;
    }
  }
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(json, json + size);
  } catch (const std::exception& e) {
    err = std::string("bad JSON: ") + e.what();
    return false;
  }
  if (!j.is_object()) {
    err = "bad JSON: the top level is not an object";
    return false;
  }
  if (!checkAssetVersion(j, err)) return false;
  const auto it = j.find("extensionsRequired");
  if (it == j.end()) return true;
  if (!it->is_array()) {
    err = "extensionsRequired is not an array";
    return false;
  }
  for (const auto& e : *it) {
    if (!e.is_string()) {
      err = "extensionsRequired holds a non-string";
      return false;
    }
    const std::string name = e.get<std::string>();
    if (std::find(supported.begin(), supported.end(), name) == supported.end()) {
      err = "required extension " + name + " is not supported";
      return false;
    }
  }
  return true;
}

bool dropDracoIndices(std::vector<unsigned char>& bytes, bool glb, size_t jsonOffset, size_t jsonSize) {
  const char* text = reinterpret_cast<const char*>(bytes.data()) + jsonOffset;
  if (std::string_view(text, jsonSize).find("KHR_draco_mesh_compression") == std::string_view::npos) return false;
  nlohmann::json j = nlohmann::json::parse(text, text + jsonSize, nullptr, false);
  if (!j.is_object() || !j.contains("meshes") || !j["meshes"].is_array()) return false;
  bool changed = false;
  for (auto& mesh : j["meshes"]) {
    if (!mesh.is_object() || !mesh.contains("primitives") || !mesh["primitives"].is_array()) continue;
    for (auto& prim : mesh["primitives"]) {
      if (!prim.is_object() || !prim.contains("extensions") || !prim["extensions"].is_object() ||
          !prim["extensions"].contains("KHR_draco_mesh_compression") || !prim.contains("indices"))
        continue;
      prim.erase("indices");
      changed = true;
    }
  }
  if (!changed) return false;
  std::string json = j.dump();
  if (!glb) {
    bytes.assign(json.begin(), json.end());
    return true;
  }
  // GLB: 12-byte header, the JSON chunk (8-byte chunk header, padded to 4 with spaces), then the
  // rest of the file (the binary chunk) unchanged.
  while (json.size() % 4 != 0) json.push_back(' ');
  std::vector<unsigned char> out(20);
  std::memcpy(out.data(), bytes.data(), 8);  // magic, version
  out.insert(out.end(), json.begin(), json.end());
  const size_t end = std::min<size_t>(le32(bytes, 8), bytes.size());  // checkGlbContainer checked it
  out.insert(out.end(), bytes.begin() + static_cast<std::ptrdiff_t>(jsonOffset + jsonSize),
             bytes.begin() + static_cast<std::ptrdiff_t>(std::max(end, jsonOffset + jsonSize)));
  const uint32_t total = static_cast<uint32_t>(out.size()), chunk = static_cast<uint32_t>(json.size());
  const uint32_t type = 0x4E4F534A;  // "JSON"
  std::memcpy(out.data() + 8, &total, 4);
  std::memcpy(out.data() + 12, &chunk, 4);
  std::memcpy(out.data() + 16, &type, 4);
  bytes = std::move(out);
  return true;
}

tinygltf::FsCallbacks sandboxCallbacks(Sandbox& sandbox) {
  tinygltf::FsCallbacks cb{};
  cb.FileExists = &sbFileExists;
  cb.ExpandFilePath = &sbExpand;
  cb.ReadWholeFile = &sbRead;
  cb.WriteWholeFile = &sbWrite;
  cb.user_data = &sandbox;
  return cb;
}

bool limitedImageLoader(tinygltf::Image* image, const int imageIndex, std::string* err, std::string* warn, int reqWidth,
                        int reqHeight, const unsigned char* bytes, int size, void*) {
  int w = 0, h = 0, comp = 0;
  if (bytes && size > 0 && stbi_info_from_memory(bytes, size, &w, &h, &comp) &&
      (w > kMaxTextureSize || h > kMaxTextureSize)) {
    if (err)
      *err += "image " + std::to_string(imageIndex) + " is " + std::to_string(w) + "x" + std::to_string(h) +
              ", over the " + std::to_string(kMaxTextureSize) + "x" + std::to_string(kMaxTextureSize) + " limit";
    return false;
  }
  // A PNG's chunk lengths against the bytes present: stb sizes its buffers from them.
  std::string why;
  if (size > 0 && hasPngSignature(bytes, size_t(size)) && !checkPngChunks(bytes, size_t(size), why)) {
    if (err) *err += "image " + std::to_string(imageIndex) + " is a truncated or corrupt PNG (" + why + ")";
    return false;
  }
  // nullptr options: tinygltf's loader then asks stb for 4 channels (RGBA).
  return tinygltf::LoadImageData(image, imageIndex, err, warn, reqWidth, reqHeight, bytes, size, nullptr);
}

}  // namespace luster::engine::gltf_detail
