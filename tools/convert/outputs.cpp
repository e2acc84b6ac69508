// luster-convert: writing one set's outputs (EXR, PNG, side-by-side, anaglyph, the maps and the
// --formats files), each atomically, and the list of the files a set writes.
#include "convert.h"
#include "formats.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace luster::convert {

namespace fs = std::filesystem;

namespace {

engine::FloatImage rgbaImage(uint32_t w, uint32_t h, const std::vector<cpu::Vec4>& px) {
  engine::FloatImage im;
  im.width = w;
  im.height = h;
  im.channels = 4;
  im.pixels.resize(px.size() * 4);
  for (size_t i = 0; i < px.size(); ++i)
    for (size_t c = 0; c < 4; ++c) im.pixels[i * 4 + c] = px[i][c];
  return im;
}

/// A display preview of a map: weights and holes as grey [0,1]; w_a / max; signed shifts mid-grey.
engine::FloatImage mapPreview(uint32_t w, uint32_t h, const std::vector<float>& v, size_t index) {
  engine::FloatImage im;
  im.width = w;
  im.height = h;
  im.channels = 1;
  im.pixels.resize(v.size());
  float scale = 1.0f, bias = 0.0f;
  if (index == 2) scale = 1.0f / std::max(1.0f, *std::max_element(v.begin(), v.end()));
  if (index >= 3 && index <= 5) {
    scale = 0.5f / kMaxShiftPx;
    bias = 0.5f;
  }
  for (size_t i = 0; i < v.size(); ++i) im.pixels[i] = std::clamp(v[i] * scale + bias, 0.0f, 1.0f);
  return im;
}

}  // namespace

std::vector<std::string> outputFileNames(const Options& o, const std::string& stem) {
  std::vector<std::string> names = {"left.exr", "right.exr", "left.png", "right.png", "sbs.png", "anaglyph.png"};
  if (o.dump)
    for (const char* m : kMapNames) {
      names.push_back(std::string(m) + ".exr");
      if (o.dumpPreviews) names.push_back(std::string("preview_") + m + ".png");
    }
  for (Format f : o.formats) names.push_back(formatFileName(f, o.playerNames, stem));
  return names;
}

bool writeOutputs(const std::string& dir, const RunResult& r, const Options& o, const std::string& stem,
                  std::string& error) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) {
    error = "Could not create the output folder " + dir + (ec ? ": " + ec.message() : "") + ".";
    return false;
  }
  const float exposure = o.exposure;
  const uint32_t W = r.width, H = r.height;
  const std::string base = (fs::path(dir) / "").string();
  const engine::FloatImage L = rgbaImage(W, H, r.left), R = rgbaImage(W, H, r.right);
  if (!engine::writeExr(base + "left.exr", L, error) || !engine::writeExr(base + "right.exr", R, error) ||
      !engine::writePngTonemapped(base + "left.png", L, exposure, error) ||
      !engine::writePngTonemapped(base + "right.png", R, exposure, error) ||
      !engine::writePngTonemapped(base + "sbs.png", sideBySide(L, R), exposure, error))
    return false;
  // Anaglyph as the library's TonemappedSrgb anaglyph form: Dubois on tonemapped colours, then sRGB.
  const engine::FloatImage ana = engine::anaglyphSrgb(L, R, exposure);
  if (!engine::writePngDirect(base + "anaglyph.png", ana, error)) return false;
  if (o.dump) {
    for (size_t p = 0; p < 8 && p < r.maps.size(); ++p) {
      if (!engine::writeExrMap(base + kMapNames[p] + ".exr", W, H, r.maps[p], error)) return false;
      if (o.dumpPreviews &&
          !engine::writePngDirect(base + "preview_" + kMapNames[p] + ".png", mapPreview(W, H, r.maps[p], p), error))
        return false;
    }
  }
  for (Format f : o.formats)
    if (!writeFormat(f, base + formatFileName(f, o.playerNames, stem), L, R, exposure, error)) return false;
  return true;
}

}  // namespace luster::convert
