#include "constraints.h"

#include "io/image_io.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace luster::demo {

using nlohmann::json;

namespace {

bool finiteNumber(const json& v, float& out) {
  if (!v.is_number()) return false;
  const double d = v.get<double>();
  if (!std::isfinite(d) || std::fabs(d) > 3.0e38) return false;  // must survive the cast to float
  out = float(d);
  return true;
}

}  // namespace

bool parseConstraints(const std::string& text, std::vector<Anchor>& out, std::string& error) {
  const json doc = json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (doc.is_discarded()) return error = "not valid JSON.", false;
  if (!doc.is_object()) return error = "the top level must be an object.", false;
  for (auto it = doc.begin(); it != doc.end(); ++it) {
    if (it.key() != "version" && it.key() != "constraints") return error = "unknown key '" + it.key() + "'.", false;
  }
  if (!doc.contains("version") || !doc["version"].is_number_integer() || doc["version"].get<int64_t>() != 1)
    return error = "\"version\" must be 1.", false;
  if (!doc.contains("constraints") || !doc["constraints"].is_array())
    return error = "\"constraints\" must be an array.", false;
  const json& list = doc["constraints"];
  if (list.size() > kMaxConstraints)
    return error =
               "at most " + std::to_string(kMaxConstraints) + " constraints, not " + std::to_string(list.size()) + ".",
           false;
  std::vector<Anchor> parsed;
  for (size_t i = 0; i < list.size(); ++i) {
    const json& e = list[i];
    const std::string at = "constraints[" + std::to_string(i) + "]";
    if (!e.is_object()) return error = at + " must be an object.", false;
    for (auto it = e.begin(); it != e.end(); ++it) {
      if (it.key() != "position" && it.key() != "strength" && it.key() != "falloff")
        return error = at + " has an unknown key '" + it.key() + "'.", false;
    }
    Anchor a;
    if (!e.contains("position") || !e["position"].is_array() || e["position"].size() != 3)
      return error = at + ".position must be an array of 3 numbers.", false;
    for (int c = 0; c < 3; ++c) {
      if (!finiteNumber(e["position"][size_t(c)], a.position[c]))
        return error = at + ".position must hold finite numbers.", false;
    }
    if (!e.contains("strength") || !finiteNumber(e["strength"], a.strength) || std::fabs(a.strength) > kMaxStrength)
      return error = at + ".strength must be a finite number with |h| <= 16.", false;
    if (!e.contains("falloff") || !finiteNumber(e["falloff"], a.falloff) || !(a.falloff > 0.0f))
      return error = at + ".falloff must be a finite number > 0.", false;
    parsed.push_back(a);
  }
  out = std::move(parsed);
  return true;
}

std::string formatConstraints(const std::vector<Anchor>& anchors) {
  json list = json::array();
  for (const Anchor& a : anchors) {
    list.push_back(
        {{"position", {a.position.x, a.position.y, a.position.z}}, {"strength", a.strength}, {"falloff", a.falloff}});
  }
  const json doc = {{"version", 1}, {"constraints", list}};
  return doc.dump(2) + "\n";
}

bool loadConstraints(const std::string& path, std::vector<Anchor>& out, std::string& error) {
  std::ifstream f(path, std::ios::binary);
  if (!f) return error = "cannot open " + path + ".", false;
  std::string text(1u << 20, '\0');
  f.read(text.data(), std::streamsize(text.size()));
  text.resize(size_t(f.gcount()));
  if (f.peek() != std::char_traits<char>::eof()) return error = path + " is larger than 1 MiB.", false;
  if (!parseConstraints(text, out, error)) return error = path + ": " + error, false;
  return true;
}

bool saveConstraints(const std::string& path, const std::vector<Anchor>& anchors, std::string& error) {
  return engine::writeTextAtomic(path, formatConstraints(anchors), error);
}

