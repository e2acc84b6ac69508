// Luster engine: runs luster::passes on a CPU-side frame (upload, dispatch, read back).
//
// Used by the tests (GPU against the CPU reference), luster-convert (files in, stereo out) and
// anything else that holds a frame in memory rather than in G-buffer images. Inputs are uploaded
// as exact float formats (R32 depth, RGBA32F normals and colours), so the GPU sees the same
// numbers the CPU reference does.
#pragma once

#include "vk/device.h"

#include <luster/passes.h>
#include <luster/reference.h>

#include <memory>
#include <string>
#include <vector>

namespace luster::engine {

/// What one GPU run produced, read back to the host.
struct GpuFrameResult {
  uint32_t width = 0, height = 0;               ///< output size (W x H)
  std::vector<std::vector<cpu::Vec4>> outputs;  ///< one per output image of the form, RGBA32F
  std::vector<uint32_t> outputWidths, outputHeights;
  std::vector<float> debug;                  ///< LUSTER_DEBUG_PLANES planes of W_in * H_in, if requested
  std::vector<float> depthLeft, depthRight;  ///< W x H per-eye depth outputs (runners made with depthOutputs)
  Statistics statistics{};
  double submitMs = 0.0;     ///< wall time of submit + wait of the dispatch (median of repeats)
  double gpuMs = 0.0;        ///< the library's timestamps, first to last (median of repeats)
  double gpuPassMs[3] = {};  ///< prepare, warpmap + tiles, reproject (medians)
  double cpuMs = 0.0;        ///< process CPU time during submit + wait (median): on lavapipe
                             ///< the work itself, much less sensitive to a busy machine
};

/// A context description for in-memory frames at exact float formats (R32 depth, RGBA32F XyzSigned
/// normals, RGBA32F colour and outputs): what FrameRunner uses, and what tests that drive the
/// library directly start from.
ContextDesc exactFloatContextDesc(const Device& device, uint32_t maxWidth, uint32_t maxHeight);

/// Copies what a dispatch takes from the CPU reference's settings (projection, depth convention,
/// stereo parameters, mode, search steps, specular mode; not the guard band, which sizes the
/// outputs: FrameRunner::run sets it) into `d`, so that the GPU runs exactly the
/// settings the reference does. `d` points at `s.constraints`: `s` must outlive the dispatch.
void applyReferenceSettings(const cpu::Settings& s, DispatchDesc& d);

/// The context choices a FrameRunner can be made with (the rest is exactFloatContextDesc's).
struct FrameRunnerOptions {
  /// The context declares R32_SFLOAT per-eye depth outputs and every run reads them back
  /// (GpuFrameResult::depthLeft / depthRight).
  bool depthOutputs = false;
  /// ContextDesc::preparePixelsPerInvocation (0: the library's choice for the device).
  uint32_t preparePixelsPerInvocation = 0;
};

class FrameRunner {
 public:
  /// Creates a pass context for inputs up to maxWidth x maxHeight. nullptr + error on failure.
  static std::unique_ptr<FrameRunner> create(Device& device, uint32_t maxWidth, uint32_t maxHeight,
                                             float maxDisparityPx, std::string& error,
                                             const FrameRunnerOptions& options = {});
  ~FrameRunner();

  /// Uploads `frame`, records one dispatch with `settings` and the given form and encoding, reads
  /// everything back. Returns the library's result (and its message in `error`).
  /// `repeats` > 1 submits the same dispatch that many times (uploads once) and reports the median
  /// wall time in GpuFrameResult::submitMs and the median GPU time from the library's timestamps.
  Result run(const cpu::Frame& frame, const cpu::Settings& settings, OutputForm form, OutputEncoding encoding,
             float exposure, bool debugMaps, GpuFrameResult& out, std::string& error, int repeats = 1);

  Context* context() const { return context_; }

 private:
  FrameRunner(Device& device) : device_(device) {}
  Device& device_;
  Context* context_ = nullptr;
  bool depthOutputs_ = false;
  std::string lastMessage_;
  static void onMessage(Result r, const char* message, void* user);
};

}  // namespace luster::engine
