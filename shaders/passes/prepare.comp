#version 460
// Pass 1 of 3: per centre pixel, disparity and (microdisparity frames only) the weight w; per tile,
// the disparity range (not for b = 0 frames: LUSTER_TILE_BOUNDS = 0, they run no tile pass).
#extension GL_GOOGLE_include_directive : require
#extension GL_KHR_shader_subgroup_arithmetic : require
#extension GL_KHR_shader_subgroup_ballot : require
#extension GL_KHR_shader_subgroup_vote : require

#include "luster_shared.h"

layout(local_size_x = LUSTER_TILE, local_size_y_id = LUSTER_SPEC_PREPARE_WG_Y) in;
layout(constant_id = LUSTER_SPEC_NORMAL_ENCODING) const uint LUSTER_NORMAL_ENC = 0;
layout(constant_id = LUSTER_SPEC_DEBUG) const uint LUSTER_DEBUG = 0;
layout(constant_id = LUSTER_SPEC_WEIGHTS) const uint LUSTER_WEIGHTS = 1;
layout(constant_id = LUSTER_SPEC_ROUGHNESS) const uint LUSTER_ROUGHNESS = 0;
layout(constant_id = LUSTER_SPEC_FADE) const uint LUSTER_FADE = 0;
layout(constant_id = LUSTER_SPEC_FIRST_PERSON) const uint LUSTER_FIRST_PERSON = 0;
layout(constant_id = LUSTER_SPEC_STATS) const uint LUSTER_STATS = 1;
layout(constant_id = LUSTER_SPEC_TILE_BOUNDS) const uint LUSTER_TILE_BOUNDS = 1;

layout(push_constant) uniform Push { LusterPrepareParams P; };
layout(set = 0, binding = LUSTER_BIND_PREPARE_DEPTH) uniform sampler2D luster_depth;
layout(set = 0, binding = LUSTER_BIND_PREPARE_NORMAL) uniform sampler2D luster_normal;
layout(set = 0, binding = LUSTER_BIND_PREPARE_ROUGHNESS) uniform sampler2D luster_roughness;
layout(set = 0, binding = LUSTER_BIND_PREPARE_FP_MASK) uniform sampler2D luster_fp_mask;
layout(set = 0, binding = LUSTER_BIND_PREPARE_DISP, std430) writeonly buffer Disp { float luster_disp[]; };
layout(set = 0, binding = LUSTER_BIND_PREPARE_WEIGHT, std430) writeonly buffer Weight { float luster_weight[]; };
// [0, n): ordered min per tile then per tile row; [n, 2n): ordered max. n = tiles + tile rows.
layout(set = 0, binding = LUSTER_BIND_PREPARE_TILES, std430) buffer Tiles { uint luster_tiles[]; };
layout(set = 0, binding = LUSTER_BIND_PREPARE_STATS, std430) buffer Stats { uint luster_stats[]; };
layout(set = 0, binding = LUSTER_BIND_PREPARE_CONSTRAINTS, std430) readonly buffer Constraints {
  vec4 luster_constraints[];
};
layout(set = 0, binding = LUSTER_BIND_PREPARE_DEBUG, std430) writeonly buffer Debug { float luster_debug[]; };
layout(set = 0, binding = LUSTER_BIND_PREPARE_FP_TILES, std430) buffer FpTiles { uint luster_fp_tiles[]; };

#include "core/weights.glsl"

// One centre pixel: its disparity (and w) stored, folded into the invocation's tile-bound and
// statistics accumulators.
struct LusterTileAcc {
  float lo, hi;
  uint clamped, nonFinite;
  bool firstPerson;
};

// A run's pixels past the image edge were computed from clamped taps; they are dropped here.
void luster_prepare_pixel(ivec2 p, LusterWeights r, inout LusterTileAcc acc) {
  if (p.x >= P.inputWidth || p.y >= P.inputHeight) return;
  uint i = uint(p.y * P.inputWidth + p.x);
  luster_disp[i] = r.disparity;
  if (LUSTER_WEIGHTS != 0u) luster_weight[i] = r.w;
  acc.lo = min(acc.lo, r.disparity);
  acc.hi = max(acc.hi, r.disparity);
  acc.clamped += r.clamped ? 1u : 0u;
  acc.nonFinite += r.nonFinite ? 1u : 0u;
  acc.firstPerson = acc.firstPerson || luster_is_first_person(r.disparity);
  if (LUSTER_DEBUG != 0u) {
    uint plane = uint(P.inputWidth * P.inputHeight);
    luster_debug[LUSTER_DEBUG_WC * plane + i] = r.wc;
    luster_debug[LUSTER_DEBUG_WE * plane + i] = r.we;
    luster_debug[LUSTER_DEBUG_WA * plane + i] = r.wa;
    luster_debug[LUSTER_DEBUG_W * plane + i] = r.w;
    luster_debug[LUSTER_DEBUG_WG * plane + i] = r.wg;
    luster_debug[LUSTER_DEBUG_WZ * plane + i] = r.wz;
  }
}

