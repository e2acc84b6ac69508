// Fuzz target: luster-convert's multi-layer OpenEXR reader (luster::convert::readLayersExr: Blender
// pass names, combined into diffuse, specular, depth and normals) on bytes written to a file in a
// private temporary folder. Whatever it accepts must be within the image limits, give the four
// inputs the same size with the documented channel counts, and be finite except for +inf depth
// (sky), which docs/convert.md allows.
#include "fuzz_common.h"
#include "layers.h"

namespace {

void checkSameSize(const luster::convert::LoadedImage& a, const luster::convert::LoadedImage& b, uint32_t channels) {
  LUSTER_FUZZ_CHECK(b.image.width == a.image.width && b.image.height == a.image.height);
  LUSTER_FUZZ_CHECK(b.image.channels == channels);
  LUSTER_FUZZ_CHECK(b.image.pixels.size() == size_t(b.image.width) * b.image.height * channels);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = luster::fuzz::writeInput("layers", "layers.exr", data, size);
  luster::convert::LayerInputs in;
  std::string error;
  const bool ok = luster::convert::readLayersExr(path, in, error);
  luster::fuzz::countResult(ok, error);
  if (!ok) {
    LUSTER_FUZZ_CHECK(!error.empty());
    return 0;
  }
  const auto& d = in.diffuse.image;
  LUSTER_FUZZ_CHECK(d.width >= 1 && d.height >= 1);
  LUSTER_FUZZ_CHECK(d.width <= luster::convert::kMaxImageSide && d.height <= luster::convert::kMaxImageSide);
  LUSTER_FUZZ_CHECK(uint64_t(d.width) * d.height <= luster::convert::kMaxImagePixels);
  checkSameSize(in.diffuse, in.diffuse, 3);
  checkSameSize(in.diffuse, in.specular, 3);
  checkSameSize(in.diffuse, in.depth, 1);
  if (!in.normals.image.pixels.empty()) checkSameSize(in.diffuse, in.normals, 3);
  for (float v : in.diffuse.image.pixels) LUSTER_FUZZ_CHECK(std::isfinite(v));
  for (float v : in.specular.image.pixels) LUSTER_FUZZ_CHECK(std::isfinite(v));
  for (float v : in.normals.image.pixels) LUSTER_FUZZ_CHECK(std::isfinite(v));
  for (float v : in.depth.image.pixels) LUSTER_FUZZ_CHECK(!std::isnan(v) && !(std::isinf(v) && v < 0.0f));
  if (in.headerCamera)
    for (float m : in.headerCamera->worldToView) LUSTER_FUZZ_CHECK(std::isfinite(m));
  return 0;
}
