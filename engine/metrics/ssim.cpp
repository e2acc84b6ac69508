// Luster engine metrics: SSIM (Wang et al. 2004) on tonemapped sRGB luma.
//
// Separable Gaussian filtering with a rolling window of horizontally filtered rows, so memory is
// O(width * 11) however large the image: a 4K frame would otherwise need five full-size double
// buffers (~330 MB) for the local means and second moments.
#include "metrics/metrics.h"

#include "metrics/metrics_detail.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace luster::metrics {

namespace {
constexpr double kSigma = 1.5;
constexpr uint32_t kRadius = 5;                      // 11 taps
constexpr double kC1 = (0.01 * 1.0) * (0.01 * 1.0);  // (K1 L)^2
constexpr double kC2 = (0.03 * 1.0) * (0.03 * 1.0);  // (K2 L)^2

// Normalised Gaussian of radius r (2r + 1 taps); truncating and renormalising keeps the weights
// a proper average when the window is clamped for small images.
std::vector<double> gaussian(uint32_t r) {
  std::vector<double> g(2 * r + 1);
  double sum = 0;
  for (uint32_t k = 0; k < g.size(); ++k) {
    const double d = double(k) - double(r);
    g[k] = std::exp(-d * d / (2.0 * kSigma * kSigma));
    sum += g[k];
  }
  for (double& v : g) v /= sum;
  return g;
}

// The five filtered quantities per position: E[x], E[y], E[x^2], E[y^2], E[xy].
constexpr int kMoments = 5;
}  // namespace

double ssim(ImageView a, ImageView b, float exposure) {
  detail::requireSameSize(a, b, "ssim");
  if (a.size() == 0) return std::numeric_limits<double>::quiet_NaN();

  const uint32_t w = a.width, h = a.height;
  // Clamp the radius so at least one valid position exists along each axis.
  const uint32_t rx = std::min(kRadius, (w - 1) / 2), ry = std::min(kRadius, (h - 1) / 2);
  const std::vector<double> gx = gaussian(rx), gy = gaussian(ry);
  const uint32_t ow = w - 2 * rx, oh = h - 2 * ry;  // valid positions
  const uint32_t taps = 2 * ry + 1;

  std::vector<double> lumaA(w), lumaB(w);
  // ring[row % taps][moment * ow + ox]: horizontally filtered moments of one input row.
  std::vector<std::vector<double>> ring(taps, std::vector<double>(size_t(kMoments) * ow));
  std::vector<double> v(kMoments);
  double sum = 0;

  for (uint32_t y = 0; y < h; ++y) {
    for (uint32_t x = 0; x < w; ++x) {
      const Rgba& p = a.at(x, y);
      const Rgba& q = b.at(x, y);
      lumaA[x] =
          detail::rec709(displayValue(p[0], exposure), displayValue(p[1], exposure), displayValue(p[2], exposure));
      lumaB[x] =
          detail::rec709(displayValue(q[0], exposure), displayValue(q[1], exposure), displayValue(q[2], exposure));
    }
    std::vector<double>& row = ring[y % taps];
    for (uint32_t ox = 0; ox < ow; ++ox) {
      double mx = 0, my = 0, xx = 0, yy = 0, xy = 0;
      for (uint32_t k = 0; k <= 2 * rx; ++k) {
        const double sx = lumaA[ox + k], sy = lumaB[ox + k], g = gx[k];
        mx += g * sx;
        my += g * sy;
        xx += g * (sx * sx);
        yy += g * (sy * sy);
        xy += g * (sx * sy);
      }
      row[0 * size_t(ow) + ox] = mx;
      row[1 * size_t(ow) + ox] = my;
      row[2 * size_t(ow) + ox] = xx;
      row[3 * size_t(ow) + ox] = yy;
      row[4 * size_t(ow) + ox] = xy;
    }
    if (y < 2 * ry) continue;
    const uint32_t oy = y - 2 * ry;  // rows oy .. y are in the ring
    for (uint32_t ox = 0; ox < ow; ++ox) {
      std::fill(v.begin(), v.end(), 0.0);
      for (uint32_t k = 0; k < taps; ++k) {
        const std::vector<double>& r = ring[(oy + k) % taps];
        for (int m = 0; m < kMoments; ++m) v[size_t(m)] += gy[k] * r[size_t(m) * ow + ox];
      }
      const double mux = v[0], muy = v[1];
      // Population (co)variances. Written so that swapping a and b swaps operands of commutative
      // operations only: ssim(a, b) == ssim(b, a) bit for bit, and identical inputs give 1 exactly.
      const double varX = v[2] - mux * mux, varY = v[3] - muy * muy, cov = v[4] - mux * muy;
      const double num = (2.0 * (mux * muy) + kC1) * (2.0 * cov + kC2);
      const double den = ((mux * mux + muy * muy) + kC1) * ((varX + varY) + kC2);
      sum += num / den;
    }
  }
  return sum / (double(ow) * double(oh));
}

}  // namespace luster::metrics
