// luster-convert: reading one PNG or EXR input file with every check (size limits from the header,
// chunk lengths against the file, truncation, channel layout, non-finite samples).
#include "inputs.h"

#include <io/file_bytes.h>
#include <io/png_check.h>
#include <stb/stb_image.h>
#include <tinyexr.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <vector>

namespace luster::convert {

namespace {

std::string sizeText(uint64_t w, uint64_t h) { return std::to_string(w) + "x" + std::to_string(h); }

bool checkSize(const std::string& what, uint64_t w, uint64_t h, std::string& error) {
  if (w == 0 || h == 0) {
    error = what + " is a zero-size image (" + sizeText(w, h) + ").";
    return false;
  }
  if (w > kMaxImageSide || h > kMaxImageSide || w * h > kMaxImagePixels) {
    error = what + " is " + sizeText(w, h) + ", over the limit of " + std::to_string(kMaxImageSide) +
            " px per side and " + std::to_string(kMaxImagePixels) + " pixels (64 Mpx).";
    return false;
  }
  return true;
}

bool readPngFile(const std::string& what, const std::string& path, LoadedImage& out, std::string& error) {
  // The whole file once; stb then decodes from memory, so the bytes checked are the bytes decoded.
  std::vector<uint8_t> bytes;
  std::string why;
  if (!engine::readImageBytes(path, bytes, why)) {
    error = what + " " + why + ".";  // checkInputPath already refused what cannot be opened
    return false;
  }
  // The size from the IHDR chunk first, so zero-size and huge images get a clear message
  // before any decoding (and before stb's own, terser limits).
  uint32_t headerW = 0, headerH = 0;
  if (!engine::pngHeaderSize(bytes.data(), bytes.size(), headerW, headerH)) {
    error = what + " is not a readable PNG (no IHDR header: truncated or corrupt).";
    return false;
  }
  if (!checkSize(what, headerW, headerH, error)) return false;
  // Every chunk's length against the bytes present, before stb sizes a buffer from it.
  if (!engine::checkPngChunks(bytes.data(), bytes.size(), why)) {
    error = what + " could not be decoded: truncated or corrupt PNG (" + why + ").";
    return false;
  }
  const auto* data0 = bytes.data();
  const int size = int(bytes.size());
  int w = 0, h = 0, comp = 0;
  if (!stbi_info_from_memory(data0, size, &w, &h, &comp)) {
    const char* reason = stbi_failure_reason();
    error = what + " is not a readable PNG (" + (reason ? reason : "unknown error") + ").";
    return false;
  }
  if (!checkSize(what, uint64_t(std::max(w, 0)), uint64_t(std::max(h, 0)), error)) return false;
  const bool is16 = stbi_is_16_bit_from_memory(data0, size) != 0;
  const size_t n = size_t(w) * size_t(h) * size_t(comp);
  // The float pixels are sized only after stb decoded the file, so that a tiny truncated PNG
  // claiming a huge size does not allocate for it first.
  int w2 = 0, h2 = 0, c2 = 0;
  if (is16) {
    stbi_us* data = stbi_load_16_from_memory(data0, size, &w2, &h2, &c2, 0);
    if (data && w2 == w && h2 == h && c2 == comp) {
      out.image.pixels.resize(n);
      for (size_t i = 0; i < n; ++i) out.image.pixels[i] = float(data[i]) / 65535.0f;
    }
    stbi_image_free(data);
    if (!data) w2 = 0;
  } else {
    stbi_uc* data = stbi_load_from_memory(data0, size, &w2, &h2, &c2, 0);
    if (data && w2 == w && h2 == h && c2 == comp) {
      out.image.pixels.resize(n);
      for (size_t i = 0; i < n; ++i) out.image.pixels[i] = float(data[i]) / 255.0f;
    }
    stbi_image_free(data);
    if (!data) w2 = 0;
  }
  if (w2 != w || h2 != h || c2 != comp) {
    const char* reason = stbi_failure_reason();
    error = what + " could not be decoded: truncated or corrupt PNG (" + (reason ? reason : "unknown error") + ").";
    return false;
  }
  out.png = true;
  out.bitDepth = is16 ? 16 : 8;
  out.image.width = uint32_t(w);
  out.image.height = uint32_t(h);
  out.image.channels = uint32_t(comp);
  return true;
}

bool readExrFile(const std::string& what, const std::string& path, LoadedImage& out, std::string& error) {
  EXRVersion version;
  if (ParseEXRVersionFromFile(&version, path.c_str()) != TINYEXR_SUCCESS) {
    error = what + " is not a readable OpenEXR file.";
    return false;
  }
  if (version.multipart || version.tiled || version.non_image) {
    error = what + ": multipart, tiled and deep EXR files are not supported.";
    return false;
  }
  EXRHeader header;
  InitEXRHeader(&header);
  const char* err = nullptr;
  if (ParseEXRHeaderFromFile(&header, &version, path.c_str(), &err) != TINYEXR_SUCCESS) {
    std::string why = err ? err : "unknown error";
    while (!why.empty() && (why.back() == '\n' || why.back() == '.' || why.back() == ' ')) why.pop_back();
    error = what + " could not be decoded: truncated or corrupt EXR header (" + why + ").";
    if (err) FreeEXRErrorMessage(err);
    FreeEXRHeader(&header);  // a failed parse may leave custom attributes allocated (found by fuzz_images)
    return false;
  }
  const int64_t w = int64_t(header.data_window.max_x) - header.data_window.min_x + 1;
  const int64_t h = int64_t(header.data_window.max_y) - header.data_window.min_y + 1;
  FreeEXRHeader(&header);
  if (!checkSize(what, uint64_t(std::max<int64_t>(w, 0)), uint64_t(std::max<int64_t>(h, 0)), error)) return false;
  std::string why;
  if (!engine::readExr(path, out.image, why)) {
    why.erase(std::remove(why.begin(), why.end(), '\n'), why.end());
    while (!why.empty() && (why.back() == '.' || why.back() == ' ')) why.pop_back();
    error = what + " could not be decoded: truncated or corrupt EXR (" + why + ").";
    return false;
  }
  out.png = false;
  out.bitDepth = 32;
  return true;
}

const char* channelName(uint32_t channels, uint32_t c) {
  static const char* rgba[4] = {"R", "G", "B", "A"};
  if (channels == 1) return "Y";
  return rgba[c];
}

bool checkFinite(const std::string& what, const engine::FloatImage& im, bool allowPlusInf, std::string& error) {
  for (uint32_t y = 0; y < im.height; ++y)
    for (uint32_t x = 0; x < im.width; ++x)
      for (uint32_t c = 0; c < im.channels; ++c) {
        const float v = im.at(x, y, c);
        if (allowPlusInf && std::isinf(v) && v > 0.0f) continue;  // metric depth: +inf is sky
        if (!std::isfinite(v)) {
          error = what + ": pixel (" + std::to_string(x) + ", " + std::to_string(y) + ") channel " +
                  channelName(im.channels, c) + " is " + (std::isnan(v) ? "NaN" : "Inf") +
                  "; luster-convert refuses non-finite inputs rather than sanitising them.";
          return false;
        }
      }
  return true;
}

}  // namespace

bool checkInputPath(const std::string& role, const std::string& path, std::string& error) {
  std::error_code ec;
  const auto st = std::filesystem::status(path, ec);
  if (st.type() == std::filesystem::file_type::not_found) {
    error = role + " " + path + " cannot be opened: it does not exist.";
    return false;
  }
  if (st.type() == std::filesystem::file_type::directory) {
    error = role + " " + path + " is a directory, not a file.";
    return false;
  }
  if (ec || st.type() != std::filesystem::file_type::regular) {
    error = role + " " + path + (ec ? " cannot be examined: " + ec.message() + "." : " is not a regular file.");
    return false;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error = role + " " + path + " cannot be opened (missing or unreadable).";
    return false;
  }
  return true;
}

float srgbDecode(float c) { return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f); }

bool readImageFile(const std::string& role, const std::string& path, LoadedImage& out, std::string& error,
                   bool allowPlusInf) {
  const std::string what = role + " " + path;
  if (!checkInputPath(role, path, error)) return false;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error = what + " cannot be opened (missing or unreadable).";
    return false;
  }
  unsigned char magic[8] = {};
  in.read(reinterpret_cast<char*>(magic), 8);
  const std::streamsize got = in.gcount();
  in.close();
  static const unsigned char exr[4] = {0x76, 0x2f, 0x31, 0x01};
  bool ok = false;
  if (engine::hasPngSignature(magic, size_t(got))) {
    ok = readPngFile(what, path, out, error);
  } else if (got >= 4 && std::memcmp(magic, exr, 4) == 0) {
    ok = readExrFile(what, path, out, error);
  } else {
    error = what + " is neither a PNG nor an OpenEXR file" + (got < 8 ? " (it is empty or truncated)." : ".");
    return false;
  }
  if (!ok) return false;
  return checkFinite(what, out.image, allowPlusInf, error);
}

}  // namespace luster::convert
