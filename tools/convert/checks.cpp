#include "checks.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <map>

namespace luster::convert {

namespace fs = std::filesystem;

namespace {

/// The path with `.`, `..` and symbolic links resolved as far as it exists.
fs::path resolved(const std::string& p) {
  std::error_code ec;
  fs::path r = fs::weakly_canonical(fs::absolute(p, ec), ec);
  return ec ? fs::absolute(p).lexically_normal() : r;
}

/// A file's identity (device, inode) when it exists: equal for hard links to one file.
bool fileId(const std::string& p, std::pair<uint64_t, uint64_t>& id) {
  struct stat st {};
  if (::stat(p.c_str(), &st) != 0) return false;
  id = {uint64_t(st.st_dev), uint64_t(st.st_ino)};
  return true;
}

}  // namespace

std::vector<NamedPath> namedInputs(const InputSet& set) {
  std::vector<NamedPath> v;
  for (auto [role, path] : {std::pair<const char*, const std::string*>{"diffuse", &set.diffuse},
                            {"specular", &set.specular},
                            {"depth", &set.depth},
                            {"normals", &set.normals},
                            {"--layers", &set.layers}})
    if (!path->empty()) v.push_back({role, *path});
  return v;
}

bool checkInputsExist(const std::vector<NamedPath>& inputs, std::string& error) {
  for (const NamedPath& in : inputs)
    if (!checkInputPath(in.role, in.path, error)) return false;
  return true;
}

bool checkOutputsSpareInputs(const std::vector<NamedPath>& inputs, const std::string& dir,
                             const std::vector<std::string>& names, const std::vector<std::string>& extra,
                             std::string& error) {
  // Each path is resolved once (a batch of many sets compares every output with every input).
  std::map<std::string, size_t> byPath;
  std::map<std::pair<uint64_t, uint64_t>, size_t> byId;
  for (size_t k = 0; k < inputs.size(); ++k) {
    byPath.emplace(resolved(inputs[k].path).string(), k);
    std::pair<uint64_t, uint64_t> id;
    if (fileId(inputs[k].path, id)) byId.emplace(id, k);
  }
  std::vector<std::string> outputs = extra;
  for (const std::string& n : names) outputs.push_back((fs::path(dir) / n).string());
  for (const std::string& out : outputs) {
    auto hit = byPath.find(resolved(out).string());
    size_t k = hit == byPath.end() ? inputs.size() : hit->second;
    std::pair<uint64_t, uint64_t> id;
    if (k == inputs.size() && fileId(out, id) && byId.count(id)) k = byId[id];
    if (k < inputs.size()) {
      error = "the output " + out + " would replace the input " + inputs[k].path + " (" + inputs[k].role +
              "); choose another --out folder or move the input: luster-convert never overwrites its inputs.";
      return false;
    }
  }
  return true;
}

bool checkOutputFolder(const std::string& dir, std::string& error) {
  std::error_code ec;
  const auto st = fs::status(dir, ec);
  if (st.type() != fs::file_type::not_found && st.type() != fs::file_type::directory && !ec) {
    error = "--out " + dir + " exists and is not a folder.";
    return false;
  }
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) {
    error = "Could not create the output folder " + dir + (ec ? ": " + ec.message() : "") + ".";
    return false;
  }
  const std::string probe = (fs::path(dir) / (".luster-convert-probe-" + std::to_string(::getpid()))).string();
  FILE* f = std::fopen(probe.c_str(), "wb");
  if (!f) {
    error = "The output folder " + dir + " is not writable (could not create a file in it).";
    return false;
  }
  std::fclose(f);
  std::remove(probe.c_str());
  return true;
}

}  // namespace luster::convert
