// CPU reference, stage 1: frame constants, disparity and the microdisparity weights
// w = w_b * w_c * w_e * w_a (paper section 3), the warp maps wbar, and the tile ranges.
#include "luster/reference.h"

#include "frame_constants.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace luster::cpu {
namespace {

constexpr int kTile = 8;
// The shader's constants (luster_shared.h), so that the reference cannot drift from them.
constexpr float kSlopeEps = shader::LUSTER_SPHERE_SLOPE_EPS;
constexpr float kMaxOwnSlope = shader::LUSTER_MAX_OWN_SLOPE;  // a pixel seen edge-on

bool finite(float v) { return std::isfinite(v); }

int clampi(int v, int lo, int hi) { return std::min(std::max(v, lo), hi); }

}  // namespace

bool deriveConstants(const Settings& s, uint32_t inputWidth, FrameConstants& k, const char** error) {
  // The library's own derivation (passes/src/frame_constants.cpp), so CPU and GPU cannot differ.
  FrameInputs in;
  in.projection = s.projection;
  in.depthConvention = s.depthConvention;
  in.inputWidth = inputWidth;
  in.inputHeight = 1;  // the constants below do not depend on the height
  in.supersample = s.supersample;
  in.maxDisparityPx = s.maxDisparityPx;
  in.stereo = s.stereo;
  in.normalFormat = s.normalFormat;
  in.stereo.microdisparity.constraintCount = uint32_t(s.constraints.size());
  in.firstPerson = &s.firstPerson;
  shader::LusterPrepareParams p{};
  static thread_local std::string message;  // *error points here until the next call on this thread
  if (!deriveFrameConstants(in, p, message)) {
    *error = message.c_str();
    return false;
  }
  k.qScale = p.qScale;
  k.qBias = p.qBias;
  k.qFar = p.qFar;
  k.dispScale = p.dispScale;
  k.qZeroParallax = p.qZeroParallax;
  k.maxDisparity = p.maxDisparity;
  k.wb = p.wb;
  k.wMax = p.wMax;
  k.searchRadius = int(std::ceil(k.wMax));
  k.fadeScale = p.fadeScale;
  k.fadeBias = p.fadeBias;
  k.glossInvKnee4 = p.glossInvKnee4;
  k.glossFloor = p.glossFloor;
  k.slopeNoise = p.slopeNoise;
  k.rayScale = p.rayScale;
  k.rayBias = p.rayBias;
  k.fpDispScale = p.fpDispScale;
  k.fpQZeroParallax = p.fpQZeroParallax;
  k.fpWb = p.fpWb;
  k.fpFadeScale = p.fpFadeScale;
  k.fpFadeBias = p.fpFadeBias;
  return true;
}

