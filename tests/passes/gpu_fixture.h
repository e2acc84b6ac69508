// A shared validated Vulkan device for the GPU pass tests. The Khronos validation layer runs with
// synchronization validation; any error message during a test fails it.
#pragma once

#include "stereo/frame_runner.h"
#include "vk/device.h"

#include <gtest/gtest.h>

#include <memory>

namespace luster::test {

class GpuTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite();
  static void TearDownTestSuite();
  void SetUp() override;
  void TearDown() override;

  /// A runner with a context for inputs up to 512 x 512 (maxDisparityPx 128).
  engine::FrameRunner& runner();

  static std::unique_ptr<engine::Device> device_;
  static std::unique_ptr<engine::FrameRunner> runner_;
  static std::string error_;
  uint32_t errorsBefore_ = 0;
};

/// A GPU run's four Layers outputs (diffuse L, diffuse R, specular L, specular R) against the CPU
/// reference's: each at least 50 dB (psnrSrgb: the GPU = CPU bar of the pass tests).
void expectLayersMatchCpu(const engine::GpuFrameResult& gpu, const cpu::StereoResult& ref);

}  // namespace luster::test
