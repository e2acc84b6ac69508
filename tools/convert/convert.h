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

/// Writes left/right .exr and .png, sbs.png, anaglyph.png (and the maps with `dump`) into `dir`,
/// creating it. Every file is written atomically (tmp + rename).
bool writeOutputs(const std::string& dir, const RunResult& r, float exposure, bool dump, bool previews,
                  std::string& error);

/// One set from o.diffuse etc. Returns the exit status (0, or 1 after printing the reason).
int runSingle(const Options& o, const std::vector<Constraint>& constraints, Runner& runner);
/// --batch: one line per set, a progress line each, a summary; 1 when any set failed.
int runBatch(const Options& o, const std::vector<Constraint>& constraints, Runner& runner);

}  // namespace luster::convert
