#include "hud.h"

#include <algorithm>
#include <cmath>

namespace luster::demo {

float hudShiftPx(float projXX, uint32_t width, float interaxial, float zeroParallax, float hudDepth) {
  return projXX * float(width) * 0.5f * interaxial * 0.5f * (1.0f / hudDepth - 1.0f / zeroParallax);
}

namespace {

// Area of [x0, x1] x [y0, y1] inside pixel (px, py) (the unit square from (px, py)).
float overlap(float x0, float x1, float y0, float y1, uint32_t px, uint32_t py) {
  const float w = std::min(x1, float(px) + 1.0f) - std::max(x0, float(px));
  const float h = std::min(y1, float(py) + 1.0f) - std::max(y0, float(py));
  return std::max(w, 0.0f) * std::max(h, 0.0f);
}

// The share of pixel (px, py) covered by the union of a horizontal ha x ht and a vertical ht x ha bar
// (half sizes) through (cx, cy): a + b minus the centre square, the only place they overlap.
float crossCover(float cx, float cy, float ha, float ht, uint32_t px, uint32_t py) {
  const float a = overlap(cx - ha, cx + ha, cy - ht, cy + ht, px, py);
  const float b = overlap(cx - ht, cx + ht, cy - ha, cy + ha, px, py);
  const float centre = overlap(cx - ht, cx + ht, cy - ht, cy + ht, px, py);
  return std::min(a + b - centre, 1.0f);
}

}  // namespace

void drawCrosshair(engine::FloatImage& img, float cx, float cy, float arm, float thickness, float outline) {
  // The black halo (the bars grown by `outline`) first, then the white bars over it: black where the
  // halo covers the pixel, white where the bars do, area-weighted at both edges.
  const float ha = 0.5f * arm, ht = 0.5f * thickness, hr = ha + outline;
  const int x0 = std::max(0, int(std::floor(cx - hr))), x1 = std::min(int(img.width) - 1, int(std::ceil(cx + hr)));
  const int y0 = std::max(0, int(std::floor(cy - hr))), y1 = std::min(int(img.height) - 1, int(std::ceil(cy + hr)));
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      const float halo = crossCover(cx, cy, hr, ht + outline, uint32_t(x), uint32_t(y));
      if (halo <= 0.0f) continue;
      const float cover = crossCover(cx, cy, ha, ht, uint32_t(x), uint32_t(y));
      float* p = &img.pixels[(size_t(y) * img.width + size_t(x)) * img.channels];
      for (uint32_t c = 0; c < std::min(img.channels, 3u); ++c) p[c] = p[c] * (1.0f - halo) * (1.0f - cover) + cover;
    }
  }
}

void drawHudCrosshair(engine::FloatImage& left, engine::FloatImage& right, float shiftPx) {
  const float cx = 0.5f * float(left.width), cy = 0.5f * float(left.height);
  drawCrosshair(left, cx + shiftPx, cy);
  drawCrosshair(right, cx - shiftPx, cy);
}

bool framebufferToEye(const engine::shader::LusterEngPresentParams& pp, float fbX, float fbY, bool hudShifted, float& x,
                      float& y) {
  enum { Anaglyph = 0, SideBySide = 1, TopBottom = 2, Left = 3, Right = 4, Map = 5 };  // engine::DisplayView
  x = (fbX - pp.offsetX) / pp.scale;
  y = (fbY - pp.offsetY) / pp.scale;
  const float w = float(pp.outW), h = float(pp.outH);
  float canvasW = w, canvasH = h;
  bool leftEye = pp.view != Right;
  if (pp.view == SideBySide) {
    canvasW = 2.0f * w;
    leftEye = x < w;
  } else if (pp.view == TopBottom) {
    canvasH = 2.0f * h;
    leftEye = y < h;
  } else if (pp.view == Map) {
    canvasW = float(pp.inW), canvasH = float(pp.inH);
  }
  const bool inside = x >= 0.0f && y >= 0.0f && x < canvasW && y < canvasH;
  if (pp.view == SideBySide && !leftEye) x -= w;
  if (pp.view == TopBottom && !leftEye) y -= h;
  if (pp.view == Map) x *= w / canvasW, y *= h / canvasH;
  const bool shifted = hudShifted && pp.view != Anaglyph && pp.view != Map;
  if (shifted) x -= leftEye ? pp.hudShift : -pp.hudShift;
  return inside;
}

}  // namespace luster::demo
