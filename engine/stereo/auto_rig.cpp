#include "stereo/auto_rig.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace luster::engine {
namespace {

std::string budgetError(const char* which, float v) {
  char buf[160];
  std::snprintf(buf, sizeof(buf),
                "the %s comfort budget (--comfort-%s) must be in (0, %g] %% of the image width, not %g", which, which,
                double(kMaxComfortPercent), double(v));
  return buf;
}

// The element at fraction p of the sorted order (nearest rank), reordering v.
float quantile(std::vector<float>& v, float p) {
  const size_t k = std::min(v.size() - 1, size_t(std::floor(p * float(v.size() - 1) + 0.5f)));
  std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(k), v.end());
  return v[k];
}

float moveTowards(float current, float target, float rate, float maxLogStep) {
  const float lc = std::log(current), lt = std::log(target);
  const float step = std::clamp(rate * (lt - lc), -maxLogStep, maxLogStep);
  return std::exp(lc + step);
}

}  // namespace

std::string validateBudget(const ComfortBudget& b) {
  auto ok = [](float v) { return std::isfinite(v) && v > 0.0f && v <= kMaxComfortPercent; };
  if (!ok(b.crossedPercent)) return budgetError("crossed", b.crossedPercent);
  if (!ok(b.uncrossedPercent)) return budgetError("uncrossed", b.uncrossedPercent);
  return {};
}

DepthRange measureDepthRange(const DepthSamples& s, float znear, uint32_t columnStride) {
  DepthRange r;
  if (s.width == 0 || s.rows == 0 || s.depth.size() < size_t(s.width) * s.rows || !(znear > 0.0f)) return r;
  columnStride = std::max(1u, columnStride);
  // Work in q = depth = znear / z (nearer = larger); the order in z is the reverse.
  std::vector<float> all, centre;
  all.reserve(size_t(s.width / columnStride + 1) * s.rows);
  size_t total = 0;
  const float lo = 0.5f - 0.5f * kCentralRegion, hi = 0.5f + 0.5f * kCentralRegion;
  for (uint32_t y = 0; y < s.rows; ++y) {
    const float fy = (float(y) + 0.5f) / float(s.rows);
    const bool centralRow = fy >= lo && fy <= hi;
    for (uint32_t x = 0; x < s.width; x += columnStride) {
      const size_t i = size_t(y) * s.width + x;
      if (i < s.excluded.size() && s.excluded[i]) continue;
      ++total;
      const float q = s.depth[i];
      if (!std::isfinite(q) || !(q > 0.0f)) continue;  // sky (0) or a non-finite depth (the far plane)
      all.push_back(q);
      const float fx = (float(x) + 0.5f) / float(s.width);
      if (centralRow && fx >= lo && fx <= hi) centre.push_back(q);
    }
  }
  if (all.empty() || total == 0) return r;
  r.valid = true;
  r.skyFraction = float(total - all.size()) / float(total);
  const float qNear = quantile(all, 1.0f - kRangePercentile);
  const float qFar = quantile(all, kRangePercentile);
  const float qSubject = quantile(centre.empty() ? all : centre, 0.5f);
  r.nearZ = znear / qNear;
  r.farZ = r.skyFraction > kSkyFraction ? std::numeric_limits<float>::infinity() : znear / qFar;
  r.subjectZ = znear / qSubject;
  r.nearestZ = znear / *std::max_element(all.begin(), all.end());
  r.farthestZ =
      all.size() < total ? std::numeric_limits<float>::infinity() : znear / *std::min_element(all.begin(), all.end());
  return r;
}

float fitInteraxial(const DepthRange& range, float zc, float hfov, const ComfortBudget& budget) {
  const float t = std::tan(0.5f * hfov);
  const float crossed = 2.0f * t * budget.crossedPercent * 0.01f;
  const float uncrossed = 2.0f * t * budget.uncrossedPercent * 0.01f;
  float b = kMaxInteraxialOverZc * zc;
  const float nearSpan = 1.0f / range.nearZ - 1.0f / zc;
  const float farSpan = 1.0f / zc - 1.0f / range.farZ;  // 1/inf = 0
  if (nearSpan > 0.0f) b = std::min(b, crossed / nearSpan);
  if (farSpan > 0.0f) b = std::min(b, uncrossed / farSpan);
  return b;
}

RigValues solveRig(const DepthRange& range, float hfov, const ComfortBudget& budget) {
  RigValues v;
  v.zeroParallax = std::clamp(range.subjectZ, range.nearZ, std::max(range.nearZ, range.farZ));
  v.interaxial = fitInteraxial(range, v.zeroParallax, hfov, budget);
  return v;
}

float parallaxPx(const RigValues& rig, float z, float focalPx) {
  return focalPx * rig.interaxial * (1.0f / z - 1.0f / rig.zeroParallax);
}

RigValues RigSmoother::step(const DepthRange& range, float hfov, const ComfortBudget& budget) {
  const RigValues target = solveRig(range, hfov, budget);
  if (!primed_) {
    primed_ = true;
    current_ = target;
    previousQ_ = 1.0f / range.nearZ;
    havePrevious_ = true;
    approaching_ = false;
    return current_;
  }
  current_.zeroParallax = moveTowards(current_.zeroParallax, target.zeroParallax, rate, maxLogStep);
  // The rig is used a frame after its measurement, so on a steady approach every frame would be a
  // little over the crossed budget. Two approaching measurements in a row are taken as a trend and
  // continued one frame (linearly in 1/z, at most doubling it); a single jump is not extrapolated,
  // so a step in depth still converges without overshoot.
  const float q = 1.0f / range.nearZ;
  const bool approach = havePrevious_ && q > previousQ_;
  DepthRange fitRange = range;
  if (approach && approaching_) fitRange.nearZ = 1.0f / std::min(2.0f * q, q + (q - previousQ_));
  approaching_ = approach;
  previousQ_ = q;
  havePrevious_ = true;
  const float fit = fitInteraxial(fitRange, current_.zeroParallax, hfov, budget);
  current_.interaxial = fit <= current_.interaxial ? fit : moveTowards(current_.interaxial, fit, rate, maxLogStep);
  return current_;
}

}  // namespace luster::engine
