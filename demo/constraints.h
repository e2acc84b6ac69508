// luster-demo: artistic constraints anchored to world-space points (paper section 3, "artistic
// control": s(p) = sum_i exp(-eps_i |p - p_i|^2) h_i, w_a = 2^s).
//
// The library takes constraint positions in output pixels of the frame being dispatched. An
// artist instead clicks a surface: the viewer reads the cyclopean depth under the cursor and
// unprojects it to a world-space anchor, so the constraint stays on that surface while the camera
// moves. Each frame the anchors are projected back with the centre camera; an anchor is skipped
// when it is behind the camera, projects outside the output image (its occlusion cannot be
// checked there), or is occluded (its view depth lies behind the cyclopean depth sampled at its
// pixel by more than kOcclusionSlack).
//
// File format (<scene>.constraints.json, or --constraints FILE), all keys required, no others:
//   {"version": 1, "constraints": [{"position": [x, y, z], "strength": h, "falloff": eps}, ...]}
// Loading validates everything (finite numbers, eps > 0, |h| <= 16, at most 256 entries, known
// keys) and changes nothing when the file is refused.
#pragma once

#include <luster/passes.h>

#include <glm/glm.hpp>

#include <string>
#include <vector>

namespace luster::demo {

struct Anchor {
  glm::vec3 position{0.0f};  ///< world space
  float strength = 1.0f;     ///< h, |h| <= 16
  float falloff = 1e-3f;     ///< eps > 0, 1 / output px^2
};

constexpr float kMaxStrength = luster::kMaxConstraintStrength;
constexpr float kMinFalloff = 1e-6f, kMaxFalloff = 1.0f;  ///< the viewer's eps key stays in here
/// Relative slack of the occlusion test: visible when z_anchor <= z_surface * (1 + slack) + 0.01.
/// A few percent absorbs the depth change between the anchor's pixel and the probed pixel centre
/// on slanted surfaces without letting a surface a hand's width in front hide nothing.
constexpr float kOcclusionSlack = 0.03f;

/// Parses and validates; on failure `error` names the first problem and `out` is untouched.
bool parseConstraints(const std::string& text, std::vector<Anchor>& out, std::string& error);
std::string formatConstraints(const std::vector<Anchor>& anchors);
/// Reads a file (at most 1 MiB) with parseConstraints.
bool loadConstraints(const std::string& path, std::vector<Anchor>& out, std::string& error);
/// Writes atomically (temporary file + rename).
bool saveConstraints(const std::string& path, const std::vector<Anchor>& anchors, std::string& error);
/// "<scene>.constraints.json" beside a scene file; "default-scene.constraints.json" for the built-in scene.
std::string defaultConstraintsPath(const std::string& scenePath);

/// Where an anchor lands in the output image of a frame.
struct ProjectedAnchor {
  float x = 0, y = 0;     ///< output pixels (pixel centres at +0.5)
  float viewDepth = 0;    ///< distance along the view direction (-z_view)
  bool onScreen = false;  ///< in front of the near plane and inside the W x H image
};

/// `projection` is the centre camera's (perspectiveReversedZ), cameraWorld camera-to-world.
ProjectedAnchor projectAnchor(const glm::vec3& world, const glm::mat4& cameraWorld, const glm::mat4& projection,
                              uint32_t width, uint32_t height);
/// Inverse of projectAnchor for a pixel (x, y) with reversed-Z depth d > 0.
glm::vec3 unprojectPixel(float x, float y, float depth, const glm::mat4& cameraWorld, const glm::mat4& projection,
                         uint32_t width, uint32_t height);
/// Occlusion test against the reversed-Z depth `surfaceDepth` sampled at the anchor's pixel.
bool anchorVisible(const ProjectedAnchor& p, float surfaceDepth, float znear);

/// The editable set with an undo history (every edit snapshots the list before it).
class ConstraintSet {
 public:
  const std::vector<Anchor>& anchors() const { return anchors_; }
  int selected() const { return selected_; }
  void select(int i) { selected_ = (i >= 0 && i < int(anchors_.size())) ? i : -1; }
  bool add(const Anchor& a);  ///< false when kMaxConstraints are placed already
  bool removeSelected();
  void changeStrength(float delta);                  ///< of the selected anchor, clamped to |h| <= 16
  void scaleFalloff(float factor);                   ///< of the selected anchor, clamped to [kMinFalloff, kMaxFalloff]
  void replace(const std::vector<Anchor>& anchors);  ///< e.g. after a load (undoable)
  bool undo();
  size_t undoDepth() const { return history_.size(); }

 private:
  void snapshot(int kind);
  std::vector<Anchor> anchors_;
  int selected_ = -1;
  std::vector<std::pair<std::vector<Anchor>, int>> history_;
  int lastKind_ = -1, lastIndex_ = -1;  // runs of scroll / eps edits on one anchor undo as one step
};

}  // namespace luster::demo
