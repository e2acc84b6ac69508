// Luster engine: exrPixelsFitTheFile (exr_check.h).
#include "io/exr_check.h"

#include <cstdio>
#include <filesystem>
#include <system_error>

namespace luster::engine {

namespace {

/// A byte count that may exceed 2^64 (a corrupt header's product), as a whole decimal number.
std::string bytes(long double n) {
  char text[64];
  std::snprintf(text, sizeof(text), "%.0Lf", n);
  return text;
}

}  // namespace

bool exrPixelsFitTheFile(const std::string& path, int minX, int minY, int maxX, int maxY, const int* pixelTypes,
                         int channels, std::string& why) {
  const int64_t width = int64_t(maxX) - minX + 1, height = int64_t(maxY) - minY + 1;
  if (width < 1 || height < 1) {
    why = "declares an empty or inverted data window (" + std::to_string(width) + "x" + std::to_string(height) + ")";
    return false;
  }
  uint64_t bytesPerPixel = 0;
  for (int c = 0; c < channels; ++c) bytesPerPixel += pixelTypes[c] == 1 ? 2 : 4;  // half 2; uint, float 4
  std::error_code ec;
  const uintmax_t fileSize = std::filesystem::file_size(path, ec);
  if (ec) {
    why = "has a size that cannot be read (" + ec.message() + ")";
    return false;
  }
  // In long double: a corrupt header's 2^32 x 2^32 x 4 bytes per channel must not wrap a 64-bit product.
  const long double stored =
      static_cast<long double>(width) * static_cast<long double>(height) * static_cast<long double>(bytesPerPixel);
  if (stored > static_cast<long double>(fileSize) * static_cast<long double>(kExrMaxRatio)) {
    why = "declares " + std::to_string(width) + "x" + std::to_string(height) + " pixels of " +
          std::to_string(bytesPerPixel) + " bytes (" + bytes(stored) + " bytes), more than its " +
          std::to_string(fileSize) + " bytes can hold at " + std::to_string(kExrMaxRatio) +
          ":1, the densest EXR compression";
    return false;
  }
  return true;
}

}  // namespace luster::engine
