// Luster engine metrics: error heat maps with the "inferno" colour map.
#include "metrics/metrics.h"

#include "metrics/metrics_detail.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace luster::metrics {

namespace {
// matplotlib inferno at t = 0, 0.1, ..., 1 (the 11 sRGB hex stops published with the map:
// #000004 #160b39 #420a68 #6a176e #932667 #bc3754 #dd513a #f37819 #fca50a #f6d746 #fcffa4).
// Lightness rises monotonically, so larger errors always read brighter, also in greyscale.
constexpr uint8_t kInferno[11][3] = {
    {0x00, 0x00, 0x04}, {0x16, 0x0b, 0x39}, {0x42, 0x0a, 0x68}, {0x6a, 0x17, 0x6e},
    {0x93, 0x26, 0x67}, {0xbc, 0x37, 0x54}, {0xdd, 0x51, 0x3a}, {0xf3, 0x78, 0x19},
    {0xfc, 0xa5, 0x0a}, {0xf6, 0xd7, 0x46}, {0xfc, 0xff, 0xa4},
};
constexpr int kStops = 11;
}  // namespace

std::array<float, 3> heatColour(float t) {
  if (!(t > 0.0f)) t = 0.0f;  // also maps NaN to the first colour
  t = std::min(t, 1.0f);
  const float s = t * float(kStops - 1);
  const int i = std::min(int(s), kStops - 2);
  const float f = s - float(i);  // 1 exactly at t = 1, so the last stop is hit exactly
  std::array<float, 3> c{};
  for (size_t k = 0; k < 3; ++k) {
    const float lo = float(kInferno[i][k]) / 255.0f, hi = float(kInferno[i + 1][k]) / 255.0f;
    c[k] = f == 0.0f ? lo : (f == 1.0f ? hi : lo + (hi - lo) * f);
  }
  return c;
}

engine::FloatImage errorHeatMap(ImageView a, ImageView b, float exposure, float maxError) {
  detail::requireSameSize(a, b, "errorHeatMap");
  if (!(maxError > 0.0f)) throw std::invalid_argument("errorHeatMap: maxError must be > 0");
  engine::FloatImage out;
  out.width = a.width;
  out.height = a.height;
  out.channels = 3;
  out.pixels.resize(a.size() * 3);
  for (size_t i = 0; i < a.size(); ++i) {
    float err = 0;
    for (size_t c = 0; c < 3; ++c)
      err = std::max(err, std::abs(displayValue(a.pixels[i][c], exposure) - displayValue(b.pixels[i][c], exposure)));
    const std::array<float, 3> colour = heatColour(err / maxError);
    std::copy(colour.begin(), colour.end(), out.pixels.begin() + std::ptrdiff_t(i * 3));
  }
  return out;
}

}  // namespace luster::metrics
