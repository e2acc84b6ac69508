#version 460
// Pass 2a: the gathered, fold-free warp maps of both eyes (paper section 3):
//   wbar_L(x) = +min_{i>=0} w(x+i) + i,  wbar_R(x) = -min_{i>=0} w(x-i) + i.
// w <= wMax, so only i <= ceil(wMax) can win; the loop stops as soon as i reaches the best value.
#extension GL_GOOGLE_include_directive : require

#include "luster_shared.h"

layout(local_size_x = LUSTER_TILE, local_size_y = LUSTER_TILE) in;
layout(constant_id = LUSTER_SPEC_DEBUG) const uint LUSTER_DEBUG = 0;

layout(push_constant) uniform Push { LusterWarpParams P; };
layout(set = 0, binding = LUSTER_BIND_WARP_WEIGHT, std430) readonly buffer Weight { float luster_weight[]; };
layout(set = 0, binding = LUSTER_BIND_WARP_WBAR, std430) writeonly buffer Wbar { uint luster_wbar[]; };
layout(set = 0, binding = LUSTER_BIND_WARP_DEBUG, std430) writeonly buffer Debug { float luster_debug[]; };

void main() {
  ivec2 p = ivec2(gl_GlobalInvocationID.xy);
  if (p.x >= P.inputWidth || p.y >= P.inputHeight) return;
  int row = p.y * P.inputWidth;
  float bestL = 3.0e38, bestR = 3.0e38;
  for (int i = 0; i <= P.searchRadius; ++i) {
    float fi = float(i);
    if (fi >= bestL && fi >= bestR) break;
    if (p.x + i < P.inputWidth) bestL = min(bestL, luster_weight[row + p.x + i] + fi);
    if (p.x - i >= 0) bestR = min(bestR, luster_weight[row + p.x - i] + fi);
  }
  uint idx = uint(row + p.x);
  // 16-bit fixed point (luster_shared.h): half the bytes of two floats for the reproject's loads.
  ivec2 q = ivec2(clamp(roundEven(vec2(bestL, -bestR) * LUSTER_WBAR_SCALE), -LUSTER_WBAR_LIMIT, LUSTER_WBAR_LIMIT));
  luster_wbar[idx] = uint(q.x & 0xFFFF) | (uint(q.y) << 16u);
  if (LUSTER_DEBUG != 0u) {
    // The map before its 16-bit storage (what the CPU reference's Maps hold).
    uint plane = uint(P.inputWidth * P.inputHeight);
    luster_debug[LUSTER_DEBUG_WBAR_L * plane + idx] = bestL;
    luster_debug[LUSTER_DEBUG_WBAR_R * plane + idx] = -bestR;
  }
}
