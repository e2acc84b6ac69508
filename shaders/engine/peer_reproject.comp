#version 460
// Peer pass 2 of 2: both eyes of every pixel by a peer's source selection (engine/peer_core.glsl),
// one colour fetch per layer at the chosen source. No tile ranges, no hole detection (alpha 1).
#extension GL_GOOGLE_include_directive : require
#include "engine/engine_shared.h"

layout(local_size_x = LUSTER_ENG_PEER_WG, local_size_y = LUSTER_ENG_PEER_WG) in;
layout(constant_id = LUSTER_ENG_SPEC_PEER_KIND) const uint LUSTER_ENG_KIND = LUSTER_ENG_PEER_CRYENGINE;
layout(constant_id = LUSTER_ENG_SPEC_PEER_PAIR) const uint LUSTER_ENG_PAIR = 0;
layout(push_constant) uniform Push { LusterEngPeerParams P; };
layout(set = 0, binding = LUSTER_ENG_BIND_PEER_DEPTH) uniform sampler2D luster_eng_depth;
layout(set = 0, binding = LUSTER_ENG_BIND_PEER_DIFFUSE) uniform sampler2D luster_eng_diffuse;
layout(set = 0, binding = LUSTER_ENG_BIND_PEER_SPECULAR_L) uniform sampler2D luster_eng_specular_l;
layout(set = 0, binding = LUSTER_ENG_BIND_PEER_SPECULAR_R) uniform sampler2D luster_eng_specular_r;
layout(set = 0, binding = LUSTER_ENG_BIND_PEER_RANGE, std430) readonly buffer Range { uint luster_eng_range[2]; };
layout(set = 0, binding = LUSTER_ENG_BIND_PEER_OUT0) uniform writeonly image2D luster_eng_out0;
layout(set = 0, binding = LUSTER_ENG_BIND_PEER_OUT1) uniform writeonly image2D luster_eng_out1;
layout(set = 0, binding = LUSTER_ENG_BIND_PEER_OUT2) uniform writeonly image2D luster_eng_out2;
layout(set = 0, binding = LUSTER_ENG_BIND_PEER_OUT3) uniform writeonly image2D luster_eng_out3;

#include "engine/peer_core.glsl"

float luster_eng_source(int g, ivec2 p, float lo, float hi) {
  if (LUSTER_ENG_KIND == LUSTER_ENG_PEER_INSOMNIAC) return luster_eng_select_insomniac(g, p.x, p.y, lo, hi);
  // CryENGINE's maximum separation: the frame's largest |d|, with its sign.
  return luster_eng_select_cryengine(g, p.x, p.y, abs(hi) >= abs(lo) ? hi : lo);
}

void main() {
  ivec2 p = ivec2(gl_GlobalInvocationID.xy);
  if (p.x >= P.width || p.y >= P.height) return;
  float lo = uintBitsToFloat(luster_eng_unorder_bits(luster_eng_range[0]));
  float hi = uintBitsToFloat(luster_eng_unorder_bits(luster_eng_range[1]));
  // One call per eye with a literal sign (no eye loop around the selection's loop).
  float sl = luster_eng_source(1, p, lo, hi), sr = luster_eng_source(-1, p, lo, hi);
  vec4 dl = vec4(luster_eng_peer_fetch(luster_eng_diffuse, sl, p.y).rgb, 1.0);
  vec4 dr = vec4(luster_eng_peer_fetch(luster_eng_diffuse, sr, p.y).rgb, 1.0);
  vec4 spl = vec4(luster_eng_peer_fetch(luster_eng_specular_l, sl, p.y).rgb, 1.0);
  vec4 spr = vec4(luster_eng_peer_fetch(luster_eng_specular_r, sr, p.y).rgb, 1.0);
  if (LUSTER_ENG_PAIR != 0u) {
    imageStore(luster_eng_out0, p, vec4(dl.rgb + spl.rgb, 1.0));
    imageStore(luster_eng_out1, p, vec4(dr.rgb + spr.rgb, 1.0));
    return;
  }
  imageStore(luster_eng_out0, p, dl);
  imageStore(luster_eng_out1, p, dr);
  imageStore(luster_eng_out2, p, spl);
  imageStore(luster_eng_out3, p, spr);
}
