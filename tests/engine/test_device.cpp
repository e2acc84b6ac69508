// Device creation on lavapipe with validation, and the clear-message paths.
#include <gtest/gtest.h>

#include <cstdlib>

#include "validated_device.h"
#include "vk/device.h"

using namespace luster::engine;
using luster::test::expectNoValidationErrors;
using luster::test::makeValidatedDevice;

TEST(EngineDevice, CreatesLavapipeWithValidation) {
  auto dev = makeValidatedDevice();
  ASSERT_TRUE(dev);
  EXPECT_TRUE(dev->isCpu());
  EXPECT_NE(dev->name().find("llvmpipe"), std::string::npos) << dev->name();
  EXPECT_GE(dev->properties().apiVersion, VK_API_VERSION_1_3);
  // An empty submit works and returns a non-negative wall time.
  EXPECT_GE(dev->submitAndWait([](VkCommandBuffer) {}), 0.0);
  expectNoValidationErrors(*dev);
}

TEST(EngineDevice, EnvironmentSelectsCpu) {
  setenv("LUSTER_DEVICE", "cpu", 1);
  std::string err;
  auto dev = Device::create(DeviceOptions{}, err);
  unsetenv("LUSTER_DEVICE");
  ASSERT_TRUE(dev) << err;
  EXPECT_TRUE(dev->isCpu());
}

TEST(EngineDevice, BadEnvironmentValueIsAClearError) {
  setenv("LUSTER_DEVICE", "tpu", 1);
  std::string err;
  auto dev = Device::create(DeviceOptions{}, err);
  unsetenv("LUSTER_DEVICE");
  EXPECT_FALSE(dev);
  EXPECT_NE(err.find("LUSTER_DEVICE"), std::string::npos) << err;
}

TEST(EngineDevice, UnmetGpuPreferenceIsAClearError) {
  DeviceOptions o;
  o.preference = DevicePreference::Gpu;
  std::string err;
  auto dev = Device::create(o, err);
  if (dev && !dev->isCpu()) GTEST_SKIP() << "this machine has a GPU: " << dev->name();
  EXPECT_FALSE(dev);
  EXPECT_NE(err.find("GPU"), std::string::npos) << err;
  EXPECT_NE(err.find("devices seen"), std::string::npos) << err;
}

TEST(EngineDevice, BufferAndImageRoundTrip) {
  auto dev = makeValidatedDevice();
  ASSERT_TRUE(dev);
  {
    // Upload RGBA8 with 3 mips (exercises the blit chain), read mip 0 back.
    const uint32_t w = 8, h = 4;
    std::vector<uint8_t> texels(w * h * 4);
    for (size_t i = 0; i < texels.size(); ++i) texels[i] = uint8_t(i * 7);
    Image img =
        createImage(*dev, w, h, VK_FORMAT_R8G8B8A8_UNORM,
                    VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT, 3);
    ASSERT_TRUE(img.image);
    ASSERT_TRUE(uploadImage(*dev, img, texels.data(), texels.size()));
    std::vector<uint8_t> back;
    ASSERT_TRUE(readbackImage(*dev, img, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, back));
    EXPECT_EQ(back, texels);
    destroyImage(*dev, img);

    std::vector<float> values = {1.0f, 2.0f, 3.0f, 4.0f};
    Buffer b = createBuffer(*dev, 16, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT, false);
    ASSERT_TRUE(b.buffer);
    EXPECT_EQ(b.mapped, nullptr);
    EXPECT_TRUE(uploadBuffer(*dev, b, values.data(), 16));
    destroyBuffer(*dev, b);
  }
  expectNoValidationErrors(*dev);
}
