// Luster core: per eye sample source selection (gathered DIBR). Needs: LusterReprojectParams P,
// buffer luster_disp[], spec constants LUSTER_MODE, LUSTER_STEPS, LUSTER_FIRST_PERSON.
//
// First-person layer (LUSTER_FIRST_PERSON): each disparity's lowest bit is its pixel's layer. The
// layer has its own z_c, so "larger d = nearer" holds only within a layer; across layers the rule is
// "first person in front": a first-person cover wins over any world cover, a segment joining the
// layers is a discontinuity, and its background end is always the world one.
//
// Eye sign g: +1 left, -1 right. A centre pixel at sigma appears in the eye at sigma + g*d(sigma),
// d = left-eye disparity (larger = nearer, for both eyes). A source reaching eye position x has
// d = g*(x - sigma): scanning sigma front-most first (ascending for g=+1), the first cover wins.
#ifndef LUSTER_DIBR_GLSL
#define LUSTER_DIBR_GLSL

#include "core/common.glsl"

struct LusterSource {
  float sigma;  // continuous source x in the centre row
  float w;      // weight of texel floor(sigma) + 1 in the fetch at sigma (luster_side_weight)
  bool hole;
  bool outOfRange;
};

int luster_row;  // index of the current row's first element in luster_disp

float luster_d(int x) { return luster_disp[luster_row + clamp(x, 0, P.inputWidth - 1)]; }
float luster_d_nearest(float s) { return luster_d(int(floor(s + 0.5))); }
// A depth discontinuity between two neighbouring disparities (with the layer: also a layer change).
bool luster_cut(float d0, float d1) {
  bool cut = abs(d1 - d0) >= LUSTER_STRETCH_LIMIT_PX;
  if (LUSTER_FIRST_PERSON != 0u) cut = cut || luster_is_first_person(d0) != luster_is_first_person(d1);
  return cut;
}

// Weight of texel floor(s) + 1 in a row fetch at s. On one surface (|d1 - d0| below the stretch
// limit the selection uses) it is the linear weight; across a depth discontinuity the fetch takes
// one texel alone, the one whose one-pixel footprint holds the sample (the nearest): the selected
// surface where it covers x, the other side where x lies in that surface's disocclusion. Colour
// is never blended across a depth edge (that blend is the ghost contour beside silhouettes and the
// grey of thin rods). A select, not a branch: every lane runs the same two loads.
float luster_side_weight(float s) {
  float i0 = floor(s), t = s - i0;
  float d0 = luster_d(int(i0)), d1 = luster_d(int(i0) + 1);
  return luster_cut(d0, d1) ? (t >= 0.5 ? 1.0 : 0.0) : t;
}

// A half footprint wins (kind 1: pixel a's, ending at f0 + 1/2 with its surface left of it; kind 2:
// pixel a+1's, beginning at f1 - 1/2 with its surface right of it): when that silhouette lies inside
// the output pixel's footprint [x - 1/2, x + 1/2] and the surface across it is farther, the pixel
// is partly that farther surface, as a box-filtered render sees it. The fetch then takes the
// texel across the edge (the other texel of the pair: the background's own edge texel) by the
// share of the pixel beyond the silhouette, and only there: the pixel holding the silhouette, not
// the stretched segment beside it (the ghost contour). A one-texel-wide surface (a rod: its other
// side discontinuous too) is not spread, so it keeps its full contrast. w: the one-side weight.
float luster_silhouette_weight(int g, float x, int kind, int a, float f0, float f1, float w) {
  int own = kind == 1 ? a : a + 1, side = kind == 1 ? -1 : 1;
  float dIn = luster_d(own), dOwnSide = luster_d(own + side), dAcross = luster_d(own - side);
  float share = kind == 1 ? f0 + 0.5 - (x - 0.5) : x + 0.5 - (f1 - 0.5);  // the winner's share
  bool blend = dAcross < dIn && abs(dOwnSide - dIn) < LUSTER_STRETCH_LIMIT_PX && share < 1.0;
  // With the first-person layer the texel across must be farther by layer too: a world winner never
  // takes colour from a first-person texel (which is in front whatever its disparity).
  if (LUSTER_FIRST_PERSON != 0u) blend = blend && !(luster_is_first_person(dAcross) && !luster_is_first_person(dIn));
  // The pair is (a, a+1): kind 1 keeps texel a (w = 0), kind 2 texel a+1 (w = 1; at sigma = a+1
  // exactly the share is 1, so the pair (a+1, a+2) is never blended).
  return blend ? (kind == 1 ? 1.0 - share : share) : w;
}

