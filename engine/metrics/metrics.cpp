// Luster engine metrics: display transform, PSNR, masks, hole and shift statistics.
// SSIM lives in ssim.cpp, the heat map in heatmap.cpp.
#include "metrics/metrics.h"

#include <luster/display.h>
#include "metrics/metrics_detail.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace luster::metrics {

namespace detail {
void requireSameSize(ImageView a, ImageView b, const char* function) {
  if (a.width != b.width || a.height != b.height)
    throw std::invalid_argument(std::string(function) + ": image sizes differ (" + std::to_string(a.width) + "x" +
                                std::to_string(a.height) + " vs " + std::to_string(b.width) + "x" +
                                std::to_string(b.height) + ")");
  if ((a.size() != 0 && a.pixels == nullptr) || (b.size() != 0 && b.pixels == nullptr))
    throw std::invalid_argument(std::string(function) + ": null pixels for a non-empty image");
}
}  // namespace detail

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void requireMask(const Mask& mask, size_t pixels, const char* function) {
  if (mask.size() != pixels)
    throw std::invalid_argument(std::string(function) + ": mask has " + std::to_string(mask.size()) + " entries for " +
                                std::to_string(pixels) + " pixels");
}

// Sum of squared display-space RGB differences of pixel i (double accumulation: a 4K image has
// ~25M terms, float sums would lose the small ones).
double squaredError(const Rgba& p, const Rgba& q, float exposure) {
  double sum = 0;
  for (int c = 0; c < 3; ++c) {
    const double d = double(displayValue(p[size_t(c)], exposure)) - double(displayValue(q[size_t(c)], exposure));
    sum += d * d;
  }
  return sum;
}

double psnrFromSum(double sumSquared, size_t pixels) {
  if (pixels == 0) return kNaN;
  const double mse = sumSquared / (3.0 * double(pixels));
  if (mse == 0.0) return std::numeric_limits<double>::infinity();
  return -10.0 * std::log10(mse);  // 10 log10(peak^2 / MSE) with peak 1
}
}  // namespace

ImageView viewOf(const std::vector<Rgba>& pixels, uint32_t width, uint32_t height) {
  if (pixels.size() != size_t(width) * height)
    throw std::invalid_argument("viewOf: " + std::to_string(pixels.size()) + " pixels for " + std::to_string(width) +
                                "x" + std::to_string(height));
  return ImageView{pixels.data(), width, height};
}

std::vector<Rgba> toRgba(const engine::FloatImage& image) {
  const size_t n = size_t(image.width) * image.height;
  if (image.channels < 1 || image.channels > 4 || image.pixels.size() != n * image.channels)
    throw std::invalid_argument("toRgba: inconsistent FloatImage");
  std::vector<Rgba> out(n);
  for (size_t i = 0; i < n; ++i) {
    const float* p = &image.pixels[i * image.channels];
    switch (image.channels) {
      case 1:
        out[i] = {p[0], p[0], p[0], 1.0f};
        break;
      case 2:
        out[i] = {p[0], p[1], 0.0f, 1.0f};
        break;
      case 3:
        out[i] = {p[0], p[1], p[2], 1.0f};
        break;
      default:
        out[i] = {p[0], p[1], p[2], p[3]};
        break;
    }
  }
  return out;
}

float displayValue(float linear, float exposure) {
  return display::luster_srgb_encode(display::luster_tonemap(linear * exposure));
}

double psnrSrgb(ImageView a, ImageView b, float exposure) {
  detail::requireSameSize(a, b, "psnrSrgb");
  double sum = 0;
  for (size_t i = 0; i < a.size(); ++i) sum += squaredError(a.pixels[i], b.pixels[i], exposure);
  return psnrFromSum(sum, a.size());
}

double psnrSrgbMasked(ImageView a, ImageView b, const Mask& mask, float exposure) {
  detail::requireSameSize(a, b, "psnrSrgbMasked");
  requireMask(mask, a.size(), "psnrSrgbMasked");
  double sum = 0;
  size_t count = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    if (mask[i] == 0) continue;
    sum += squaredError(a.pixels[i], b.pixels[i], exposure);
    ++count;
  }
  return psnrFromSum(sum, count);  // count 0 -> NaN: "no highlight pixels", not "perfect"
}

double finiteForJson(double value) {
  if (std::isinf(value)) return value > 0 ? 999.0 : -999.0;
  return value;
}

LayerErrors layerErrors(ImageView a, ImageView b, float exposure) {
  return LayerErrors{psnrSrgb(a, b, exposure), ssim(a, b, exposure)};
}

double meanAbsDiff(ImageView a, ImageView b) {
  detail::requireSameSize(a, b, "meanAbsDiff");
  if (a.size() == 0) return kNaN;
  double sum = 0;
  for (size_t i = 0; i < a.size(); ++i)
    for (size_t c = 0; c < 3; ++c) sum += std::abs(double(a.pixels[i][c]) - double(b.pixels[i][c]));
  return sum / (3.0 * double(a.size()));
}

Mask highlightMask(ImageView specular, float threshold) {
  detail::requireSameSize(specular, specular, "highlightMask");
  Mask mask(specular.size(), 0);
  for (size_t i = 0; i < specular.size(); ++i) {
    const Rgba& p = specular.pixels[i];
    mask[i] = detail::rec709(p[0], p[1], p[2]) > double(threshold) ? 1 : 0;
  }
  return mask;
}

double holePercent(const float* alpha, size_t count) {
  if (count == 0) return kNaN;
  if (alpha == nullptr) throw std::invalid_argument("holePercent: null alpha");
  double sum = 0;
  for (size_t i = 0; i < count; ++i) sum += 1.0 - std::clamp(double(alpha[i]), 0.0, 1.0);
  return 100.0 * sum / double(count);
}

double holePercent(ImageView image) {
  detail::requireSameSize(image, image, "holePercent");
  if (image.size() == 0) return kNaN;
  double sum = 0;
  for (size_t i = 0; i < image.size(); ++i) sum += 1.0 - std::clamp(double(image.pixels[i][3]), 0.0, 1.0);
  return 100.0 * sum / double(image.size());
}

ShiftStats shiftOverMask(const float* wbar, const Mask& mask, uint32_t width, uint32_t height, double scale) {
  const size_t n = size_t(width) * height;
  requireMask(mask, n, "shiftOverMask");
  if (n != 0 && wbar == nullptr) throw std::invalid_argument("shiftOverMask: null wbar");
  ShiftStats stats;
  double sum = 0, maxAbs = 0;
  for (size_t i = 0; i < n; ++i) {
    if (mask[i] == 0) continue;
    const double s = std::abs(double(wbar[i]) * scale);
    sum += s;
    maxAbs = std::max(maxAbs, s);
    ++stats.count;
  }
  stats.meanAbs = stats.count ? sum / double(stats.count) : kNaN;
  stats.maxAbs = stats.count ? maxAbs : kNaN;
  return stats;
}

}  // namespace luster::metrics
