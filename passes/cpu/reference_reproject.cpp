// CPU reference, stage 2: per eye sample source selection (fast / search; exact in
// reference_exact.cpp), the diffuse and specular fetches, supersample filtering and the presentation transforms.
#include "reference_row.h"

#include "luster_shared.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace luster::cpu {
namespace {

using detail::clampi;
using detail::Row;
using detail::sanitize;

constexpr int kTile = 8;

float farDepth(DepthConvention c) { return c == DepthConvention::ReversedZ ? 0.0f : 1.0f; }
float nearerDepth(DepthConvention c, float a, float b) {
  return c == DepthConvention::ReversedZ ? std::max(a, b) : std::min(a, b);
}
// The input depth of the texel a fetch at (s, weight w on texel floor(s) + 1) is nearest to
// (luster_source_depth): copied, clamped to [0,1], non-finite as the far plane.
float sourceDepth(const Frame& f, DepthConvention c, float s, float w, int y) {
  const int x = clampi(int(std::floor(s)) + (w >= 0.5f ? 1 : 0), 0, int(f.width) - 1);
  const float v = f.depth[size_t(y) * f.width + size_t(x)];
  return std::isfinite(v) ? std::min(std::max(v, 0.0f), 1.0f) : farDepth(c);
}

// Search: march a "ray" of candidate disparities from hi down to lo (POM-style) and stop at the
// first sample whose own disparity reaches the ray; refine with one secant step.
// A bracket across a depth discontinuity takes the hit surface's own mapping instead of the secant,
// which would land between the two surfaces (a ramp of mixed colour through the disocclusion).
void selectSearch(const Row& r, int g, float x, float lo, float hi, uint32_t steps, EyeSample& out) {
  const float delta = (hi - lo) / float(steps);
  float prevSigma = 0.0f, prevPhi = 0.0f, prevD = 0.0f;
  for (uint32_t k = 0; k <= steps; ++k) {
    const float ray = hi - float(k) * delta;
    const float sigma = x - float(g) * ray;
    const float dHit = r.dNearest(sigma);
    const float phi = dHit - ray;
    if (phi >= 0.0f) {
      if (k == 0) {
        out.source = sigma;
      } else if (r.cut(prevD, dHit)) {
        out.source = x - float(g) * dHit;
      } else {
        const float t = prevPhi / (prevPhi - phi);
        out.source = prevSigma + (sigma - prevSigma) * t;
      }
      return;
    }
    prevSigma = sigma;
    prevPhi = phi;
    prevD = dHit;
  }
  out.outOfRange = true;
  out.source = prevSigma;
}

// Fast: CryENGINE-style. Four disparity taps across the range, keep the nearest (largest d).
void selectFast(const Row& r, int g, float x, float lo, float hi, EyeSample& out) {
  const float c[4] = {0.0f, 1.0f / 3.0f, 2.0f / 3.0f, 1.0f};
  float best = -1e30f;
  bool bestFp = false;
  for (float cj : c) {
    const float t = lo + cj * (hi - lo);
    const float d = r.dNearest(x - float(g) * t);
    // With the layer: a first-person tap beats any world tap, the nearest within a layer.
    const bool fp = r.layered && shader::luster_is_first_person(d);
    const bool better = fp != bestFp ? fp : d > best;
    best = better ? d : best;
    bestFp = better ? fp : bestFp;
  }
  out.source = x - float(g) * best;
}

}  // namespace

EyeSample reprojectSample(const Frame& f, const Maps& m, const TileRanges& t, const Settings& s, int g, int x, int y) {
  Row r{f, m, int(f.width), y};
  r.H = int(f.height);
  r.layered = !f.firstPersonMask.empty();
  const auto& range = t.range[size_t(y / kTile) * t.tilesX + size_t(x / kTile)];
  const float lo = g > 0 ? range[0] : range[2];
  const float hi = g > 0 ? range[1] : range[3];
  EyeSample out;
  detail::Selection sel;
  switch (s.mode) {
    case DibrMode::Exact:
      detail::selectExact(r, g, float(x), lo, hi, out, sel);
      break;
    case DibrMode::Search:
      selectSearch(r, g, float(x), lo, hi, s.searchSteps, out);
      break;
    case DibrMode::Fast:
      selectFast(r, g, float(x), lo, hi, out);
      break;
    case DibrMode::CopyFloor:
      out.source = float(x);
      out.diffuse = sanitize(f.diffuse[size_t(y) * r.W + x]);  // one texel fetch, no interpolation
      out.specular = sanitize(f.specular[size_t(y) * r.W + x]);
      out.depth = sourceDepth(f, s.depthConvention, out.source, 0.0f, y);
      return out;
  }
  const float clamped = std::min(std::max(out.source, 0.0f), float(r.W - 1));
  // Exact knows the side from its scan; fast and search read the two disparities around the source.
  const float w = s.mode == DibrMode::Exact ? (clamped != out.source ? 0.0f : sel.w) : r.sideWeight(clamped);
  out.source = clamped;
  out.depth = sourceDepth(f, s.depthConvention, out.source, w, y);
  out.diffuse = r.lerpRow(f.diffuse, out.source, w);
  float u = out.source, wu = w;
  if (s.specular == SpecularMode::Microdisparity && s.mode != DibrMode::CopyFloor) {
    u = std::min(std::max(u + r.lerpWbar(g > 0 ? m.wbarLeft : m.wbarRight, out.source, w), 0.0f), float(r.W - 1));
    // w-bar = 0 on the texel a discontinuous fetch keeps (w = 0 on both texels of a depth edge), so
    // u == source keeps its side; elsewhere u stays on the source's surface and blends linearly.
    wu = u == out.source ? w : u - std::floor(u);
  }
  out.specular = r.lerpRow(f.specular, u, wu);
  return out;
}

