// Luster engine: the scene model's own functions (bounds, triangle count, camera poses and paths).
#include "scene/scene.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace luster::engine {

void TextureTransform::rows(glm::vec3& row0, glm::vec3& row1) const {
  const float c = std::cos(rotation), s = std::sin(rotation);
  row0 = glm::vec3(c * scale.x, s * scale.y, offset.x);
  row1 = glm::vec3(-s * scale.x, c * scale.y, offset.y);
}

float Scene::nearPlane() const {
  const float diagonal = glm::length(boundsMax - boundsMin);
  const float n = kNearPlaneOfDiagonal * diagonal;
  return std::isfinite(n) && n > 0.0f ? std::min(n, kMaxNearPlane) : kMaxNearPlane;
}

void Scene::updateBounds() {
  glm::vec3 lo(std::numeric_limits<float>::max());
  glm::vec3 hi(-std::numeric_limits<float>::max());
  bool any = false;
  for (const Instance& inst : instances) {
    if (inst.firstPerson) continue;  // placed relative to the camera, not in the world
    if (inst.mesh < 0 || static_cast<size_t>(inst.mesh) >= meshes.size()) continue;
    const Mesh& m = meshes[static_cast<size_t>(inst.mesh)];
    if (m.vertices.empty()) continue;
    // The 8 corners of the object-space box, transformed: exact for the box, conservative
    // for the mesh, and cheap enough to redo after every edit.
    for (int c = 0; c < 8; ++c) {
      const glm::vec3 p((c & 1) ? m.boundsMax.x : m.boundsMin.x, (c & 2) ? m.boundsMax.y : m.boundsMin.y,
                        (c & 4) ? m.boundsMax.z : m.boundsMin.z);
      const glm::vec3 w = glm::vec3(inst.transform * glm::vec4(p, 1.0f));
      lo = glm::min(lo, w);
      hi = glm::max(hi, w);
    }
    any = true;
  }
  boundsMin = any ? lo : glm::vec3(0.0f);
  boundsMax = any ? hi : glm::vec3(0.0f);
}

size_t Scene::triangleCount() const {
  // Drawn triangles: a mesh placed twice counts twice, as the renderer draws it twice.
  size_t n = 0;
  for (const Instance& inst : instances) {
    if (inst.mesh >= 0 && static_cast<size_t>(inst.mesh) < meshes.size())
      n += meshes[static_cast<size_t>(inst.mesh)].indices.size() / 3;
  }
  return n;
}

glm::mat4 CameraPose::world() const {
  glm::vec3 forward = target - position;
  const float len = glm::length(forward);
  forward = (len > 1e-6f && std::isfinite(len)) ? forward / len : glm::vec3(0.0f, 0.0f, -1.0f);
  // Looking straight up or down leaves +Y useless as the up hint; -Z keeps the frame defined.
  const glm::vec3 upHint = std::abs(forward.y) > 0.999f ? glm::vec3(0.0f, 0.0f, -1.0f) : glm::vec3(0.0f, 1.0f, 0.0f);
  const glm::vec3 right = glm::normalize(glm::cross(forward, upHint));
  const glm::vec3 up = glm::cross(right, forward);
  glm::mat4 m(1.0f);
  m[0] = glm::vec4(right, 0.0f);
  m[1] = glm::vec4(up, 0.0f);
  m[2] = glm::vec4(-forward, 0.0f);  // the camera looks down its local -Z
  m[3] = glm::vec4(position, 1.0f);
  return m;
}

namespace {

// Centripetal Catmull-Rom (alpha = 0.5, Barry-Goldman evaluation) on one segment p1..p2,
// u in [0, 1]. Centripetal knots never form cusps or self-intersections within a segment,
// which keeps a walkthrough from looping back on itself between unevenly spaced keys.
glm::vec3 centripetal(const glm::vec3& p0, const glm::vec3& p1, const glm::vec3& p2, const glm::vec3& p3, float u) {
  auto knot = [](const glm::vec3& a, const glm::vec3& b) {
    // Coincident keys would give a zero knot interval; a tiny one degrades to uniform-like.
    return std::max(std::sqrt(glm::length(b - a)), 1e-4f);
  };
  const float t0 = 0.0f;
  const float t1 = t0 + knot(p0, p1);
  const float t2 = t1 + knot(p1, p2);
  const float t3 = t2 + knot(p2, p3);
  const float t = t1 + (t2 - t1) * u;
  const glm::vec3 a1 = ((t1 - t) * p0 + (t - t0) * p1) / (t1 - t0);
  const glm::vec3 a2 = ((t2 - t) * p1 + (t - t1) * p2) / (t2 - t1);
  const glm::vec3 a3 = ((t3 - t) * p2 + (t - t2) * p3) / (t3 - t2);
  const glm::vec3 b1 = ((t2 - t) * a1 + (t - t0) * a2) / (t2 - t0);
  const glm::vec3 b2 = ((t3 - t) * a2 + (t - t1) * a3) / (t3 - t1);
  return ((t2 - t) * b1 + (t - t1) * b2) / (t2 - t1);
}

}  // namespace

CameraPose CameraPath::at(float t) const {
  if (keys.empty()) return CameraPose{};
  if (keys.size() == 1) return keys.front();
  if (!std::isfinite(t)) t = 0.0f;
  t = std::clamp(t, 0.0f, 1.0f);
  // Keys are spread evenly in t: key i sits at t = i / (n - 1).
  const size_t segments = keys.size() - 1;
  const float s = t * static_cast<float>(segments);
  const size_t i = std::min(static_cast<size_t>(s), segments - 1);
  const float u = s - static_cast<float>(i);
  // The curve's end tangents come from mirrored phantom keys, so it starts and ends at rest
  // in the direction of the first/last segment instead of overshooting.
  auto key = [&](size_t k) -> const CameraPose& { return keys[k]; };
  const CameraPose& k1 = key(i);
  const CameraPose& k2 = key(i + 1);
  CameraPose k0, k3;
  if (i > 0) {
    k0 = key(i - 1);
  } else {
    k0.position = 2.0f * k1.position - k2.position;
    k0.target = 2.0f * k1.target - k2.target;
  }
  if (i + 2 < keys.size()) {
    k3 = key(i + 2);
  } else {
    k3.position = 2.0f * k2.position - k1.position;
    k3.target = 2.0f * k2.target - k1.target;
  }
  CameraPose out;
  out.position = centripetal(k0.position, k1.position, k2.position, k3.position, u);
  out.target = centripetal(k0.target, k1.target, k2.target, k3.target, u);
  return out;
}

}  // namespace luster::engine
