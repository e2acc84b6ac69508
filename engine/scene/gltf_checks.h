// Luster engine (internal to the glTF loader): the small checks and labels its files share.
#pragma once

#include <cmath>
#include <string>
#include <vector>

namespace luster::engine::gltf_detail {

/// "mesh 3 'Chair'": how errors and warnings name a glTF object.
inline std::string label(const std::string& kind, int index, const std::string& name) {
  return kind + " " + std::to_string(index) + (name.empty() ? "" : " '" + name + "'");
}

/// True when every value is finite (an empty list is).
inline bool finiteAll(const std::vector<double>& v) {
  for (double d : v)
    if (!std::isfinite(d)) return false;
  return true;
}

}  // namespace luster::engine::gltf_detail
