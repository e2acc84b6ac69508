// Tests of luster::metrics on hand-made image pairs whose answers are known in closed form or
// from a direct (slow, obviously correct) implementation written here in double precision.
#include "metrics/metrics.h"

#include <luster/display.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

using namespace luster::metrics;

namespace {

struct Image {
  uint32_t w = 0, h = 0;
  std::vector<Rgba> px;
  Image(uint32_t width, uint32_t height, Rgba fill = {0, 0, 0, 1})
      : w(width), h(height), px(size_t(width) * height, fill) {}
  Rgba& at(uint32_t x, uint32_t y) { return px[size_t(y) * w + x]; }
  ImageView view() const { return viewOf(px, w, h); }
};

// A smooth, structured linear-radiance texture in about [0.05, 0.85] (so noise rarely clips).
Image texture(uint32_t w, uint32_t h) {
  Image img(w, h);
  for (uint32_t y = 0; y < h; ++y)
    for (uint32_t x = 0; x < w; ++x) {
      const float s =
          0.45f + 0.25f * std::sin(0.7f * float(x)) * std::cos(0.45f * float(y)) + 0.01f * float((x * 7 + y * 3) % 11);
      img.at(x, y) = {s, 0.8f * s + 0.05f, 0.5f * s + 0.1f, 1.0f};
    }
  return img;
}

Image randomImage(uint32_t w, uint32_t h, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0.0f, 2.0f);  // includes values the tonemap compresses
  Image img(w, h);
  for (Rgba& p : img.px) p = {u(rng), u(rng), u(rng), 1.0f};
  return img;
}

// Display value written straight from the shared functions, independent of metrics.cpp.
double disp(float x, float exposure = 1.0f) {
  return luster::display::luster_srgb_encode(luster::display::luster_tonemap(x * exposure));
}
double luma(const Rgba& p, float exposure) {
  return 0.2126 * disp(p[0], exposure) + 0.7152 * disp(p[1], exposure) + 0.0722 * disp(p[2], exposure);
}

