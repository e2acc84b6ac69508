// Luster engine: the PNG chunk walk of png_check.h.
#include "io/png_check.h"

#include <algorithm>
#include <cstring>

namespace luster::engine {

namespace {

uint32_t be32(const uint8_t* p) {
  return (uint32_t(p[0]) << 24) | (uint32_t(p[1]) << 16) | (uint32_t(p[2]) << 8) | uint32_t(p[3]);
}

std::string chunkName(const uint8_t* p) {
  std::string s;
  for (int i = 0; i < 4; ++i) s += (p[i] >= 0x20 && p[i] < 0x7f) ? char(p[i]) : '?';
  return s;
}

/// Samples per pixel of a PNG colour type (0 when the type is invalid).
uint64_t samplesPerPixel(uint8_t colorType) {
  switch (colorType) {
    case 0:
      return 1;  // grey
    case 2:
      return 3;  // RGB
    case 3:
      return 1;  // palette index
    case 4:
      return 2;  // grey + alpha
    case 6:
      return 4;  // RGBA
    default:
      return 0;
  }
}

}  // namespace

bool hasPngSignature(const uint8_t* bytes, size_t size) {
  static const uint8_t signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  return bytes && size >= 8 && std::memcmp(bytes, signature, 8) == 0;
}

bool pngHeaderSize(const uint8_t* bytes, size_t size, uint32_t& width, uint32_t& height) {
  if (!bytes || size < 24 || std::memcmp(bytes + 12, "IHDR", 4) != 0) return false;
  width = be32(bytes + 16);
  height = be32(bytes + 20);
  return true;
}

bool checkPngChunks(const uint8_t* bytes, size_t size, std::string& why) {
  if (!hasPngSignature(bytes, size)) {
    why = "no PNG signature";
    return false;
  }
  size_t at = 8;
  uint64_t idataBytes = 0;
  long double leastRawBytes = 0;
  bool sawHeader = false;
  while (at < size) {
    if (size - at < 12) {
      why = "the file ends inside the chunk header at byte " + std::to_string(at);
      return false;
    }
    const uint32_t length = be32(bytes + at);
    const std::string name = chunkName(bytes + at + 4);
    const size_t follow = size - at - 8;  // the data and the 4-byte CRC must fit in these
    if (length > 0x7fffffffu || uint64_t(length) + 4 > follow) {
      why = "chunk " + name + " at byte " + std::to_string(at) + " declares " + std::to_string(length) +
            " bytes of data, but only " + std::to_string(follow) + " bytes follow its header";
      return false;
    }
    const uint8_t* data = bytes + at + 8;
    if (!sawHeader) {
      if (name != "IHDR" || length < 13) {
        why = "the first chunk is " + name + ", not a 13-byte IHDR";
        return false;
      }
      sawHeader = true;
      // The unfiltered pixel bytes alone; filter bytes and interlacing only add to it, so a
      // stream that cannot reach this much is certainly short. In long double: a corrupt IHDR's
      // 2^32 x 2^32 x 4 x 16 bits would wrap a 64-bit product to a small number.
      leastRawBytes = (static_cast<long double>(be32(data)) * be32(data + 4) * samplesPerPixel(data[9]) * data[8]) / 8;
    } else if (name == "IDAT") {
      idataBytes += length;
    } else if (name == "IEND") {
      break;
    }
    at += 12 + size_t(length);
  }
  if (!sawHeader) {
    why = "no IHDR chunk";
    return false;
  }
  if (static_cast<long double>(idataBytes) * kDeflateMaxRatio < leastRawBytes) {
    why = "its " + std::to_string(idataBytes) + " bytes of IDAT data cannot inflate to the " +
          std::to_string(static_cast<unsigned long long>(std::min<long double>(leastRawBytes, 1.8e19L))) +
          " bytes its size needs (deflate's limit is " + std::to_string(kDeflateMaxRatio) + ":1; truncated)";
    return false;
  }
  return true;
}

}  // namespace luster::engine
