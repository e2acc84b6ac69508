// Luster engine metrics: regions from a reference eye's depth, ghost count, temporal error, crops.
#include "metrics/regions.h"

#include "metrics/metrics_detail.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace luster::metrics {
namespace {

void requireSize(size_t got, size_t want, const char* function, const char* what) {
  if (got != want)
    throw std::invalid_argument(std::string(function) + ": " + what + " has " + std::to_string(got) +
                                " entries, expected " + std::to_string(want));
}

void requireDepth(const RegionDepth& d, const char* function) {
  const size_t n = size_t(d.width) * d.height;
  requireSize(d.nearest.size(), n, function, "depth.nearest");
  requireSize(d.farthest.size(), n, function, "depth.farthest");
}

// A discontinuity between q[i] and q[i + step] along a line of `count` values starting at `first`:
// the jump is large relative to the depth and not the steady slope of a plane (q is affine in
// screen space over a plane, so a plane's neighbouring slopes equal its jump).
bool lineJump(const float* q, size_t first, size_t step, uint32_t i, uint32_t count, float ratio) {
  const float a = q[first + i * step], b = q[first + (i + 1) * step];
  if (!depthJump(a, b, ratio)) return false;
  const float jump = std::fabs(b - a);
  float slope = std::numeric_limits<float>::infinity();
  if (i > 0) slope = std::min(slope, std::fabs(a - q[first + (i - 1) * step]));
  if (i + 2 < count) slope = std::min(slope, std::fabs(q[first + (i + 2) * step] - b));
  if (!std::isfinite(slope)) slope = 0.0f;  // a line of two values: nothing to compare with
  return jump > 3.0f * slope;
}

}  // namespace

RegionDepth reduceDepth(const std::vector<float>& samples, uint32_t width, uint32_t height, uint32_t s) {
  if (s == 0) throw std::invalid_argument("reduceDepth: the supersample factor must be >= 1");
  requireSize(samples.size(), size_t(width) * s * height * s, "reduceDepth", "samples");
  RegionDepth d;
  d.width = width;
  d.height = height;
  d.nearest.assign(size_t(width) * height, 0.0f);
  d.farthest.assign(size_t(width) * height, 0.0f);
  const size_t rowIn = size_t(width) * s;
  for (uint32_t y = 0; y < height; ++y) {
    for (uint32_t x = 0; x < width; ++x) {
      float lo = std::numeric_limits<float>::infinity(), hi = -lo;
      for (uint32_t j = 0; j < s; ++j) {
        for (uint32_t i = 0; i < s; ++i) {
          const float q = samples[(size_t(y) * s + j) * rowIn + size_t(x) * s + i];
          lo = std::min(lo, q);
          hi = std::max(hi, q);
        }
      }
      d.nearest[size_t(y) * width + x] = hi;
      d.farthest[size_t(y) * width + x] = lo;
    }
  }
  return d;
}

bool depthJump(float a, float b, float ratio) {
  const float hi = std::max(a, b), lo = std::min(a, b);
  return hi > 0.0f && hi - lo > ratio * hi;
}

Mask discontinuityMask(const RegionDepth& depth, float ratio) {
  requireDepth(depth, "discontinuityMask");
  const uint32_t w = depth.width, h = depth.height;
  Mask m(size_t(w) * h, 0);
  const float* q = depth.nearest.data();
  for (uint32_t y = 0; y < h; ++y) {
    for (uint32_t x = 0; x + 1 < w; ++x) {
      if (lineJump(q, size_t(y) * w, 1, x, w, ratio)) m[size_t(y) * w + x] = m[size_t(y) * w + x + 1] = 1;
    }
  }
  for (uint32_t x = 0; x < w; ++x) {
    for (uint32_t y = 0; y + 1 < h; ++y) {
      if (lineJump(q, x, w, y, h, ratio)) m[size_t(y) * w + x] = m[size_t(y + 1) * w + x] = 1;
    }
  }
  for (size_t i = 0; i < m.size(); ++i) {
    if (depthJump(depth.nearest[i], depth.farthest[i], ratio)) m[i] = 1;
  }
  return m;
}

