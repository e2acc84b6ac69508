#version 460
// Pass 2b: per 8x8 tile, the disparity range its eye samples must search. Sources that can reach
// tile columns [x0, x1] lie at sigma = x - g*d, d within the tile row's range (+-1 for a segment's
// second end); the union of those source tiles' own ranges bounds the search.
#extension GL_GOOGLE_include_directive : require

#include "core/common.glsl"

layout(local_size_x = LUSTER_TILE_PASS_WG) in;
layout(constant_id = LUSTER_SPEC_FIRST_PERSON) const uint LUSTER_FIRST_PERSON = 0;
layout(constant_id = LUSTER_SPEC_STATS) const uint LUSTER_STATS = 1;
layout(push_constant) uniform Push { LusterTilesParams P; };
layout(set = 0, binding = LUSTER_BIND_TILES_MINMAX, std430) readonly buffer Tiles { uint luster_tiles[]; };
layout(set = 0, binding = LUSTER_BIND_TILES_RANGE, std430) writeonly buffer Range { vec4 luster_range[]; };
layout(set = 0, binding = LUSTER_BIND_TILES_FP, std430) readonly buffer FpTiles { uint luster_fp_tiles[]; };
layout(set = 0, binding = LUSTER_BIND_TILES_LIST, std430) buffer TileList { uint luster_tile_list[]; };
layout(set = 0, binding = LUSTER_BIND_TILES_STATS, std430) buffer Stats { uint luster_stats[]; };

void luster_union(int ty, float s0, float s1, out float lo, out float hi) {
  int n = int(luster_minmax_half(uint(P.tilesX), uint(P.tilesY)));
  int a = clamp(int(floor(s0)), 0, P.inputWidth - 1) / int(LUSTER_TILE);
  int b = clamp(int(floor(s1)), 0, P.inputWidth - 1) / int(LUSTER_TILE);
  lo = 3.0e38;
  hi = -3.0e38;
  bool reach = false;
  for (int j = a; j <= b; ++j) {
    lo = min(lo, luster_unorder_float(luster_tiles[ty * P.tilesX + j]));
    hi = max(hi, luster_unorder_float(luster_tiles[n + ty * P.tilesX + j]));
    if (LUSTER_FIRST_PERSON != 0u) reach = reach || luster_fp_tiles[ty * P.tilesX + j] != 0u;
  }
  if (LUSTER_FIRST_PERSON != 0u) lo = luster_with_layer(lo, reach);
}

void main() {
  int t = int(gl_GlobalInvocationID.x);
  if (t >= P.tilesX * P.tilesY) return;
  int tx = t % P.tilesX, ty = t / P.tilesX;
  int n = int(luster_minmax_half(uint(P.tilesX), uint(P.tilesY)));
  float rowLo = luster_unorder_float(luster_tiles[P.tilesX * P.tilesY + ty]);
  float rowHi = luster_unorder_float(luster_tiles[n + P.tilesX * P.tilesY + ty]);
  float x0 = float(tx * int(LUSTER_TILE));
  float x1 = float(min(tx * int(LUSTER_TILE) + int(LUSTER_TILE) - 1, P.inputWidth - 1));
  vec4 r;
  luster_union(ty, x0 - rowHi - 1.0, x1 - rowLo + 1.0, r.x, r.y);
  luster_union(ty, x0 + rowLo - 1.0, x1 + rowHi + 1.0, r.z, r.w);
  luster_range[t] = r;
  if (P.classify == 0) return;
  // Tile classes (luster_shared.h): every pair of neighbouring disparities the scan of this tile can
  // read lies within the union above (the scan's window is inside it), so a range narrower than the
  // stretch limit in both eyes holds no discontinuity. With the first-person layer a layer change is
  // one too: only tiles no first-person source reaches (the range's lo bit) are smooth.
  int ox = tx - P.tileOffsetX;
  if (ox < 0 || ox >= P.outTilesX || ty >= P.outTilesY) return;  // guard-band columns: no output tile
  bool isSmooth = r.y - r.x < LUSTER_STRETCH_LIMIT_PX && r.w - r.z < LUSTER_STRETCH_LIMIT_PX;
  if (LUSTER_FIRST_PERSON != 0u) isSmooth = isSmooth && !luster_is_first_person(r.x) && !luster_is_first_person(r.z);
  uint outTile = uint(ox) | (uint(ty) << 16u);  // (x, y): no division to unpack in reproject
  uint last = uint(P.outTilesX * P.outTilesY) - 1u;
  if (isSmooth) {
    uint k = atomicAdd(luster_tile_list[LUSTER_TILE_LIST_SMOOTH_ARGS], 1u);
    luster_tile_list[LUSTER_TILE_LIST_HEADER + k] = outTile;
    if (LUSTER_STATS != 0u) atomicAdd(luster_stats[LUSTER_STAT_SMOOTH_TILES], 1u);
  } else {
    uint k = atomicAdd(luster_tile_list[LUSTER_TILE_LIST_EDGES_ARGS], 1u);
    luster_tile_list[LUSTER_TILE_LIST_HEADER + last - k] = outTile;
  }
}
