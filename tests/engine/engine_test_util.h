// Shared helpers for the engine tests: one G-buffer render with readback of all four targets,
// decoded to floats (the validated device comes from tests/support).
#pragma once

#include <gtest/gtest.h>

#include "gbuffer/gbuffer.h"
#include "io/image_io.h"
#include "validated_device.h"
#include "vk/device.h"

#include <string>
#include <vector>

namespace luster::test {

/// Rounding steps of the engine's float formats, relative to the value, one ulp (not half: covers a
/// conversion that truncates instead of rounding): B10G11R11 per channel (6 mantissa bits for R and
/// G, 5 for B) and RGBA16F (10 bits); kSmallFloatFloor, the absolute floor below which denormals
/// round (B10G11R11's denormal ulp 2^-20 ~ 1e-6, half's 2^-24).
constexpr double kB10G11R11Ulp[3] = {1.0 / 64, 1.0 / 64, 1.0 / 32};
constexpr double kRgba16fUlp = 1.0 / 2048;
constexpr double kSmallFloatFloor = 2e-6;

struct GBufferImages {
  engine::FloatImage depth, normal, diffuse, specular;  // RGBA floats; depth in .r, normal decoded xyz
};

/// Records one view into `targets` (the lean variant without the roughness target when
/// `writeRoughness` is false), submits, reads every target but roughness back and decodes it.
inline bool renderAndRead(engine::Device& dev, engine::GBufferPass& pass, engine::GBufferTargets& targets,
                          const engine::ViewParams& view, GBufferImages& out, bool writeRoughness = true) {
  if (dev.submitAndWait([&](VkCommandBuffer cmd) { pass.record(cmd, targets, view, writeRoughness); }) < 0.0)
    return false;
  std::string err;
  const VkImageLayout layout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
  struct Item {
    const engine::Image* image;
    engine::FloatImage* out;
  } items[4] = {{&targets.depth, &out.depth},
                {&targets.normal, &out.normal},
                {&targets.diffuse, &out.diffuse},
                {&targets.specular, &out.specular}};
  for (auto& it : items) {
    std::vector<uint8_t> bytes;
    if (!engine::readbackImage(dev, *it.image, layout, bytes)) return false;
    if (!engine::decodeToRgba(it.image->format, it.image->width, it.image->height, bytes, *it.out, err)) {
      ADD_FAILURE() << err;
      return false;
    }
  }
  return true;
}

}  // namespace luster::test