Mask dilate(const Mask& mask, uint32_t width, uint32_t height, uint32_t radius) {
  requireSize(mask.size(), size_t(width) * height, "dilate", "mask");
  // Separable: a square (Chebyshev) neighbourhood is a row pass then a column pass.
  Mask rows(mask.size(), 0), out(mask.size(), 0);
  const int r = int(radius);
  for (uint32_t y = 0; y < height; ++y) {
    int last = -1000000;  // the last set pixel at or left of x, then the next one to the right
    for (int x = 0; x < int(width); ++x) {
      if (mask[size_t(y) * width + size_t(x)]) last = x;
      if (x - last <= r) rows[size_t(y) * width + size_t(x)] = 1;
    }
    last = 1000000;
    for (int x = int(width) - 1; x >= 0; --x) {
      if (mask[size_t(y) * width + size_t(x)]) last = x;
      if (last - x <= r) rows[size_t(y) * width + size_t(x)] = 1;
    }
  }
  for (uint32_t x = 0; x < width; ++x) {
    int last = -1000000;
    for (int y = 0; y < int(height); ++y) {
      if (rows[size_t(y) * width + x]) last = y;
      if (y - last <= r) out[size_t(y) * width + x] = 1;
    }
    last = 1000000;
    for (int y = int(height) - 1; y >= 0; --y) {
      if (rows[size_t(y) * width + x]) last = y;
      if (last - y <= r) out[size_t(y) * width + x] = 1;
    }
  }
  return out;
}

Mask edgeBandMask(const RegionDepth& depth, float ratio) {
  return dilate(discontinuityMask(depth, ratio), depth.width, depth.height, 2);
}

Mask thinMask(const RegionDepth& depth, uint32_t maxWidth, float ratio) {
  requireDepth(depth, "thinMask");
  const uint32_t w = depth.width, h = depth.height;
  Mask m(size_t(w) * h, 0);
  const float* q = depth.nearest.data();
  for (uint32_t y = 0; y < h; ++y) {
    const size_t row = size_t(y) * w;
    uint32_t start = 0;
    for (uint32_t x = 0; x < w; ++x) {
      const bool end = x + 1 == w || lineJump(q, row, 1, x, w, ratio);
      if (!end) continue;
      // The run [start, x]: thin when short and nearer than each neighbour it has.
      const uint32_t len = x - start + 1;
      if (len <= maxWidth && (start > 0 || x + 1 < w)) {
        float runFar = std::numeric_limits<float>::infinity();
        for (uint32_t i = start; i <= x; ++i) runFar = std::min(runFar, q[row + i]);
        auto nearerThan = [&](float n) { return runFar > n && depthJump(runFar, n, ratio); };
        const bool thin = (start == 0 || nearerThan(q[row + start - 1])) && (x + 1 == w || nearerThan(q[row + x + 1]));
        if (thin) std::fill(m.begin() + std::ptrdiff_t(row + start), m.begin() + std::ptrdiff_t(row + x + 1), 1);
      }
      start = x + 1;
    }
  }
  return m;
}

Mask disocclusionMask(const RegionDepth& eye, const std::vector<float>& centre, const DisparityModel& model, int g,
                      float tolerance) {
  requireDepth(eye, "disocclusionMask");
  const uint32_t w = eye.width, h = eye.height;
  requireSize(centre.size(), size_t(w) * h, "disocclusionMask", "centre depth");
  if (g != 1 && g != -1) throw std::invalid_argument("disocclusionMask: the eye sign g must be +1 or -1");
  Mask m(size_t(w) * h, 0);
  for (uint32_t y = 0; y < h; ++y) {
    for (uint32_t x = 0; x < w; ++x) {
      const size_t i = size_t(y) * w + x;
      const float q = eye.farthest[i];
      const float sigma = float(x) - float(g) * model.disparity(q);
      if (!(sigma >= -0.5f && sigma <= float(w) - 0.5f)) {
        m[i] = 1;  // outside the centre view: no centre pixel shows it
        continue;
      }
      const int x0 = std::clamp(int(std::floor(sigma)), 0, int(w) - 1);
      const int x1 = std::clamp(int(std::ceil(sigma)), 0, int(w) - 1);  // = x0 at a pixel centre
      const float limit = q * (1.0f + tolerance);
      const size_t row = size_t(y) * w;
      if (centre[row + size_t(x0)] > limit && centre[row + size_t(x1)] > limit) m[i] = 1;
    }
  }
  return m;
}

Mask complementOf(const std::vector<const Mask*>& masks, size_t count) {
  Mask out(count, 1);
  for (const Mask* m : masks) {
    requireSize(m->size(), count, "complementOf", "mask");
    for (size_t i = 0; i < count; ++i) {
      if ((*m)[i]) out[i] = 0;
    }
  }
  return out;
}

