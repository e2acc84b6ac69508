#version 460
// Pass 3 of 3: every output pixel of both eyes. Per eye sample: source selection (core/dibr.glsl),
// diffuse at the source, specular at the source plus the warp map; then the supersample box filter
// and the output form (layers, pair, side-by-side, top-bottom, anaglyph), fused in one pass because
// on lavapipe per-pixel work, not bandwidth, dominates.
#extension GL_GOOGLE_include_directive : require
#extension GL_KHR_shader_subgroup_arithmetic : require
#extension GL_KHR_shader_subgroup_ballot : require

#include "luster_shared.h"

layout(local_size_x = LUSTER_TILE, local_size_y = LUSTER_TILE) in;
layout(constant_id = LUSTER_SPEC_MODE) const uint LUSTER_MODE = LUSTER_MODE_EXACT;
layout(constant_id = LUSTER_SPEC_SEARCH_STEPS) const uint LUSTER_STEPS = 8;
layout(constant_id = LUSTER_SPEC_SUPERSAMPLE) const uint LUSTER_SS = 1;
layout(constant_id = LUSTER_SPEC_OUTPUT_FORM) const uint LUSTER_FORM = LUSTER_FORM_STEREO_PAIR;
layout(constant_id = LUSTER_SPEC_ENCODING) const uint LUSTER_ENCODING = LUSTER_ENCODING_LINEAR;
layout(constant_id = LUSTER_SPEC_MICRODISPARITY) const uint LUSTER_MICRO = 1;
layout(constant_id = LUSTER_SPEC_NORMAL_ENCODING) const uint LUSTER_NORMAL_ENC = 0;
layout(constant_id = LUSTER_SPEC_DEBUG) const uint LUSTER_DEBUG = 0;
layout(constant_id = LUSTER_SPEC_DEPTH_OUTPUT) const uint LUSTER_DEPTH_OUT = 0;
layout(constant_id = LUSTER_SPEC_FIRST_PERSON) const uint LUSTER_FIRST_PERSON = 0;
layout(constant_id = LUSTER_SPEC_STATS) const uint LUSTER_STATS = 1;

layout(push_constant) uniform Push { LusterReprojectParams P; };
layout(set = 0, binding = LUSTER_BIND_REPRO_DEPTH) uniform sampler2D luster_depth;
layout(set = 0, binding = LUSTER_BIND_REPRO_NORMAL) uniform sampler2D luster_normal;
layout(set = 0, binding = LUSTER_BIND_REPRO_DIFFUSE) uniform sampler2D luster_diffuse;
layout(set = 0, binding = LUSTER_BIND_REPRO_SPECULAR) uniform sampler2D luster_specular;
layout(set = 0, binding = LUSTER_BIND_REPRO_DISP, std430) readonly buffer Disp { float luster_disp[]; };
layout(set = 0, binding = LUSTER_BIND_REPRO_WBAR, std430) readonly buffer Wbar { uint luster_wbar[]; };
layout(set = 0, binding = LUSTER_BIND_REPRO_RANGE, std430) readonly buffer Range { vec4 luster_range[]; };
layout(set = 0, binding = LUSTER_BIND_REPRO_STATS, std430) buffer Stats { uint luster_stats[]; };
layout(set = 0, binding = LUSTER_BIND_REPRO_OUT0) uniform writeonly image2D luster_out0;
layout(set = 0, binding = LUSTER_BIND_REPRO_OUT1) uniform writeonly image2D luster_out1;
layout(set = 0, binding = LUSTER_BIND_REPRO_OUT2) uniform writeonly image2D luster_out2;
layout(set = 0, binding = LUSTER_BIND_REPRO_OUT3) uniform writeonly image2D luster_out3;
layout(set = 0, binding = LUSTER_BIND_REPRO_DEBUG, std430) writeonly buffer Debug { float luster_debug[]; };
layout(set = 0, binding = LUSTER_BIND_REPRO_DEPTH_OUT_L) uniform writeonly image2D luster_depth_out_l;
layout(set = 0, binding = LUSTER_BIND_REPRO_DEPTH_OUT_R) uniform writeonly image2D luster_depth_out_r;

