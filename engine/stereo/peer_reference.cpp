// Luster engine: CPU reference of the peers (see peer_reference.h); line for line peer_core.glsl.
#include "stereo/peer_reference.h"

#include "engine/engine_shared.h"

#include <luster/reference.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace luster::engine {
namespace {

float tap(const PeerFrame& f, const PeerConstants& k, float s, int y) {
  const int i = std::clamp(int(std::floor(s + 0.5f)), 0, int(f.width) - 1);
  return peerDisparity(k, f.depth[size_t(y) * f.width + size_t(i)]);
}

float selectCryEngine(const PeerFrame& f, const PeerConstants& k, int g, int x, int y, float separation) {
  const float taps[4] = {0.5f, 0.66f, 1.0f, 1.1f};
  float best = -3.4e38f;
  for (float t : taps) best = std::max(best, tap(f, k, float(x) - float(g) * t * separation, y));
  return float(x) - float(g) * best;
}

float selectInsomniac(const PeerFrame& f, const PeerConstants& k, int g, int x, int y, float lo, float hi) {
  const int n = int(shader::LUSTER_ENG_PEER_INSOMNIAC_STEPS);
  const float delta = (hi - lo) / float(n - 1);
  float prevS = float(x), prevPhi = 0.0f;
  for (int i = 0; i < n; ++i) {
    const float ray = i == n - 1 ? lo : hi - float(i) * delta;
    const float s = float(x) - float(g) * ray;
    const float phi = tap(f, k, s, y) - ray;
    if (phi >= 0.0f) return i == 0 ? s : prevS + (s - prevS) * (prevPhi / (prevPhi - phi));
    prevS = s;
    prevPhi = phi;
  }
  return prevS;
}

PeerRgba fetch(const std::vector<PeerRgba>& t, uint32_t width, float s, int y) {
  const float c = std::clamp(s, 0.0f, float(width - 1));
  const int i0 = int(std::floor(c));
  const float fr = c - float(i0);
  const PeerRgba& a = t[size_t(y) * width + size_t(i0)];
  const PeerRgba& b = t[size_t(y) * width + size_t(std::min(i0 + 1, int(width) - 1))];
  PeerRgba o{};
  for (size_t ch = 0; ch < 3; ++ch) o[ch] = a[ch] + (b[ch] - a[ch]) * fr;
  o[3] = 1.0f;
  return o;
}

}  // namespace

bool derivePeerConstants(const float projection[16], DepthConvention convention, const StereoParams& rig,
                         float maxDisparityPx, uint32_t width, PeerConstants& out, std::string& error) {
  if (!(rig.interaxial >= 0.0f) || !std::isfinite(rig.interaxial) || !(rig.zeroParallaxDistance > 0.0f) ||
      !std::isfinite(rig.zeroParallaxDistance) || !(maxDisparityPx > 0.0f)) {
    error = "the rig needs interaxial >= 0, zeroParallaxDistance > 0 (finite) and maxDisparityPx > 0";
    return false;
  }
  cpu::Settings s;
  std::copy(projection, projection + 16, s.projection);
  s.depthConvention = convention;
  s.maxDisparityPx = maxDisparityPx;
  s.stereo = rig;
  s.stereo.microdisparity.constraints = nullptr;
  s.stereo.microdisparity.constraintCount = 0;
  cpu::FrameConstants k;
  const char* message = nullptr;
  if (!cpu::deriveConstants(s, width, k, &message)) {
    error = message ? message : "invalid projection";
    return false;
  }
  out = {k.qScale, k.qBias, k.qFar, k.dispScale, k.qZeroParallax, k.maxDisparity};
  return true;
}

float peerDisparity(const PeerConstants& k, float depth) {
  const float q = std::isfinite(depth) ? std::max(std::clamp(depth, 0.0f, 1.0f) * k.qScale + k.qBias, 0.0f) : k.qFar;
  return std::clamp(k.dispScale * (q - k.qZeroParallax), -k.maxDisparity, k.maxDisparity);
}

PeerRange peerRange(const PeerFrame& f, const PeerConstants& k) {
  PeerRange r{std::numeric_limits<float>::max(), std::numeric_limits<float>::lowest()};
  for (float d : f.depth) {
    const float v = peerDisparity(k, d);
    r.lo = std::min(r.lo, v);
    r.hi = std::max(r.hi, v);
  }
  return r;
}

float peerSource(PeerKind kind, const PeerFrame& f, const PeerConstants& k, const PeerRange& r, int g, int x, int y) {
  if (kind == PeerKind::Insomniac16) return selectInsomniac(f, k, g, x, y, r.lo, r.hi);
  return selectCryEngine(f, k, g, x, y, std::fabs(r.hi) >= std::fabs(r.lo) ? r.hi : r.lo);
}

void peerReproject(PeerKind kind, const PeerFrame& f, const PeerConstants& k, std::vector<PeerRgba> out[4]) {
  const PeerRange r = peerRange(f, k);
  const size_t n = size_t(f.width) * f.height;
  for (int i = 0; i < 4; ++i) out[i].assign(n, PeerRgba{});
  for (int y = 0; y < int(f.height); ++y) {
    for (int x = 0; x < int(f.width); ++x) {
      const size_t at = size_t(y) * f.width + size_t(x);
      for (int e = 0; e < 2; ++e) {
        const float s = peerSource(kind, f, k, r, e == 0 ? 1 : -1, x, y);
        out[e][at] = fetch(f.diffuse, f.width, s, y);
        out[2 + e][at] = fetch(f.specular[e], f.width, s, y);
      }
    }
  }
}

}  // namespace luster::engine
