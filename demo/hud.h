// The demo's HUD: a crosshair (and, in the viewer, the control panel's UI layer) drawn into each eye
// AFTER the reprojection, at a set depth, so it is never reprojected (no holes, no warp, no microdisparity):
// the way shipped stereo engines draw their UI. Its depth is a view distance: an element at
// distance z_hud appears, like any point at that distance, shifted by
//   +(f_px * b / 2) * (1/z_hud - 1/z_c) output px in the left eye and by the negative in the right
// (the rig's b and z_c, f_px = m[0][0] * W / 2; luster/passes.h, "Stereo rig").
#pragma once

#include "engine/engine_shared.h"
#include "io/image_io.h"

#include <cstdint>

namespace luster::demo {

struct HudSettings {
  bool enabled = true;
  /// View distance of the HUD plane, scene units (> 0), or 0 for automatic: kAutoHudDepthOfZeroParallax
  /// times the frame's zero-parallax distance, so the HUD floats just in front of the screen plane
  /// whatever the rig (a fixed distance would leave the comfort budget when the automatic rig moves
  /// the screen plane out: 1.5 against z_c 4.8 is ~19 px per eye at 1280 px).
  float depth = 0.0f;
};

/// The automatic HUD depth as a fraction of z_c. At 0.75 the HUD's crossed parallax is a third of
/// the parallax of infinity, f_px b / z_c (f_px b (1/(0.75 z_c) - 1/z_c) = f_px b / (3 z_c)), so it
/// stays within a third of the rig's uncrossed budget, which the automatic rig keeps.
inline constexpr float kAutoHudDepthOfZeroParallax = 0.75f;

/// The HUD's view distance for a frame whose zero-parallax distance is `zeroParallax`.
inline float hudDepthOf(const HudSettings& hud, float zeroParallax) {
  return hud.depth > 0.0f ? hud.depth : kAutoHudDepthOfZeroParallax * zeroParallax;
}

/// The left eye's horizontal shift (output px) of a HUD element at distance `hudDepth`; the right
/// eye's is the negative. `projXX` = m[0][0] of the centre projection, `width` the eye width.
float hudShiftPx(float projXX, uint32_t width, float interaxial, float zeroParallax, float hudDepth);

/// Draws a crosshair centred on the continuous position (cx, cy) (output px, pixel centres at +0.5)
/// into a linear RGBA image: two white bars of `arm` x `thickness` px over a black halo (the same
/// bars grown by `outline` px on every side), each blended by the exact area each pixel shares with
/// it (so a sub-pixel shift moves the drawn mass by exactly that much). present.frag draws the same.
void drawCrosshair(engine::FloatImage& image, float cx, float cy, float arm = engine::shader::LUSTER_ENG_HUD_ARM_PX,
                   float thickness = engine::shader::LUSTER_ENG_HUD_THICKNESS_PX,
                   float outline = engine::shader::LUSTER_ENG_HUD_OUTLINE_PX);

/// The crosshair in both eyes: at the image centre shifted by +-hudShiftPx.
void drawHudCrosshair(engine::FloatImage& left, engine::FloatImage& right, float shiftPx);

/// Where a framebuffer position (px, e.g. the cursor) lands in an eye: undoes the display pass's
/// letterbox (`pp` offsetX/offsetY/scale) and layout (`pp.view`: the half of a side-by-side or
/// top-bottom canvas it lies in; a map view's input-size canvas is scaled to the eye size). With
/// `hudShifted` it also undoes that eye's HUD shift (+pp.hudShift left, -pp.hudShift right), giving
/// the position in the UI layer that present.frag shows there; the anaglyph fuses both eyes' layers
/// at the unshifted position, so it gets no shift. (x, y) are eye output px (continuous, pixel
/// centres at +0.5); false when the position lies outside the canvas (x, y still set).
bool framebufferToEye(const engine::shader::LusterEngPresentParams& pp, float fbX, float fbY, bool hudShifted, float& x,
                      float& y);

}  // namespace luster::demo
