// Luster pass cores: helpers shared by every pass entry point.
#ifndef LUSTER_COMMON_GLSL
#define LUSTER_COMMON_GLSL

#include "luster_shared.h"

// Ordered encoding: atomicMin/atomicMax on these uints order the floats they encode.
uint luster_order_float(float f) {
  uint u = floatBitsToUint(f);
  return (u & 0x80000000u) != 0u ? ~u : (u | 0x80000000u);
}
float luster_unorder_float(uint e) {
  uint u = (e & 0x80000000u) != 0u ? (e & 0x7FFFFFFFu) : ~e;
  return uintBitsToFloat(u);
}

bool luster_finite(float v) { return !isnan(v) && !isinf(v); }
bool luster_finite4(vec4 v) { return !any(isnan(v)) && !any(isinf(v)); }
vec4 luster_sanitize(vec4 c) { return luster_finite4(c) ? c : vec4(0.0); }

#include "luster/octahedral.h"

vec3 luster_decode_octahedral(vec2 e) {
  vec3 n;
  luster_decode_octahedral(e.x, e.y, n.x, n.y, n.z);
  return n;  // not normalised: the slope n_x / n_z does not need it
}

vec3 luster_decode_normal(vec4 t, uint encoding) {
  if (encoding == LUSTER_NORMALS_OCTAHEDRAL) return luster_decode_octahedral(t.xy);
  if (encoding == LUSTER_NORMALS_XYZ_UNORM) return t.xyz * 2.0 - 1.0;
  return t.xyz;
}

#endif