// The scan only finds the winning segment; the source is computed once after it. (On a SIMD CPU
// every lane runs the loop body until the slowest lane is done, so the body is kept to one load and
// a few compares: no division, no nested loop.)
LusterSource luster_select_exact(int g, float x, float lo, float hi) {
  LusterSource r;
  float fg = float(g);
  float s0 = x - fg * hi, s1 = x - fg * lo;
  // A segment [a, a+1] can cover x only for a <= floor(max) (beyond it both ends map past x); the
  // -1 below the minimum reaches the stretched segment whose far end lies on the range's edge.
  int aLo = int(floor(min(s0, s1))) - 1, aHi = int(floor(max(s0, s1)));
  int aMin = clamp(aLo, -1, P.inputWidth - 1), aMax = clamp(aHi, -1, P.inputWidth - 1);
  // Sources beyond the image border: an uncovered sample there is a screen-edge disocclusion.
  bool pastBorder = aLo < -1 || aHi > P.inputWidth - 1;
  int count = aMax - aMin + 1;
  bool haveFallback = false;
  // The disocclusion the scan meets first: its background end (index, eye position) and
  // the direction away from the foreground, along which the fill mirrors the background.
  float fillIdx = 0.0, fillPos = 0.0, fillDir = 0.0;
  // The last discontinuity to a nearer surface the scan passed before it: the mirror stops there,
  // so it never reaches the texels of another object (a compare and a select per step, no load).
  float lastCut = g > 0 ? -1e30 : 1e30;
  // The winning segment: kind 0 = a continuous segment, 1 = pixel a's half footprint, 2 = pixel
  // a+1's half footprint (across a depth discontinuity each end keeps the half pixel of its own
  // footprint at its own disparity, so thin objects keep their width).
  int kind = -1;
  float f0 = 0.0, f1 = 0.0;
  // The winning segment's start and eye positions (with the first-person layer the scan can go on
  // past a world cover, looking for a first-person one).
  int ka = 0;
  float kf0 = 0.0, kf1 = 0.0;
  // Whether a first-person source can reach this tile at all (the range's lo bit, tiles.comp).
  bool fpReach = LUSTER_FIRST_PERSON != 0u && luster_is_first_person(lo);
  // Walking a moves one pixel per step: carry d(a+1) over as the next d(a) (one load per step).
  int a = g > 0 ? aMin : aMax;
  float dNext = luster_d(a + (g > 0 ? 0 : 1));
  // The texel beyond the pair on the mirror's side (d(a-1) for g > 0, d(a+2) for g < 0), carried
  // from the step before; at the window's end the pair's own end texel stands in for it.
  float dOuter = dNext;
  for (int k = 0; k < count; ++k) {
    float d0, d1;
    if (g > 0) {
      d0 = dNext;
      d1 = luster_d(a + 1);
      dNext = d1;
    } else {
      d1 = dNext;
      d0 = luster_d(a);
      dNext = d0;
    }
    f0 = float(a) + fg * d0;
    f1 = float(a + 1) + fg * d1;
    // A step to a nearer surface below the stretch limit (LUSTER_MIRROR_STEP_PX): the pair's end
    // on the mirror's side (a for g > 0, a+1 for g < 0) nearer than its other end, and nearer than
    // the line through that end and its own outer neighbour.
    // Not with the first-person layer, and tested in a statement of its own below: that variant
    // sits at llvmpipe's code-size step, and one stop test combining both rules made it 1.3-1.5x
    // slower (docs/benchmark.md).
    bool bump = false;
    if (LUSTER_FIRST_PERSON == 0u) {
      float dBeyond = g > 0 ? d0 : d1, dHoleSide = g > 0 ? d1 : d0;
      float rise = dBeyond - dHoleSide;
      bump = min(rise, rise + dBeyond - dOuter) >= LUSTER_MIRROR_STEP_PX;
      dOuter = dBeyond;
    }
    bool cont = !luster_cut(d0, d1);
    bool inC = cont && f0 <= x && x <= f1;
    bool inA = !cont && f0 <= x && x <= f0 + 0.5;
    bool inB = !cont && f1 - 0.5 <= x && x <= f1;
    if (inC || inA || inB) {
      // Front-most first: pixel a's half before pixel a+1's for g > 0, the other way for g < 0.
      int k = inC ? 0 : (g > 0 ? (inA ? 1 : 2) : (inB ? 2 : 1));
      if (!fpReach) {
        kind = k;
        ka = a;
        kf0 = f0;
        kf1 = f1;
        break;
      }
      // First person in front: a first-person cover ends the scan (the first one is the nearest of
      // its layer); the first world cover is kept while the scan looks on for one.
      bool fpA = luster_is_first_person(d0), fpB = luster_is_first_person(d1);
      bool coverA = inA && fpA, coverB = inB && fpB;
      if (inC ? fpA : (coverA || coverB)) {
        kind = inC ? 0 : (coverA && coverB ? k : (coverA ? 1 : 2));
        ka = a;
        kf0 = f0;
        kf1 = f1;
        break;
      }
      if (kind < 0) {
        kind = k;
        ka = a;
        kf0 = f0;
        kf1 = f1;
      }
    }
    if (!haveFallback && !cont && min(f0, f1) <= x && x <= max(f0, f1)) {
      haveFallback = true;  // a disocclusion: fill from the background (smaller d; the world side)
      bool bgIsA = d0 < d1;
      if (LUSTER_FIRST_PERSON != 0u && luster_is_first_person(d0) != luster_is_first_person(d1))
        bgIsA = !luster_is_first_person(d0);
      fillIdx = float(bgIsA ? a : a + 1);
      fillPos = bgIsA ? f0 : f1;
      fillDir = bgIsA ? -1.0 : 1.0;
    }
    // Only a cut whose far side (away from the hole, where the mirror goes) is nearer stops the
    // mirror: that is another object. Across a step down the mirror goes on into the deeper surface
    // (a thin object in front of a wall beside the hole is mirrored, then the wall, not the thin
    // object's texel repeated over the whole hole). So does a nearer surface below the stretch
    // limit (the bump): the fill never copies a rod just in front of the wall into the hole. With
    // the first-person layer every cut stops it and the bump is not tested (the layer test per
    // step pushed that variant over llvmpipe's code-size step: +45 %).
    bool nearerBeyond = LUSTER_FIRST_PERSON != 0u || (g > 0 ? d0 > d1 : d1 > d0);
    lastCut = (!cont && !haveFallback && nearerBeyond) ? float(a) : lastCut;
    if (LUSTER_FIRST_PERSON == 0u) lastCut = (bump && !haveFallback) ? float(a) : lastCut;
    a += g;
  }
  if (kind >= 0) {
    r.sigma = kind == 0 ? float(ka) + (x - kf0) / (kf1 - kf0)
                        : (kind == 1 ? float(ka) + (x - kf0) : float(ka + 1) - (kf1 - x));
    // The segment kind tells the side with no load: a continuous segment blends its two texels; a
    // half footprint across a discontinuity fetches its own texel alone (a for 1, a+1 for 2).
    r.w = kind == 0 ? r.sigma - floor(r.sigma) : (kind == 1 || r.sigma >= float(ka + 1) ? 0.0 : 1.0);
    r.w = kind == 0 ? r.w : luster_silhouette_weight(g, x, kind, ka, kf0, kf1, r.w);
    r.hole = r.sigma < 0.0 || r.sigma > float(P.inputWidth - 1);
    r.outOfRange = false;
    return r;
  }
  r.hole = true;
  r.outOfRange = !haveFallback && !pastBorder;
  // The fill mirrors the background about the edge of its end pixel's footprint (half a pixel past
  // its eye position): the hole shows the background texture beside it, continuous at the seam,
  // drawn from background texels only. The mirror stops at the last discontinuity to a nearer
  // surface the scan passed (across a step down it goes on into the deeper surface) and at the end
  // of the stretch it scanned (texels beyond it may be another object's: between closely spaced
  // objects the background's run is shorter than the hole) and repeats that texel.
  // (Folding back inside the run instead, or blending the hole-side silhouette pixel by the
  // foreground's coverage, made llvmpipe's pass up to 1.8x slower: docs/passes.md, Cost model.)
  float dEdge = luster_d(int(x));
  float mirrored = fillIdx + fillDir * max(abs(x - fillPos) - 1.0, 0.0);
  mirrored = g > 0 ? max(mirrored, max(lastCut + 1.0, float(aMin))) : min(mirrored, min(lastCut, float(aMax + 1)));
  r.sigma = haveFallback ? mirrored : clamp(x - fg * dEdge, 0.0, float(P.inputWidth - 1));
  r.w = r.sigma - floor(r.sigma);  // inside the background's run: a linear blend
  return r;
}

