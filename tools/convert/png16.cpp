#include "png16.h"

#include "io/image_io.h"

#include <algorithm>

namespace luster::convert {

namespace {

uint32_t crc32(const uint8_t* data, size_t n, uint32_t crc = 0xffffffffu) {
  for (size_t i = 0; i < n; ++i) {
    crc ^= data[i];
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
  }
  return crc;
}

void put32(std::vector<uint8_t>& v, uint32_t x) {
  v.push_back(uint8_t(x >> 24));
  v.push_back(uint8_t(x >> 16));
  v.push_back(uint8_t(x >> 8));
  v.push_back(uint8_t(x));
}

void chunk(std::vector<uint8_t>& file, const char* type, const std::vector<uint8_t>& data) {
  put32(file, uint32_t(data.size()));
  const size_t start = file.size();
  file.insert(file.end(), type, type + 4);
  file.insert(file.end(), data.begin(), data.end());
  put32(file, crc32(file.data() + start, file.size() - start) ^ 0xffffffffu);
}

}  // namespace

bool writePng16(const std::string& path, uint32_t width, uint32_t height, uint32_t channels,
                const std::vector<uint16_t>& values, std::string& error) {
  if (width == 0 || height == 0 || channels < 1 || channels > 4 || values.size() != size_t(width) * height * channels) {
    error = "writePng16: " + path + ": bad image size or channel count.";
    return false;
  }
  static const uint8_t colourType[5] = {0, 0, 4, 2, 6};
  std::vector<uint8_t> raw;  // filter byte 0 + big-endian samples per row
  const size_t rowBytes = size_t(width) * channels * 2;
  raw.reserve((rowBytes + 1) * height);
  for (uint32_t y = 0; y < height; ++y) {
    raw.push_back(0);
    for (size_t i = 0; i < size_t(width) * channels; ++i) {
      const uint16_t v = values[size_t(y) * width * channels + i];
      raw.push_back(uint8_t(v >> 8));
      raw.push_back(uint8_t(v & 0xff));
    }
  }
  // zlib stream of stored blocks (<= 65535 bytes each) + Adler-32.
  std::vector<uint8_t> z = {0x78, 0x01};
  for (size_t pos = 0; pos < raw.size() || pos == 0;) {
    const size_t n = std::min<size_t>(65535, raw.size() - pos);
    const bool last = pos + n >= raw.size();
    z.push_back(last ? 1 : 0);
    z.push_back(uint8_t(n & 0xff));
    z.push_back(uint8_t(n >> 8));
    z.push_back(uint8_t(~n & 0xff));
    z.push_back(uint8_t((~n >> 8) & 0xff));
    z.insert(z.end(), raw.begin() + long(pos), raw.begin() + long(pos + n));
    pos += n;
    if (last) break;
  }
  uint32_t a = 1, b = 0;
  for (uint8_t c : raw) {
    a = (a + c) % 65521u;
    b = (b + a) % 65521u;
  }
  put32(z, (b << 16) | a);

  std::vector<uint8_t> file = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  std::vector<uint8_t> ihdr;
  put32(ihdr, width);
  put32(ihdr, height);
  ihdr.push_back(16);
  ihdr.push_back(colourType[channels]);
  ihdr.push_back(0);
  ihdr.push_back(0);
  ihdr.push_back(0);
  chunk(file, "IHDR", ihdr);
  chunk(file, "IDAT", z);
  chunk(file, "IEND", {});

  return engine::writeBytesAtomic(path, file.data(), file.size(), error);
}

}  // namespace luster::convert
