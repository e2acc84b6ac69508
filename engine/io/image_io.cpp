// Luster engine: PNG/EXR files (atomic writes) and G-buffer readback decoding.
#include "io/image_io.h"

#include <luster/display.h>
#include "engine/engine_shared.h"
#include "io/exr_check.h"
#include "io/file_bytes.h"
#include "io/png_check.h"

#include <stb/stb_image.h>
#include <stb/stb_image_write.h>
#include <tinyexr.h>

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace luster::engine {

std::string atomicTempPath(const std::string& path) { return path + ".tmp-" + std::to_string(::getpid()); }

bool commitAtomic(const std::string& tmp, const std::string& path, std::string& error) {
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    error = "Could not rename " + tmp + " to " + path + ": " + std::strerror(errno) + ".";
    std::remove(tmp.c_str());
    return false;
  }
  return true;
}

namespace {

std::string tempPath(const std::string& path) { return atomicTempPath(path); }
bool commit(const std::string& tmp, const std::string& path, std::string& error) {
  return commitAtomic(tmp, path, error);
}

bool checkImage(const std::string& path, const FloatImage& image, std::string& error) {
  if (image.width == 0 || image.height == 0 || image.channels < 1 || image.channels > 4 ||
      image.pixels.size() != size_t(image.width) * image.height * image.channels) {
    error = "Cannot write " + path + ": the image is " + std::to_string(image.width) + "x" +
            std::to_string(image.height) + "x" + std::to_string(image.channels) + " but holds " +
            std::to_string(image.pixels.size()) + " floats.";
    return false;
  }
  return true;
}

bool writePng8(const std::string& path, uint32_t w, uint32_t h, const std::vector<uint8_t>& rgb, std::string& error) {
  const std::string tmp = tempPath(path);
  if (!stbi_write_png(tmp.c_str(), int(w), int(h), 3, rgb.data(), int(w * 3))) {
    error = "Could not write the PNG " + tmp + " (is the folder writable?).";
    std::remove(tmp.c_str());
    return false;
  }
  return commit(tmp, path, error);
}

uint8_t toByte(float v) { return uint8_t(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); }

// 11- and 10-bit unsigned floats: 5-bit exponent (bias 15), 6- or 5-bit mantissa, no sign.
float unpackUfloat(uint32_t bits, uint32_t mantissaBits) {
  const uint32_t mantissa = bits & ((1u << mantissaBits) - 1u);
  const uint32_t exponent = bits >> mantissaBits;
  const float m = float(mantissa) / float(1u << mantissaBits);
  if (exponent == 0) return std::ldexp(m, -14);
  if (exponent == 31) return mantissa ? NAN : INFINITY;
  return std::ldexp(1.0f + m, int(exponent) - 15);
}

}  // namespace

bool writeTextAtomic(const std::string& path, const std::string& text, std::string& error) {
  return writeBytesAtomic(path, text.data(), text.size(), error);
}

bool writeBytesAtomic(const std::string& path, const void* data, size_t size, std::string& error) {
  const std::string tmp = tempPath(path);
  FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) {
    error = "Could not write " + tmp + ": " + std::strerror(errno) + ".";
    return false;
  }
  const bool ok = std::fwrite(data, 1, size, f) == size;
  if (std::fclose(f) != 0 || !ok) {
    error = "Could not write " + tmp + ".";
    std::remove(tmp.c_str());
    return false;
  }
  return commit(tmp, path, error);
}

float halfToFloat(uint16_t h) {
  const uint32_t sign = h >> 15, exponent = (h >> 10) & 31u, mantissa = h & 1023u;
  float v;
  if (exponent == 0)
    v = std::ldexp(float(mantissa), -24);
  else if (exponent == 31)
    v = mantissa ? NAN : INFINITY;
  else
    v = std::ldexp(1.0f + float(mantissa) / 1024.0f, int(exponent) - 15);
  return sign ? -v : v;
}

void unpackB10G11R11(uint32_t packed, float rgb[3]) {
  rgb[0] = unpackUfloat(packed & 0x7FFu, 6);
  rgb[1] = unpackUfloat((packed >> 11) & 0x7FFu, 6);
  rgb[2] = unpackUfloat((packed >> 22) & 0x3FFu, 5);
}

