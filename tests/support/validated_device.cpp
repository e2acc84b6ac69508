#include "validated_device.h"

#include <string>

namespace luster::test {

std::unique_ptr<engine::Device> makeValidatedDevice(engine::DevicePreference preference) {
  engine::DeviceOptions o;
  o.preference = preference;
  o.validation = true;
  o.requireValidation = true;
  std::string err;
  std::unique_ptr<engine::Device> dev = engine::Device::create(o, err);
  if (!dev) ADD_FAILURE() << "no validated Vulkan device: " << err;
  return dev;
}

void expectNoValidationErrors(const engine::Device& device, uint32_t first) {
  EXPECT_EQ(device.validationErrorCount(), first) << "validation errors during the test";
  const auto& all = device.validationErrors();
  for (size_t i = first; i < all.size(); ++i) ADD_FAILURE() << all[i];
}

void ValidatedDeviceTest::SetUp() {
  dev = makeValidatedDevice(devicePreference());
  ASSERT_TRUE(dev);
}

void ValidatedDeviceTest::TearDown() {
  if (!dev) return;
  vkDeviceWaitIdle(dev->device());
  expectNoValidationErrors(*dev);
  dev.reset();
}

}  // namespace luster::test
