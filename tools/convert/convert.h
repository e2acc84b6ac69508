// luster-convert: runs one prepared set (GPU library through FrameRunner, or the CPU reference)
// and writes its outputs; the single-set and batch drivers used by main().
#pragma once

#include "inputs.h"
#include "options.h"

#include <stereo/frame_runner.h>
#include <vk/device.h>

#include <memory>
#include <string>
#include <vector>

namespace luster::convert {

/// Names of the --dump maps, in the order of RunResult::maps (file = name + ".exr").
extern const char* const kMapNames[8];

struct RunResult {
  uint32_t width = 0, height = 0;
  std::vector<cpu::Vec4> left, right;    ///< linear composite D + S, alpha = 1 - hole fraction
  std::vector<std::vector<float>> maps;  ///< 8 planes (kMapNames) when requested, W x H
  double ms = 0.0;                       ///< time of the run (upload + dispatch + readback, or the CPU run)
  /// Percentage of eye pixels that are disocclusion holes (mean of 1 - alpha over both eyes).
  double holePercent() const;
};

/// Runs sets one after another on the CPU reference or on a Vulkan device (created on first use
/// unless one is handed in; the pass context grows to the largest set seen).
class Runner {
 public:
  explicit Runner(bool cpu, engine::Device* device = nullptr) : cpu_(cpu), device_(device) {}
  bool run(const PreparedSet& set, bool maps, RunResult& out, std::string& error);
  /// "CPU reference" or the Vulkan device's name (after the first GPU run).
  std::string deviceName() const;

 private:
  bool cpu_;
  engine::Device* device_;
  std::unique_ptr<engine::Device> owned_;
  std::unique_ptr<engine::FrameRunner> runner_;
  uint32_t runnerW_ = 0, runnerH_ = 0;
  std::string deviceError_;
};

/// The names of the files one set writes into its folder (formats named after `stem` with
/// --player-names), in the order writeOutputs writes them.
std::vector<std::string> outputFileNames(const Options& o, const std::string& stem);

/// Writes left/right .exr and .png, sbs.png, anaglyph.png, the maps with --dump and the --formats
/// files into `dir`, creating it. Every file is written atomically (tmp + rename).
bool writeOutputs(const std::string& dir, const RunResult& r, const Options& o, const std::string& stem,
                  std::string& error);

/// What converting one set gave (for the progress line, the summary and --report).
struct SetOutcome {
  bool ok = false;
  std::string error;                  ///< why it failed
  std::string description;            ///< size, focal length, rig, largest disparity
  double ms = 0.0;                    ///< the whole set: reading, running and writing
  float largestDisparityPx = 0.0f;    ///< over the image (Camera::maxAbsDisparityPx)
  double holePercent = 0.0;           ///< RunResult::holePercent
  std::vector<std::string> warnings;  ///< PreparedSet::warnings
};

/// Reads and validates `in`, runs it and writes its outputs into `outDir` (formats named after
/// `stem` with --player-names). Nothing is written unless the set was valid and ran.
SetOutcome convertSet(const Options& o, const std::vector<Constraint>& constraints, const InputSet& in,
                      const std::string& outDir, const std::string& stem, Runner& runner);

/// One set from o.diffuse etc. Returns the exit status (0, or 1 after printing the reason).
int runSingle(const Options& o, const std::vector<Constraint>& constraints, Runner& runner);
/// --batch: one line per set, a progress line each, a summary; 1 when any set failed.
int runBatch(const Options& o, const std::vector<Constraint>& constraints, Runner& runner);

}  // namespace luster::convert
