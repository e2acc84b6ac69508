// Fuzz target: the image loaders of luster-convert (luster::convert::readImageFile: PNG 8/16-bit
// through stb_image, OpenEXR through tinyexr, chosen by magic bytes) on bytes written to a file
// in a private temporary folder. An accepted image must be within the documented limits, have
// 1..4 channels, exactly width * height * channels samples, all finite.
#include "fuzz_common.h"
#include "inputs.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = luster::fuzz::writeInput("images", "image", data, size);
  luster::convert::LoadedImage im;
  std::string error;
  const bool ok = luster::convert::readImageFile("fuzz", path, im, error);
  luster::fuzz::countResult(ok, error);
  if (ok) {
    const auto& i = im.image;
    LUSTER_FUZZ_CHECK(i.width >= 1 && i.height >= 1);
    LUSTER_FUZZ_CHECK(i.width <= luster::convert::kMaxImageSide && i.height <= luster::convert::kMaxImageSide);
    LUSTER_FUZZ_CHECK(uint64_t(i.width) * i.height <= luster::convert::kMaxImagePixels);
    LUSTER_FUZZ_CHECK(i.channels >= 1 && i.channels <= 4);
    LUSTER_FUZZ_CHECK(i.pixels.size() == size_t(i.width) * i.height * i.channels);
    LUSTER_FUZZ_CHECK(im.png ? (im.bitDepth == 8 || im.bitDepth == 16) : im.bitDepth == 32);
    for (float v : i.pixels) LUSTER_FUZZ_CHECK(std::isfinite(v));
  } else {
    LUSTER_FUZZ_CHECK(!error.empty());
  }
  return 0;
}
