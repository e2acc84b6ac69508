// Luster core: disparity and the microdisparity weights of centre pixels (paper section 3), one
// pixel at a time or along a run of a row with the shared taps carried (LusterRowTaps).
// Needs: LusterPrepareParams P; sampler2D luster_depth, luster_normal; constraint buffer
// luster_constraints[]; spec constants LUSTER_NORMAL_ENC, LUSTER_ROUGHNESS (with sampler2D
// luster_roughness), LUSTER_FADE, LUSTER_FIRST_PERSON (with sampler2D luster_fp_mask).
#ifndef LUSTER_WEIGHTS_GLSL
#define LUSTER_WEIGHTS_GLSL

#include "core/common.glsl"

// q = 1/z of one depth value; non-finite depth is the far plane.
float luster_q(float d) {
  return luster_finite(d) ? max(clamp(d, 0.0, 1.0) * P.qScale + P.qBias, 0.0) : P.qFar;
}

// p clamped to the input image: the border rule of every tap (the gathers' clamp-to-edge sampler
// applies the same), and what keeps a run's pixels past the image edge inside it.
ivec2 luster_clamp_input(ivec2 p) { return clamp(p, ivec2(0), ivec2(P.inputWidth - 1, P.inputHeight - 1)); }

// The decoded normal (not normalised) of input pixel p.
vec3 luster_normal_at(ivec2 p) {
  return luster_decode_normal(texelFetch(luster_normal, luster_clamp_input(p), 0), LUSTER_NORMAL_ENC);
}

// The depth of input pixel p.
float luster_depth_at(ivec2 p) { return texelFetch(luster_depth, luster_clamp_input(p), 0).r; }

// Slope g_x = n_x / n_z of the decoded normal n0 (view space, z toward the viewer): the paper's
// -n_x / n_z with z away, measured in the frame of the view ray x / -z = u: the normal turned about
// the vertical axis by atan u (n_x' = n_x + u n_z, n_z' = n_z - u n_x, all times sqrt(1 + u^2)), so
// that a camera turn does not change it (docs/passes.md, "Temporal behaviour"); u = 0 is the paper's slope.
// The denominator is kept at least 1e-4 |n| in magnitude: an edge-on silhouette (n_x != 0) gets a
// huge slope and so w_c = 0, while a floor seen level (n_x = n_z = 0) keeps slope 0. Zero or
// non-finite normals return false: no microdisparity.
bool luster_slope(vec3 n0, float u, out float g) {
  vec3 n = vec3(n0.x + u * n0.z, n0.y * sqrt(1.0 + u * u), n0.z - u * n0.x);
  float len = length(n);
  bool ok = luster_finite(len) && len > 0.0;
  float denom = max(abs(n.z), LUSTER_SPHERE_SLOPE_EPS * len) * (n.z < 0.0 ? -1.0 : 1.0);
  g = ok ? n.x / denom : 0.0;
  return ok;
}

struct LusterWeights {
  float disparity;  // left eye, input px, clamped
  bool clamped;
  bool nonFinite;
  float wc, we, wa, wg, wz, w;
};

// Whether a centre pixel belongs to the first-person layer (always false without the layer).
bool luster_first_person_at(ivec2 p) {
  if (LUSTER_FIRST_PERSON == 0u) return false;
  return texelFetch(luster_fp_mask, luster_clamp_input(p), 0).r >= 0.5;
}

// Disparity (left eye, input px) of one depth value with its layer's rig, clamped to the search
// limit; with the first-person layer its lowest bit carries the layer (luster_with_layer).
float luster_disparity_of(float depth, bool fp, out bool clamped) {
  float scale = fp ? P.fpDispScale : P.dispScale;
  float q0 = fp ? P.fpQZeroParallax : P.qZeroParallax;
  float d = scale * (luster_q(depth) - q0);
  clamped = abs(d) > P.maxDisparity;
  d = clamp(d, -P.maxDisparity, P.maxDisparity);
  return LUSTER_FIRST_PERSON != 0u ? luster_with_layer(d, fp) : d;
}

// Only the disparity: what on-surface frames need (no normals, no curvature, no w).
LusterWeights luster_disparity_only(ivec2 p) {
  LusterWeights r;
  float depth = luster_depth_at(p);
  r.nonFinite = !luster_finite(depth);
  r.disparity = luster_disparity_of(depth, luster_first_person_at(p), r.clamped);
  r.wc = r.we = r.wa = r.wg = r.wz = r.w = 0.0;
  return r;
}

// The taps a pixel shares with its right neighbour, carried along a run of pixels of one row
// (ContextDesc::preparePixelsPerInvocation): the left neighbour's and the pixel's own decoded normal,
// q and first-person flag, and the pixel's depth. Each step then fetches only its right neighbour's
// normal and flag: one normal fetch per pixel instead of three (on lavapipe fetches are the cost).
struct LusterRowTaps {
  vec3 nLeft, nHere;
  float qLeft, depthHere;
  bool fpLeft, fpHere;
};

LusterRowTaps luster_row_taps(ivec2 p) {
  LusterRowTaps t;
  t.nLeft = luster_normal_at(p + ivec2(-1, 0));
  t.nHere = luster_normal_at(p);
  t.qLeft = luster_q(luster_depth_at(p + ivec2(-1, 0)));
  t.depthHere = luster_depth_at(p);
  t.fpLeft = luster_first_person_at(p + ivec2(-1, 0));
  t.fpHere = luster_first_person_at(p);
  return t;
}