#include "core/dibr.glsl"
#include "core/present.glsl"

// Interpolation along the row at continuous x = s (texel centres at integers) from the two texels
// of the row with weight f on the second (luster_side_weight: linear on a surface, one side at a
// depth discontinuity), each sanitised before the blend: a non-finite texel darkens only the
// samples whose footprint it is in, never a neighbouring row (a hardware linear sample would).
vec4 luster_fetch_row(sampler2D t, float s, float f, int y) {
  int i0 = int(floor(s));
  vec4 a = luster_sanitize(texelFetch(t, ivec2(clamp(i0, 0, P.inputWidth - 1), y), 0));
  vec4 b = luster_sanitize(texelFetch(t, ivec2(clamp(i0 + 1, 0, P.inputWidth - 1), y), 0));
  return a + (b - a) * f;
}

// Eye g's w-bar at element i: the low (left) or high (right) signed 16-bit half, in input px.
float luster_wbar_load(int g, int i) {
  uint u = luster_wbar[i];
  return float(g > 0 ? int(u << 16u) >> 16 : int(u) >> 16) / LUSTER_WBAR_SCALE;
}

// w-bar at s with the fetch weight t of the diffuse fetch at s (the same two texels, the same side).
float luster_wbar_at(int g, float s, float t) {
  int i0 = int(floor(s));
  float a = luster_wbar_load(g, luster_row + clamp(i0, 0, P.inputWidth - 1));
  float b = luster_wbar_load(g, luster_row + clamp(i0 + 1, 0, P.inputWidth - 1));
  return a + (b - a) * t;
}

// Depth outputs: the far plane of the input convention, and the nearer of two depths.
float luster_depth_far() { return P.depthReversed != 0 ? 0.0 : 1.0; }
float luster_depth_nearer(float a, float b) { return P.depthReversed != 0 ? max(a, b) : min(a, b); }

// The input depth of the texel the fetch at (sigma, weight w on texel floor(sigma) + 1) is nearest
// to: the chosen source's own depth, copied (clamped to [0,1], non-finite as the far plane).
float luster_source_depth(float sigma, float w, int y) {
  int x = clamp(int(floor(sigma)) + (w >= 0.5 ? 1 : 0), 0, P.inputWidth - 1);
  float v = texelFetch(luster_depth, ivec2(x, y), 0).r;
  return luster_finite(v) ? clamp(v, 0.0, 1.0) : luster_depth_far();
}

// One eye sample (input pixel p) of eye g: source selection, diffuse at the source, specular at the
// source plus the warp map; accumulated for the supersample filter.
void luster_eye_sample(int g, ivec2 p, vec2 range, inout vec4 dAcc, inout vec4 sAcc, inout float holeAcc,
                       inout uint outOfRange, inout float depthAcc) {
  LusterSource src = luster_select(g, p.x, range.x, range.y);
  if (LUSTER_DEPTH_OUT != 0u) depthAcc = luster_depth_nearer(depthAcc, luster_source_depth(src.sigma, src.w, p.y));
  dAcc += luster_fetch_row(luster_diffuse, src.sigma, src.w, p.y);
  float u = src.sigma, wu = src.w;
  if (LUSTER_MICRO != 0u) {
    u = clamp(u + luster_wbar_at(g, src.sigma, src.w), 0.0, float(P.inputWidth - 1));
    // w = 0 on both texels of a depth edge, so w-bar = 0 on the side a discontinuous fetch keeps:
    // u == sigma and the specular keeps the same texel; elsewhere u stays on sigma's surface
    // (x + w-bar(x) never passes a w = 0 texel) and blends linearly.
    wu = u == src.sigma ? src.w : u - floor(u);
  }
  sAcc += luster_fetch_row(luster_specular, u, wu, p.y);
  holeAcc += src.hole ? 1.0 : 0.0;
  outOfRange += src.outOfRange ? 1u : 0u;
  if (LUSTER_DEBUG != 0u) {
    uint plane = uint(P.inputWidth * P.inputHeight);
    uint at = uint(luster_row + p.x);
    luster_debug[(g > 0 ? LUSTER_DEBUG_HOLE_L : LUSTER_DEBUG_HOLE_R) * plane + at] = src.hole ? 1.0 : 0.0;
    luster_debug[(g > 0 ? LUSTER_DEBUG_SOURCE_L : LUSTER_DEBUG_SOURCE_R) * plane + at] = src.sigma;
  }
}