size_t maskCount(const Mask& m) {
  return size_t(std::count_if(m.begin(), m.end(), [](uint8_t v) { return v != 0; }));
}

std::vector<int32_t> ghostSources(const RegionDepth& depth, const DisparityModel& model, uint32_t slackPx,
                                  float ratio) {
  requireDepth(depth, "ghostSources");
  const uint32_t w = depth.width, h = depth.height;
  std::vector<int32_t> src(size_t(w) * h, -1);
  for (uint32_t y = 0; y < h; ++y) {
    const size_t row = size_t(y) * w;
    for (uint32_t x = 0; x < w; ++x) {
      const float q = depth.nearest[row + x];
      auto isSource = [&](int xf, int distance) {
        const float f = depth.farthest[row + size_t(xf)];
        if (!(f > q && depthJump(f, q, ratio))) return false;
        return float(distance) <= std::fabs(model.disparity(f) - model.disparity(q)) + float(slackPx);
      };
      for (int d = 1; d <= int(kGhostSearchPx); ++d) {
        const int l = int(x) - d, r = int(x) + d;
        if (l >= 0 && isSource(l, d)) {
          src[row + x] = int32_t(row + size_t(l));
          break;
        }
        if (r < int(w) && isSource(r, d)) {
          src[row + x] = int32_t(row + size_t(r));
          break;
        }
      }
    }
  }
  return src;
}

std::vector<Rgba> displayImage(ImageView linear, float exposure) {
  std::vector<Rgba> out(linear.size());
  for (size_t i = 0; i < out.size(); ++i) {
    for (size_t c = 0; c < 3; ++c) out[i][c] = displayValue(linear.pixels[i][c], exposure);
    out[i][3] = linear.pixels[i][3];
  }
  return out;
}

std::vector<float> squaredErrorMap(ImageView displayA, ImageView displayB) {
  detail::requireSameSize(displayA, displayB, "squaredErrorMap");
  std::vector<float> e(displayA.size());
  for (size_t i = 0; i < e.size(); ++i) {
    float s = 0;
    for (size_t c = 0; c < 3; ++c) {
      const float d = displayA.pixels[i][c] - displayB.pixels[i][c];
      s += d * d;
    }
    e[i] = s;
  }
  return e;
}

double psnrOverMask(const std::vector<float>& errorMap, const Mask& mask) {
  requireSize(mask.size(), errorMap.size(), "psnrOverMask", "mask");
  double sum = 0;
  size_t n = 0;
  for (size_t i = 0; i < mask.size(); ++i) {
    if (!mask[i]) continue;
    sum += double(errorMap[i]);
    ++n;
  }
  if (n == 0) return std::numeric_limits<double>::quiet_NaN();
  const double mse = sum / (3.0 * double(n));
  return mse == 0.0 ? std::numeric_limits<double>::infinity() : -10.0 * std::log10(mse);
}

Mask ghostMask(ImageView displayImage, ImageView displayReference, const std::vector<int32_t>& sources,
               float minError) {
  detail::requireSameSize(displayImage, displayReference, "ghostMask");
  requireSize(sources.size(), displayImage.size(), "ghostMask", "sources");
  auto dist2 = [](const Rgba& a, const Rgba& b) {
    float s = 0;
    for (size_t c = 0; c < 3; ++c) s += (a[c] - b[c]) * (a[c] - b[c]);
    return s;
  };
  Mask ghost(sources.size(), 0);
  for (size_t i = 0; i < sources.size(); ++i) {
    if (sources[i] < 0) continue;
    const Rgba& p = displayImage.pixels[i];
    const Rgba& bg = displayReference.pixels[i];
    float err = 0;
    for (size_t c = 0; c < 3; ++c) err = std::max(err, std::fabs(p[c] - bg[c]));
    if (err <= minError) continue;
    if (dist2(p, displayReference.pixels[size_t(sources[i])]) < dist2(p, bg)) ghost[i] = 1;
  }
  return ghost;
}

size_t ghostCount(ImageView displayImage, ImageView displayReference, const std::vector<int32_t>& sources,
                  float minError) {
  return maskCount(ghostMask(displayImage, displayReference, sources, minError));
}

