#version 460
// Peer pass 1 of 2: the frame's disparity range, one (min, max) for the whole frame (what the
// peers' "global" search bounds are made of; engine/stereo/peer_reproject.h). The caller clears
// the range to (0xFFFFFFFF, 0) first.
#extension GL_GOOGLE_include_directive : require
#extension GL_KHR_shader_subgroup_arithmetic : require
#extension GL_KHR_shader_subgroup_basic : require
#include "engine/engine_shared.h"

layout(local_size_x = LUSTER_ENG_PEER_WG, local_size_y = LUSTER_ENG_PEER_WG) in;
layout(push_constant) uniform Push { LusterEngPeerParams P; };
layout(set = 0, binding = LUSTER_ENG_BIND_RANGE_DEPTH) uniform sampler2D luster_eng_depth;
layout(set = 0, binding = LUSTER_ENG_BIND_RANGE_OUT, std430) buffer Range { uint luster_eng_range[2]; };

#include "engine/peer_core.glsl"

void main() {
  // Lanes past the border read the border pixel: it cannot change the frame's min or max.
  ivec2 p = min(ivec2(gl_GlobalInvocationID.xy), ivec2(P.width - 1, P.height - 1));
  float d = luster_eng_peer_disparity(texelFetch(luster_eng_depth, p, 0).r);
  float lo = subgroupMin(d), hi = subgroupMax(d);
  if (subgroupElect()) {
    atomicMin(luster_eng_range[0], luster_eng_order_bits(floatBitsToUint(lo)));
    atomicMax(luster_eng_range[1], luster_eng_order_bits(floatBitsToUint(hi)));
  }
}
