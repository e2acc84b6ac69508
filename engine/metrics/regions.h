// Luster engine: image regions where stereo reprojection errors are seen, from a reference eye's
// depth (CPU only), and the error metrics that use them (ghost count, temporal stability).
//
// Depth here is q = 1 / distance along the view axis (any positive scale: reversed-Z depth
// near / distance is q * near), 0 for the sky. q is affine in screen space over a plane, so a
// depth discontinuity is a jump in q that the neighbouring slopes do not explain; that keeps
// slanted floors at grazing angles out of the edge band while a 1-px rod on a wall is in it.
//
// Every mask is one byte per pixel (metrics::Mask), row-major, at the size of the images
// compared (output resolution). Size mismatches throw std::invalid_argument.
#pragma once

#include "metrics/metrics.h"

#include <cstdint>
#include <vector>

namespace luster::metrics {

/// A depth image at output resolution: per pixel the nearest (largest q) and farthest (smallest
/// q) of the s x s samples that were box-filtered into it. At s = 1 both are the pixel's depth.
struct RegionDepth {
  uint32_t width = 0, height = 0;
  std::vector<float> nearest, farthest;
};

/// Reduces a (s*W) x (s*H) depth image (q values, row-major) to W x H nearest / farthest.
/// `samples` must be s*W * s*H values; s >= 1.
RegionDepth reduceDepth(const std::vector<float>& samples, uint32_t width, uint32_t height, uint32_t s);

/// Relative size of a jump in q that counts as a depth discontinuity (3 %: a 30 cm step at 10 m).
/// A railing 15 cm in front of a wall seen along the wall is a step of about 9 %, which 10 %
/// missed; planes are kept out by the slope test (discontinuityMask), not by this ratio.
inline constexpr float kDiscontinuityRatio = 0.03f;

/// True when q jumps from a to b by more than `ratio` of the larger (one of them may be sky, 0).
bool depthJump(float a, float b, float ratio = kDiscontinuityRatio);

/// Pixels next to a depth discontinuity of `depth.nearest` (either side, along x or y): the jump
/// between neighbours p and p+1 counts when depthJump(p, p+1) and it is more than 3x the smaller
/// of the two slopes beside it (p-1 -> p, p+1 -> p+2), i.e. not the steady change across a plane.
/// A pixel whose own samples span a discontinuity (depthJump(nearest, farthest)) also counts.
Mask discontinuityMask(const RegionDepth& depth, float ratio = kDiscontinuityRatio);

/// Pixels within `radius` output px (Chebyshev distance) of a set pixel of `mask`.
Mask dilate(const Mask& mask, uint32_t width, uint32_t height, uint32_t radius);

/// The edge band: pixels within 2 output px of a depth discontinuity (dilate(discontinuityMask, 2)).
Mask edgeBandMask(const RegionDepth& depth, float ratio = kDiscontinuityRatio);

/// Thin structures: along each row, a run of pixels between two consecutive x-discontinuities
/// (as in discontinuityMask) that is at most `maxWidth` px long and nearer than the pixels on
/// both sides of it (at the image border, than the one side it has): a rod or wire, not a gap.
Mask thinMask(const RegionDepth& depth, uint32_t maxWidth = 3, float ratio = kDiscontinuityRatio);

/// The rig's disparity model, output px: a centre-view point with depth q appears in eye g
/// (+1 left, -1 right) at x = sigma + g * scale * (q - qZeroParallax)
/// (scale = f_px * b / 2, f_px = P[0][0] * W / 2; engine/stereo.h).
struct DisparityModel {
  float scale = 0;          ///< px per unit of q
  float qZeroParallax = 0;  ///< 1 / zero-parallax distance
  float disparity(float q) const { return scale * (q - qZeroParallax); }
};

/// Relative depth tolerance of the disocclusion test (a 2 % nearer centre surface occludes).
inline constexpr float kDisocclusionTolerance = 0.02f;

/// Disocclusions of eye g, from geometry: each eye pixel's farthest sample (the part of it most
/// likely hidden) is projected to the centre view, sigma = x - g * d(q); the pixel is disoccluded
/// when sigma falls outside the centre image or when the centre depth at the pixels around
/// sigma (floor and ceil, one pixel at a pixel centre) is nearer than q by more than `tolerance` (relative): no centre
/// pixel shows that surface. `centre` is the centre view's depth (q) at the same W x H.
Mask disocclusionMask(const RegionDepth& eye, const std::vector<float>& centre, const DisparityModel& model, int g,
                      float tolerance = kDisocclusionTolerance);

/// Per pixel of `count`: 1 where none of `masks` is set (the interior: none of the other regions).
Mask complementOf(const std::vector<const Mask*>& masks, size_t count);
/// Number of set pixels.
size_t maskCount(const Mask& m);

/// A ghost sits where the foreground was in the centre view: beside the silhouette, at most the
/// disparity step |d(q_fg) - d(q_bg)| away along the row; kGhostSlackPx more allows for the
/// reprojection's filter footprint and AA edge pixels. kGhostSearchPx bounds the search.
inline constexpr uint32_t kGhostSlackPx = 2;
inline constexpr uint32_t kGhostSearchPx = 64;
/// A ghost pixel's error, max over R, G, B in tonemapped sRGB.
inline constexpr float kGhostMinError = 0.1f;

/// For each pixel of the reference eye, the adjacent foreground it could be ghosted from: the
/// nearest pixel f along the row whose farthest sample is nearer than this pixel's nearest sample
/// by a depth discontinuity (so this pixel is background by depth, and f wholly foreground) and
/// that lies within the disparity step between them plus kGhostSlackPx; -1 where there is none.
/// Depends only on the reference, so it is computed once per reference eye and shared by every method.
std::vector<int32_t> ghostSources(const RegionDepth& depth, const DisparityModel& model,
                                  uint32_t slackPx = kGhostSlackPx, float ratio = kDiscontinuityRatio);

/// The display transform of every pixel (displayValue() per R, G, B; alpha kept): the metrics
/// below take display-space images so that a benchmark transforms each image once.
std::vector<Rgba> displayImage(ImageView linear, float exposure = 1.0f);

/// Per pixel, the sum over R, G, B of the squared difference of two display-space images.
std::vector<float> squaredErrorMap(ImageView displayA, ImageView displayB);
/// PSNR (dB, peak 1) over the pixels whose mask byte is set, from squaredErrorMap(); an empty
/// mask gives NaN, no error +infinity (as psnrSrgbMasked, of which this is the fast form).
double psnrOverMask(const std::vector<float>& errorMap, const Mask& mask);

/// Ghost pixels of a display-space image against the display-space reference: background pixels
/// with a ghost source (see ghostSources) whose error exceeds `minError` (max over R, G, B) and
/// whose colour is closer (Euclidean RGB) to the reference colour of that foreground pixel than
/// to the reference colour of the pixel itself.
size_t ghostCount(ImageView displayImage, ImageView displayReference, const std::vector<int32_t>& sources,
                  float minError = kGhostMinError);
/// The ghost pixels themselves (1 = counted by ghostCount with the same arguments), for images.
Mask ghostMask(ImageView displayImage, ImageView displayReference, const std::vector<int32_t>& sources,
               float minError = kGhostMinError);

/// Temporal stability of one eye over two consecutive frames (0 then 1) against the reference's
/// frames: the frame-to-frame change of each (display-space images), compared per pixel and channel.
struct TemporalError {
  double psnr = 0;              ///< 10 log10(1 / MSE(delta_image - delta_reference)), +inf if equal
  double unstableFraction = 0;  ///< pixels where max over R, G, B |delta_image - delta_ref| > threshold
};
/// Default threshold of TemporalError::unstableFraction (display space, as kGhostMinError).
inline constexpr float kTemporalThreshold = 0.1f;
/// With `mask` (one byte per pixel), over the masked pixels only (NaN for an empty mask).
TemporalError temporalError(ImageView display0, ImageView display1, ImageView reference0, ImageView reference1,
                            float threshold = kTemporalThreshold, const Mask* mask = nullptr);

/// The window (`size` x `size` px, clamped to the image) whose masked pixels carry the largest
/// summed error (squaredErrorMap()): where a crop of the worst silhouette is taken.
struct Window {
  uint32_t x = 0, y = 0, width = 0, height = 0;
};
Window worstWindow(const std::vector<float>& errorMap, const Mask& mask, uint32_t width, uint32_t height,
                   uint32_t size);

/// A crop of `window` from reference | image | error heat map (heatColour() of the max channel
/// error / 0.1), side by side, each pixel enlarged `zoom` times (nearest). Inputs are
/// display-space; the result is display-referred RGB, for engine::writePngDirect.
engine::FloatImage cropStrip(ImageView displayImage, ImageView displayReference, const Window& window, uint32_t zoom);

}  // namespace luster::metrics
