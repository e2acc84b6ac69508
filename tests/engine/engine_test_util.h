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
