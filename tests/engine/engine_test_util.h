// Shared helpers for the engine tests: a validated lavapipe device, one G-buffer render with
// readback of all four targets, decoded to floats.
#pragma once

#include <gtest/gtest.h>

#include "gbuffer/gbuffer.h"
#include "io/image_io.h"
#include "vk/device.h"

#include <memory>
#include <string>

namespace luster::engine::test {

inline std::unique_ptr<Device> makeValidatedDevice() {
  DeviceOptions o;
  o.preference = DevicePreference::Cpu;
  o.validation = true;
  o.requireValidation = true;
  std::string err;
  auto dev = Device::create(o, err);
  EXPECT_TRUE(dev) << err;
  return dev;
}

/// Fails the current test with every validation message, if there were any.
inline void expectNoValidationErrors(const Device& d) {
  EXPECT_EQ(d.validationErrorCount(), 0u);
  for (const auto& m : d.validationErrors()) ADD_FAILURE() << m;
}

struct GBufferImages {
  FloatImage depth, normal, diffuse, specular;  // RGBA floats; depth in .r, normal decoded xyz
};

/// Records one view into `targets`, submits, reads every target back and decodes it.
inline bool renderAndRead(Device& dev, GBufferPass& pass, GBufferTargets& targets, const ViewParams& view,
                          GBufferImages& out) {
  if (dev.submitAndWait([&](VkCommandBuffer cmd) { pass.record(cmd, targets, view); }) < 0.0) return false;
  std::string err;
  const VkImageLayout layout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
  struct Item { const Image* image; FloatImage* out; } items[4] = {
      {&targets.depth, &out.depth}, {&targets.normal, &out.normal},
      {&targets.diffuse, &out.diffuse}, {&targets.specular, &out.specular}};
  for (auto& it : items) {
    std::vector<uint8_t> bytes;
    if (!readbackImage(dev, *it.image, layout, bytes)) return false;
    if (!decodeToRgba(it.image->format, it.image->width, it.image->height, bytes, *it.out, err)) {
      ADD_FAILURE() << err;
      return false;
    }
  }
  return true;
}

}  // namespace luster::engine::test