bool run(const Frame& f, const Settings& s, Maps& maps, StereoResult& res, const char** error) {
  FrameConstants k;
  if (!deriveConstants(s, f.width, k, error)) return false;
  computeMaps(f, s, k, maps);
  TileRanges tiles;
  computeTileRanges(maps, tiles, !f.firstPersonMask.empty());

  const uint32_t ss = s.supersample;
  const int Wi = int(f.width), Hi = int(f.height);
  res.width = f.width / ss;
  res.height = f.height / ss;
  const size_t no = size_t(res.width) * res.height, ni = size_t(Wi) * Hi;
  for (auto* v : {&res.diffuseLeft, &res.diffuseRight, &res.specularLeft, &res.specularRight}) {
    v->assign(no, Vec4{0, 0, 0, 0});
  }
  res.sourceLeft.assign(ni, 0.0f);
  res.sourceRight.assign(ni, 0.0f);
  res.holeLeft.assign(ni, 0.0f);
  res.holeRight.assign(ni, 0.0f);
  res.depthLeft.assign(no, farDepth(s.depthConvention));
  res.depthRight.assign(no, farDepth(s.depthConvention));
  res.holesLeft = res.holesRight = res.outOfRange = 0;

  const float norm = 1.0f / float(ss * ss);
  for (uint32_t Y = 0; Y < res.height; ++Y) {
    for (uint32_t X = 0; X < res.width; ++X) {
      const size_t o = size_t(Y) * res.width + X;
      for (int g : {+1, -1}) {
        Vec4 dsum{0, 0, 0, 0}, ssum{0, 0, 0, 0};
        float holes = 0.0f;
        float depth = farDepth(s.depthConvention);  // nearest of the s x s samples
        for (uint32_t j = 0; j < ss; ++j) {
          for (uint32_t i = 0; i < ss; ++i) {
            const int x = int(X * ss + i), y = int(Y * ss + j);
            const EyeSample e = reprojectSample(f, maps, tiles, s, g, x, y);
            for (int c = 0; c < 4; ++c) {
              dsum[size_t(c)] += e.diffuse[size_t(c)];
              ssum[size_t(c)] += e.specular[size_t(c)];
            }
            const size_t ii = size_t(y) * Wi + x;
            (g > 0 ? res.sourceLeft : res.sourceRight)[ii] = e.source;
            (g > 0 ? res.holeLeft : res.holeRight)[ii] = e.hole ? 1.0f : 0.0f;
            if (e.hole) (g > 0 ? res.holesLeft : res.holesRight)++;
            if (e.outOfRange) res.outOfRange++;
            holes += e.hole ? 1.0f : 0.0f;
            depth = nearerDepth(s.depthConvention, depth, e.depth);
          }
        }
        Vec4 dOut, sOut;
        for (int c = 0; c < 3; ++c) {
          dOut[size_t(c)] = dsum[size_t(c)] * norm;
          sOut[size_t(c)] = ssum[size_t(c)] * norm;
        }
        dOut[3] = sOut[3] = 1.0f - holes * norm;
        (g > 0 ? res.diffuseLeft : res.diffuseRight)[o] = dOut;
        (g > 0 ? res.specularLeft : res.specularRight)[o] = sOut;
        (g > 0 ? res.depthLeft : res.depthRight)[o] = depth;
      }
    }
  }
  return true;
}

Vec4 composite(const Vec4& d, const Vec4& s) { return {d[0] + s[0], d[1] + s[1], d[2] + s[2], d[3]}; }

Vec3 anaglyphDubois(const Vec3& l, const Vec3& r) {
  using namespace luster::display;
  return {luster_anaglyph_r(l[0], l[1], l[2], r[0], r[1], r[2]), luster_anaglyph_g(l[0], l[1], l[2], r[0], r[1], r[2]),
          luster_anaglyph_b(l[0], l[1], l[2], r[0], r[1], r[2])};
}

Vec4 encodeSrgb(const Vec4& c, float exposure) {
  using namespace luster::shader;
  return {luster_srgb_encode(luster_tonemap(c[0] * exposure)), luster_srgb_encode(luster_tonemap(c[1] * exposure)),
          luster_srgb_encode(luster_tonemap(c[2] * exposure)), c[3]};
}

}  // namespace luster::cpu
