// Test support: a Vulkan device with the Khronos validation layer (synchronization validation
// included, the layer required) and the check that fails a test on any validation error message.
#pragma once

#include "vk/device.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <memory>

namespace luster::test {

/// A device of `preference` (default lavapipe) with validation required. On failure: nullptr,
/// and the current test fails with the reason (callers ASSERT_TRUE on the result).
std::unique_ptr<engine::Device> makeValidatedDevice(
    engine::DevicePreference preference = engine::DevicePreference::Cpu);

/// Fails the current test with every validation error `device` reported from the first-th on.
void expectNoValidationErrors(const engine::Device& device, uint32_t first = 0);

/// A fixture that gives each test a fresh validated device in `dev` and, in TearDown, fails the
/// test on any validation error. Derived fixtures call SetUp() first and TearDown() last, after
/// destroying what they made on the device.
class ValidatedDeviceTest : public ::testing::Test {
 protected:
  void SetUp() override;
  void TearDown() override;
  /// Which device the fixture makes (lavapipe unless a suite overrides it).
  virtual engine::DevicePreference devicePreference() const { return engine::DevicePreference::Cpu; }

  std::unique_ptr<engine::Device> dev;
};

}  // namespace luster::test