void main() {
  ivec2 o = ivec2(gl_GlobalInvocationID.xy);
  bool inside = o.x < P.outputWidth && o.y < P.outputHeight;
  vec4 dEye[2] = vec4[2](vec4(0.0), vec4(0.0));
  vec4 sEye[2] = vec4[2](vec4(0.0), vec4(0.0));
  float holes[2] = float[2](0.0, 0.0);
  uint outOfRange = 0u;
  float depthEye[2] = float[2](luster_depth_far(), luster_depth_far());  // nearest of the s x s samples
  if (inside) {
    for (uint j = 0u; j < LUSTER_SS; ++j) {
      for (uint i = 0u; i < LUSTER_SS; ++i) {
        // The guard band: the output's first column reads input column inputOffsetX (s * G).
        ivec2 p = o * int(LUSTER_SS) + ivec2(int(i) + P.inputOffsetX, j);
        luster_row = p.y * P.inputWidth;
        if (LUSTER_MODE == LUSTER_MODE_COPY_FLOOR) {
          // The least any pass must do: read each input once, write each output once.
          float keep = P.floorKeep * (texelFetch(luster_depth, p, 0).r + texelFetch(luster_normal, p, 0).x);
          keep = luster_finite(keep) ? keep : 0.0;
          vec4 dc = luster_sanitize(texelFetch(luster_diffuse, p, 0) + keep);
          vec4 sc = luster_sanitize(texelFetch(luster_specular, p, 0));
          dEye[0] += dc; dEye[1] += dc; sEye[0] += sc; sEye[1] += sc;
          if (LUSTER_DEPTH_OUT != 0u) {
            float z = luster_depth_nearer(depthEye[0], luster_source_depth(float(p.x), 0.0, p.y));
            depthEye[0] = z; depthEye[1] = z;
          }
          continue;
        }
        if (LUSTER_MODE == LUSTER_MODE_IDENTITY) {
          // b = 0: no reprojection. One fetch per layer serves both eyes; only the specular warp
          // differs between them.
          vec4 dc = luster_sanitize(texelFetch(luster_diffuse, p, 0));
          dEye[0] += dc; dEye[1] += dc;
          if (LUSTER_DEPTH_OUT != 0u) {
            float z = luster_depth_nearer(depthEye[0], luster_source_depth(float(p.x), 0.0, p.y));
            depthEye[0] = z; depthEye[1] = z;
          }
          if (LUSTER_MICRO != 0u) {
            vec2 wb = vec2(luster_wbar_load(1, luster_row + p.x), luster_wbar_load(-1, luster_row + p.x));
            float xs = float(p.x), last = float(P.inputWidth - 1);
            // b = 0 has no disparity map; the warp stops at edges anyway (w = 0 there), so linear.
            float uL = clamp(xs + wb.x, 0.0, last), uR = clamp(xs + wb.y, 0.0, last);
            sEye[0] += luster_fetch_row(luster_specular, uL, fract(uL), p.y);
            sEye[1] += luster_fetch_row(luster_specular, uR, fract(uR), p.y);
          } else {
            vec4 sc = luster_sanitize(texelFetch(luster_specular, p, 0));
            sEye[0] += sc; sEye[1] += sc;
          }
          if (LUSTER_DEBUG != 0u) {
            uint plane = uint(P.inputWidth * P.inputHeight);
            uint at = uint(luster_row + p.x);
            luster_debug[LUSTER_DEBUG_HOLE_L * plane + at] = 0.0;
            luster_debug[LUSTER_DEBUG_HOLE_R * plane + at] = 0.0;
            luster_debug[LUSTER_DEBUG_SOURCE_L * plane + at] = float(p.x);
            luster_debug[LUSTER_DEBUG_SOURCE_R * plane + at] = float(p.x);
          }
          continue;
        }
        vec4 range = luster_range[(p.y / int(LUSTER_TILE)) * P.tilesX + p.x / int(LUSTER_TILE)];
        // One call per eye with a literal sign: after inlining g is a constant, so no lane runs the
        // other eye's branches (an eye loop would not be unrolled around the scan's loop).
        luster_eye_sample(1, p, range.xy, dEye[0], sEye[0], holes[0], outOfRange, depthEye[0]);
        luster_eye_sample(-1, p, range.zw, dEye[1], sEye[1], holes[1], outOfRange, depthEye[1]);
      }
    }
  }
  uint hl = 0u, hr = 0u, oor = 0u;
  const bool counts =
      LUSTER_STATS != 0u && LUSTER_MODE != LUSTER_MODE_COPY_FLOOR && LUSTER_MODE != LUSTER_MODE_IDENTITY;
  if (counts) { hl = subgroupAdd(uint(holes[0])); hr = subgroupAdd(uint(holes[1])); oor = subgroupAdd(outOfRange); }
  if (counts && subgroupElect()) {
    if (hl != 0u) atomicAdd(luster_stats[LUSTER_STAT_HOLES_LEFT], hl);
    if (hr != 0u) atomicAdd(luster_stats[LUSTER_STAT_HOLES_RIGHT], hr);
    if (oor != 0u) atomicAdd(luster_stats[LUSTER_STAT_OUT_OF_RANGE], oor);
  }
  if (!inside) return;
  if (LUSTER_DEPTH_OUT != 0u) {
    imageStore(luster_depth_out_l, o, vec4(depthEye[0]));
    imageStore(luster_depth_out_r, o, vec4(depthEye[1]));
  }

  float norm = 1.0 / float(LUSTER_SS * LUSTER_SS);
  vec4 D[2], S[2];
  for (int e = 0; e < 2; ++e) {
    D[e] = vec4(dEye[e].rgb * norm, 1.0 - holes[e] * norm);
    S[e] = vec4(sEye[e].rgb * norm, D[e].a);
  }
  if (LUSTER_FORM == LUSTER_FORM_LAYERS) {
    imageStore(luster_out0, o, luster_encode(D[0], LUSTER_ENCODING, P.exposure));
    imageStore(luster_out1, o, luster_encode(D[1], LUSTER_ENCODING, P.exposure));
    imageStore(luster_out2, o, luster_encode(S[0], LUSTER_ENCODING, P.exposure));
    imageStore(luster_out3, o, luster_encode(S[1], LUSTER_ENCODING, P.exposure));
    return;
  }
  vec4 L = vec4(D[0].rgb + S[0].rgb, D[0].a), R = vec4(D[1].rgb + S[1].rgb, D[1].a);
  if (LUSTER_FORM == LUSTER_FORM_ANAGLYPH) {
    vec4 a;
    if (LUSTER_ENCODING == LUSTER_ENCODING_SRGB) {
      vec3 c = luster_anaglyph(luster_tonemap3(L.rgb, P.exposure), luster_tonemap3(R.rgb, P.exposure));
      a = vec4(luster_srgb3(c), min(L.a, R.a));
    } else {
      a = vec4(luster_anaglyph(L.rgb, R.rgb), min(L.a, R.a));
    }
    imageStore(luster_out0, o, a);
    return;
  }
  L = luster_encode(L, LUSTER_ENCODING, P.exposure);
  R = luster_encode(R, LUSTER_ENCODING, P.exposure);
  if (LUSTER_FORM == LUSTER_FORM_STEREO_PAIR) {
    imageStore(luster_out0, o, L);
    imageStore(luster_out1, o, R);
  } else if (LUSTER_FORM == LUSTER_FORM_SIDE_BY_SIDE) {
    imageStore(luster_out0, o, L);
    imageStore(luster_out0, o + ivec2(P.outputWidth, 0), R);
  } else {
    imageStore(luster_out0, o, L);
    imageStore(luster_out0, o + ivec2(0, P.outputHeight), R);
  }
}
