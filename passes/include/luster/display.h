// Luster display transforms: what the library's TonemappedSrgb encoding and Anaglyph output form
// apply, as plain scalar functions that compile both as C++ and as GLSL (include it from a shader
// with GL_GOOGLE_include_directive and -I<luster>/include). An engine that composes its own display
// image from the library's linear layers uses these to get the same bytes the library would write.
//
//   luster_tonemap(x)         ACES filmic fit (Narkowicz 2015) of linear radiance x (exposure
//                             already applied), [0, 1]
//   luster_srgb_encode(c)     linear [0, 1] to sRGB-encoded [0, 1]
//   luster_anaglyph_{r,g,b}   Dubois (2001) least-squares red-cyan anaglyph of two display-linear
//                             colours (left l, right r), clamped at 0
#ifndef LUSTER_DISPLAY_H
#define LUSTER_DISPLAY_H

#ifdef __cplusplus
#include <algorithm>
#include <cmath>
namespace luster::display {
#define LUSTER_DISPLAY_FN inline
inline float clamp(float x, float lo, float hi) { return std::min(std::max(x, lo), hi); }
inline float pow(float x, float y) { return std::pow(x, y); }
inline float max(float a, float b) { return std::max(a, b); }
#else
#define LUSTER_DISPLAY_FN
#endif

LUSTER_DISPLAY_FN float luster_tonemap(float x) {
  x = max(x, 0.0f);
  return clamp((x * (2.51f * x + 0.03f)) / (x * (2.43f * x + 0.59f) + 0.14f), 0.0f, 1.0f);
}

LUSTER_DISPLAY_FN float luster_srgb_encode(float c) {
  c = clamp(c, 0.0f, 1.0f);
  return c <= 0.0031308f ? 12.92f * c : 1.055f * pow(c, 1.0f / 2.4f) - 0.055f;
}

// Dubois' tables, one output channel each (rows of his left and right matrices).
LUSTER_DISPLAY_FN float luster_anaglyph_r(float lr, float lg, float lb, float rr, float rg, float rb) {
  return max(0.437f * lr + 0.449f * lg + 0.164f * lb - 0.011f * rr - 0.032f * rg - 0.007f * rb, 0.0f);
}
LUSTER_DISPLAY_FN float luster_anaglyph_g(float lr, float lg, float lb, float rr, float rg, float rb) {
  return max(-0.062f * lr - 0.062f * lg - 0.024f * lb + 0.377f * rr + 0.761f * rg + 0.009f * rb, 0.0f);
}
LUSTER_DISPLAY_FN float luster_anaglyph_b(float lr, float lg, float lb, float rr, float rg, float rb) {
  return max(-0.048f * lr - 0.050f * lg - 0.017f * lb - 0.026f * rr - 0.093f * rg + 1.234f * rb, 0.0f);
}

#undef LUSTER_DISPLAY_FN
#ifdef __cplusplus
}  // namespace luster::display
#endif

#endif  // LUSTER_DISPLAY_H
