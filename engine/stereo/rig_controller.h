// Luster engine: the automatic stereo rig of a program (docs/stereo.md).
//
// Each frame, after StereoRenderer::record, record() copies kProbeRows evenly spread rows of the
// frame's depth target (StereoRenderer::lastDepth) into a host-visible buffer in the same command
// buffer; after that frame's fence, update() measures the depth range (measureDepthRange), solves
// the rig (solveRig) and steps the smoother, so the rig of frame k+1 comes from the depth of
// frame k. In Manual mode nothing is recorded and rig() is the manual rig.
#pragma once

#include "stereo.h"
#include "stereo/auto_rig.h"
#include "vk/device.h"

#include <memory>
#include <string>
#include <vector>

namespace luster::engine {

/// The rows of depth the measurement copies (a row costs W x 4 bytes of transfer).
inline constexpr uint32_t kProbeRows = 64;

/// The state of the automatic rig, for reports and the viewer panel.
struct RigState {
  RigMode mode = RigMode::Auto;
  ComfortBudget budget;
  RigValues values;  ///< the rig in use (the manual one in Manual mode)
  DepthRange range;  ///< the last measurement (valid = false before the first)
  RigValues target;  ///< the unsmoothed solution of the last measurement
};

class RigController {
 public:
  /// `manual`: the rig of Manual mode and the starting rig of Auto mode; its microdisparity
  /// settings are always kept. maxDepthWidth: the widest depth target record() will see.
  static std::unique_ptr<RigController> create(Device& device, uint32_t maxDepthWidth, RigMode mode,
                                               const ComfortBudget& budget, const StereoRig& manual,
                                               std::string& error);
  ~RigController();
  RigController(const RigController&) = delete;
  RigController& operator=(const RigController&) = delete;

  /// Records the depth copy (depth in SHADER_READ_ONLY_OPTIMAL, left so; its writes visible to
  /// transfer reads, as GBufferPass leaves them). No-op in Manual mode or for a null depth.
  /// `firstPersonMask` (optional, R8, the depth's size, same layout rules): its marked pixels are
  /// left out of the measurement, since the first-person layer has its own rig. `middleColumns`
  /// (0: all): only the middle ones are measured. With a guard band the depth is the wider centre
  /// view's (s (W + 2G) columns) and the rig is for what the eyes show, its middle s W; a depth no
  /// wider than that is measured whole. maxDepthWidth bounds the columns measured.
  void record(VkCommandBuffer cmd, const Image* depth, const Image* firstPersonMask = nullptr,
              uint32_t middleColumns = 0);
  /// After the fence of the frame record() went into: measures that frame (znear: its near
  /// plane; hfov: the horizontal field of view, radians) and steps the smoother. Returns false
  /// when nothing new was measured (Manual, nothing recorded, or no geometry seen): the rig stays.
  bool update(float znear, float hfov);
  /// The rig of the next frame: the manual rig with interaxial and z_c replaced in Auto mode.
  StereoRig rig() const;
  const RigState& state() const { return state_; }

  /// Switches mode. Auto -> Manual keeps the current values as the manual rig (no jump);
  /// Manual -> Auto starts the smoother from the manual values.
  void setMode(RigMode mode);
  /// Sets the manual rig (Manual mode's values; microdisparity settings in both modes).
  void setManual(const StereoRig& manual);
  /// Measures a frame without a smoother step and makes its solution the current rig (the
  /// priming of frame 0, whose rig cannot come from an earlier frame).
  bool prime(float znear, float hfov);

 private:
  RigController() = default;
  bool measure(float znear, float hfov);
  Device* device_ = nullptr;
  Buffer buffer_{};
  Buffer maskBuffer_{};  ///< the first-person mask's rows (R8), when record() was given one
  bool maskRecorded_ = false;
  uint32_t maxWidth_ = 0;
  DepthSamples pending_;  ///< the layout of the last recorded copy (width, rows)
  bool recorded_ = false;
  StereoRig manual_;
  RigSmoother smoother_;
  RigState state_;
};

/// The horizontal field of view of a W x H view with vertical field of view yfov (radians).
float horizontalFov(float yfov, uint32_t width, uint32_t height);

/// The rig flags of a program (--rig, --comfort-crossed, --comfort-uncrossed, and whether
/// --interaxial or --zero-parallax was given), resolved by resolveRigOptions.
struct RigOptions {
  RigMode mode = RigMode::Auto;
  ComfortBudget budget;
  bool modeGiven = false;    ///< --rig was on the command line
  bool manualGiven = false;  ///< --interaxial or --zero-parallax was
  bool budgetGiven = false;  ///< a --comfort-* flag was
};

/// --interaxial / --zero-parallax imply --rig manual. Refused, with a sentence naming the flags:
/// them together with an explicit --rig auto, a --comfort-* flag with the manual rig, and a
/// budget out of (0, kMaxComfortPercent].
bool resolveRigOptions(RigOptions& options, std::string& error);

/// Parses a --rig value ("auto" or "manual"); false for anything else.
bool parseRigMode(const std::string& text, RigMode& out);
const char* rigModeName(RigMode mode);

/// One frame's rig and the screen parallax it gave, percent of the image width (for reports):
/// at the measured 1 % / 99 % depths (what the budget bounds) and at the nearest / farthest sample.
struct RigFrameRecord {
  RigValues rig;
  DepthRange range;
  float crossedPercent = 0, uncrossedPercent = 0, maxCrossedPercent = 0, maxUncrossedPercent = 0;
};
/// The record of a frame rendered with `used` whose depth measured `measured`.
RigFrameRecord frameRecord(const RigValues& used, const DepthRange& measured, uint32_t width, float hfov);
/// The rig of a run as a JSON object (mode, budget, the range of the values, the worst parallax,
/// one entry per frame; a far distance at infinity is null), each line after the first prefixed
/// with `indent`.
std::string rigJson(const RigOptions& options, const std::vector<RigFrameRecord>& frames, const std::string& indent);
/// One line: mode, budget, the range of the values and the worst parallax over `frames`.
std::string rigSummary(const RigOptions& options, const std::vector<RigFrameRecord>& frames);

}  // namespace luster::engine
