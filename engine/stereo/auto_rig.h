// Luster engine: the automatic stereo rig (docs/stereo.md).
//
// From the visible depth range of the cyclopean frame, the image width, the horizontal field of
// view and a comfort budget, solveRig() picks the zero-parallax distance z_c (the screen plane on
// the subject) and the largest interaxial b that keeps the crossed (near) and the uncrossed (far,
// up to infinity where the sky shows) screen parallax within the budget. RigSmoother filters the
// per-frame targets (exponential in log space with a rate limit) so the rig does not pump.
// Everything here is pure (no Vulkan) and scale-free: scaling every depth by k scales b and z_c by
// k and leaves every pixel disparity unchanged.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace luster::engine {

/// How the rig is chosen: from the frame (Auto) or as given (Manual: the StereoRig's own numbers).
enum class RigMode { Auto, Manual };

/// The comfort budget of the automatic rig: the largest screen parallax between the two eyes
/// (left-eye position minus right-eye position, both eyes together), in percent of the image width.
struct ComfortBudget {
  float crossedPercent = 2.0f;    ///< in front of the screen plane (near geometry); (0, 10]
  float uncrossedPercent = 1.0f;  ///< behind it, up to infinity (far geometry, sky); (0, 10]
};
inline constexpr float kMaxComfortPercent = 10.0f;

/// Empty when the budget is valid, else a sentence naming the bad value, e.g.
/// "the crossed comfort budget (--comfort-crossed) must be in (0, 10] % of the image width, not 12".
std::string validateBudget(const ComfortBudget& budget);

/// The visible depth range of one frame, view-space distances (scene units).
struct DepthRange {
  bool valid = false;  ///< false: no geometry was seen (all sky): the rig keeps its values
  float nearZ = 0.0f;  ///< a low percentile (kRangePercentile) of the distance of non-sky samples
  float subjectZ = 0;  ///< the median distance of the non-sky samples of the central region
  float farZ = 0.0f;   ///< a high percentile of the distance, or +infinity where the sky shows
  float skyFraction = 0;
  float nearestZ = 0;   ///< the extremes of the samples (no percentile): what the budget check reports
  float farthestZ = 0;  ///< +infinity when any sample is sky
};

/// The tail left out at each end of the depth range (robust against a few stray pixels).
inline constexpr float kRangePercentile = 0.01f;
/// The sky counts as visible (far = infinity) when more than this fraction of samples is sky.
inline constexpr float kSkyFraction = 0.01f;
/// The central region whose median is the subject: the middle half of the image in x and y.
inline constexpr float kCentralRegion = 0.5f;

/// Reversed-Z depth samples of one frame (depth = znear / distance, 0 = sky): `width` samples per
/// row, row-major, `rows` rows spread evenly over the image.
struct DepthSamples {
  uint32_t width = 0, rows = 0;
  std::vector<float> depth;
  /// Empty, or one byte per depth sample: nonzero leaves the sample out of the measurement (it
  /// counts neither as geometry nor as sky). The first-person layer's pixels, which have a rig
  /// of their own, are left out this way.
  std::vector<uint8_t> excluded;
};

/// The frame's depth range from its samples (znear: the projection's near plane). Every
/// `columnStride`-th sample of a row is used.
DepthRange measureDepthRange(const DepthSamples& samples, float znear, uint32_t columnStride = 2);

/// The rig values the automatic rig sets (the rest of StereoRig stays as given).
struct RigValues {
  float interaxial = 0.065f;
  float zeroParallax = 3.0f;
};

/// The interaxial is never larger than this multiple of z_c (a scene with no depth, e.g. one
/// plane, would otherwise take any b: its disparities are all zero).
inline constexpr float kMaxInteraxialOverZc = 0.1f;

/// The rig for `range` (valid) seen with horizontal field of view `hfov` (radians):
///   z_c = clamp(subjectZ, nearZ, farZ),  b = fitInteraxial(range, z_c, hfov, budget).
RigValues solveRig(const DepthRange& range, float hfov, const ComfortBudget& budget);

/// The largest interaxial within the budget for screen plane z_c, t = tan(hfov / 2) (f_px = W / (2 t)):
///   b = min( 2 t C / (1/nearZ - 1/z_c),  2 t U / (1/z_c - 1/farZ),  kMaxInteraxialOverZc z_c )
/// with C, U the budget as fractions of the width (a term whose denominator is <= 0 drops out), so
/// that the parallax f_px b (1/z - 1/z_c) stays within +C W at nearZ and -U W at farZ.
float fitInteraxial(const DepthRange& range, float zc, float hfov, const ComfortBudget& budget);

/// Screen parallax between the eyes of a point at distance z, pixels: f_px b (1/z - 1/z_c);
/// > 0 crossed (in front of the screen), < 0 uncrossed. z = +infinity gives -f_px b / z_c.
float parallaxPx(const RigValues& rig, float z, float focalPx);

/// Temporal filter of the rig. Each frame z_c moves towards the frame's solution in log space by
/// `rate` of the remaining distance, at most `maxLogStep` (a step converges monotonically, without
/// overshoot, at most a factor e^maxLogStep per frame). The interaxial is then refitted to the
/// frame's range at that z_c (fitInteraxial): where the fit is smaller it is taken at once (the
/// budget holds on every measured frame: comfort first), where it is larger b grows towards it
/// at the same rate and limit (so a scene that opens up does not make the depth pump).
class RigSmoother {
 public:
  float rate = 0.25f;          ///< in (0, 1]
  float maxLogStep = 0.0953f;  ///< ln 1.1: at most 10 % per frame
  /// The first call (after reset) takes the frame's solution as it is.
  RigValues step(const DepthRange& range, float hfov, const ComfortBudget& budget);
  /// Starts from `values` (e.g. the manual rig when switching to auto).
  void start(const RigValues& values) {
    primed_ = true, current_ = values, havePrevious_ = false, approaching_ = false;
  }
  void reset() { primed_ = false, havePrevious_ = false, approaching_ = false; }
  bool primed() const { return primed_; }
  const RigValues& current() const { return current_; }

 private:
  bool primed_ = false;
  RigValues current_;
  // The trend of the near end (1 / nearZ) over the last two measurements (see step()).
  float previousQ_ = 0.0f;
  bool havePrevious_ = false, approaching_ = false;
};

}  // namespace luster::engine