void main() {
  // One workgroup is one 8 x 8 tile, 8 x (8 / run) invocations, each computing `run` consecutive
  // pixels of one tile row (LUSTER_SPEC_PREPARE_WG_Y = 8 / run, ContextDesc::preparePixelsPerInvocation),
  // carrying the taps a pixel shares with its right neighbour. With run > 1 the invocation's x picks
  // the row: llvmpipe fills its SIMD lanes along the workgroup's x, so its 8 lanes walk 8 rows side by
  // side, and on its 8-lane subgroups with run = 8 the workgroup is one subgroup (the tile's bounds
  // take one reduction and one set of atomics). With run = 1 (GPUs) x and y are the pixel's own.
  const uint run = LUSTER_TILE / gl_WorkGroupSize.y;
  LusterTileAcc acc = LusterTileAcc(3.0e38, -3.0e38, 0u, 0u, false);
  uvec2 tile = gl_WorkGroupID.xy * LUSTER_TILE;
  uvec2 local = gl_LocalInvocationID.xy;
  ivec2 first = ivec2(run == 1u ? tile + local : tile + uvec2(local.y * run, local.x));
  LusterRowTaps taps;  // only frames with weights fetch and carry them
  if (LUSTER_WEIGHTS != 0u) taps = luster_row_taps(first);
  for (uint k = 0u; k < run; ++k) {
    ivec2 p = first + ivec2(k, 0);
    luster_prepare_pixel(p, LUSTER_WEIGHTS != 0u ? luster_weights(p, taps) : luster_disparity_only(p), acc);
  }
  // Reduce in the subgroup, then one atomic per subgroup. Without the tile pass (LUSTER_TILE_BOUNDS
  // = 0: b = 0) the bounds, the first-person flags and their atomics are compiled out (lo > hi skips
  // the stores).
  float lo = LUSTER_TILE_BOUNDS != 0u ? subgroupMin(acc.lo) : 1.0;
  float hi = LUSTER_TILE_BOUNDS != 0u ? subgroupMax(acc.hi) : 0.0;
  // Without statistics (LUSTER_STATS = 0) the counts and their atomics are compiled out.
  uint nClamped = LUSTER_STATS != 0u ? subgroupAdd(acc.clamped) : 0u;
  uint nNonFinite = LUSTER_STATS != 0u ? subgroupAdd(acc.nonFinite) : 0u;
  bool anyFirstPerson = LUSTER_FIRST_PERSON != 0u && LUSTER_TILE_BOUNDS != 0u && subgroupAny(acc.firstPerson);
  if (subgroupElect()) {
    uint tilesY = uint(P.inputHeight + int(LUSTER_TILE) - 1) / LUSTER_TILE;
    uint n = luster_minmax_half(uint(P.tilesX), tilesY);
    uint tile = gl_WorkGroupID.y * uint(P.tilesX) + gl_WorkGroupID.x;
    uint row = uint(P.tilesX) * tilesY + gl_WorkGroupID.y;
    if (LUSTER_TILE_BOUNDS != 0u && lo <= hi) {
      atomicMin(luster_tiles[tile], luster_order_float(lo));
      atomicMax(luster_tiles[n + tile], luster_order_float(hi));
      atomicMin(luster_tiles[row], luster_order_float(lo));
      atomicMax(luster_tiles[n + row], luster_order_float(hi));
    }
    if (LUSTER_STATS != 0u && nClamped != 0u) atomicAdd(luster_stats[LUSTER_STAT_CLAMPED], nClamped);
    if (LUSTER_STATS != 0u && nNonFinite != 0u) atomicAdd(luster_stats[LUSTER_STAT_NONFINITE], nNonFinite);
    if (anyFirstPerson) atomicOr(luster_fp_tiles[tile], 1u);
  }
}