FloatImage anaglyphSrgb(const FloatImage& l, const FloatImage& r, float exposure) {
  using namespace luster::display;
  FloatImage o{l.width, l.height, 3, std::vector<float>(size_t(l.width) * l.height * 3)};
  for (size_t i = 0; i < size_t(l.width) * l.height; ++i) {
    const float* a = &l.pixels[i * l.channels];
    const float* b = &r.pixels[i * r.channels];
    float t[6];
    for (int c = 0; c < 3; ++c) {
      t[c] = luster_tonemap(a[c] * exposure);
      t[3 + c] = luster_tonemap(b[c] * exposure);
    }
    o.pixels[i * 3 + 0] = luster_srgb_encode(luster_anaglyph_r(t[0], t[1], t[2], t[3], t[4], t[5]));
    o.pixels[i * 3 + 1] = luster_srgb_encode(luster_anaglyph_g(t[0], t[1], t[2], t[3], t[4], t[5]));
    o.pixels[i * 3 + 2] = luster_srgb_encode(luster_anaglyph_b(t[0], t[1], t[2], t[3], t[4], t[5]));
  }
  return o;
}

bool writePngTonemapped(const std::string& path, const FloatImage& image, float exposure, std::string& error) {
  if (!checkImage(path, image, error)) return false;
  std::vector<uint8_t> rgb(size_t(image.width) * image.height * 3);
  for (size_t i = 0; i < size_t(image.width) * image.height; ++i)
    for (uint32_t c = 0; c < 3; ++c) {
      const float x = image.pixels[i * image.channels + std::min(c, image.channels - 1)];
      // The same display transform as the pass library's sRGB output (luster/display.h).
      rgb[i * 3 + c] = toByte(luster::display::luster_srgb_encode(luster::display::luster_tonemap(x * exposure)));
    }
  return writePng8(path, image.width, image.height, rgb, error);
}

bool writePngDirect(const std::string& path, const FloatImage& image, std::string& error) {
  if (!checkImage(path, image, error)) return false;
  std::vector<uint8_t> rgb(size_t(image.width) * image.height * 3);
  for (size_t i = 0; i < size_t(image.width) * image.height; ++i)
    for (uint32_t c = 0; c < 3; ++c)
      rgb[i * 3 + c] = toByte(image.pixels[i * image.channels + std::min(c, image.channels - 1)]);
  return writePng8(path, image.width, image.height, rgb, error);
}

bool writeExr(const std::string& path, const FloatImage& image, std::string& error) {
  if (!checkImage(path, image, error)) return false;
  // EXR viewers expect channels sorted by name: A, B, G, R (or Y alone).
  static const char* const kNames[4][4] = {{"Y"}, {"G", "R"}, {"B", "G", "R"}, {"A", "B", "G", "R"}};
  static const int kSource[4][4] = {{0}, {1, 0}, {2, 1, 0}, {3, 2, 1, 0}};
  const uint32_t nc = image.channels;
  const size_t n = size_t(image.width) * image.height;
  std::vector<std::vector<float>> planes(nc, std::vector<float>(n));
  std::vector<float*> planePtrs(nc);
  for (uint32_t c = 0; c < nc; ++c) {
    const int src = kSource[nc - 1][c];
    for (size_t i = 0; i < n; ++i) planes[c][i] = image.pixels[i * nc + size_t(src)];
    planePtrs[c] = planes[c].data();
  }
  EXRHeader header;
  InitEXRHeader(&header);
  EXRImage exr;
  InitEXRImage(&exr);
  exr.num_channels = int(nc);
  exr.images = reinterpret_cast<unsigned char**>(planePtrs.data());
  exr.width = int(image.width);
  exr.height = int(image.height);
  std::vector<EXRChannelInfo> channels(nc);
  std::vector<int> types(nc, TINYEXR_PIXELTYPE_FLOAT);
  for (uint32_t c = 0; c < nc; ++c) {
    std::memset(&channels[c], 0, sizeof(EXRChannelInfo));
    std::snprintf(channels[c].name, sizeof(channels[c].name), "%s", kNames[nc - 1][c]);
  }
  header.num_channels = int(nc);
  header.channels = channels.data();
  header.pixel_types = types.data();
  header.requested_pixel_types = types.data();  // 32-bit float: depth needs it
  header.compression_type = TINYEXR_COMPRESSIONTYPE_ZIP;
  const std::string tmp = tempPath(path);
  const char* err = nullptr;
  if (SaveEXRImageToFile(&exr, &header, tmp.c_str(), &err) != TINYEXR_SUCCESS) {
    error = "Could not write the EXR " + tmp + ": " + (err ? err : "unknown tinyexr error") + ".";
    if (err) FreeEXRErrorMessage(err);
    std::remove(tmp.c_str());
    return false;
  }
  return commit(tmp, path, error);
}

