// Luster engine: the scene description parser (format in docs/scenes.md).
//
// Strict by design: a typo in a key or a wrong type is an error with its JSON path, not a
// silently ignored field, because a benchmark scene that quietly lost a light or an item
// produces plausible but wrong numbers.
#include "scene/scene_description.h"

#include "scene/default_scene.h"
#include "scene/gltf_loader.h"
#include "scene/heavy_scene.h"

#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <sstream>

namespace luster::engine {

namespace {

using nlohmann::json;
namespace fs = std::filesystem;
constexpr float kDeg = 0.01745329252f;
constexpr size_t kMaxItems = 256, kMaxLights = 1024, kMaxKeys = 1024;
const std::string kAssetsVar = "${LUSTER_ASSETS_DIR}";

struct Parser {
  std::string file;
  std::string error;
  std::vector<std::string>* warnings = nullptr;  ///< the glTF loader's, for every item

  bool fail(const std::string& where, const std::string& what) {
    error = file + ": " + where + ": " + what;
    return false;
  }

  bool object(const json& j, const std::string& where, std::initializer_list<const char*> known) {
    if (!j.is_object()) return fail(where, "must be an object");
    for (auto it = j.begin(); it != j.end(); ++it) {
      bool ok = false;
      for (const char* k : known) ok = ok || it.key() == k;
      if (ok) continue;
      std::string list;
      for (const char* k : known) list += std::string(list.empty() ? "" : ", ") + k;
      return fail(where, "unknown key '" + it.key() + "' (known: " + list + ")");
    }
    return true;
  }

  bool number(const json& j, const std::string& where, float& out) {
    if (!j.is_number()) return fail(where, "must be a number");
    const double v = j.get<double>();
    if (!std::isfinite(v) || std::abs(v) > 1e30) return fail(where, "must be a finite number");
    out = static_cast<float>(v);
    return true;
  }

  bool vec3(const json& j, const std::string& where, glm::vec3& out) {
    if (!j.is_array() || j.size() != 3) return fail(where, "must be an array of 3 numbers");
    for (size_t i = 0; i < 3; ++i)
      if (!number(j[i], where + "[" + std::to_string(i) + "]", out[static_cast<int>(i)])) return false;
    return true;
  }

  bool string(const json& j, const std::string& where, std::string& out) {
    if (!j.is_string()) return fail(where, "must be a string");
    out = j.get<std::string>();
    return true;
  }

