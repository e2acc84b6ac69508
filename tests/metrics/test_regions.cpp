// Tests of the region masks, ghost count and temporal error (engine/metrics/regions.h) on
// synthetic depth and images whose answers are known exactly: a step edge gives a 2-px band on
// each side, a known disocclusion is found from geometry alone, a 2-px rod is thin and a 5-px one
// is not, and a planted ghost is counted while a correct background is not.
#include "metrics/regions.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

using namespace luster::metrics;

namespace {

// A depth image of w x h, every pixel at q = background, with columns [x0, x1) at q = fg.
RegionDepth columns(uint32_t w, uint32_t h, float background, float fg, uint32_t x0, uint32_t x1) {
  RegionDepth d;
  d.width = w;
  d.height = h;
  d.nearest.assign(size_t(w) * h, background);
  for (uint32_t y = 0; y < h; ++y) {
    for (uint32_t x = x0; x < x1; ++x) d.nearest[size_t(y) * w + x] = fg;
  }
  d.farthest = d.nearest;
  return d;
}

std::vector<uint32_t> setColumns(const Mask& m, uint32_t w, uint32_t y) {
  std::vector<uint32_t> xs;
  for (uint32_t x = 0; x < w; ++x) {
    if (m[size_t(y) * w + x]) xs.push_back(x);
  }
  return xs;
}

}  // namespace

TEST(Regions, StepEdgeGivesTwoPixelBandOnEachSide) {
  // Background at 10 m (q = 0.1), foreground at 2 m (q = 0.5) from x = 16 on.
  const RegionDepth d = columns(32, 8, 0.1f, 0.5f, 16, 32);
  const Mask disc = discontinuityMask(d);
  EXPECT_EQ(setColumns(disc, 32, 3), (std::vector<uint32_t>{15, 16}));
  // The band: within 2 px of the two discontinuity pixels, i.e. x in 13..18, on every row.
  const Mask band = edgeBandMask(d);
  for (uint32_t y = 0; y < 8; ++y) EXPECT_EQ(setColumns(band, 32, y), (std::vector<uint32_t>{13, 14, 15, 16, 17, 18}));
  EXPECT_EQ(maskCount(band), 6u * 8u);
}

TEST(Regions, PlaneAtGrazingAngleIsNoEdge) {
  // q affine along x (a slanted plane) with steps of 30 % of q: large relative jumps, but every
  // jump equals its neighbours' slope, so nothing is a discontinuity.
  RegionDepth d;
  d.width = 16;
  d.height = 2;
  for (uint32_t y = 0; y < 2; ++y) {
    for (uint32_t x = 0; x < 16; ++x) d.nearest.push_back(0.02f + 0.05f * float(x));
  }
  d.farthest = d.nearest;
  EXPECT_EQ(maskCount(discontinuityMask(d)), 0u);
}

TEST(Regions, SupersampledDepthReducesToNearestAndFarthest) {
  // 2x2 samples per pixel; the right pixel has one foreground sample: it spans an edge.
  const std::vector<float> s = {0.1f, 0.1f, 0.1f, 0.5f,  //
                                0.1f, 0.1f, 0.1f, 0.1f};
  const RegionDepth d = reduceDepth(s, 2, 1, 2);
  EXPECT_EQ(d.nearest, (std::vector<float>{0.1f, 0.5f}));
  EXPECT_EQ(d.farthest, (std::vector<float>{0.1f, 0.1f}));
  EXPECT_EQ(discontinuityMask(d), (Mask{1, 1}));
  EXPECT_THROW(reduceDepth(s, 2, 2, 2), std::invalid_argument);
}

TEST(Regions, TwoPixelRodIsThinFivePixelRodIsNot) {
  const RegionDepth rod2 = columns(32, 4, 0.1f, 0.5f, 10, 12);
  EXPECT_EQ(setColumns(thinMask(rod2), 32, 2), (std::vector<uint32_t>{10, 11}));
  const RegionDepth rod3 = columns(32, 4, 0.1f, 0.5f, 10, 13);
  EXPECT_EQ(maskCount(thinMask(rod3)), 3u * 4u);
  const RegionDepth rod5 = columns(32, 4, 0.1f, 0.5f, 10, 15);
  EXPECT_EQ(maskCount(thinMask(rod5)), 0u);
  // A 2-px gap (farther than both sides) is not a thin object.
  const RegionDepth gap = columns(32, 4, 0.5f, 0.1f, 10, 12);
  EXPECT_EQ(maskCount(thinMask(gap)), 0u);
}