bool writeExrMap(const std::string& path, uint32_t width, uint32_t height, const std::vector<float>& values,
                 std::string& error) {
  FloatImage img;
  img.width = width;
  img.height = height;
  img.channels = 1;
  img.pixels = values;
  return writeExr(path, img, error);
}

bool readExr(const std::string& path, FloatImage& image, std::string& error) {
  EXRVersion version;
  if (ParseEXRVersionFromFile(&version, path.c_str()) != TINYEXR_SUCCESS) {
    error = "Could not read " + path + ": not an OpenEXR file, or it does not exist.";
    return false;
  }
  if (version.multipart || version.tiled || version.non_image) {
    error = "Could not read " + path + ": multipart, tiled and deep EXR files are not supported.";
    return false;
  }
  EXRHeader header;
  InitEXRHeader(&header);
  const char* err = nullptr;
  if (ParseEXRHeaderFromFile(&header, &version, path.c_str(), &err) != TINYEXR_SUCCESS) {
    error = "Could not read the EXR header of " + path + ": " + (err ? err : "unknown error") + ".";
    if (err) FreeEXRErrorMessage(err);
    FreeEXRHeader(&header);  // a failed parse may leave custom attributes allocated (found by fuzz_images)
    return false;
  }
  // 1 to 4 channels, refused before tinyexr allocates a full plane for each declared channel.
  if (header.num_channels < 1 || header.num_channels > 4) {
    error = "Could not read " + path + ": " + std::to_string(header.num_channels) + " channels (1 to 4 supported).";
    FreeEXRHeader(&header);
    return false;
  }
  // Only half and float channels are read (as float). tinyexr asserts instead of failing when a
  // UINT channel is asked for as float, so refuse those first (found by fuzz_images).
  for (int c = 0; c < header.num_channels; ++c) {
    if (header.pixel_types[c] != TINYEXR_PIXELTYPE_HALF && header.pixel_types[c] != TINYEXR_PIXELTYPE_FLOAT) {
      error = "Could not read " + path + ": channel " + std::string(header.channels[c].name) +
              " is not a half or float channel (32-bit unsigned integer channels are not supported).";
      FreeEXRHeader(&header);
      return false;
    }
    header.requested_pixel_types[c] = TINYEXR_PIXELTYPE_FLOAT;
  }
  // The declared pixels against the file's size, before tinyexr allocates them (exr_check.h).
  std::string why;
  const EXRBox2i& window = header.data_window;
  if (!exrPixelsFitTheFile(path, window.min_x, window.min_y, window.max_x, window.max_y, header.pixel_types,
                           header.num_channels, why)) {
    error = "Could not read " + path + ": the file " + why + ".";
    FreeEXRHeader(&header);
    return false;
  }
  EXRImage exr;
  InitEXRImage(&exr);
  if (LoadEXRImageFromFile(&exr, &header, path.c_str(), &err) != TINYEXR_SUCCESS) {
    error = "Could not read the pixels of " + path + ": " + (err ? err : "unknown error") + ".";
    if (err) FreeEXRErrorMessage(err);
    FreeEXRHeader(&header);
    return false;
  }
  bool ok = header.num_channels >= 1 && header.num_channels <= 4 && exr.images != nullptr;
  if (ok) {
    // Stored order is alphabetical; hand back R, G, B, A (or the single channel).
    const char* order[4] = {"R", "G", "B", "A"};
    std::vector<int> map;
    if (header.num_channels == 1) {
      map.push_back(0);
    } else {
      for (const char* want : order)
        for (int c = 0; c < header.num_channels; ++c)
          if (std::strcmp(header.channels[c].name, want) == 0) map.push_back(c);
      ok = int(map.size()) == header.num_channels;
      if (!ok) error = "Could not read " + path + ": its channels are not R, G, B, A.";
    }
    if (ok) {
      image.width = uint32_t(exr.width);
      image.height = uint32_t(exr.height);
      image.channels = uint32_t(map.size());
      const size_t n = size_t(image.width) * image.height;
      image.pixels.assign(n * image.channels, 0.0f);
      for (size_t c = 0; c < map.size(); ++c) {
        const float* plane = reinterpret_cast<const float*>(exr.images[map[c]]);
        for (size_t i = 0; i < n; ++i) image.pixels[i * image.channels + c] = plane[i];
      }
    }
  } else {
    error = "Could not read " + path + ": " + std::to_string(header.num_channels) + " channels (1 to 4 supported).";
  }
  FreeEXRImage(&exr);
  FreeEXRHeader(&header);
  return ok;
}

