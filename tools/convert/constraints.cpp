// luster-convert: the --constraints JSON file.
#include "inputs.h"
#include "options.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

namespace luster::convert {

namespace {

std::string fmt(float v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace

bool loadConstraints(const std::string& path, std::vector<Constraint>& out, std::string& error) {
  out.clear();
  if (!checkInputPath("the constraints file", path, error)) return false;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error = "Could not open the constraints file " + path + ".";
    return false;
  }
  nlohmann::json j;
  try {
    in >> j;
  } catch (const std::exception& e) {
    error = "The constraints file " + path + " is not valid JSON: " + e.what();
    return false;
  }
  if (!j.is_object() || !j.contains("constraints") || !j["constraints"].is_array()) {
    error = "The constraints file " + path + " must hold {\"constraints\": [ ... ]}.";
    return false;
  }
  const auto& list = j["constraints"];
  if (list.size() > kMaxConstraints) {
    error = "The constraints file " + path + " holds " + std::to_string(list.size()) + " constraints; at most " +
            std::to_string(kMaxConstraints) + " are allowed.";
    return false;
  }
  for (size_t i = 0; i < list.size(); ++i) {
    const auto& c = list[i];
    const std::string where = path + ": constraint " + std::to_string(i);
    if (!c.is_object()) {
      error = where + " is not an object.";
      return false;
    }
    for (const auto& item : c.items()) {
      if (item.key() != "x" && item.key() != "y" && item.key() != "h" && item.key() != "eps") {
        error = where + " has an unknown key '" + item.key() + "' (x, y, h, eps).";
        return false;
      }
    }
    Constraint k;
    auto get = [&](const char* key, float& dst, bool required) {
      if (!c.contains(key)) {
        if (required) error = where + " lacks \"" + key + "\".";
        return !required;
      }
      if (!c[key].is_number() || !std::isfinite(c[key].get<double>())) {
        error = where + ": \"" + key + "\" must be a finite number.";
        return false;
      }
      const double v = c[key].get<double>();
      if (std::fabs(v) > double(std::numeric_limits<float>::max())) {  // would become +-Inf as a float
        error = where + ": \"" + key + "\" must be a finite number within float range.";
        return false;
      }
      dst = float(v);
      return true;
    };
    if (!get("x", k.x, true) || !get("y", k.y, true) || !get("h", k.strength, true) || !get("eps", k.falloff, false))
      return false;
    if (std::fabs(k.strength) > luster::kMaxConstraintStrength) {
      error = where + ": \"h\" must be in [-16, 16], got " + fmt(k.strength) + ".";
      return false;
    }
    if (!(k.falloff > 0.0f)) {
      error = where + ": \"eps\" must be > 0, got " + fmt(k.falloff) + ".";
      return false;
    }
    out.push_back(k);
  }
  return true;
}

}  // namespace luster::convert
