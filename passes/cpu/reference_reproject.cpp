// CPU reference, stage 2: per eye sample source selection (fast / search / exact), the diffuse
// and specular fetches, supersample filtering and the presentation transforms.
#include "luster/reference.h"

#include "luster_shared.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace luster::cpu {
namespace {

constexpr int kTile = 8;
constexpr float kStretchLimit = shader::LUSTER_STRETCH_LIMIT_PX;

int clampi(int v, int lo, int hi) { return std::min(std::max(v, lo), hi); }

// w-bar as the GPU stores it between the warp map and the reproject: 16-bit fixed point, round half
// to even (the shader's roundEven; the scale is a power of two, so v * scale is exact on both sides).
float quantiseWbar(float v) {
  const float q = std::nearbyint(v * shader::LUSTER_WBAR_SCALE);
  return std::min(std::max(q, -shader::LUSTER_WBAR_LIMIT), shader::LUSTER_WBAR_LIMIT) / shader::LUSTER_WBAR_SCALE;
}

Vec4 sanitize(Vec4 c) {
  for (float& v : c) {
    if (!std::isfinite(v)) return Vec4{0, 0, 0, 0};
  }
  return c;
}

struct Row {
  const Frame& f;
  const Maps& m;
  int W;
  int y;
  float d(int x) const { return m.disparity[size_t(y) * W + clampi(x, 0, W - 1)]; }
  float dNearest(float s) const { return d(int(std::floor(s + 0.5f))); }
  int H = 1;
  bool layered = false;  // the first-person layer: each disparity's lowest bit is its pixel's layer
  // A depth discontinuity between neighbouring disparities (luster_cut): with the layer, also a layer change.
  bool cut(float d0, float d1) const {
    return std::fabs(d1 - d0) >= kStretchLimit ||
           (layered && shader::luster_is_first_person(d0) != shader::luster_is_first_person(d1));
  }
  // Weight of texel floor(s) + 1 in a row fetch at s (luster_side_weight): linear on a surface;
  // across a depth discontinuity the texel whose one-pixel footprint holds the sample, alone.
  float sideWeight(float s) const {
    const float i0 = std::floor(s), t = s - i0;
    const float d0 = d(int(i0)), d1 = d(int(i0) + 1);
    return cut(d0, d1) ? (t >= 0.5f ? 1.0f : 0.0f) : t;
  }
  // Blend of the row's two texels at s (clamp-to-edge) with weight t on the second, each sanitised
  // before the blend, as the shader's fetch does: a non-finite texel affects only its own footprint.
  Vec4 lerpRow(const std::vector<Vec4>& v, float s, float t) const {
    const int i0 = int(std::floor(s));
    const Vec4 a = sanitize(v[size_t(y) * W + clampi(i0, 0, W - 1)]);
    const Vec4 b = sanitize(v[size_t(y) * W + clampi(i0 + 1, 0, W - 1)]);
    Vec4 r{};
    for (size_t c = 0; c < r.size(); ++c) r[c] = a[c] + (b[c] - a[c]) * t;
    return r;
  }
  // w-bar at s like luster_wbar_at: the two stored (16-bit) texels of the row, blended with weight t.
  float lerpWbar(const std::vector<float>& v, float s, float t) const {
    const int i0 = int(std::floor(s));
    const float a = quantiseWbar(v[size_t(y) * W + clampi(i0, 0, W - 1)]);
    const float b = quantiseWbar(v[size_t(y) * W + clampi(i0 + 1, 0, W - 1)]);
    return a + (b - a) * t;
  }
};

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

// What exact mode's scan knows besides the source: the weight of texel floor(source) + 1 in the
// fetch, i.e. which side of a discontinuity the sample is on (fast and search read it from d).
struct Selection {
  float w = 0.0f;
};

// A half footprint wins (pixel a's, ending at f0 + 1/2 with its surface left of it, or pixel a+1's,
// beginning at f1 - 1/2 with its surface right of it): when that silhouette lies inside the output
// pixel's footprint [x - 1/2, x + 1/2] and the surface across it is farther, the pixel is partly
// that farther surface, as a box-filtered render sees it. The fetch then takes the texel across the
// edge (the other texel of the pair (a, a+1): the background's own edge texel) by the share of the
// pixel beyond the silhouette, and only in the pixel holding the silhouette (not the stretched
// segment beside it: that blend is the ghost contour). A one-texel-wide surface (a rod: its other
// side discontinuous too) is not spread, so it keeps its full contrast. w: the one-side weight.
float silhouetteWeight(const Row& r, float x, bool isA, int a, float f0, float f1, float w) {
  const int own = isA ? a : a + 1, side = isA ? -1 : 1;
  const float dIn = r.d(own), dOwnSide = r.d(own + side), dAcross = r.d(own - side);
  const float share = isA ? f0 + 0.5f - (x - 0.5f) : x + 0.5f - (f1 - 0.5f);  // the winner's share
  bool blend = dAcross < dIn && std::fabs(dOwnSide - dIn) < kStretchLimit && share < 1.0f;
  // With the first-person layer a world winner never takes colour from a first-person texel across.
  if (r.layered) blend = blend && !(shader::luster_is_first_person(dAcross) && !shader::luster_is_first_person(dIn));
  // Pixel a keeps texel a (w = 0), pixel a+1 texel a+1 (w = 1; at source = a+1 exactly the share
  // is 1, so the pair (a+1, a+2) is never blended).
  return blend ? (isA ? 1.0f - share : share) : w;
}

// Exact: walk segments [a, a+1] front-most first. A point reaching x has d = g * (x - sigma), so
// for the left eye (g = +1) smaller sigma means nearer; the first covering segment wins.
void selectExact(const Row& r, int g, float x, float lo, float hi, EyeSample& out, Selection& sel) {
  const float s0 = x - float(g) * hi, s1 = x - float(g) * lo;
  // A segment [a, a+1] can cover x only for a <= floor(max) (beyond it both ends map past x); the
  // -1 below the minimum reaches the stretched segment whose far end lies on the range's edge.
  const int aLo = int(std::floor(std::min(s0, s1))) - 1, aHi = int(std::floor(std::max(s0, s1)));
  const int aMin = clampi(aLo, -1, r.W - 1), aMax = clampi(aHi, -1, r.W - 1);
  // Sources beyond the image border: an uncovered sample there is a screen-edge disocclusion.
  const bool pastBorder = aLo < -1 || aHi > r.W - 1;
  const int count = aMax - aMin + 1;
  bool haveFallback = false;
  // The first disocclusion met: its background end (index, eye position) and the
  // direction away from the foreground, along which the fill mirrors the background.
  float fillIdx = 0.0f, fillPos = 0.0f, fillDir = 0.0f;
  // The last discontinuity to a nearer surface passed before it: the mirror stops there (never
  // another object's texels).
  float lastCut = g > 0 ? -1e30f : 1e30f;
  // The first world cover, kept while the scan looks on for a first-person one (layered only):
  // first person in front, whatever the disparities of the two layers say.
  // Only where a first-person source can reach the tile (the range's lo bit, computeTileRanges);
  // elsewhere the first cover wins as without the layer.
  const bool prefer = r.layered && shader::luster_is_first_person(lo);
  bool haveWorld = false;
  EyeSample world;
  Selection worldSel;
  for (int k = 0; k < count; ++k) {
    const int a = g > 0 ? aMin + k : aMax - k;
    const float d0 = r.d(a), d1 = r.d(a + 1);
    const float f0 = float(a) + float(g) * d0, f1 = float(a + 1) + float(g) * d1;
    // A step to a nearer surface below the stretch limit, where the mirror stops too: the pair's
    // end on the mirror's side (a for g > 0, a+1 for g < 0) nearer than its other end and than the
    // line through that end and its own outer neighbour (at the window's end the pair's end stands
    // in for that neighbour). Not with the layer (luster_select_exact).
    const float dBeyond = g > 0 ? d0 : d1, dHoleSide = g > 0 ? d1 : d0;
    const float dOuter = k == 0 ? dBeyond : r.d(g > 0 ? a - 1 : a + 2);
    const float rise = dBeyond - dHoleSide;
    const bool bump = !r.layered && std::min(rise, rise + dBeyond - dOuter) >= shader::LUSTER_MIRROR_STEP_PX;
    const bool fp0 = r.layered && shader::luster_is_first_person(d0);
    const bool fp1 = r.layered && shader::luster_is_first_person(d1);
    // A cover: take it if it is first person (or there is no layer), else keep the first world one.
    auto cover = [&](float source, float w, bool firstPerson) {
      if (!prefer || firstPerson) {
        out.source = source;
        out.hole = source < 0.0f || source > float(r.W - 1);
        sel.w = w;
        return true;
      }
      if (!haveWorld) {
        haveWorld = true;
        world = out;
        world.source = source;
        world.hole = source < 0.0f || source > float(r.W - 1);
        worldSel.w = w;
      }
      return false;
    };
    if (!r.cut(d0, d1)) {
      if (f0 <= x && x <= f1) {
        const float src = float(a) + (x - f0) / (f1 - f0);
        if (cover(src, src - std::floor(src), fp0)) return;  // one surface: a linear blend
      }
    } else {
      // Across a depth discontinuity each end keeps the half pixel of its own footprint, at its own
      // disparity: pixel a covers [f0, f0 + 1/2], pixel a+1 covers [f1 - 1/2, f1]. (Without this a
      // one-pixel rod would vanish and every silhouette would lose half a pixel.) Front-most first:
      // ascending sigma for g > 0 means pixel a's half first; with the layer a first-person half
      // before a world one.
      bool inHalf[2] = {false, false};
      float src[2] = {0.0f, 0.0f};
      for (int side = 0; side < 2; ++side) {
        const bool isA = (side == 0) == (g > 0);
        const float lo0 = isA ? f0 : f1 - 0.5f, hi0 = isA ? f0 + 0.5f : f1;
        inHalf[side] = lo0 <= x && x <= hi0;
        src[side] = isA ? float(a) + (x - f0) : float(a + 1) - (f1 - x);
      }
      int pick = -1;
      for (int side = 0; side < 2 && pick < 0; ++side) {
        const bool isA = (side == 0) == (g > 0);
        if (inHalf[side] && (!prefer || (isA ? fp0 : fp1))) pick = side;
      }
      const bool fpPick = pick >= 0 && prefer;
      if (pick < 0) pick = inHalf[0] ? 0 : (inHalf[1] ? 1 : -1);
      if (pick >= 0) {
        const bool isA = (pick == 0) == (g > 0);
        // This end's own texel alone (no blend across the discontinuity): a, or a+1.
        const float w = silhouetteWeight(r, x, isA, a, f0, f1, isA || src[pick] >= float(a + 1) ? 0.0f : 1.0f);
        if (cover(src[pick], w, fpPick || !prefer)) return;
      }
      if (!haveFallback && std::min(f0, f1) <= x && x <= std::max(f0, f1)) {
        // A disocclusion: fill from the background (the farther end, smaller d; the world end
        // where the segment joins the layers).
        haveFallback = true;
        const bool bgIsA = fp0 != fp1 ? !fp0 : d0 < d1;
        fillIdx = float(bgIsA ? a : a + 1);
        fillPos = bgIsA ? f0 : f1;
        fillDir = bgIsA ? -1.0f : 1.0f;
      }
      // Only a cut whose far side (away from the hole) is nearer stops the mirror (another object);
      // across a step down it goes on into the deeper surface. With the layer every cut stops it.
      const bool nearerBeyond = r.layered || (g > 0 ? d0 > d1 : d1 > d0);
      if (!haveFallback && nearerBeyond) lastCut = float(a);
    }
    if (!haveFallback && bump) lastCut = float(a);
  }
  if (haveWorld) {
    out = world;
    sel = worldSel;
    return;
  }
  out.hole = true;
  if (!haveFallback) {
    out.outOfRange = !pastBorder;
    const float dEdge = r.d(int(x));
    out.source = std::min(std::max(x - float(g) * dEdge, 0.0f), float(r.W - 1));  // the border texel repeats
    sel.w = out.source - std::floor(out.source);
    return;
  }
  // Mirror the background about the edge of its end pixel's footprint (half a pixel past its eye
  // position): the background's texture continues into the hole, from background texels only:
  // the mirror stops at the last discontinuity to a nearer surface passed and at the end of the
  // scanned window (the texels beyond it may be another object's) and repeats that texel there.
  const float mirrored = fillIdx + fillDir * std::max(std::fabs(x - fillPos) - 1.0f, 0.0f);
  out.source = g > 0 ? std::max(mirrored, std::max(lastCut + 1.0f, float(aMin)))
                     : std::min(mirrored, std::min(lastCut, float(aMax + 1)));
  sel.w = out.source - std::floor(out.source);  // inside the background's run: a linear blend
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
  Selection sel;
  switch (s.mode) {
    case DibrMode::Exact:
      selectExact(r, g, float(x), lo, hi, out, sel);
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
  const uint32_t ss = s.supersample, guard = s.guardBand;
  if (guard > kMaxGuardBandPx || f.width % ss != 0 || f.width / ss <= 2 * guard) {
    *error =
        "Settings::guardBand: the frame must be supersample * (W + 2 * guardBand) wide with W >= 1 and "
        "guardBand <= kMaxGuardBandPx";
    return false;
  }
  computeMaps(f, s, k, maps);
  TileRanges tiles;
  computeTileRanges(maps, tiles, !f.firstPersonMask.empty());

  const int Wi = int(f.width), Hi = int(f.height);
  res.width = f.width / ss - 2 * guard;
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
            const int x = int((X + guard) * ss + i), y = int(Y * ss + j);  // the guard band's offset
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
