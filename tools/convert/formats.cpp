#include "formats.h"

#include "jpeg.h"

#include <luster/display.h>

#include <algorithm>
#include <cmath>

namespace luster::convert {

namespace {

/// Resizes axis x (horizontal) or y to `to` samples by area averaging (box filter of the exact
/// footprint: a source pixel straddling two output pixels is split between them).
engine::FloatImage resizeAxis(const engine::FloatImage& im, bool horizontal, uint32_t to) {
  const uint32_t from = horizontal ? im.width : im.height;
  engine::FloatImage out;
  out.width = horizontal ? to : im.width;
  out.height = horizontal ? im.height : to;
  out.channels = im.channels;
  out.pixels.assign(size_t(out.width) * out.height * out.channels, 0.0f);
  const double scale = double(from) / double(to);
  for (uint32_t k = 0; k < to; ++k) {
    const double a = k * scale, b = (k + 1) * scale;
    for (uint32_t s = uint32_t(std::floor(a)); s < from && double(s) < b; ++s) {
      const float weight = float((std::min(b, double(s + 1)) - std::max(a, double(s))) / scale);
      if (weight <= 0.0f) continue;
      const uint32_t lines = horizontal ? im.height : im.width;
      for (uint32_t l = 0; l < lines; ++l) {
        const uint32_t sx = horizontal ? s : l, sy = horizontal ? l : s;
        const uint32_t dx = horizontal ? k : l, dy = horizontal ? l : k;
        for (uint32_t c = 0; c < im.channels; ++c)
          out.pixels[(size_t(dy) * out.width + dx) * out.channels + c] += weight * im.at(sx, sy, c);
      }
    }
  }
  return out;
}

engine::FloatImage place(const engine::FloatImage& a, const engine::FloatImage& b, bool horizontal) {
  engine::FloatImage out;
  out.width = horizontal ? a.width + b.width : a.width;
  out.height = horizontal ? a.height : a.height + b.height;
  out.channels = a.channels;
  out.pixels.resize(size_t(out.width) * out.height * out.channels);
  for (int k = 0; k < 2; ++k) {
    const engine::FloatImage& src = k == 0 ? a : b;
    const uint32_t ox = horizontal && k == 1 ? a.width : 0, oy = !horizontal && k == 1 ? a.height : 0;
    for (uint32_t y = 0; y < src.height; ++y)
      for (uint32_t x = 0; x < src.width; ++x)
        for (uint32_t c = 0; c < src.channels; ++c)
          out.pixels[(size_t(y + oy) * out.width + x + ox) * out.channels + c] = src.at(x, y, c);
  }
  return out;
}

bool writeJpegFile(const std::string& path, const engine::FloatImage& im, float exposure, std::string& error) {
  std::vector<uint8_t> jpeg;
  if (!encodeJpeg(im.width, im.height, displayRgb(im, exposure), kJpegQuality, jpeg, error)) return false;
  return writeFileAtomic(path, jpeg, error);
}

}  // namespace

std::string formatFileName(Format f, bool playerNames, const std::string& stem) {
  return playerNames ? stem + kFormatPlayerSuffixes[size_t(f)] : std::string(kFormatFiles[size_t(f)]);
}

std::vector<uint8_t> displayRgb(const engine::FloatImage& linear, float exposure) {
  std::vector<uint8_t> rgb(size_t(linear.width) * linear.height * 3);
  for (size_t i = 0; i < size_t(linear.width) * linear.height; ++i)
    for (uint32_t c = 0; c < 3; ++c) {
      const float x = linear.pixels[i * linear.channels + std::min(c, linear.channels - 1)];
      const float v = display::luster_srgb_encode(display::luster_tonemap(x * exposure));
      rgb[i * 3 + c] = uint8_t(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));  // as engine/io's PNGs
    }
  return rgb;
}

engine::FloatImage halfWidth(const engine::FloatImage& im) { return resizeAxis(im, true, std::max(1u, im.width / 2)); }
engine::FloatImage halfHeight(const engine::FloatImage& im) {
  return resizeAxis(im, false, std::max(1u, im.height / 2));
}
engine::FloatImage sideBySide(const engine::FloatImage& a, const engine::FloatImage& b) { return place(a, b, true); }
engine::FloatImage topBottom(const engine::FloatImage& a, const engine::FloatImage& b) { return place(a, b, false); }

bool writeFormat(Format f, const std::string& path, const engine::FloatImage& left, const engine::FloatImage& right,
                 float exposure, std::string& error) {
  switch (f) {
    case Format::HalfSbs:
      return engine::writePngTonemapped(path, sideBySide(halfWidth(left), halfWidth(right)), exposure, error);
    case Format::HalfTb:
      return engine::writePngTonemapped(path, topBottom(halfHeight(left), halfHeight(right)), exposure, error);
    case Format::Cross:
      return engine::writePngTonemapped(path, sideBySide(right, left), exposure, error);
    case Format::Jps:
      return writeJpegFile(path, sideBySide(right, left), exposure, error);
    case Format::Mpo: {
      std::vector<uint8_t> l, r;
      if (!encodeJpeg(left.width, left.height, displayRgb(left, exposure), kJpegQuality, l, error) ||
          !encodeJpeg(right.width, right.height, displayRgb(right, exposure), kJpegQuality, r, error))
        return false;
      return writeFileAtomic(path, buildMpo(l, r), error);
    }
    case Format::Count:
      break;
  }
  error = "unknown output format";
  return false;
}

}  // namespace luster::convert
