// Luster engine: camera and stereo-rig matrices, in the conventions of luster::passes.
//
// View space: right-handed, x right, y up, camera looks down -Z (glTF/OpenGL).
// Clip space: Vulkan (y down, depth in [0,1]); reversed-Z with an infinite far plane,
// so depth = znear / z_view_distance, 1 at the near plane and 0 at infinity.
// Matrices are glm (column-major, m[column][row]).
#pragma once

#include <luster/passes.h>

#include <glm/glm.hpp>

namespace luster::engine {

/// Reversed-Z infinite perspective in Vulkan clip space. yfov in radians, aspect = w / h.
inline glm::mat4 perspectiveReversedZ(float yfov, float aspect, float znear) {
  const float f = 1.0f / std::tan(0.5f * yfov);
  glm::mat4 m(0.0f);
  m[0][0] = f / aspect;
  m[1][1] = -f;     // Vulkan's clip y points down
  m[2][2] = 0.0f;   // depth = znear / distance
  m[2][3] = -1.0f;  // clip.w = -z_view = distance
  m[3][2] = znear;
  return m;
}

/// The stereo rig: parallel eyes at -b/2 (left) and +b/2 (right) along the camera's x axis,
/// with an off-axis (sheared) frustum so that points at distance zc have zero parallax.
/// A point at distance z then appears in the left eye shifted by
///   +(f_px * b / 2) * (1/z - 1/zc) pixels (f_px = m[0][0] * width / 2), and by the negative in the right eye.
/// The rig is the library's StereoParams (interaxial b and zero-parallax distance zc in world
/// units, plus the microdisparity settings), so engine, tools and dispatch share one struct.
using StereoRig = luster::StereoParams;

/// Which eye. Its sign is the pass library's eye sign g (shaders/passes/core/dibr.glsl): +1 left,
/// -1 right; a centre-view point moves by g * d in the eye, and the eye sits at -g * b / 2.
enum class Eye { Left, Right };
constexpr float eyeSign(Eye eye) { return eye == Eye::Left ? 1.0f : -1.0f; }

inline glm::mat4 eyeView(const glm::mat4& centreView, const StereoRig& rig, Eye eye) {
  glm::mat4 t(1.0f);
  t[3][0] = eyeSign(eye) * 0.5f * rig.interaxial;  // the camera at -g*b/2 moves the world by +g*b/2
  return t * centreView;
}

inline glm::mat4 eyeProjection(const glm::mat4& centreProjection, const StereoRig& rig, Eye eye) {
  glm::mat4 p = centreProjection;
  // ndc_x gains -m[2][0]; the shear g * m00 * b / (2 zc) puts zero parallax at zc.
  p[2][0] += eyeSign(eye) * centreProjection[0][0] * 0.5f * rig.interaxial / rig.zeroParallaxDistance;
  return p;
}

/// The eye's position in world space (for shading the specular layer from that eye).
inline glm::vec3 eyePosition(const glm::mat4& centreCameraWorld, const StereoRig& rig, Eye eye) {
  return glm::vec3(centreCameraWorld * glm::vec4(-eyeSign(eye) * 0.5f * rig.interaxial, 0.0f, 0.0f, 1.0f));
}

}  // namespace luster::engine
