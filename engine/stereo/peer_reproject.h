// Luster engine: the field's published post-process stereo methods ("peers"), for the benchmark.
//
// Not a product feature (luster::passes does not know them): luster-bench runs them in the same
// rotation as Luster's passes, on the same cyclopean G-buffer, so that their speed and error sit
// next to Luster's in one table (docs/benchmark.md, "The field's baselines").
//
//   PeerKind::CryEngine    CryENGINE 3 post stereo (PostStereoPS in the CRYENGINE source release;
//                          Schulz, GDC Europe 2010): per eye 4 depth taps along the row at
//                          {0.5, 0.66, 1.0, 1.1} x the maximum separation, the nearest (largest
//                          disparity) wins, parallax from it, ONE bilinear colour fetch. No tile
//                          ranges, no hole detection: the min-depth dilation stretches the foreground.
//   PeerKind::Insomniac16  Insomniac, Ratchet & Clank: All 4 One: a parallax-occlusion-mapping-like
//                          march of 16 uniform steps over the frame's disparity range along the row,
//                          front-most first, the first crossing wins (POM's linear intersection).
//
// The "global" bounds come from the frame, as these engines have them: one disparity range
// [d_min, d_max] per frame, reduced over the frame's depth by the first pass (no tiles). CryENGINE's
// maximum separation is the rig's largest separation, which it sets to bound the scene's parallax;
// here it is the frame's own largest |d| (with its sign, i.e. the side that separation lies on):
// the tightest bound a frame-global method can have, so the peer is not handicapped by a looser rig
// bound (the near-plane disparity, clamped to 128 px, would put every tap off the scene), and it gets
// no local (per-tile) knowledge either. Insomniac marches [d_min, d_max], "the range the frame can have".
//
// Disparity comes from depth by the library's stereo geometry (luster/passes.h, the constants of
// luster::cpu::deriveConstants): the same d(sigma) Luster reprojects with. Both eyes, both layers.
// The specular each eye reprojects is an input per eye: the cyclopean specular for on-surface, or
// each eye's centre-space warped specular of a b = 0 library dispatch for microdisparity (which
// composes to Luster's spec(sigma + wbar(sigma))).
#pragma once

#include "vk/device.h"

#include <luster/passes.h>

#include <memory>
#include <string>

namespace luster::engine {

enum class PeerKind : uint32_t { CryEngine = 0, Insomniac16 = 1 };

/// A sampled input: its view and the layout it is in while the peer passes read it.
struct PeerInput {
  VkImageView view = VK_NULL_HANDLE;
  VkImageLayout layout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
};

/// One frame of a peer. Inputs and outputs are width x height (peers run at 1x). Before the call
/// the inputs' writes are visible to compute sampled reads; the outputs are in GENERAL, ordered
/// before compute storage writes. After it the outputs are written by COMPUTE_SHADER (storage write);
/// the caller adds its own barrier before reading them.
struct PeerDispatch {
  PeerKind kind = PeerKind::CryEngine;
  bool stereoPair = false;  ///< false: outputs D_L, D_R, S_L, S_R; true: composites L, R in outputs[0..1]
  uint32_t width = 0, height = 0;
  PeerInput depth;  ///< centre-view depth (any sampled depth or R32 format, luster/passes.h conventions)
  PeerInput diffuse;
  PeerInput specular[2];        ///< what the left [0] and right [1] eye reproject
  VkImageView outputs[4] = {};  ///< storage images, RGBA; outputs[2..3] unused with stereoPair
  float projection[16] = {};    ///< centre camera, column-major (luster/passes.h)
  DepthConvention depthConvention = DepthConvention::ReversedZ;
  StereoParams rig;               ///< interaxial and zero-parallax distance (microdisparity unused)
  float maxDisparityPx = 128.0f;  ///< the disparity clamp (the library context's maxDisparityPx)
  /// Optional: timestamps [first] start, [first + 1] after the range pass, [first + 2] = [first + 1]
  /// (no tile pass), [first + 3] after the reprojection (the library's four-stamp layout).
  VkQueryPool timestamps = VK_NULL_HANDLE;
  uint32_t firstTimestamp = 0;
};

class PeerReprojectPass {
 public:
  /// Builds both passes' pipelines (every kind, both output forms). nullptr with `error` on failure.
  static std::unique_ptr<PeerReprojectPass> create(Device& device, std::string& error);
  ~PeerReprojectPass();
  PeerReprojectPass(const PeerReprojectPass&) = delete;
  PeerReprojectPass& operator=(const PeerReprojectPass&) = delete;

  /// Records the range pass and the reprojection. false with `error` (nothing recorded) when the
  /// size is zero, an input or output view is missing, or the projection/rig is invalid.
  bool record(VkCommandBuffer cmd, const PeerDispatch& dispatch, std::string& error);

 private:
  PeerReprojectPass() = default;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace luster::engine