bool readPng(const std::string& path, FloatImage& image, std::string& error) {
  std::vector<uint8_t> bytes;
  std::string why;
  if (!readImageBytes(path, bytes, why)) {
    error = "Could not read the PNG " + path + ": it " + why + ".";
    return false;
  }
  if (!checkPngChunks(bytes.data(), bytes.size(), why)) {
    error = "Could not read the PNG " + path + ": " + why + ".";
    return false;
  }
  int w = 0, h = 0, comp = 0;
  stbi_uc* data = stbi_load_from_memory(bytes.data(), int(bytes.size()), &w, &h, &comp, 0);
  if (!data) {
    const char* reason = stbi_failure_reason();
    error = "Could not read the PNG " + path + ": " + (reason ? reason : "unknown error") + ".";
    return false;
  }
  image.width = uint32_t(w);
  image.height = uint32_t(h);
  image.channels = uint32_t(comp);
  image.pixels.resize(size_t(w) * size_t(h) * size_t(comp));
  for (size_t i = 0; i < image.pixels.size(); ++i) image.pixels[i] = float(data[i]) / 255.0f;
  stbi_image_free(data);
  return true;
}

bool decodeToRgba(VkFormat format, uint32_t width, uint32_t height, const std::vector<uint8_t>& bytes, FloatImage& out,
                  std::string& error) {
  const size_t n = size_t(width) * height;
  size_t texel = 0;
  switch (format) {
    case VK_FORMAT_B10G11R11_UFLOAT_PACK32:
    case VK_FORMAT_R16G16_SNORM:
    case VK_FORMAT_D32_SFLOAT:
    case VK_FORMAT_R32_SFLOAT:
    case VK_FORMAT_R8G8B8A8_UNORM:
    case VK_FORMAT_R8G8B8A8_SRGB:
      texel = 4;
      break;
    case VK_FORMAT_R16G16B16A16_SFLOAT:
      texel = 8;
      break;
    default:
      error = "decodeToRgba: VkFormat " + std::to_string(int(format)) + " is not a G-buffer format.";
      return false;
  }
  if (bytes.size() != n * texel) {
    error = "decodeToRgba: " + std::to_string(bytes.size()) + " bytes for " + std::to_string(width) + "x" +
            std::to_string(height) + " texels of " + std::to_string(texel) + " bytes.";
    return false;
  }
  out.width = width;
  out.height = height;
  out.channels = 4;
  out.pixels.assign(n * 4, 0.0f);
  for (size_t i = 0; i < n; ++i) {
    const uint8_t* t = bytes.data() + i * texel;
    float* o = out.pixels.data() + i * 4;
    uint32_t u32;
    std::memcpy(&u32, t, 4);
    switch (format) {
      case VK_FORMAT_B10G11R11_UFLOAT_PACK32:
        unpackB10G11R11(u32, o);
        o[3] = 1.0f;
        break;
      case VK_FORMAT_R16G16_SNORM: {
        int16_t s[2];
        std::memcpy(s, t, 4);
        // SNORM: c / 32767, with -32768 also mapping to -1.
        const glm::vec2 e(std::max(float(s[0]) / 32767.0f, -1.0f), std::max(float(s[1]) / 32767.0f, -1.0f));
        const glm::vec3 nrm = shader::luster_eng_oct_decode(e);
        o[0] = nrm.x;
        o[1] = nrm.y;
        o[2] = nrm.z;
        break;
      }
      case VK_FORMAT_D32_SFLOAT:
      case VK_FORMAT_R32_SFLOAT:
        std::memcpy(o, t, 4);
        break;
      case VK_FORMAT_R16G16B16A16_SFLOAT: {
        uint16_t hv[4];
        std::memcpy(hv, t, 8);
        for (int c = 0; c < 4; ++c) o[c] = halfToFloat(hv[c]);
        break;
      }
      default:  // RGBA8
        for (int c = 0; c < 4; ++c) o[c] = float(t[c]) / 255.0f;
        break;
    }
  }
  return true;
}

}  // namespace luster::engine
