// Internal to luster::reference: the row view shared by the reproject stage
// (reference_reproject.cpp) and exact mode's selection (reference_exact.cpp).
#pragma once

#include "luster/reference.h"
#include "luster_shared.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace luster::cpu::detail {

constexpr float kStretchLimit = 1.0f;  // LUSTER_STRETCH_LIMIT_PX

inline int clampi(int v, int lo, int hi) { return std::min(std::max(v, lo), hi); }

// w-bar as the GPU stores it between the warp map and the reproject: 16-bit fixed point, round half
// to even (the shader's roundEven; the scale is a power of two, so v * scale is exact on both sides).
inline float quantiseWbar(float v) {
  const float q = std::nearbyint(v * shader::LUSTER_WBAR_SCALE);
  return std::min(std::max(q, -shader::LUSTER_WBAR_LIMIT), shader::LUSTER_WBAR_LIMIT) / shader::LUSTER_WBAR_SCALE;
}

inline Vec4 sanitize(Vec4 c) {
  for (float& v : c) {
    if (!std::isfinite(v)) return Vec4{0, 0, 0, 0};
  }
  return c;
}

struct Row {
  const Frame& f;
  const Maps& m;
  int W;
  int y;
  float d(int x) const { return m.disparity[size_t(y) * W + clampi(x, 0, W - 1)]; }
  float dNearest(float s) const { return d(int(std::floor(s + 0.5f))); }
  int H = 1;
  bool layered = false;  // the first-person layer: each disparity's lowest bit is its pixel's layer
  // A depth discontinuity between neighbouring disparities (luster_cut): with the layer, also a layer change.
  bool cut(float d0, float d1) const {
    return std::fabs(d1 - d0) >= kStretchLimit ||
           (layered && shader::luster_is_first_person(d0) != shader::luster_is_first_person(d1));
  }
  // Weight of texel floor(s) + 1 in a row fetch at s (luster_side_weight): linear on a surface;
  // across a depth discontinuity the texel whose one-pixel footprint holds the sample, alone.
  float sideWeight(float s) const {
    const float i0 = std::floor(s), t = s - i0;
    const float d0 = d(int(i0)), d1 = d(int(i0) + 1);
    return cut(d0, d1) ? (t >= 0.5f ? 1.0f : 0.0f) : t;
  }
  // Blend of the row's two texels at s (clamp-to-edge) with weight t on the second, each sanitised
  // before the blend, as the shader's fetch does: a non-finite texel affects only its own footprint.
  Vec4 lerpRow(const std::vector<Vec4>& v, float s, float t) const {
    const int i0 = int(std::floor(s));
    const Vec4 a = sanitize(v[size_t(y) * W + clampi(i0, 0, W - 1)]);
    const Vec4 b = sanitize(v[size_t(y) * W + clampi(i0 + 1, 0, W - 1)]);
    Vec4 r{};
    for (size_t c = 0; c < r.size(); ++c) r[c] = a[c] + (b[c] - a[c]) * t;
    return r;
  }
  // w-bar at s like luster_wbar_at: the two stored (16-bit) texels of the row, blended with weight t.
  float lerpWbar(const std::vector<float>& v, float s, float t) const {
    const int i0 = int(std::floor(s));
    const float a = quantiseWbar(v[size_t(y) * W + clampi(i0, 0, W - 1)]);
    const float b = quantiseWbar(v[size_t(y) * W + clampi(i0 + 1, 0, W - 1)]);
    return a + (b - a) * t;
  }
};

// What exact mode's scan knows besides the source: the weight of texel floor(source) + 1 in the
// fetch, i.e. which side of a discontinuity the sample is on (fast and search read it from d).
struct Selection {
  float w = 0.0f;
};

/// Exact mode's source selection for eye g at x (range [lo, hi]): the scan, the silhouette
/// coverage weight and the hole fill (luster_select_exact).
void selectExact(const Row& r, int g, float x, float lo, float hi, EyeSample& out, Selection& sel);

}  // namespace luster::cpu::detail