void computeMaps(const Frame& f, const Settings& s, const FrameConstants& k, Maps& out) {
  const int W = int(f.width), H = int(f.height);
  const size_t n = size_t(W) * size_t(H);
  out.width = f.width;
  out.height = f.height;
  out.disparity.assign(n, 0.0f);
  out.wc.assign(n, 0.0f);
  out.we.assign(n, 0.0f);
  out.wa.assign(n, 1.0f);
  out.w.assign(n, 0.0f);
  out.wg.assign(n, 1.0f);
  out.wz.assign(n, 0.0f);
  const bool rough = !f.roughness.empty();
  const bool fade = s.stereo.microdisparity.distanceFade;
  const bool layered = !f.firstPersonMask.empty();
  auto firstPerson = [&](int x, int y) {
    return layered && f.firstPersonMask[size_t(y) * W + size_t(clampi(x, 0, W - 1))] >= 0.5f;
  };
  out.wbarLeft.assign(n, 0.0f);
  out.wbarRight.assign(n, 0.0f);
  out.clamped = out.nonFinite = 0;

  // q = 1/z per pixel; non-finite depth is the far plane; depth clamped to [0,1].
  std::vector<float> q(n);
  for (size_t i = 0; i < n; ++i) {
    const float d = f.depth[i];
    if (!finite(d)) out.nonFinite++;
    q[i] = finite(d) ? std::max(std::min(std::max(d, 0.0f), 1.0f) * k.qScale + k.qBias, 0.0f) : k.qFar;
  }
  // Slope g_x = n_x / n_z in our view space (z toward the viewer) equals the paper's -n_x / n_z
  // (z away); its sign does not depend on the normal's orientation. Measured in the frame of the
  // view ray x / -z = u (the centre pixel's: the normal turned about the vertical axis by atan u),
  // so a camera turn does not change it. The denominator keeps at least 1e-4 |n|: silhouettes get
  // huge slopes (w_c = 0), a level floor (n_x = n_z = 0) slope 0. NaN marks a zero or non-finite normal.
  auto slope = [&](size_t i, float u) {
    const Vec3& n0 = f.normal[i];
    const float nv[3] = {n0[0] + u * n0[2], n0[1] * std::sqrt(1.0f + u * u), n0[2] - u * n0[0]};
    const float len = std::sqrt(nv[0] * nv[0] + nv[1] * nv[1] + nv[2] * nv[2]);
    const bool ok = finite(len) && len > 0.0f;
    const float denom = std::max(std::fabs(nv[2]), kSlopeEps * len) * (nv[2] < 0.0f ? -1.0f : 1.0f);
    return ok ? nv[0] / denom : std::numeric_limits<float>::quiet_NaN();
  };

  const float ssInv = 1.0f / float(s.supersample);
  for (int y = 0; y < H; ++y) {
    for (int x = 0; x < W; ++x) {
      const size_t i = size_t(y) * W + x;
      const int xl = clampi(x - 1, 0, W - 1), xr = clampi(x + 1, 0, W - 1);
      const int yu = clampi(y - 1, 0, H - 1), yd = clampi(y + 1, 0, H - 1);

      // Each pixel with its layer's rig; with the layer the lowest bit of d carries it.
      const bool fp = firstPerson(x, y);
      float d = (fp ? k.fpDispScale : k.dispScale) * (q[i] - (fp ? k.fpQZeroParallax : k.qZeroParallax));
      if (std::fabs(d) > k.maxDisparity) {
        out.clamped++;
        d = std::min(std::max(d, -k.maxDisparity), k.maxDisparity);
      }
      out.disparity[i] = layered ? shader::luster_with_layer(d, fp) : d;

      // w_c: curvature from the horizontal derivative of the slope, per output pixel.
      // The pixel's own normal must be valid too, though h_x does not read it.
      const float u = (float(x) + 0.5f) * k.rayScale + k.rayBias;
      const float gl = slope(size_t(y) * W + xl, u), gr = slope(size_t(y) * W + xr, u), gc = slope(i, u);
      // |h| less what the normal format's quantisation can cause: (1 + g^2) per radian of error.
      const float noiseL = k.slopeNoise * (1.0f + gl * gl), noiseR = k.slopeNoise * (1.0f + gr * gr);
      // Per on-axis pixel of view angle: a pixel at u spans 1 / (1 + u^2) of an on-axis pixel's angle.
      const float h = std::max(std::fabs((gr - gl) * 0.5f) - 0.5f * (noiseL + noiseR), 0.0f) * float(s.supersample) *
                      (1.0f + u * u);
      // Edge-on pixel, unless it and its neighbours share one slope (a plane through the view axis).
      const bool planar = std::fabs(gc - gl) <= noiseL && std::fabs(gr - gc) <= noiseR;
      const bool ownOk = finite(gc) && (planar || std::fabs(gc) < kMaxOwnSlope);
      const float wc = ownOk && finite(h)
                           ? std::min(std::max(1.0f - std::fabs(h) / s.stereo.microdisparity.cmax, 0.0f), 1.0f)
                           : 0.0f;

      // w_e: 3x3 Laplacian of q = 1/z (affine in NDC depth: zero on any plane), relative to q so
      // the threshold is scale-free.
      const float lap =
          q[size_t(y) * W + xl] + q[size_t(y) * W + xr] + q[size_t(yu) * W + x] + q[size_t(yd) * W + x] - 4.0f * q[i];
      const float we = std::fabs(lap) > s.stereo.microdisparity.edgeThreshold * q[i] ? 0.0f : 1.0f;

      // w_a = 2^s, Gaussian RBFs in output pixels.
      float sum = 0.0f;
      const float px = (float(x) + 0.5f) * ssInv, py = (float(y) + 0.5f) * ssInv;
      for (const Constraint& c : s.constraints) {
        // The constraint in the input's output-px frame (x + G), as the GPU path uploads it.
        const float dx = px - (c.x + float(s.guardBand)), dy = py - c.y;
        sum += std::exp(-c.falloff * (dx * dx + dy * dy)) * c.strength;
      }
      sum = std::min(std::max(sum, -kMaxConstraintStrength), kMaxConstraintStrength);
      const float wa = std::exp2(sum);

      // w_z: smoothstep in q, 1 up to the fade distance, 0 from twice it (only with the fade on).
      float wz = 1.0f;
      if (fade) {
        const float t = std::min(
            std::max(q[i] * (fp ? k.fpFadeScale : k.fadeScale) + (fp ? k.fpFadeBias : k.fadeBias), 0.0f), 1.0f);
        wz = t * t * (3.0f - 2.0f * t);
      }

      // w_g: glossiness from the perceptual roughness (alpha = r^2), only with the input.
      float wg = 1.0f;
      if (rough) {
        float r = f.roughness[i];
        r = finite(r) ? std::min(std::max(r, 0.0f), 1.0f) : 1.0f;
        const float r2 = r * r;
        wg = k.glossFloor + (1.0f - k.glossFloor) / std::sqrt(1.0f + r2 * r2 * k.glossInvKnee4);
      }

      float w = (fp ? k.fpWb : k.wb) * wc * we * wa;
      if (rough) w *= wg;
      if (fade) w *= wz;
      // The shift stops at the first-person layer's outline (never carried across the layers).
      if (layered && (firstPerson(x - 1, y) != fp || firstPerson(x + 1, y) != fp)) w = 0.0f;
      w = finite(w) ? std::min(std::max(w, 0.0f), k.wMax) : 0.0f;
      out.wg[i] = wg;
      out.wz[i] = wz;
      out.wc[i] = wc;
      out.we[i] = we;
      out.wa[i] = wa;
      out.w[i] = w;
    }
  }

  // Gathered warp maps: wbar_L(x) = +min_{i>=0} w(x+i) + i, wbar_R(x) = -min_{i>=0} w(x-i) + i.
  // w <= wMax, so terms with i > searchRadius never win.
  for (int y = 0; y < H; ++y) {
    for (int x = 0; x < W; ++x) {
      float bestL = std::numeric_limits<float>::infinity(), bestR = bestL;
      for (int i = 0; i <= k.searchRadius; ++i) {
        if (x + i < W) bestL = std::min(bestL, out.w[size_t(y) * W + x + i] + float(i));
        if (x - i >= 0) bestR = std::min(bestR, out.w[size_t(y) * W + x - i] + float(i));
      }
      out.wbarLeft[size_t(y) * W + x] = bestL;
      out.wbarRight[size_t(y) * W + x] = -bestR;
    }
  }
}

