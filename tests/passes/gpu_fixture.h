// A shared validated Vulkan device for the GPU pass tests. The Khronos validation layer runs with
// synchronization validation; any error message during a test fails it.
#pragma once

#include "stereo/frame_runner.h"
#include "vk/device.h"

#include <gtest/gtest.h>

#include <initializer_list>
#include <memory>
#include <utility>
#include <vector>

namespace luster::test {

class GpuTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite();
  static void TearDownTestSuite();
  void SetUp() override;
  void TearDown() override;

  /// A runner with a context for inputs up to 512 x 512 (maxDisparityPx 128).
  engine::FrameRunner& runner();

  /// The CPU reference (maps and images) and the GPU pass (Layers, linear, exposure 1, with debug
  /// maps) of the same frame and settings; either failing is a fatal test failure.
  void runCpuAndGpu(const cpu::Frame& frame, const cpu::Settings& s, cpu::Maps& maps, cpu::StereoResult& ref,
                    engine::GpuFrameResult& gpu);

  static std::unique_ptr<engine::Device> device_;
  static std::unique_ptr<engine::FrameRunner> runner_;
  static std::string error_;
  uint32_t errorsBefore_ = 0;
};

/// A GPU run's four Layers outputs (diffuse L, diffuse R, specular L, specular R) against the CPU
/// reference's: each at least 50 dB (psnrSrgb: the GPU = CPU bar of the pass tests).
void expectLayersMatchCpu(const engine::GpuFrameResult& gpu, const cpu::StereoResult& ref);

/// Each GPU debug plane against its CPU map (W x H input pixels): the largest difference at most
/// `tolerance` (the pass tests use 1e-4: the same fp32 formulas, sqrt within an ulp).
void expectDebugPlanesMatch(const engine::GpuFrameResult& gpu,
                            std::initializer_list<std::pair<DebugPlane, const std::vector<float>*>> planes, uint32_t W,
                            uint32_t H, float tolerance);

}  // namespace luster::test