// The weights of pixel p, whose taps `t` hold; leaves in `t` the taps of p + (1, 0).
LusterWeights luster_weights(ivec2 p, inout LusterRowTaps t) {
  LusterWeights r;
  // The rest of the 3x3 cross of depth: one gather at the corner (x+1, y+1) (clamp-to-edge sampler
  // = the image border rule): x = (x, y+1), z = (x+1, y); and (x, y-1).
  vec4 g1 = textureGather(luster_depth, (vec2(p) + 1.0) * vec2(P.invInputWidth, P.invInputHeight));
  float depthUp = luster_depth_at(p + ivec2(0, -1));
  vec3 nRight = luster_normal_at(p + ivec2(1, 0));
  bool fpRight = luster_first_person_at(p + ivec2(1, 0));
  bool nfC = !luster_finite(t.depthHere);
  float q = luster_q(t.depthHere);
  bool fp = t.fpHere;
  r.disparity = luster_disparity_of(t.depthHere, fp, r.clamped);

  // w_c: |h_x| = |g(p+) - g(p-)| / 2, per output pixel, against c_max, with the three slopes in
  // the centre pixel's ray frame (a plane's slopes stay equal: h = 0 on planes).
  // The pixel's own normal must be valid too, though h_x does not read it.
  float gl, gr, gc;
  float u = (float(p.x) + 0.5) * P.rayScale + P.rayBias;  // all three in the centre pixel's ray frame
  bool okL = luster_slope(t.nLeft, u, gl);
  bool okR = luster_slope(nRight, u, gr);
  bool okC = luster_slope(t.nHere, u, gc);
  // |h| less the slope error the normal format's quantisation can cause: a slope g = tan(angle)
  // moves by (1 + g^2) per radian of normal error (docs/passes.md, "Temporal behaviour").
  float noiseL = P.slopeNoise * (1.0 + gl * gl), noiseR = P.slopeNoise * (1.0 + gr * gr);
  // Per on-axis pixel of view angle: a pixel at u spans 1 / (1 + u^2) of an on-axis pixel's angle.
  float h = max(abs((gr - gl) * 0.5) - 0.5 * (noiseL + noiseR), 0.0) * P.curvatureScale * (1.0 + u * u);
  // The pixel itself seen edge-on, unless it and both neighbours have the same slope (within the
  // noise): then it is a plane through the view axis (a corridor wall seen straight on), which is
  // smooth in screen space; only a slope that changes there is a silhouette.
  bool planar = abs(gc - gl) <= noiseL && abs(gr - gc) <= noiseR;
  okC = okC && (planar || abs(gc) < LUSTER_MAX_OWN_SLOPE);
  r.wc = (okL && okR && okC && luster_finite(h)) ? clamp(1.0 - abs(h) / P.cmax, 0.0, 1.0) : 0.0;

  // w_e: 3x3 Laplacian of 1/z, relative to 1/z (zero on planes, independent of scene scale).
  float lap = t.qLeft + luster_q(g1.z) + luster_q(depthUp) + luster_q(g1.x) - 4.0 * q;
  r.we = abs(lap) > P.edgeThreshold * q ? 0.0 : 1.0;

  // w_a = 2^s with s the sum of Gaussian RBF constraints, positions in output pixels.
  float s = 0.0;
  vec2 po = (vec2(p) + 0.5) * P.outputPerInput;
  for (int i = 0; i < P.constraintCount; ++i) {
    vec4 c = luster_constraints[i];  // (x, y, h, eps)
    vec2 dv = po - c.xy;
    s += exp(-c.w * dot(dv, dv)) * c.z;
  }
  r.wa = exp2(clamp(s, -LUSTER_MAX_CONSTRAINT_STRENGTH, LUSTER_MAX_CONSTRAINT_STRENGTH));

  // w_z: smoothstep in q from 1 at the fade distance to 0 at twice it (the spec constant removes
  // it for frames without the fade).
  r.wz = 1.0;
  if (LUSTER_FADE != 0u) {
    float t = clamp(q * (fp ? P.fpFadeScale : P.fadeScale) + (fp ? P.fpFadeBias : P.fadeBias), 0.0, 1.0);
    r.wz = t * t * (3.0 - 2.0 * t);
  }

  // w_g: the glossiness term of the roughness input (the spec constant removes it otherwise).
  r.wg = 1.0;
  if (LUSTER_ROUGHNESS != 0u) {
    float rough = texelFetch(luster_roughness, luster_clamp_input(p), 0).r;
    rough = luster_finite(rough) ? clamp(rough, 0.0, 1.0) : 1.0;
    float r2 = rough * rough;
    r.wg = P.glossFloor + (1.0 - P.glossFloor) / sqrt(1.0 + r2 * r2 * P.glossInvKnee4);
  }

  float w = (fp ? P.fpWb : P.wb) * r.wc * r.we * r.wa;
  if (LUSTER_ROUGHNESS != 0u) w *= r.wg;
  if (LUSTER_FADE != 0u) w *= r.wz;
  // The shift stops at the first-person layer's outline: the warp never carries one layer's
  // highlight onto the other.
  bool outline = t.fpLeft != fp || fpRight != fp;
  if (LUSTER_FIRST_PERSON != 0u && outline) w = 0.0;
  r.w = luster_finite(w) ? clamp(w, 0.0, P.wMax) : 0.0;
  r.nonFinite = nfC;  // non-finite normals need no count: they only zero w_c

  // Move the taps one pixel right: the right neighbour's depth is the gather's z.
  t.nLeft = t.nHere;
  t.nHere = nRight;
  t.qLeft = q;
  t.depthHere = g1.z;
  t.fpLeft = fp;
  t.fpHere = fpRight;
  return r;
}

#endif