  bool nonNegative(const glm::vec3& v, const std::string& where) {
    return (v.x >= 0 && v.y >= 0 && v.z >= 0) || fail(where, "must not be negative");
  }
};

// "${LUSTER_ASSETS_DIR}/x" -> assets folder; relative -> against the description's folder.
bool resolvePath(Parser& p, const std::string& where, const std::string& raw, const fs::path& base, std::string& out) {
  std::string s = raw;
  if (s.compare(0, kAssetsVar.size(), kAssetsVar) == 0) {
    const std::string dir = assetsDir();
    if (dir.empty()) return p.fail(where, "uses ${LUSTER_ASSETS_DIR} but no assets folder is configured");
    s = dir + s.substr(kAssetsVar.size());
  } else if (s.find("${") != std::string::npos) {
    return p.fail(where, "'" + raw + "' uses an unknown variable (only ${LUSTER_ASSETS_DIR} is defined)");
  }
  fs::path path(s);
  if (path.is_relative()) path = base / path;
  out = path.lexically_normal().string();
  return true;
}

bool parseTransform(Parser& p, const json& item, const std::string& where, glm::mat4& m) {
  glm::vec3 t(0.0f), r(0.0f), s(1.0f);
  if (item.contains("translate") && !p.vec3(item["translate"], where + ".translate", t)) return false;
  if (item.contains("rotate_deg") && !p.vec3(item["rotate_deg"], where + ".rotate_deg", r)) return false;
  if (item.contains("scale")) {
    const json& js = item["scale"];
    if (js.is_number()) {
      float u = 1.0f;
      if (!p.number(js, where + ".scale", u)) return false;
      s = glm::vec3(u);
    } else if (!p.vec3(js, where + ".scale", s)) {
      return false;
    }
    if (!(s.x > 0 && s.y > 0 && s.z > 0)) return p.fail(where + ".scale", "must be > 0 (mirroring is not allowed)");
  }
  // M = T * Rz * Ry * Rx * S: scale first, then rotate about X, Y, Z (degrees), then move.
  m = glm::translate(glm::mat4(1.0f), t);
  m = glm::rotate(m, r.z * kDeg, glm::vec3(0, 0, 1));
  m = glm::rotate(m, r.y * kDeg, glm::vec3(0, 1, 0));
  m = glm::rotate(m, r.x * kDeg, glm::vec3(1, 0, 0));
  m = glm::scale(m, s);
  return true;
}

// The built-in scenes, by the name a description's "builtin" gives, with their walkthroughs.
struct Builtin {
  const char* name;
  Scene (*make)();
  CameraPath (*walkthrough)();
};
constexpr Builtin kBuiltins[] = {{"default", &makeDefaultScene, &defaultWalkthrough},
                                 {"heavy", &makeHeavyScene, &heavyWalkthrough}};

// `builtin` receives the item's built-in scene, or nullptr for a glTF item.
bool parseItem(Parser& p, const json& item, const std::string& where, const fs::path& base, Scene& scene,
               const Builtin*& builtin, glm::mat4& m) {
  if (!p.object(item, where, {"gltf", "builtin", "translate", "rotate_deg", "scale", "lights"})) return false;
  // "lights": false drops the item's own lights (e.g. a 6830-lux exported sun) so that the
  // description's lights alone light the composition.
  bool keepLights = true;
  if (item.contains("lights")) {
    if (!item["lights"].is_boolean()) return p.fail(where + ".lights", "must be true or false");
    keepLights = item["lights"].get<bool>();
  }
  const bool hasGltf = item.contains("gltf"), hasBuiltin = item.contains("builtin");
  if (hasGltf == hasBuiltin) return p.fail(where, "needs exactly one of 'gltf' or 'builtin'");
  if (!parseTransform(p, item, where, m)) return false;
  Scene part;
  builtin = nullptr;
  if (hasBuiltin) {
    std::string name, known;
    if (!p.string(item["builtin"], where + ".builtin", name)) return false;
    for (const Builtin& b : kBuiltins) {
      if (name == b.name) builtin = &b;
      known += std::string(known.empty() ? "" : ", ") + b.name;
    }
    if (!builtin) return p.fail(where + ".builtin", "unknown builtin '" + name + "' (known: " + known + ")");
    part = builtin->make();
  } else {
    std::string raw, resolved, err;
    if (!p.string(item["gltf"], where + ".gltf", raw) || !resolvePath(p, where + ".gltf", raw, base, resolved))
      return false;
    if (!loadGltf(resolved, part, err, p.warnings)) return p.fail(where + ".gltf", err);
  }
  if (!keepLights) part.lights.clear();
  appendScene(scene, part, m);
  return true;
}

bool parseLight(Parser& p, const json& j, const std::string& where, Light& l) {
  if (!p.object(j, where,
                {"type", "position", "direction", "color", "intensity", "range", "inner_cone_deg", "outer_cone_deg"}))
    return false;
  std::string type;
  if (!j.contains("type")) return p.fail(where, "missing 'type' (point, spot or directional)");
  if (!p.string(j["type"], where + ".type", type)) return false;
  if (type == "point")
    l.type = Light::Type::Point;
  else if (type == "spot")
    l.type = Light::Type::Spot;
  else if (type == "directional")
    l.type = Light::Type::Directional;
  else
    return p.fail(where + ".type", "unknown light type '" + type + "' (point, spot or directional)");
  const bool positioned = l.type != Light::Type::Directional, aimed = l.type != Light::Type::Point;
  if (positioned && !j.contains("position")) return p.fail(where, "a " + type + " light needs 'position'");
  if (aimed && !j.contains("direction")) return p.fail(where, "a " + type + " light needs 'direction'");
  if (j.contains("position") && !p.vec3(j["position"], where + ".position", l.position)) return false;
  if (j.contains("direction")) {
    if (!p.vec3(j["direction"], where + ".direction", l.direction)) return false;
    if (glm::length(l.direction) < 1e-6f) return p.fail(where + ".direction", "must not be zero");
    l.direction = glm::normalize(l.direction);
  }
  if (j.contains("color") &&
      (!p.vec3(j["color"], where + ".color", l.color) || !p.nonNegative(l.color, where + ".color")))
    return false;
  if (j.contains("intensity")) {
    if (!p.number(j["intensity"], where + ".intensity", l.intensity)) return false;
    if (l.intensity < 0) return p.fail(where + ".intensity", "must not be negative");
  }
  if (j.contains("range")) {
    if (!p.number(j["range"], where + ".range", l.range)) return false;
    if (l.range < 0) return p.fail(where + ".range", "must not be negative (0 = infinite)");
  }
  float inner = l.innerConeAngle / kDeg, outer = l.outerConeAngle / kDeg;
  if (j.contains("inner_cone_deg") && !p.number(j["inner_cone_deg"], where + ".inner_cone_deg", inner)) return false;
  if (j.contains("outer_cone_deg") && !p.number(j["outer_cone_deg"], where + ".outer_cone_deg", outer)) return false;
  if (!(inner >= 0 && inner < outer && outer <= 90))
    return p.fail(where, "spot cones need 0 <= inner_cone_deg < outer_cone_deg <= 90");
  l.innerConeAngle = inner * kDeg;
  l.outerConeAngle = outer * kDeg;
  return true;
}

bool parseWalkthrough(Parser& p, const json& j, const std::string& where, CameraPath& path) {
  if (!p.object(j, where, {"yfov_deg", "keys"})) return false;
  float yfov = 60.0f;
  if (j.contains("yfov_deg") && !p.number(j["yfov_deg"], where + ".yfov_deg", yfov)) return false;
  if (!(yfov > 1.0f && yfov < 170.0f)) return p.fail(where + ".yfov_deg", "must be in (1, 170)");
  path.yfov = yfov * kDeg;
  if (!j.contains("keys")) return p.fail(where, "missing 'keys'");
  const json& keys = j["keys"];
  if (!keys.is_array() || keys.empty() || keys.size() > kMaxKeys)
    return p.fail(where + ".keys", "must be an array of 1 to " + std::to_string(kMaxKeys) + " poses");
  path.keys.clear();
  for (size_t i = 0; i < keys.size(); ++i) {
    const std::string w = where + ".keys[" + std::to_string(i) + "]";
    CameraPose k;
    if (!p.object(keys[i], w, {"position", "target"})) return false;
    if (!keys[i].contains("position") || !keys[i].contains("target")) return p.fail(w, "needs 'position' and 'target'");
    if (!p.vec3(keys[i]["position"], w + ".position", k.position) ||
        !p.vec3(keys[i]["target"], w + ".target", k.target))
      return false;
    if (glm::length(k.target - k.position) < 1e-4f) return p.fail(w, "target must differ from position");
    path.keys.push_back(k);
  }
  return true;
}

bool parseDescription(Parser& p, const json& root, const fs::path& base, Scene& out, CameraPath* walkthrough) {
  if (!p.object(root, "$", {"name", "items", "lights", "walkthrough", "ambient", "environment"})) return false;
  if (root.contains("name") && !p.string(root["name"], "name", out.name)) return false;
  if (!root.contains("items")) return p.fail("$", "missing 'items'");
  const json& items = root["items"];
  if (!items.is_array() || items.empty() || items.size() > kMaxItems)
    return p.fail("items", "must be an array of 1 to " + std::to_string(kMaxItems) + " items");
  const Builtin* builtin = nullptr;
  glm::mat4 firstTransform(1.0f), m(1.0f);
  for (size_t i = 0; i < items.size(); ++i) {
    if (!parseItem(p, items[i], "items[" + std::to_string(i) + "]", base, out, builtin, m)) return false;
    if (i == 0) firstTransform = m;
  }
  const Builtin* onlyBuiltin = items.size() == 1 ? builtin : nullptr;
  if (root.contains("lights")) {
    const json& lights = root["lights"];
    if (!lights.is_array() || lights.size() > kMaxLights)
      return p.fail("lights", "must be an array of at most " + std::to_string(kMaxLights) + " lights");
    for (size_t i = 0; i < lights.size(); ++i) {
      Light l;
      if (!parseLight(p, lights[i], "lights[" + std::to_string(i) + "]", l)) return false;
      out.lights.push_back(l);
    }
  }
  if (root.contains("ambient")) {
    if (!p.vec3(root["ambient"], "ambient", out.ambient) || !p.nonNegative(out.ambient, "ambient")) return false;
  }
  // Image-based lighting: on by default (the procedural studio); false turns it off; a string is an
  // equirectangular .hdr/.exr relative to the description.
  out.environment.enabled = true;
  if (root.contains("environment")) {
    const json& e = root["environment"];
    if (e.is_boolean()) {
      out.environment.enabled = e.get<bool>();
    } else if (e.is_string()) {
      fs::path f(e.get<std::string>());
      if (f.is_relative()) f = base / f;
      if (!fs::exists(f)) return p.fail("environment", "file not found: " + f.string());
      out.environment.file = f.string();
    } else {
      return p.fail("environment", "must be false, true or the path of an equirectangular .hdr/.exr");
    }
  }
  out.updateBounds();
  // The walkthrough first: generated lights are placed relative to its middle pose.
  CameraPath path;
  if (root.contains("walkthrough")) {
    if (!parseWalkthrough(p, root["walkthrough"], "walkthrough", path)) return false;
  } else if (onlyBuiltin) {  // the built-in scene's own path, moved with the item
    path = onlyBuiltin->walkthrough();
    for (CameraPose& k : path.keys) {
      k.position = glm::vec3(firstTransform * glm::vec4(k.position, 1.0f));
      k.target = glm::vec3(firstTransform * glm::vec4(k.target, 1.0f));
    }
  } else {
    path = walkthroughFromScene(out);
  }
  if (out.lights.empty()) addLightsFromBounds(out, path.at(0.5f));
  if (walkthrough) *walkthrough = std::move(path);
  return true;
}

}  // namespace

bool loadSceneDescription(const std::string& path, Scene& out, CameraPath* walkthrough, std::string& error,
                          std::vector<std::string>* warnings) {
  Parser p;
  p.warnings = warnings;
  p.file = fs::path(path).filename().string();
  try {
    out = Scene{};
    std::ifstream in(path, std::ios::binary);
    if (!in) {
      error = p.file + ": cannot open '" + path + "'";
      return false;
    }
    std::stringstream ss;
    ss << in.rdbuf();
    json root;
    try {
      root = json::parse(ss.str());
    } catch (const json::exception& e) {
      error = p.file + ": bad JSON: " + e.what();
      return false;
    }
    out.name = fs::path(path).stem().string();
    const fs::path base = fs::absolute(fs::path(path)).parent_path();
    if (!parseDescription(p, root, base, out, walkthrough)) {
      error = p.error;
      return false;
    }
    return true;
  } catch (const std::exception& e) {
    error = p.file + ": " + e.what();
  }
  return false;
}

}  // namespace luster::engine
