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

}  // namespace

void drawCrosshair(engine::FloatImage& img, float cx, float cy, float arm, float thickness) {
  // Two bars through (cx, cy): horizontal arm x thickness and vertical thickness x arm. Their
  // union's coverage is a + b - (the centre square's share) per pixel: the bars overlap only there.
  const float ha = 0.5f * arm, ht = 0.5f * thickness;
  const int x0 = std::max(0, int(std::floor(cx - ha))), x1 = std::min(int(img.width) - 1, int(std::ceil(cx + ha)));
  const int y0 = std::max(0, int(std::floor(cy - ha))), y1 = std::min(int(img.height) - 1, int(std::ceil(cy + ha)));
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      const float a = overlap(cx - ha, cx + ha, cy - ht, cy + ht, uint32_t(x), uint32_t(y));
      const float b = overlap(cx - ht, cx + ht, cy - ha, cy + ha, uint32_t(x), uint32_t(y));
      const float centre = overlap(cx - ht, cx + ht, cy - ht, cy + ht, uint32_t(x), uint32_t(y));
      const float cover = std::min(a + b - centre, 1.0f);
      if (cover <= 0.0f) continue;
      float* p = &img.pixels[(size_t(y) * img.width + size_t(x)) * img.channels];
      for (uint32_t c = 0; c < std::min(img.channels, 3u); ++c) p[c] = p[c] * (1.0f - cover) + cover;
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
