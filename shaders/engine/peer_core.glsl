// Luster engine: the peers' per-eye source selection (engine/stereo/peer_reproject.h). Needs the
// push constants `P` (LusterEngPeerParams) and `sampler2D luster_eng_depth`.
//
// Conventions are the library's (luster/passes.h): eye g (+1 left, -1 right) sees centre pixel
// sigma at sigma + g * d(sigma), d larger = nearer. A source reaching eye pixel x with disparity d
// lies at sigma = x - g * d. The CPU transcription is engine/stereo/peer_reference.cpp.
#ifndef LUSTER_ENG_PEER_CORE_GLSL
#define LUSTER_ENG_PEER_CORE_GLSL

// The library's depth -> disparity (non-finite depth is the far plane, depth clamped to [0,1]).
float luster_eng_peer_disparity(float depth) {
  float q = (isnan(depth) || isinf(depth)) ? P.qFar : max(clamp(depth, 0.0, 1.0) * P.qScale + P.qBias, 0.0);
  return clamp(P.dispScale * (q - P.qZeroParallax), -P.maxDisparity, P.maxDisparity);
}

// One depth tap at the pixel nearest to continuous x = s of row y (texel centres at integers).
float luster_eng_peer_tap(float s, int y) {
  int i = clamp(int(floor(s + 0.5)), 0, P.width - 1);
  return luster_eng_peer_disparity(texelFetch(luster_eng_depth, ivec2(i, y), 0).r);
}

// CryENGINE 3 post stereo (PostStereoPS, Schulz GDC Europe 2010): 4 depth taps along the row at
// fixed fractions of the maximum separation S, the nearest (largest disparity) wins, the parallax
// is that tap's. S carries its sign (the side the frame's largest separation lies on).
float luster_eng_select_cryengine(int g, int x, int y, float separation) {
  const float taps[4] = float[4](0.5, 0.66, 1.0, 1.1);
  float best = -3.4e38;
  for (int j = 0; j < 4; ++j) best = max(best, luster_eng_peer_tap(float(x) - float(g) * taps[j] * separation, y));
  return float(x) - float(g) * best;
}

// Insomniac (Ratchet & Clank: All 4 One): parallax-occlusion-mapping-like march of uniform steps
// along the row over the frame's disparity range [lo, hi], front-most first; the first sample whose
// surface lies in front of the ray wins, with POM's linear intersection between the last two
// samples. The last sample is the range's minimum, which every pixel reaches, so one always wins.
float luster_eng_select_insomniac(int g, int x, int y, float lo, float hi) {
  const int n = int(LUSTER_ENG_PEER_INSOMNIAC_STEPS);
  float delta = (hi - lo) / float(n - 1);
  float prevS = float(x), prevPhi = 0.0;
  for (int k = 0; k < n; ++k) {
    float ray = k == n - 1 ? lo : hi - float(k) * delta;
    float s = float(x) - float(g) * ray;
    float phi = luster_eng_peer_tap(s, y) - ray;
    if (phi >= 0.0) return k == 0 ? s : prevS + (s - prevS) * (prevPhi / (prevPhi - phi));
    prevS = s;
    prevPhi = phi;
  }
  return prevS;
}

// The single colour fetch: bilinear at (s, row centre), i.e. the two texels of the row blended.
vec4 luster_eng_peer_fetch(sampler2D t, float s, int y) {
  float c = clamp(s, 0.0, float(P.width - 1));
  int i0 = int(floor(c));
  float f = c - float(i0);
  vec4 a = texelFetch(t, ivec2(i0, y), 0);
  vec4 b = texelFetch(t, ivec2(min(i0 + 1, P.width - 1), y), 0);
  return a + (b - a) * f;
}

#endif
