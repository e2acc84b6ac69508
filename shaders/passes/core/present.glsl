// Luster core: composite, display encoding and the anaglyph of one output pixel.
#ifndef LUSTER_PRESENT_GLSL
#define LUSTER_PRESENT_GLSL

#include "core/common.glsl"

vec3 luster_tonemap3(vec3 c, float exposure) {
  c *= exposure;
  return vec3(luster_tonemap(c.r), luster_tonemap(c.g), luster_tonemap(c.b));
}
vec3 luster_srgb3(vec3 c) {
  return vec3(luster_srgb_encode(c.r), luster_srgb_encode(c.g), luster_srgb_encode(c.b));
}

// Display transform of one colour: linear stays linear; sRGB = tonemap then encode.
vec4 luster_encode(vec4 c, uint encoding, float exposure) {
  if (encoding == LUSTER_ENCODING_SRGB) return vec4(luster_srgb3(luster_tonemap3(c.rgb, exposure)), c.a);
  return c;
}

// Dubois (2001) least-squares red-cyan anaglyph. GLSL matrices are column-major: the constructor
// lists columns, so these are the transposes of Dubois' row tables.
vec3 luster_anaglyph(vec3 l, vec3 r) {
  const mat3 ML = mat3(0.437, -0.062, -0.048, 0.449, -0.062, -0.050, 0.164, -0.024, -0.017);
  const mat3 MR = mat3(-0.011, 0.377, -0.026, -0.032, 0.761, -0.093, -0.007, 0.009, 1.234);
  return max(ML * l + MR * r, vec3(0.0));
}

#endif
