#include "panels.h"

#include <luster/display.h>
#include "io/image_io.h"
#include "metrics/metrics.h"

#include <luster/reference.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace luster::figures {

using namespace luster::engine;

namespace {

float display(float linear, float exposure) {
  return display::luster_srgb_encode(display::luster_tonemap(linear * exposure));
}

}  // namespace

Rgb tonemapped(const std::vector<float>& rgba, uint32_t w, uint32_t h, float exposure) {
  Rgb r(w, h);
  for (size_t i = 0; i < size_t(w) * h; ++i)
    for (int c = 0; c < 3; ++c) r.p[i * 3 + size_t(c)] = display(rgba[i * 4 + size_t(c)], exposure);
  return r;
}

Rgb heat(const float* v, uint32_t w, uint32_t h, float lo, float hi, bool absolute) {
  Rgb r(w, h);
  for (size_t i = 0; i < size_t(w) * h; ++i) {
    const float x = absolute ? std::fabs(v[i]) : v[i];
    const std::array<float, 3> c = metrics::heatColour((x - lo) / (hi - lo));
    for (int k = 0; k < 3; ++k) r.p[i * 3 + size_t(k)] = c[size_t(k)];
  }
  return r;
}

Rgb anaglyph(const std::vector<float>& L, const std::vector<float>& R, uint32_t w, uint32_t h, float exposure) {
  // engine::anaglyphSrgb: the one CPU anaglyph, as the library's TonemappedSrgb Anaglyph form.
  const FloatImage a = anaglyphSrgb({w, h, 4, L}, {w, h, 4, R}, exposure);
  Rgb out(w, h);
  out.p = a.pixels;
  return out;
}

Rgb crop(const Rgb& src, Rect r, int zoom) {
  r.x = std::clamp(r.x, 0, int(src.w) - 1);
  r.y = std::clamp(r.y, 0, int(src.h) - 1);
  r.w = std::clamp(r.w, 1, int(src.w) - r.x);
  r.h = std::clamp(r.h, 1, int(src.h) - r.y);
  Rgb out(uint32_t(r.w * zoom), uint32_t(r.h * zoom));
  for (uint32_t y = 0; y < out.h; ++y)
    for (uint32_t x = 0; x < out.w; ++x)
      std::memcpy(out.at(x, y), src.at(uint32_t(r.x) + x / uint32_t(zoom), uint32_t(r.y) + y / uint32_t(zoom)),
                  3 * sizeof(float));
  return out;
}

Rgb reduce(const Rgb& src, int k) {
  if (k <= 1) return src;
  Rgb out(src.w / uint32_t(k), src.h / uint32_t(k));
  for (uint32_t y = 0; y < out.h; ++y)
    for (uint32_t x = 0; x < out.w; ++x)
      for (int c = 0; c < 3; ++c) {
        float sum = 0.0f;
        for (int j = 0; j < k; ++j)
          for (int i = 0; i < k; ++i) sum += src.at(x * uint32_t(k) + uint32_t(i), y * uint32_t(k) + uint32_t(j))[c];
        out.at(x, y)[c] = sum / float(k * k);
      }
  return out;
}

Rgb hstack(const std::vector<Rgb>& panels, uint32_t gap) {
  uint32_t w = 0, h = 0;
  for (const Rgb& p : panels) w += p.w, h = std::max(h, p.h);
  w += gap * uint32_t(panels.size() - 1);
  Rgb out(w, h, 1.0f);
  uint32_t x0 = 0;
  for (const Rgb& p : panels) {
    for (uint32_t y = 0; y < p.h; ++y) std::memcpy(out.at(x0, y), p.at(0, y), size_t(p.w) * 3 * sizeof(float));
    x0 += p.w + gap;
  }
  return out;
}

Rgb vstack(const std::vector<Rgb>& rows, uint32_t gap) {
  uint32_t w = 0, h = 0;
  for (const Rgb& r : rows) w = std::max(w, r.w), h += r.h;
  h += gap * uint32_t(rows.size() - 1);
  Rgb out(w, h, 1.0f);
  uint32_t y0 = 0;
  for (const Rgb& r : rows) {
    for (uint32_t y = 0; y < r.h; ++y) std::memcpy(out.at(0, y0 + y), r.at(0, y), size_t(r.w) * 3 * sizeof(float));
    y0 += r.h + gap;
  }
  return out;
}

void outline(Rgb& img, Rect r, float red, float green, float blue) {
  auto put = [&](int x, int y) {
    if (x < 0 || y < 0 || x >= int(img.w) || y >= int(img.h)) return;
    float* p = img.at(uint32_t(x), uint32_t(y));
    p[0] = red, p[1] = green, p[2] = blue;
  };
  for (int t = 0; t < 2; ++t) {  // 2 px, so that the outline survives --reduce 2
    for (int x = r.x; x < r.x + r.w; ++x) put(x, r.y + t), put(x, r.y + r.h - 1 - t);
    for (int y = r.y; y < r.y + r.h; ++y) put(r.x + t, y), put(r.x + r.w - 1 - t, y);
  }
}

bool writeFigure(const std::filesystem::path& path, const Rgb& img, std::string& error) {
  FloatImage f;
  f.width = img.w;
  f.height = img.h;
  f.channels = 3;
  f.pixels = img.p;
  if (!writePngDirect(path.string(), f, error)) return false;
  std::printf("  %s (%ux%u)\n", path.string().c_str(), img.w, img.h);
  return true;
}

}  // namespace luster::figures
