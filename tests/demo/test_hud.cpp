// demo/hud.h's cursor mapping (no GPU): a framebuffer position goes back through the display
// pass's letterbox and layout to an eye, and (for the UI layer) through that eye's HUD shift, the
// inverse of how present.frag places the layer: the left eye shows UI point u at canvas u + s, the
// right eye at u - s (plus the eye's origin in the canvas), the anaglyph both fused at u. And the
// crosshair's look: a white core with a black rim, so it reads on bright and on dark backgrounds.
#include "hud.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <utility>

namespace {

using Params = luster::engine::shader::LusterEngPresentParams;

// A 200 x 100 eye, the canvas letterboxed at scale 1.5 from (10, 20); HUD shift 3.25 px.
Params params(int view) {
  Params p{};
  p.view = view;
  p.outW = 200, p.outH = 100;
  p.inW = 400, p.inH = 200;  // a map view's input (2 x 2 supersampling)
  p.offsetX = 10.0f, p.offsetY = 20.0f, p.scale = 1.5f;
  p.hudShift = 3.25f;
  return p;
}
/// Canvas px to framebuffer px (what the letterbox does).
float fbX(const Params& p, float canvasX) { return p.offsetX + canvasX * p.scale; }
float fbY(const Params& p, float canvasY) { return p.offsetY + canvasY * p.scale; }

constexpr float kEps = 1e-4f;  // float round-off of the scale and offset (|values| < 1000)

TEST(HudCursor, SideBySideUndoesEachHalfsShift) {
  const Params p = params(1);
  const float ux = 50.5f, uy = 40.5f;  // a point of the UI layer
  float x = 0, y = 0;
  // Left half: the layer is drawn at u + s.
  ASSERT_TRUE(luster::demo::framebufferToEye(p, fbX(p, ux + p.hudShift), fbY(p, uy), true, x, y));
  EXPECT_NEAR(x, ux, kEps);
  EXPECT_NEAR(y, uy, kEps);
  // Right half: at W + u - s.
  ASSERT_TRUE(luster::demo::framebufferToEye(p, fbX(p, 200.0f + ux - p.hudShift), fbY(p, uy), true, x, y));
  EXPECT_NEAR(x, ux, kEps);
  EXPECT_NEAR(y, uy, kEps);
  // Without the shift (the pick of a scene point): the eye pixel itself.
  ASSERT_TRUE(luster::demo::framebufferToEye(p, fbX(p, 200.0f + ux), fbY(p, uy), false, x, y));
  EXPECT_NEAR(x, ux, kEps);
}

TEST(HudCursor, TopBottomShiftsHorizontallyPerHalf) {
  const Params p = params(2);
  float x = 0, y = 0;
  ASSERT_TRUE(luster::demo::framebufferToEye(p, fbX(p, 20.0f + p.hudShift), fbY(p, 30.0f), true, x, y));
  EXPECT_NEAR(x, 20.0f, kEps);
  EXPECT_NEAR(y, 30.0f, kEps);
  ASSERT_TRUE(luster::demo::framebufferToEye(p, fbX(p, 20.0f - p.hudShift), fbY(p, 100.0f + 30.0f), true, x, y));
  EXPECT_NEAR(x, 20.0f, kEps);
  EXPECT_NEAR(y, 30.0f, kEps);
}

TEST(HudCursor, OneEyeViewsAndTheAnaglyph) {
  float x = 0, y = 0;
  Params p = params(3);  // left eye: +s
  ASSERT_TRUE(luster::demo::framebufferToEye(p, fbX(p, 60.0f), fbY(p, 10.0f), true, x, y));
  EXPECT_NEAR(x, 60.0f - p.hudShift, kEps);
  p = params(4);  // right eye: -s
  ASSERT_TRUE(luster::demo::framebufferToEye(p, fbX(p, 60.0f), fbY(p, 10.0f), true, x, y));
  EXPECT_NEAR(x, 60.0f + p.hudShift, kEps);
  p = params(0);  // anaglyph: the two layers fuse at the unshifted position
  ASSERT_TRUE(luster::demo::framebufferToEye(p, fbX(p, 60.0f), fbY(p, 10.0f), true, x, y));
  EXPECT_NEAR(x, 60.0f, kEps);
  EXPECT_NEAR(y, 10.0f, kEps);
}

TEST(HudCursor, MapViewScalesTheInputCanvasToTheEyeUnshifted) {
  const Params p = params(5);  // canvas 400 x 200 (the input size), the layer stretched over it
  float x = 0, y = 0;
  ASSERT_TRUE(luster::demo::framebufferToEye(p, fbX(p, 300.0f), fbY(p, 150.0f), true, x, y));
  EXPECT_NEAR(x, 150.0f, kEps);
  EXPECT_NEAR(y, 75.0f, kEps);
}

TEST(HudCursor, OutsideTheCanvasIsReported) {
  float x = 0, y = 0;
  const Params sbs = params(1), left = params(3);
  EXPECT_FALSE(luster::demo::framebufferToEye(sbs, 5.0f, fbY(sbs, 10.0f), true, x, y));  // the letterbox bar
  EXPECT_TRUE(luster::demo::framebufferToEye(sbs, fbX(sbs, 399.0f), fbY(sbs, 10.0f), true, x, y));
  EXPECT_FALSE(luster::demo::framebufferToEye(sbs, fbX(sbs, 401.0f), fbY(sbs, 10.0f), true, x, y));
  EXPECT_FALSE(luster::demo::framebufferToEye(left, fbX(left, 201.0f), fbY(left, 10.0f), true, x, y));
  EXPECT_FALSE(luster::demo::framebufferToEye(left, fbX(left, 10.0f), fbY(left, 101.0f), true, x, y));
  // Outside, the position is still given (ImGui keeps a drag going past the edge).
  EXPECT_NEAR(x, 10.0f - left.hudShift, kEps);
}

// A 40 x 40 linear image of one grey level (3 channels).
luster::engine::FloatImage flat(float value) {
  luster::engine::FloatImage img;
  img.width = img.height = 40;
  img.channels = 3;
  img.pixels.assign(size_t(40) * 40 * 3, value);
  return img;
}

// On a bright wall (linear 0.9, brighter than the tonemapped walkthrough's walls) the cross must
// not vanish: centred on the pixel corner (20, 20), its 12 x 2 bars cover x 14..26 / y 19..21 and
// the 1 px rim the ring around them. The rim is black (the halo covers those pixels fully), the
// core white, and the rest of the image untouched.
TEST(HudCrosshair, AnOutlineDarkerThanABrightBackgroundRimsTheWhiteCore) {
  const float bright = 0.9f;
  luster::engine::FloatImage img = flat(bright);
  luster::demo::drawCrosshair(img, 20.0f, 20.0f);
  for (uint32_t c = 0; c < 3; ++c) {
    EXPECT_FLOAT_EQ(img.at(16, 19, c), 1.0f) << "the horizontal arm's core";
    EXPECT_FLOAT_EQ(img.at(20, 15, c), 1.0f) << "the vertical arm's core";
    // The rim next to the core: above and below the arm, past its ends, beside the vertical arm.
    const std::pair<uint32_t, uint32_t> rim[] = {{16, 18}, {16, 21}, {13, 19}, {26, 20}, {18, 15}, {21, 24}};
    for (const auto& [x, y] : rim) {
      EXPECT_LT(img.at(x, y, c), 0.1f * bright) << "rim pixel (" << x << ", " << y << ") is not darker";
    }
    EXPECT_FLOAT_EQ(img.at(16, 17, c), bright) << "outside the rim";
    EXPECT_FLOAT_EQ(img.at(12, 19, c), bright) << "past the rim at the arm's end";
    EXPECT_FLOAT_EQ(img.at(17, 17, c), bright) << "the corner between the arms is not outlined";
  }
}

// On a dark background the white core is what shows: brighter than the background by most of the range.
TEST(HudCrosshair, TheWhiteCoreReadsOnADarkBackground) {
  luster::engine::FloatImage img = flat(0.02f);
  luster::demo::drawCrosshair(img, 20.0f, 20.0f);
  EXPECT_FLOAT_EQ(img.at(16, 19, 0), 1.0f);
  EXPECT_LE(img.at(16, 18, 0), 0.02f) << "the rim never brightens";
}

// Sub-pixel centres blend by area: shifted by 0.5 px, the cross's column sums are symmetric about
// its centre (what the per-eye HUD shift relies on: a shift s moves the drawing by exactly s).
TEST(HudCrosshair, ASubPixelCentreKeepsTheDrawingSymmetric) {
  luster::engine::FloatImage img = flat(0.5f);
  luster::demo::drawCrosshair(img, 20.5f, 20.0f);  // the centre is the middle of column 20
  for (uint32_t d = 1; d < 10; ++d) {
    float lhs = 0, rhs = 0;
    for (uint32_t y = 0; y < 40; ++y) lhs += img.at(20 - d, y, 0), rhs += img.at(20 + d, y, 0);
    EXPECT_NEAR(lhs, rhs, 1e-5f) << "columns 20 -+ " << d;  // float sums of ~40 values <= 1
  }
}

}  // namespace