void computeTileRanges(const Maps& maps, TileRanges& t, bool firstPersonLayer) {
  const int W = int(maps.width), H = int(maps.height);
  t.tilesX = uint32_t((W + kTile - 1) / kTile);
  t.tilesY = uint32_t((H + kTile - 1) / kTile);
  const size_t nt = size_t(t.tilesX) * t.tilesY;
  t.tileMin.assign(nt, std::numeric_limits<float>::infinity());
  t.tileMax.assign(nt, -std::numeric_limits<float>::infinity());
  t.range.assign(nt, {0, 0, 0, 0});
  std::vector<bool> holdsFirstPerson(nt, false);
  for (int y = 0; y < H; ++y) {
    for (int x = 0; x < W; ++x) {
      const size_t ti = size_t(y / kTile) * t.tilesX + size_t(x / kTile);
      const float d = maps.disparity[size_t(y) * W + x];
      t.tileMin[ti] = std::min(t.tileMin[ti], d);
      t.tileMax[ti] = std::max(t.tileMax[ti], d);
      if (firstPersonLayer && shader::luster_is_first_person(d)) holdsFirstPerson[ti] = true;
    }
  }
  const int TX = int(t.tilesX);
  for (int ty = 0; ty < int(t.tilesY); ++ty) {
    float rowLo = std::numeric_limits<float>::infinity(), rowHi = -rowLo;
    for (int tx = 0; tx < TX; ++tx) {
      rowLo = std::min(rowLo, t.tileMin[size_t(ty) * TX + tx]);
      rowHi = std::max(rowHi, t.tileMax[size_t(ty) * TX + tx]);
    }
    for (int tx = 0; tx < TX; ++tx) {
      const int x0 = tx * kTile, x1 = std::min(x0 + kTile - 1, W - 1);
      // Sources that can reach this tile: sigma = x - g*d with d in the row's range, +-1 for the
      // segment's second end. The union of those tiles' own ranges is the tile's search range.
      auto unionOver = [&](float s0, float s1, float& lo, float& hi) {
        const int a = clampi(int(std::floor(s0)), 0, W - 1) / kTile;
        const int b = clampi(int(std::floor(s1)), 0, W - 1) / kTile;
        lo = std::numeric_limits<float>::infinity();
        hi = -lo;
        bool reach = false;
        for (int j = a; j <= b; ++j) {
          lo = std::min(lo, t.tileMin[size_t(ty) * TX + j]);
          hi = std::max(hi, t.tileMax[size_t(ty) * TX + j]);
          reach = reach || holdsFirstPerson[size_t(ty) * TX + j];
        }
        // With the layer, lo's lowest bit: can a first-person source reach this tile (tiles.comp)?
        if (firstPersonLayer) lo = shader::luster_with_layer(lo, reach);
      };
      auto& r = t.range[size_t(ty) * TX + tx];
      unionOver(float(x0) - rowHi - 1.0f, float(x1) - rowLo + 1.0f, r[0], r[1]);
      unionOver(float(x0) + rowLo - 1.0f, float(x1) + rowHi + 1.0f, r[2], r[3]);
    }
  }
}

}  // namespace luster::cpu
