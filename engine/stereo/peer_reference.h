// Luster engine: plain C++ reference of the peers (engine/stereo/peer_reproject.h), for the tests.
//
// A transcription of shaders/engine/peer_core.glsl and the two peer passes in float like the
// shaders: the frame's disparity range, each kind's source choice, the one colour fetch per layer.
#pragma once

#include "stereo/peer_reproject.h"

#include <array>
#include <string>
#include <vector>

namespace luster::engine {

/// The frame constants of the peers: the library's (luster::cpu::deriveConstants at 1x).
struct PeerConstants {
  float qScale = 0, qBias = 0, qFar = 0, dispScale = 0, qZeroParallax = 0, maxDisparity = 0;
};

/// Derives the constants from the centre projection and the rig, by the library's formulas.
/// false with `error` naming what is wrong (projection, zero-parallax distance, interaxial).
bool derivePeerConstants(const float projection[16], DepthConvention convention, const StereoParams& rig,
                         float maxDisparityPx, uint32_t width, PeerConstants& out, std::string& error);

using PeerRgba = std::array<float, 4>;

/// One centre view, row-major, top row first: depth (as sampled) and the colours each eye reprojects.
struct PeerFrame {
  uint32_t width = 0, height = 0;
  std::vector<float> depth;
  std::vector<PeerRgba> diffuse;
  std::vector<PeerRgba> specular[2];  ///< left, right (the same image for on-surface)
};

/// Left-eye disparity of one depth value (library geometry, clamped).
float peerDisparity(const PeerConstants& k, float depth);

/// The frame's disparity range.
struct PeerRange {
  float lo = 0, hi = 0;
};
PeerRange peerRange(const PeerFrame& f, const PeerConstants& k);

/// The continuous centre-row source (texel centres at integers, unclamped) eye g (+1 left, -1
/// right) of pixel (x, y) reads under `kind`.
float peerSource(PeerKind kind, const PeerFrame& f, const PeerConstants& k, const PeerRange& r, int g, int x, int y);

/// Both eyes, both layers (alpha 1): out[0] D_L, [1] D_R, [2] S_L, [3] S_R.
void peerReproject(PeerKind kind, const PeerFrame& f, const PeerConstants& k, std::vector<PeerRgba> out[4]);

}  // namespace luster::engine
