// Luster engine: image error metrics for comparing rendered views against references (CPU only).
//
// All images are linear RGBA float, row-major, top row first. Every display-space metric first
// applies the same display transform as the PNG writer (engine/io/image_io.h,
// writePngTonemapped): x * exposure -> luster_tonemap (ACES fit) -> luster_srgb_encode, per RGB
// channel, in float with the functions of luster/display.h. So a PSNR or SSIM number
// describes the error in the pictures a person actually looks at, and highlight errors (where
// the tonemap compresses) are not over-weighted the way linear-radiance MSE would weight them.
//
// Size mismatches (images, masks, maps) throw std::invalid_argument: a metric silently computed
// over the wrong pixels is worse than a crash in a benchmark tool.
#pragma once

#include "io/image_io.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace luster::metrics {

using Rgba = std::array<float, 4>;

/// A borrowed RGBA image: `width * height` pixels, row-major, top row first. Does not own data.
struct ImageView {
  const Rgba* pixels = nullptr;
  uint32_t width = 0, height = 0;
  size_t size() const { return size_t(width) * height; }
  const Rgba& at(uint32_t x, uint32_t y) const { return pixels[size_t(y) * width + x]; }
};

/// A view of a vector of pixels; throws std::invalid_argument if `pixels.size() != w * h`.
ImageView viewOf(const std::vector<Rgba>& pixels, uint32_t width, uint32_t height);

/// Copies a FloatImage (1 to 4 channels) to RGBA: 1 channel -> (v, v, v, 1), 2 -> (r, g, 0, 1),
/// 3 -> (r, g, b, 1). Useful for comparing EXRs read with readExr.
std::vector<Rgba> toRgba(const engine::FloatImage& image);

/// A per-pixel mask, one byte per pixel (same layout as the image); a pixel counts when != 0.
using Mask = std::vector<uint8_t>;

/// The display transform of one channel: luster_srgb_encode(luster_tonemap(linear * exposure)),
/// in float, result in [0,1]. Exposed so tests and tools can reproduce the metrics exactly.
float displayValue(float linear, float exposure);

/// PSNR in dB of the tonemapped sRGB images (see file comment), MSE over the R, G, B channels of
/// all pixels, peak value 1: 10 * log10(1 / MSE). Alpha is ignored.
/// Identical images (MSE exactly 0) give +infinity (std::numeric_limits<double>::infinity());
/// callers must cope with that, e.g. pass the value through finiteForJson() before writing JSON.
/// Empty images give NaN.
double psnrSrgb(ImageView a, ImageView b, float exposure = 1.0f);

/// psnrSrgb() over only the pixels whose mask byte is != 0. An all-zero (or empty) mask gives NaN,
/// meaning "no such pixels", not "perfect"; identical masked pixels give +infinity.
double psnrSrgbMasked(ImageView a, ImageView b, const Mask& mask, float exposure = 1.0f);

/// JSON has no infinity: returns 999.0 for +inf (and -999.0 for -inf), any other value unchanged.
/// 999 dB is far above any real PSNR (8-bit quantisation alone caps PSNR near 59 dB), so it
/// reads unambiguously as "identical". NaN passes through (nlohmann::json writes it as null).
double finiteForJson(double value);

/// Mean structural similarity (Wang, Bovik, Sheikh, Simoncelli 2004) of the Rec. 709 luma
/// (0.2126 R' + 0.7152 G' + 0.0722 B', computed in double from the float displayValue() of each
/// channel) of the tonemapped sRGB images. Gaussian window sigma = 1.5, 11x11 (radius 5),
/// normalised to sum 1; K1 = 0.01, K2 = 0.03, L = 1 (C1 = 1e-4, C2 = 9e-4); population
/// (biased) variances, as in Wang's reference ssim.m.
///
/// Borders: the mean is taken over the *valid* window positions only (the window entirely
/// inside the image, like ssim.m's filter2(..., 'valid')), so no padding values enter the
/// result. Images narrower or shorter than 11 px: the window radius along that axis is clamped
/// to floor((extent - 1) / 2) and the truncated Gaussian renormalised, so a 4-px-wide image
/// uses a 3-tap window along x; a 1-px extent degenerates to a single tap (per-pixel SSIM).
/// Filtering is separable (11 + 11 taps per pixel), in double, with variances as
/// E[x^2] - mu^2; that cancellation costs ~1e-12 relative at worst (flat regions), far below
/// any meaningful SSIM difference.
///
/// Identical images give exactly 1.0 and ssim(a, b) == ssim(b, a) bit for bit (the library is
/// built without FMA contraction to keep this). Empty images give NaN.
double ssim(ImageView a, ImageView b, float exposure = 1.0f);

