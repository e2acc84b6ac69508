// The EXR size check (io/exr_check.h) against real files at their densest: a constant image, in
// every compression tinyexr writes and reads, as float and as half. Each must be accepted by the
// check and read back whole, and its stored bytes per file byte must stay below kExrMaxRatio, the
// bound the check refuses beyond. A bound set too low would refuse valid files (a black mask, an
// unlit sky) with an error that blames the file; this is the test that catches it.
#include "test_files.h"

#include "io/exr_check.h"
#include "io/image_io.h"

#include <gtest/gtest.h>

#include <tinyexr.h>

#include <cstdio>
#include <filesystem>

using namespace luster::engine;
using namespace luster::test;

namespace {

struct Compression {
  int type;
  const char* name;
};

// tinyexr (Debian's build: PIZ on, ZFP off) writes and reads these; PXR24, B44 and DWA it reads not.
constexpr Compression kCompressions[] = {{TINYEXR_COMPRESSIONTYPE_NONE, "none"},
                                         {TINYEXR_COMPRESSIONTYPE_RLE, "RLE"},
                                         {TINYEXR_COMPRESSIONTYPE_ZIPS, "ZIPS"},
                                         {TINYEXR_COMPRESSIONTYPE_ZIP, "ZIP"},
                                         {TINYEXR_COMPRESSIONTYPE_PIZ, "PIZ"}};

/// Writes a width x height RGB image of `value` everywhere, stored as `pixelType` with `compression`.
void writeConstantExr(const std::string& path, int width, int height, float value, int pixelType, int compression) {
  const size_t n = size_t(width) * size_t(height);
  std::vector<float> plane(n, value);
  float* planes[3] = {plane.data(), plane.data(), plane.data()};  // B, G, R: tinyexr's channel order
  EXRImage image;
  InitEXRImage(&image);
  image.num_channels = 3;
  image.images = reinterpret_cast<unsigned char**>(planes);
  image.width = width;
  image.height = height;
  EXRHeader header;
  InitEXRHeader(&header);
  EXRChannelInfo channels[3] = {};
  for (int c = 0; c < 3; ++c)
    std::snprintf(channels[c].name, sizeof(channels[c].name), "%s", c == 0 ? "B" : c == 1 ? "G" : "R");
  int inputTypes[3] = {TINYEXR_PIXELTYPE_FLOAT, TINYEXR_PIXELTYPE_FLOAT, TINYEXR_PIXELTYPE_FLOAT};
  int storedTypes[3] = {pixelType, pixelType, pixelType};
  header.num_channels = 3;
  header.channels = channels;
  header.pixel_types = inputTypes;
  header.requested_pixel_types = storedTypes;
  header.compression_type = compression;
  const char* err = nullptr;
  const int rc = SaveEXRImageToFile(&image, &header, path.c_str(), &err);
  ASSERT_EQ(rc, TINYEXR_SUCCESS) << (err ? err : "tinyexr failed");
}

}  // namespace

TEST(ExrCheck, ConstantImagesInEveryCompressionFitTheBound) {
  const auto dir = freshTestDir("exr_check");
  // Wide and tall enough that ZIP's 16-scanline and PIZ's 32-scanline blocks approach deflate's
  // and Huffman's asymptotic ratios (a larger image gains under 1 % more on this one).
  const int width = 4096, height = 256;
  for (const Compression& c : kCompressions) {
    for (const int pixelType : {TINYEXR_PIXELTYPE_FLOAT, TINYEXR_PIXELTYPE_HALF}) {
      const std::string what = std::string(c.name) + (pixelType == TINYEXR_PIXELTYPE_HALF ? ", half" : ", float");
      SCOPED_TRACE(what);
      const std::string path = (dir / (std::string(c.name) + std::to_string(pixelType) + ".exr")).string();
      writeConstantExr(path, width, height, 0.5f, pixelType, c.type);
      if (HasFatalFailure()) return;
      const int types[3] = {pixelType, pixelType, pixelType};
      std::string why;
      EXPECT_TRUE(exrPixelsFitTheFile(path, 0, 0, width - 1, height - 1, types, 3, why)) << why;
      const double stored = double(width) * height * 3 * (pixelType == TINYEXR_PIXELTYPE_HALF ? 2 : 4);
      const double ratio = stored / double(std::filesystem::file_size(path));
      EXPECT_LT(ratio, double(kExrMaxRatio));
      RecordProperty(std::string("ratio_") + c.name + (pixelType == TINYEXR_PIXELTYPE_HALF ? "_half" : "_float"),
                     std::to_string(ratio));
      std::printf("  %-12s stored %.0f bytes in %ju: %.1f:1 (bound %ju:1)\n", what.c_str(), stored,
                  uintmax_t(std::filesystem::file_size(path)), ratio, uintmax_t(kExrMaxRatio));
      // And the reader that runs the check takes the file whole.
      FloatImage im;
      std::string err;
      ASSERT_TRUE(readExr(path, im, err)) << err;
      EXPECT_EQ(im.width, uint32_t(width));
      EXPECT_EQ(im.height, uint32_t(height));
      ASSERT_EQ(im.pixels.size(), size_t(width) * height * im.channels);
      EXPECT_EQ(im.pixels.front(), 0.5f);
      EXPECT_EQ(im.pixels.back(), 0.5f);
    }
  }
}
