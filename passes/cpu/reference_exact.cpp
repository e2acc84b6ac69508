// CPU reference: exact mode's per eye sample source selection (luster_select_exact in
// shaders/passes/core/dibr.glsl, line for line): the front-most-first scan of segments, the
// coverage weight at silhouettes and the hole fill (mirror folded into the background's run).
#include "reference_row.h"

#include "luster_shared.h"

#include <algorithm>
#include <cmath>

namespace luster::cpu::detail {
namespace {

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

// The hole fill's offset into the background's run (luster_fold_into_run): the run is the texels
// start, start + dir, ... on one surface inside the image; a mirror offset m that passes the run's
// far end is reflected back from there (period 2L for L texels), so the fill never reaches the
// texels of the object beyond. Checks at most ceil(m) texels.
float foldIntoRun(const Row& r, int start, int dir, float m) {
  const int need = int(std::ceil(m));
  int len = 1;
  float dPrev = r.d(start);
  for (int k = 1; k <= need; ++k) {
    const int i = start + dir * k;
    const float dk = r.d(i);
    if (i < 0 || i > r.W - 1 || r.cut(dPrev, dk)) break;
    len = k + 1;
    dPrev = dk;
  }
  const float period = 2.0f * float(len);
  float u = m + 0.5f;
  u = u - period * std::floor(u / period);
  u = u > float(len) ? period - u : u;
  return std::min(std::max(u - 0.5f, 0.0f), float(len - 1));
}

}  // namespace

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
  // The first disocclusion met: its segment, its background end (index, eye position), the
  // direction away from the foreground, along which the fill mirrors the background, and the
  // foreground end's eye position (the coverage of the pixel beside the silhouette).
  int fillSeg = 0;
  float fillIdx = 0.0f, fillPos = 0.0f, fillDir = 0.0f, fgPos = 0.0f;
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
        fillSeg = a;
        fillIdx = float(bgIsA ? a : a + 1);
        fillPos = bgIsA ? f0 : f1;
        fillDir = bgIsA ? -1.0f : 1.0f;
        fgPos = bgIsA ? f1 : f0;
      }
    }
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
  // position): the background's texture continues into the hole, from background texels only,
  // folded back inside the background's run where the run is shorter than the hole.
  const float m = std::max(std::fabs(x - fillPos) - 1.0f, 0.0f);
  out.source = fillIdx + fillDir * foldIntoRun(r, int(fillIdx), int(fillDir), m);
  sel.w = out.source - std::floor(out.source);  // inside the background's run: a linear blend
  // The pixel beside the silhouette is partly the foreground (share < 1/2, its centre in the
  // hole): the segment's own pair, the foreground texel by its share, as a box filter draws it.
  const float share = fillDir < 0.0f ? x + 1.0f - fgPos : fgPos + 1.0f - x;
  if (share > 0.0f && share < 0.5f) {  // (>= 1/2 only where the segment folds: no disocclusion side)
    out.source = float(fillSeg);
    sel.w = fillDir < 0.0f ? share : 1.0f - share;
  }
}

}  // namespace luster::cpu::detail
