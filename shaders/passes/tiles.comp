#version 460
// Pass 2b: per 8x8 tile, the disparity range its eye samples must search. Sources that can reach
// tile columns [x0, x1] lie at sigma = x - g*d, d within the tile row's range (+-1 for a segment's
// second end); the union of those source tiles' own ranges bounds the search.
#extension GL_GOOGLE_include_directive : require

#include "core/common.glsl"

layout(local_size_x = LUSTER_TILE_PASS_WG) in;
layout(constant_id = LUSTER_SPEC_FIRST_PERSON) const uint LUSTER_FIRST_PERSON = 0;
layout(push_constant) uniform Push { LusterTilesParams P; };
layout(set = 0, binding = LUSTER_BIND_TILES_MINMAX, std430) readonly buffer Tiles { uint luster_tiles[]; };
layout(set = 0, binding = LUSTER_BIND_TILES_RANGE, std430) writeonly buffer Range { vec4 luster_range[]; };
layout(set = 0, binding = LUSTER_BIND_TILES_FP, std430) readonly buffer FpTiles { uint luster_fp_tiles[]; };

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
}