TEST(Regions, DisocclusionFromGeometry) {
  // Centre view: background q = 0.1 everywhere, a foreground block q = 0.5 at centre x in [20, 30).
  // Disparity d(q) = 20 * (q - 0.1) px: background 0, foreground 8 px. In the left eye (g = +1)
  // the block moves to [28, 38); eye pixels x in [20, 28) are background that the centre's block
  // hides (centre x = x - 0 is inside [20, 30)): exactly 8 disoccluded columns.
  const uint32_t w = 64, h = 3;
  const RegionDepth centre = columns(w, h, 0.1f, 0.5f, 20, 30);
  const RegionDepth left = columns(w, h, 0.1f, 0.5f, 28, 38);
  const DisparityModel model{20.0f, 0.1f};
  const Mask m = disocclusionMask(left, centre.nearest, model, +1);
  for (uint32_t y = 0; y < h; ++y)
    EXPECT_EQ(setColumns(m, w, y), (std::vector<uint32_t>{20, 21, 22, 23, 24, 25, 26, 27}));
  // The right eye (g = -1): the block at [12, 22), disocclusion on the other side, x in [22, 30).
  const RegionDepth right = columns(w, h, 0.1f, 0.5f, 12, 22);
  EXPECT_EQ(setColumns(disocclusionMask(right, centre.nearest, model, -1), w, 1),
            (std::vector<uint32_t>{22, 23, 24, 25, 26, 27, 28, 29}));
  // A point that projects outside the centre view is disoccluded too (the foreground at x = 0..3
  // of an eye whose centre position would be x - 8 < 0).
  const RegionDepth edge = columns(w, h, 0.1f, 0.5f, 0, 4);
  const RegionDepth flat = columns(w, h, 0.1f, 0.1f, 0, 0);
  EXPECT_EQ(setColumns(disocclusionMask(edge, flat.nearest, model, +1), w, 0), (std::vector<uint32_t>{0, 1, 2, 3}));
  EXPECT_THROW(disocclusionMask(left, centre.nearest, model, 0), std::invalid_argument);
}

TEST(Regions, GhostCounterCountsAPlantedGhostAndIgnoresARealBackground) {
  // Reference: dark background (0.1 display), bright foreground (0.9) in columns [20, 30).
  const uint32_t w = 64, h = 4;
  const RegionDepth d = columns(w, h, 0.1f, 0.5f, 20, 30);
  std::vector<Rgba> ref(size_t(w) * h, Rgba{0.1f, 0.1f, 0.1f, 1});
  for (uint32_t y = 0; y < h; ++y) {
    for (uint32_t x = 20; x < 30; ++x) ref[size_t(y) * w + x] = {0.9f, 0.9f, 0.9f, 1};
  }
  // Disparity step between foreground (q 0.5) and background (q 0.1): 20 * 0.4 = 8 px, so a ghost
  // may sit up to 8 + 2 px from the silhouette.
  const std::vector<int32_t> src = ghostSources(d, DisparityModel{20.0f, 0.1f});
  EXPECT_EQ(src[10], 20);  // 10 px left of the object: a possible ghost position
  EXPECT_EQ(src[9], -1);   // 11 px: too far for this disparity step
  EXPECT_EQ(src[25], -1);  // foreground pixels are never ghosts
  EXPECT_EQ(src[35], 29);
  ImageView refView = viewOf(ref, w, h);
  EXPECT_EQ(ghostCount(refView, refView, src), 0u) << "the reference itself has no ghost";
  // Planted: a bright copy of the foreground at x = 10 on one row (a 10-px ghost), plus an error
  // of another colour (blue, not like the foreground) at x = 12 on another row, and a bright
  // pixel too far from the object (x = 5), neither of which is a ghost.
  std::vector<Rgba> img = ref;
  img[size_t(1) * w + 10] = {0.85f, 0.85f, 0.85f, 1};
  img[size_t(2) * w + 12] = {0.1f, 0.1f, 0.45f, 1};
  img[size_t(3) * w + 5] = {0.85f, 0.85f, 0.85f, 1};
  EXPECT_EQ(ghostCount(viewOf(img, w, h), refView, src), 1u);
  // The mask marks that pixel alone (the bench's ghost crops are drawn from it).
  const Mask ghosts = ghostMask(viewOf(img, w, h), refView, src);
  for (size_t i = 0; i < ghosts.size(); ++i) EXPECT_EQ(ghosts[i] != 0, i == size_t(1) * w + 10) << "pixel " << i;
  // An error below 0.1 does not count, however foreground-like.
  img = ref;
  img[size_t(1) * w + 10] = {0.19f, 0.19f, 0.19f, 1};
  EXPECT_EQ(ghostCount(viewOf(img, w, h), refView, src), 0u);
}