std::string defaultConstraintsPath(const std::string& scenePath) {
  if (scenePath.empty()) return "default-scene.constraints.json";
  std::filesystem::path p(scenePath);
  p.replace_extension();
  return p.string() + ".constraints.json";
}

ProjectedAnchor projectAnchor(const glm::vec3& world, const glm::mat4& cameraWorld, const glm::mat4& projection,
                              uint32_t width, uint32_t height) {
  ProjectedAnchor r;
  const glm::vec4 v = glm::inverse(cameraWorld) * glm::vec4(world, 1.0f);
  r.viewDepth = -v.z;
  const float znear = projection[3][2];  // perspectiveReversedZ keeps znear there
  if (!(r.viewDepth > znear)) return r;  // behind the camera or in front of the near plane
  const glm::vec4 c = projection * v;
  r.x = (c.x / c.w * 0.5f + 0.5f) * float(width);  // Vulkan clip space: y already points down
  r.y = (c.y / c.w * 0.5f + 0.5f) * float(height);
  r.onScreen = r.x >= 0.0f && r.y >= 0.0f && r.x < float(width) && r.y < float(height);
  return r;
}

glm::vec3 unprojectPixel(float x, float y, float depth, const glm::mat4& cameraWorld, const glm::mat4& projection,
                         uint32_t width, uint32_t height) {
  const glm::vec4 ndc(x / float(width) * 2.0f - 1.0f, y / float(height) * 2.0f - 1.0f, depth, 1.0f);
  glm::vec4 v = glm::inverse(projection) * ndc;
  v /= v.w;
  return glm::vec3(cameraWorld * glm::vec4(glm::vec3(v), 1.0f));
}

bool anchorVisible(const ProjectedAnchor& p, float surfaceDepth, float znear) {
  if (!p.onScreen) return false;
  if (!(surfaceDepth > 0.0f)) return true;  // sky (or no depth) in front of nothing: visible
  const float surface = znear / surfaceDepth;
  return p.viewDepth <= surface * (1.0f + kOcclusionSlack) + 0.01f;
}

void ConstraintSet::snapshot(int kind) {
  // Scroll or eps edits of the same anchor in a row are one undo step.
  if (kind >= 0 && kind == lastKind_ && selected_ == lastIndex_) return;
  history_.emplace_back(anchors_, selected_);
  if (history_.size() > 1000) history_.erase(history_.begin());
  lastKind_ = kind;
  lastIndex_ = selected_;
}

bool ConstraintSet::add(const Anchor& a) {
  if (anchors_.size() >= kMaxConstraints) return false;
  snapshot(-1);
  anchors_.push_back(a);
  selected_ = int(anchors_.size()) - 1;
  return true;
}

bool ConstraintSet::removeSelected() {
  if (selected_ < 0) return false;
  snapshot(-1);
  anchors_.erase(anchors_.begin() + selected_);
  selected_ = anchors_.empty() ? -1 : std::min(selected_, int(anchors_.size()) - 1);
  return true;
}

void ConstraintSet::changeStrength(float delta) {
  if (selected_ < 0) return;
  snapshot(0);
  float& h = anchors_[size_t(selected_)].strength;
  h = std::fmax(-kMaxStrength, std::fmin(kMaxStrength, h + delta));
}

void ConstraintSet::scaleFalloff(float factor) {
  if (selected_ < 0) return;
  snapshot(1);
  float& e = anchors_[size_t(selected_)].falloff;
  e = std::fmax(kMinFalloff, std::fmin(kMaxFalloff, e * factor));
}

void ConstraintSet::replace(const std::vector<Anchor>& anchors) {
  snapshot(-1);
  anchors_ = anchors;
  selected_ = anchors_.empty() ? -1 : 0;
}

bool ConstraintSet::undo() {
  if (history_.empty()) return false;
  anchors_ = std::move(history_.back().first);
  selected_ = history_.back().second;
  history_.pop_back();
  lastKind_ = lastIndex_ = -1;
  return true;
}

}  // namespace luster::demo