LusterSource luster_select_search(int g, float x, float lo, float hi) {
  LusterSource r;
  r.hole = false;
  float fg = float(g);
  float delta = (hi - lo) / float(LUSTER_STEPS);
  float prevSigma = 0.0, prevPhi = 0.0, prevD = 0.0;
  float sigma = 0.0, phi = -1.0, dHit = 0.0;
  uint k = 0u;
  // The loop only finds the hit; the refinement runs once after it (loop body: one load).
  for (; k <= LUSTER_STEPS; ++k) {
    if (k != 0u) {
      prevSigma = sigma;
      prevPhi = phi;
      prevD = dHit;
    }
    float ray = hi - float(k) * delta;
    sigma = x - fg * ray;
    dHit = luster_d_nearest(sigma);
    phi = dHit - ray;
    if (phi >= 0.0) break;
  }
  bool found = phi >= 0.0;
  // A bracket across a depth discontinuity: the secant would land between the two surfaces (a ramp
  // of mixed colour through the disocclusion); it takes the hit surface's own mapping instead.
  bool cut = luster_cut(prevD, dHit);
  float secant = prevSigma + (sigma - prevSigma) * (prevPhi / (prevPhi - phi));
  r.sigma = !found ? sigma : (k == 0u ? sigma : (cut ? x - fg * dHit : secant));
  r.outOfRange = !found;
  r.w = 0.0;  // set by luster_select (two loads)
  return r;
}