// Direct, non-separable SSIM: full 2-D Gaussian window at each valid position, variances as
// sum w (x - mu)^2 rather than E[x^2] - mu^2, radius clamped exactly as documented.
double ssimDirect(const Image& a, const Image& b, float exposure = 1.0f) {
  const int rx = std::min(5, int(a.w - 1) / 2), ry = std::min(5, int(a.h - 1) / 2);
  std::vector<double> wgt;
  double wsum = 0;
  for (int j = -ry; j <= ry; ++j)
    for (int i = -rx; i <= rx; ++i) {
      wgt.push_back(std::exp(-(i * i + j * j) / (2.0 * 1.5 * 1.5)));
      wsum += wgt.back();
    }
  for (double& v : wgt) v /= wsum;
  const double c1 = 1e-4, c2 = 9e-4;
  double total = 0;
  int positions = 0;
  for (int cy = ry; cy < int(a.h) - ry; ++cy)
    for (int cx = rx; cx < int(a.w) - rx; ++cx) {
      auto sample = [&](const Image& img, int i, int j) {
        return luma(img.px[size_t(cy + j) * img.w + size_t(cx + i)], exposure);
      };
      double mx = 0, my = 0;
      size_t k = 0;
      for (int j = -ry; j <= ry; ++j)
        for (int i = -rx; i <= rx; ++i, ++k) {
          mx += wgt[k] * sample(a, i, j);
          my += wgt[k] * sample(b, i, j);
        }
      double vx = 0, vy = 0, cxy = 0;
      k = 0;
      for (int j = -ry; j <= ry; ++j)
        for (int i = -rx; i <= rx; ++i, ++k) {
          const double dx = sample(a, i, j) - mx, dy = sample(b, i, j) - my;
          vx += wgt[k] * dx * dx;
          vy += wgt[k] * dy * dy;
          cxy += wgt[k] * dx * dy;
        }
      total += ((2 * mx * my + c1) * (2 * cxy + c2)) / ((mx * mx + my * my + c1) * (vx + vy + c2));
      ++positions;
    }
  return total / positions;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// PSNR
// ---------------------------------------------------------------------------------------------

TEST(Psnr, IdenticalIsInfinite) {
  const Image a = randomImage(13, 7, 1);
  const double p = psnrSrgb(a.view(), a.view());
  EXPECT_TRUE(std::isinf(p) && p > 0);
  EXPECT_EQ(finiteForJson(p), 999.0);
}

TEST(Psnr, ConstantOffsetMatchesHandComputedMse) {
  const Rgba base = {0.2f, 0.5f, 0.8f, 1.0f}, shifted = {0.25f, 0.55f, 0.85f, 1.0f};
  const Image a(6, 4, base), b(6, 4, shifted);
  // Every pixel has the same error, so MSE is the mean of the three channel errors squared.
  double mse = 0;
  for (size_t c = 0; c < 3; ++c) mse += std::pow(disp(base[c]) - disp(shifted[c]), 2.0) / 3.0;
  // 1e-6 dB: the same float display transform on both sides; only the double summation order of
  // 72 identical terms differs (~1e-15 relative in MSE, ~1e-14 dB).
  EXPECT_NEAR(psnrSrgb(a.view(), b.view()), -10.0 * std::log10(mse), 1e-6);

  // The transform really is ACES fit + sRGB: redo it in double from the published formulas.
  // 1e-3 dB: float vs double evaluation differs by ~1e-7 relative per value, i.e. ~1e-5
  // relative in a difference of ~0.03, which is ~1e-4 dB.
  auto aces = [](double x) { return std::clamp((x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0); };
  auto srgb = [](double c) { return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055; };
  double mseD = 0;
  for (size_t c = 0; c < 3; ++c) mseD += std::pow(srgb(aces(base[c])) - srgb(aces(shifted[c])), 2.0) / 3.0;
  EXPECT_NEAR(psnrSrgb(a.view(), b.view()), -10.0 * std::log10(mseD), 1e-3);

  // Exposure scales the input before the tonemap.
  double mse2 = 0;
  for (size_t c = 0; c < 3; ++c) mse2 += std::pow(disp(base[c], 2.0f) - disp(shifted[c], 2.0f), 2.0) / 3.0;
  EXPECT_NEAR(psnrSrgb(a.view(), b.view(), 2.0f), -10.0 * std::log10(mse2), 1e-6);
}

TEST(Psnr, Symmetric) {
  const Image a = randomImage(17, 9, 2), b = randomImage(17, 9, 3);
  // Exactly symmetric: (x - y)^2 == (y - x)^2 bit for bit; DOUBLE_EQ (4 ulp) leaves headroom.
  EXPECT_DOUBLE_EQ(psnrSrgb(a.view(), b.view()), psnrSrgb(b.view(), a.view()));
  EXPECT_TRUE(std::isfinite(psnrSrgb(a.view(), b.view())));
}

TEST(Psnr, MaskedCountsOnlyMaskedPixels) {
  const Image a = randomImage(8, 5, 4), b = randomImage(8, 5, 5);
  // All ones: same pixels, same summation order, so exactly the whole-image value.
  EXPECT_DOUBLE_EQ(psnrSrgbMasked(a.view(), b.view(), Mask(40, 1)), psnrSrgb(a.view(), b.view()));

  // A checkerboard mask equals the PSNR of an image made of just the masked pixels ...
  Mask mask(40, 0);
  Image sa(20, 1), sb(20, 1);
  uint32_t n = 0;
  for (uint32_t i = 0; i < 40; ++i)
    if ((i % 8 + i / 8) % 2 == 0) {
      mask[i] = 1;
      sa.px[n] = a.px[i];
      sb.px[n] = b.px[i];
      ++n;
    }
  ASSERT_EQ(n, 20u);
  const double masked = psnrSrgbMasked(a.view(), b.view(), mask);
  EXPECT_DOUBLE_EQ(masked, psnrSrgb(sa.view(), sb.view()));
  // ... and does not move when unmasked pixels change.
  Image c = b;
  for (uint32_t i = 0; i < 40; ++i)
    if (!mask[i]) c.px[i] = {100.0f, 0.0f, 7.0f, 1.0f};
  EXPECT_DOUBLE_EQ(psnrSrgbMasked(a.view(), c.view(), mask), masked);

  EXPECT_TRUE(std::isnan(psnrSrgbMasked(a.view(), b.view(), Mask(40, 0))));  // no pixels -> NaN
  EXPECT_THROW(psnrSrgbMasked(a.view(), b.view(), Mask(39, 1)), std::invalid_argument);
}

TEST(Psnr, SizeMismatchThrows) {
  const Image a(4, 4), b(4, 5);
  EXPECT_THROW(psnrSrgb(a.view(), b.view()), std::invalid_argument);
  EXPECT_THROW(ssim(a.view(), b.view()), std::invalid_argument);
  EXPECT_THROW(errorHeatMap(a.view(), b.view()), std::invalid_argument);
  EXPECT_THROW(viewOf(a.px, 4, 5), std::invalid_argument);
}

TEST(Psnr, FiniteForJson) {
  EXPECT_EQ(finiteForJson(std::numeric_limits<double>::infinity()), 999.0);
  EXPECT_EQ(finiteForJson(-std::numeric_limits<double>::infinity()), -999.0);
  EXPECT_EQ(finiteForJson(42.5), 42.5);
  EXPECT_TRUE(std::isnan(finiteForJson(std::nan(""))));
}

// ---------------------------------------------------------------------------------------------
// SSIM
// ---------------------------------------------------------------------------------------------

TEST(Ssim, IdenticalIsOne) {
  const Image a = texture(32, 24);
  // 1e-12 as asked; by construction it is exactly 1 (numerator and denominator are the same
  // floating-point expression when x == y).
  EXPECT_NEAR(ssim(a.view(), a.view()), 1.0, 1e-12);
  const Image tiny = randomImage(3, 2, 6);
  EXPECT_NEAR(ssim(tiny.view(), tiny.view()), 1.0, 1e-12);
}

TEST(Ssim, Symmetric) {
  const Image a = texture(29, 19), b = randomImage(29, 19, 7);
  // Swapping a and b only swaps operands of commutative operations (and luster_metrics is built
  // without FMA contraction), so it is exact; DOUBLE_EQ (4 ulp) leaves headroom.
  EXPECT_DOUBLE_EQ(ssim(a.view(), b.view()), ssim(b.view(), a.view()));
}

TEST(Ssim, FlatShiftIsLuminanceTerm) {
  const Image a(20, 16, {0.3f, 0.3f, 0.3f, 1.0f}), b(20, 16, {0.35f, 0.4f, 0.3f, 1.0f});
  // Flat images: all variances and the covariance are 0, so the contrast-structure term is
  // C2 / C2 = 1 and SSIM is the luminance term alone.
  const double mx = luma(a.px[0], 1.0f), my = luma(b.px[0], 1.0f), c1 = 1e-4;
  const double expected = (2 * mx * my + c1) / (mx * mx + my * my + c1);
  ASSERT_LT(expected, 0.9999);  // the test is not vacuous
  // 1e-10: the separable filter computes variances as E[x^2] - mu^2, whose cancellation leaves
  // a residual of a few ulp of x^2 (~1e-16) that is divided by C2 = 9e-4, so up to ~1e-12
  // relative; observed 1.2e-13. 1e-10 leaves margin across compilers.
  EXPECT_NEAR(ssim(a.view(), b.view()), expected, 1e-10);
}

TEST(Ssim, DecreasesWithNoise) {
  const Image a = texture(48, 40);
  // One fixed field of standard-normal samples, scaled by sigma: only the amplitude changes.
  std::mt19937 rng(11);
  std::normal_distribution<float> normal(0.0f, 1.0f);
  std::vector<float> noise(a.px.size() * 3);
  for (float& v : noise) v = normal(rng);
  double previous = 1.0;
  for (float sigma : {0.002f, 0.005f, 0.01f, 0.02f, 0.05f, 0.1f, 0.2f}) {
    Image b = a;
    for (size_t i = 0; i < b.px.size(); ++i)
      for (size_t c = 0; c < 3; ++c) b.px[i][c] += sigma * noise[i * 3 + c];
    const double s = ssim(a.view(), b.view());
    EXPECT_LT(s, previous) << "sigma " << sigma;
    previous = s;
  }
  EXPECT_LT(previous, 0.8);  // sigma 0.2 is heavy noise
}

TEST(Ssim, MatchesDirectImplementation) {
  // 1e-11: both are double sums of the same ~121 weighted terms of magnitude <= 1, in a
  // different order and with a different variance formula (E[x^2] - mu^2 vs sum w (x - mu)^2,
  // whose cancellation error is amplified by 1 / C2, see FlatShiftIsLuminanceTerm); observed
  // differences are ~3e-14.
  const Image a11 = texture(11, 11), b11 = randomImage(11, 11, 8);  // exactly one window position
  EXPECT_NEAR(ssim(a11.view(), b11.view()), ssimDirect(a11, b11), 1e-11);
  const Image a = texture(17, 14), b = randomImage(17, 14, 9);
  EXPECT_NEAR(ssim(a.view(), b.view()), ssimDirect(a, b), 1e-11);
  EXPECT_NEAR(ssim(a.view(), b.view(), 0.5f), ssimDirect(a, b, 0.5f), 1e-11);
}

TEST(Ssim, SmallImagesClampTheWindow) {
  // Under 11 px the radius shrinks (4 -> 1, 3 -> 1, 2 -> 0, 1 -> 0); the direct version applies
  // the same documented rule. Same 1e-11 argument as above.
  for (auto [w, h] : {std::pair{4u, 3u}, std::pair{2u, 7u}, std::pair{1u, 1u}, std::pair{10u, 12u}}) {
    const Image a = texture(w, h), b = randomImage(w, h, w * 31 + h);
    const double s = ssim(a.view(), b.view());
    EXPECT_TRUE(std::isfinite(s)) << w << "x" << h;
    EXPECT_NEAR(s, ssimDirect(a, b), 1e-11) << w << "x" << h;
  }
  EXPECT_TRUE(std::isnan(ssim(ImageView{}, ImageView{})));
}

// ---------------------------------------------------------------------------------------------
// Masks, holes, shifts, mean abs diff
// ---------------------------------------------------------------------------------------------

TEST(Highlight, MaskThresholdsLinearLuminance) {
  Image spec(3, 2);
  spec.at(0, 0) = {0.2f, 0.0f, 0.0f, 1};     // Y = 0.0425       -> 0
  spec.at(1, 0) = {0.0f, 0.2f, 0.0f, 1};     // Y = 0.143        -> 1
  spec.at(2, 0) = {1.0f, 1.0f, 1.0f, 1};     // Y = 1            -> 1
  spec.at(0, 1) = {0.05f, 0.05f, 0.05f, 1};  // Y = 0.05       -> 0
  spec.at(1, 1) = {0.0f, 0.0f, 1.3f, 1};     // Y = 0.0939       -> 0 (blue counts little)
  spec.at(2, 1) = {0.0f, 0.0f, 1.5f, 1};     // Y = 0.108        -> 1
  EXPECT_EQ(highlightMask(spec.view()), (Mask{0, 1, 1, 0, 0, 1}));
  EXPECT_EQ(highlightMask(spec.view(), 0.04f), (Mask{1, 1, 1, 1, 1, 1}));
  EXPECT_EQ(highlightMask(spec.view(), 2.0f), (Mask(6, 0)));
}

TEST(Holes, MeanOfOneMinusAlpha) {
  Image img(4, 1);
  const float alphas[4] = {1.0f, 0.0f, 0.75f, 0.25f};
  for (uint32_t x = 0; x < 4; ++x) img.at(x, 0)[3] = alphas[x];
  // (0 + 1 + 0.25 + 0.75) / 4 = 50 %; all values exact in binary, so 1e-12 is just headroom.
  EXPECT_NEAR(holePercent(img.view()), 50.0, 1e-12);
  EXPECT_NEAR(holePercent(alphas, 4), 50.0, 1e-12);
  const float clamped[2] = {1.5f, -0.5f};  // out-of-range alpha counts as covered / full hole
  EXPECT_NEAR(holePercent(clamped, 2), 50.0, 1e-12);
  EXPECT_NEAR(holePercent(Image(3, 3).view()), 0.0, 1e-12);  // alpha 1 everywhere
  EXPECT_TRUE(std::isnan(holePercent(nullptr, 0)));
}

TEST(Shift, StatsOverMaskInOutputPixels) {
  const float wbar[6] = {1.0f, -3.0f, 2.0f, 4.0f, -8.0f, 0.5f};
  const Mask mask = {1, 1, 0, 0, 0, 1};
  const ShiftStats s = shiftOverMask(wbar, mask, 3, 2, 0.5);  // 2x2 supersampling
  EXPECT_EQ(s.count, 3u);
  // |1|, |-3|, |0.5| halved: 0.5, 1.5, 0.25 -> mean 0.75, max 1.5 (exact in binary).
  EXPECT_NEAR(s.meanAbs, 0.75, 1e-12);
  EXPECT_NEAR(s.maxAbs, 1.5, 1e-12);
  const ShiftStats none = shiftOverMask(wbar, Mask(6, 0), 3, 2, 0.5);
  EXPECT_EQ(none.count, 0u);
  EXPECT_TRUE(std::isnan(none.meanAbs) && std::isnan(none.maxAbs));
  EXPECT_THROW(shiftOverMask(wbar, Mask(5, 1), 3, 2, 0.5), std::invalid_argument);
}

TEST(MeanAbsDiff, LinearRgb) {
  const Image a(3, 3, {0, 0, 0, 0}), b(3, 3, {0.1f, -0.2f, 0.3f, 9.0f});  // alpha ignored
  // Exact expected value from the float inputs; 1e-15 covers the double summation of 27 terms.
  const double expected = (double(0.1f) + double(0.2f) + double(0.3f)) / 3.0;
  EXPECT_NEAR(meanAbsDiff(a.view(), b.view()), expected, 1e-15);
}

TEST(Convert, ToRgbaExpandsChannels) {
  luster::engine::FloatImage grey;
  grey.width = 2;
  grey.height = 1;
  grey.channels = 1;
  grey.pixels = {0.25f, 0.5f};
  const std::vector<Rgba> rgba = toRgba(grey);
  ASSERT_EQ(rgba.size(), 2u);
  EXPECT_EQ(rgba[1], (Rgba{0.5f, 0.5f, 0.5f, 1.0f}));
}

// ---------------------------------------------------------------------------------------------
// Heat map
// ---------------------------------------------------------------------------------------------

TEST(HeatMap, ZeroAndMaxErrorHitTheEndsOfTheColourMap) {
  const std::array<float, 3> first = heatColour(0.0f), last = heatColour(1.0f);
  // The stops are exact 8-bit values / 255 (inferno #000004 and #fcffa4).
  EXPECT_EQ(first, (std::array<float, 3>{0.0f, 0.0f, 4.0f / 255.0f}));
  EXPECT_EQ(last, (std::array<float, 3>{252.0f / 255.0f, 1.0f, 164.0f / 255.0f}));
  EXPECT_EQ(heatColour(0.5f), (std::array<float, 3>{188.0f / 255.0f, 55.0f / 255.0f, 84.0f / 255.0f}));  // #bc3754
  EXPECT_EQ(heatColour(-1.0f), first);
  EXPECT_EQ(heatColour(7.0f), last);

  const Image a = texture(9, 5);
  const luster::engine::FloatImage zero = errorHeatMap(a.view(), a.view());
  ASSERT_EQ(zero.width, 9u);
  ASSERT_EQ(zero.height, 5u);
  ASSERT_EQ(zero.channels, 3u);
  for (uint32_t y = 0; y < 5; ++y)
    for (uint32_t x = 0; x < 9; ++x)
      for (uint32_t c = 0; c < 3; ++c) ASSERT_EQ(zero.at(x, y, c), first[c]);

  // Black against a very bright image: display error 1 >= maxError everywhere.
  const Image black(9, 5, {0, 0, 0, 1}), bright(9, 5, {1000.0f, 1000.0f, 1000.0f, 1});
  const luster::engine::FloatImage full = errorHeatMap(black.view(), bright.view(), 1.0f, 0.1f);
  for (uint32_t y = 0; y < 5; ++y)
    for (uint32_t x = 0; x < 9; ++x)
      for (uint32_t c = 0; c < 3; ++c) ASSERT_EQ(full.at(x, y, c), last[c]);
}

TEST(HeatMap, LightnessIncreasesWithError) {
  // Inferno's luma rises monotonically along the map, so a bigger error always looks brighter.
  double previous = -1;
  for (int i = 0; i <= 100; ++i) {
    const std::array<float, 3> c = heatColour(float(i) / 100.0f);
    const double y = 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2];
    EXPECT_GT(y, previous) << i;
    previous = y;
  }
}
