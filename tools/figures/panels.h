// luster-figures: display-referred RGB panels: tonemapping, colour maps, anaglyphs, crops,
// reductions, stacking, outlines, and writing them as PNG.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace luster::figures {

struct Rect {
  int x = 0, y = 0, w = 0, h = 0;
};

/// A display-referred RGB image in [0,1].
struct Rgb {
  uint32_t w = 0, h = 0;
  std::vector<float> p;  // 3 per pixel
  Rgb() = default;
  Rgb(uint32_t ww, uint32_t hh, float v = 0.0f) : w(ww), h(hh), p(size_t(ww) * hh * 3, v) {}
  float* at(uint32_t x, uint32_t y) { return p.data() + (size_t(y) * w + x) * 3; }
  const float* at(uint32_t x, uint32_t y) const { return p.data() + (size_t(y) * w + x) * 3; }
};

/// Linear RGBA (W x H) through exposure, the ACES fit and sRGB encoding.
Rgb tonemapped(const std::vector<float>& rgba, uint32_t w, uint32_t h, float exposure);
/// The metrics colour map of v (or |v|) from lo to hi.
Rgb heat(const float* v, uint32_t w, uint32_t h, float lo, float hi, bool absolute = false);
/// Red-cyan anaglyph of two linear composites, as the library's Anaglyph form with TonemappedSrgb:
/// tonemap each eye, Dubois matrices, sRGB encode.
Rgb anaglyph(const std::vector<float>& L, const std::vector<float>& R, uint32_t w, uint32_t h, float exposure);
/// The rectangle (clamped to the image), zoomed by `zoom` with nearest-neighbour pixels.
Rgb crop(const Rgb& src, Rect r, int zoom);
/// Box filter by an integer factor (display values; for small documentation images).
Rgb reduce(const Rgb& src, int k);
/// Panels side by side (tops aligned), separated by `gap` white pixels.
Rgb hstack(const std::vector<Rgb>& panels, uint32_t gap = 4);
/// Panels one above the other (left aligned).
Rgb vstack(const std::vector<Rgb>& rows, uint32_t gap = 4);
/// Draws a 2-px rectangle outline (for marking crops and constraints on overview images).
void outline(Rgb& img, Rect r, float red, float green, float blue);
/// Writes `img` as an 8-bit PNG and prints its name and size.
bool writeFigure(const std::filesystem::path& path, const Rgb& img, std::string& error);

}  // namespace luster::figures