TEST(Regions, TemporalErrorComparesChangesNotImages) {
  const uint32_t w = 10, h = 10;
  std::vector<Rgba> r0(100, Rgba{0.2f, 0.2f, 0.2f, 1}), r1(100, Rgba{0.4f, 0.4f, 0.4f, 1});
  // A method with a constant offset from the reference changes exactly as it does: no temporal error.
  std::vector<Rgba> m0(100, Rgba{0.25f, 0.25f, 0.25f, 1}), m1(100, Rgba{0.45f, 0.45f, 0.45f, 1});
  TemporalError t = temporalError(viewOf(m0, w, h), viewOf(m1, w, h), viewOf(r0, w, h), viewOf(r1, w, h));
  EXPECT_NEAR(t.unstableFraction, 0.0, 0.0);
  EXPECT_GT(t.psnr, 100.0);  // float rounding of 0.45 - 0.25 vs 0.4 - 0.2 only
  // 5 flickering pixels: the change differs by 0.5 in all channels -> MSE 0.25 * 5 / 100.
  for (size_t i = 0; i < 5; ++i) m1[i] = {0.95f, 0.95f, 0.95f, 1};
  t = temporalError(viewOf(m0, w, h), viewOf(m1, w, h), viewOf(r0, w, h), viewOf(r1, w, h));
  EXPECT_DOUBLE_EQ(t.unstableFraction, 0.05);
  EXPECT_NEAR(t.psnr, -10.0 * std::log10(0.25 * 5.0 / 100.0), 1e-4);
  // Over a mask of 10 pixels holding the 5 flickering ones: half unstable, MSE 0.25 / 2.
  Mask mask(100, 0);
  for (size_t i = 0; i < 10; ++i) mask[i] = 1;
  t = temporalError(viewOf(m0, w, h), viewOf(m1, w, h), viewOf(r0, w, h), viewOf(r1, w, h), 0.1f, &mask);
  EXPECT_DOUBLE_EQ(t.unstableFraction, 0.5);
  EXPECT_NEAR(t.psnr, -10.0 * std::log10(0.125), 1e-4);
  const Mask none(100, 0);
  EXPECT_TRUE(std::isnan(
      temporalError(viewOf(m0, w, h), viewOf(m1, w, h), viewOf(r0, w, h), viewOf(r1, w, h), 0.1f, &none).psnr));
}

TEST(Regions, PsnrOverMaskAndWorstWindow) {
  const uint32_t w = 20, h = 10;
  std::vector<float> err(size_t(w) * h, 0.0f);
  err[size_t(7) * w + 15] = 0.03f;  // one pixel of MSE 0.01 per channel
  Mask all(err.size(), 1), none(err.size(), 0);
  EXPECT_NEAR(psnrOverMask(err, all), -10.0 * std::log10(0.03 / (3.0 * 200.0)), 1e-5);  // 0.03f is a float
  EXPECT_TRUE(std::isnan(psnrOverMask(err, none)));
  const Window win = worstWindow(err, all, w, h, 4);
  EXPECT_TRUE(win.x <= 15 && 15 < win.x + 4 && win.y <= 7 && 7 < win.y + 4) << win.x << "," << win.y;
  std::vector<Rgba> a(err.size(), Rgba{0.5f, 0.5f, 0.5f, 1});
  const luster::engine::FloatImage strip = cropStrip(viewOf(a, w, h), viewOf(a, w, h), win, 3);
  EXPECT_EQ(strip.width, 3u * 12u + 2u * 3u);
  EXPECT_EQ(strip.height, 12u);
  EXPECT_THROW(cropStrip(viewOf(a, w, h), viewOf(a, w, h), Window{18, 0, 4, 4}, 1), std::invalid_argument);
}