LusterSource luster_select_fast(int g, float x, float lo, float hi) {
  LusterSource r;
  r.hole = false;
  r.outOfRange = false;
  float best = -1e30;
  bool bestFp = false;
  for (int j = 0; j < 4; ++j) {
    float t = lo + (float(j) / 3.0) * (hi - lo);
    float d = luster_d_nearest(x - float(g) * t);
    if (LUSTER_FIRST_PERSON == 0u) {
      best = max(best, d);
    } else {
      // First person in front: a first-person tap beats any world tap, the nearest within a layer.
      bool fp = luster_is_first_person(d);
      bool better = fp != bestFp ? fp : d > best;
      best = better ? d : best;
      bestFp = better ? fp : bestFp;
    }
  }
  r.sigma = x - float(g) * best;
  r.w = 0.0;  // set by luster_select (two loads)
  return r;
}

LusterSource luster_select(int g, int x, float lo, float hi) {
  LusterSource r;
  if (LUSTER_MODE == LUSTER_MODE_EXACT) r = luster_select_exact(g, float(x), lo, hi);
  else if (LUSTER_MODE == LUSTER_MODE_SEARCH) r = luster_select_search(g, float(x), lo, hi);
  else if (LUSTER_MODE == LUSTER_MODE_FAST) r = luster_select_fast(g, float(x), lo, hi);
  else { r.sigma = float(x); r.w = 0.0; r.hole = false; r.outOfRange = false; }
  float clamped = clamp(r.sigma, 0.0, float(P.inputWidth - 1));
  // Exact knows the side from its scan; fast and search read the two disparities around sigma.
  r.w = LUSTER_MODE == LUSTER_MODE_EXACT ? (clamped != r.sigma ? 0.0 : r.w) : luster_side_weight(clamped);
  r.sigma = clamped;
  return r;
}

#endif