/// PSNR and SSIM of one layer (diffuse, specular, or the composite) against its reference.
struct LayerErrors {
  double psnr = 0;  ///< psnrSrgb(), dB, may be +inf
  double ssim = 0;  ///< ssim(), at most 1
};
LayerErrors layerErrors(ImageView a, ImageView b, float exposure = 1.0f);

/// Mean |a - b| over the R, G, B channels of all pixels in *linear* radiance (no exposure or
/// tonemap): a scale-dependent debugging number, unlike the display metrics. Empty -> NaN.
double meanAbsDiff(ImageView a, ImageView b);

/// Default highlight threshold for highlightMask(), linear luminance at exposure 1.
/// 0.1 is where the specular layer becomes clearly visible: after the ACES fit and sRGB encoding
/// 0.1 maps to about 0.39 of full scale, while a 0.01 sheen maps to about 0.05 and is lost
/// against the diffuse layer. Pixels above it are where a highlight-shift error would be seen.
/// For other exposures scale the threshold by 1 / exposure.
inline constexpr float kDefaultHighlightThreshold = 0.1f;

/// Highlight pixels of a specular layer: 1 where the linear Rec. 709 luminance
/// 0.2126 R + 0.7152 G + 0.0722 B > threshold, else 0. Used for "PSNR over highlight pixels".
Mask highlightMask(ImageView specular, float threshold = kDefaultHighlightThreshold);

/// Hole percentage of an output whose alpha is 1 - hole fraction: the mean of
/// (1 - clamp(alpha, 0, 1)) * 100 over all pixels. The mean (not a count of alpha < 0.5) lets
/// partially covered pixels of a 2x2 supersampled output count fractionally (alpha 0.75 ->
/// 25 % of a hole). Empty -> NaN.
double holePercent(ImageView image);
/// The same over a bare alpha channel of `count` values.
double holePercent(const float* alpha, size_t count);

/// |w-bar| statistics over masked pixels.
struct ShiftStats {
  double meanAbs = 0;  ///< mean |w-bar| * scale over the masked pixels (NaN when count == 0)
  double maxAbs = 0;   ///< max  |w-bar| * scale over the masked pixels (NaN when count == 0)
  size_t count = 0;    ///< number of masked pixels
};
/// Mean and max |w-bar| (the highlight shift, in internal-resolution pixels) over pixels whose mask
/// byte is != 0, converted to OUTPUT pixels by `scale` (1 / supersample factor, e.g. 0.5 for
/// 2x2 supersampling). Used to show the shift stays within the paper's 2 px per view.
/// `wbar` and `mask` are width * height values; a null wbar with a non-empty image throws.
ShiftStats shiftOverMask(const float* wbar, const Mask& mask, uint32_t width, uint32_t height, double scale);

/// The heat-map colour map: matplotlib's "inferno" (perceptually uniform, monotone lightness,
/// readable in greyscale), as its 11 published sRGB samples at t = 0, 0.1, ..., 1
/// (#000004 ... #fcffa4), linearly interpolated. Returns sRGB-encoded RGB in [0,1];
/// t is clamped to [0,1].
std::array<float, 3> heatColour(float t);

/// Error heat map: per pixel the max over R, G, B of |displayValue(a) - displayValue(b)|,
/// divided by maxError, clamped to [0,1] and coloured with heatColour(). Zero error is
/// heatColour(0) (near black), errors >= maxError are heatColour(1) (pale yellow).
/// Returns a 3-channel display-referred image, ready for engine::writePngDirect.
engine::FloatImage errorHeatMap(ImageView a, ImageView b, float exposure = 1.0f, float maxError = 0.1f);

}  // namespace luster::metrics