TemporalError temporalError(ImageView display0, ImageView display1, ImageView reference0, ImageView reference1,
                            float threshold, const Mask* mask) {
  detail::requireSameSize(display0, display1, "temporalError");
  detail::requireSameSize(display0, reference0, "temporalError");
  detail::requireSameSize(display0, reference1, "temporalError");
  if (mask) requireSize(mask->size(), display0.size(), "temporalError", "mask");
  TemporalError t;
  double sum = 0;
  size_t unstable = 0, n = 0;
  for (size_t i = 0; i < display0.size(); ++i) {
    if (mask && !(*mask)[i]) continue;
    ++n;
    float worst = 0;
    for (size_t c = 0; c < 3; ++c) {
      const float d =
          (display1.pixels[i][c] - display0.pixels[i][c]) - (reference1.pixels[i][c] - reference0.pixels[i][c]);
      sum += double(d) * double(d);
      worst = std::max(worst, std::fabs(d));
    }
    if (worst > threshold) ++unstable;
  }
  if (n == 0) return {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
  const double mse = sum / (3.0 * double(n));
  t.psnr = mse == 0.0 ? std::numeric_limits<double>::infinity() : -10.0 * std::log10(mse);
  t.unstableFraction = double(unstable) / double(n);
  return t;
}

Window worstWindow(const std::vector<float>& errorMap, const Mask& mask, uint32_t width, uint32_t height,
                   uint32_t size) {
  requireSize(errorMap.size(), size_t(width) * height, "worstWindow", "error map");
  requireSize(mask.size(), errorMap.size(), "worstWindow", "mask");
  Window best{0, 0, std::min(size, width), std::min(size, height)};
  if (best.width == 0 || best.height == 0) return best;
  // Summed-area table of the masked error, (w+1) x (h+1).
  const size_t sw = size_t(width) + 1;
  std::vector<double> sat(sw * (size_t(height) + 1), 0.0);
  for (uint32_t y = 0; y < height; ++y) {
    double row = 0;
    for (uint32_t x = 0; x < width; ++x) {
      const size_t i = size_t(y) * width + x;
      row += mask[i] ? double(errorMap[i]) : 0.0;
      sat[(size_t(y) + 1) * sw + x + 1] = sat[size_t(y) * sw + x + 1] + row;
    }
  }
  double bestSum = -1;
  for (uint32_t y = 0; y + best.height <= height; ++y) {
    for (uint32_t x = 0; x + best.width <= width; ++x) {
      const size_t x1 = x + best.width, y1 = y + best.height;
      const double s = sat[y1 * sw + x1] - sat[size_t(y) * sw + x1] - sat[y1 * sw + x] + sat[size_t(y) * sw + x];
      if (s > bestSum) {
        bestSum = s;
        best.x = x;
        best.y = y;
      }
    }
  }
  return best;
}

engine::FloatImage cropStrip(ImageView displayImage, ImageView displayReference, const Window& window, uint32_t zoom) {
  detail::requireSameSize(displayImage, displayReference, "cropStrip");
  if (zoom == 0 || window.width == 0 || window.height == 0 || window.x + window.width > displayImage.width ||
      window.y + window.height > displayImage.height)
    throw std::invalid_argument("cropStrip: the window must be non-empty and inside the image, zoom >= 1");
  const uint32_t pw = window.width * zoom, gap = zoom;  // panels separated by a white column
  engine::FloatImage out;
  out.width = 3 * pw + 2 * gap;
  out.height = window.height * zoom;
  out.channels = 3;
  out.pixels.assign(size_t(out.width) * out.height * 3, 1.0f);
  for (uint32_t y = 0; y < out.height; ++y) {
    for (uint32_t px = 0; px < pw; ++px) {
      const size_t src = size_t(window.y + y / zoom) * displayImage.width + window.x + px / zoom;
      const Rgba& r = displayReference.pixels[src];
      const Rgba& m = displayImage.pixels[src];
      float err = 0;
      for (size_t c = 0; c < 3; ++c) err = std::max(err, std::fabs(m[c] - r[c]));
      const std::array<float, 3> heat = heatColour(err / 0.1f);
      for (size_t c = 0; c < 3; ++c) {
        const size_t row = size_t(y) * out.width;
        out.pixels[(row + px) * 3 + c] = std::clamp(r[c], 0.0f, 1.0f);
        out.pixels[(row + pw + gap + px) * 3 + c] = std::clamp(m[c], 0.0f, 1.0f);
        out.pixels[(row + 2 * (pw + gap) + px) * 3 + c] = heat[c];
      }
    }
  }
  return out;
}

}  // namespace luster::metrics
