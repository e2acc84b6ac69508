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

// Dubois (2001) least-squares red-cyan anaglyph (luster/display.h).
vec3 luster_anaglyph(vec3 l, vec3 r) {
  return vec3(luster_anaglyph_r(l.r, l.g, l.b, r.r, r.g, r.b), luster_anaglyph_g(l.r, l.g, l.b, r.r, r.g, r.b),
              luster_anaglyph_b(l.r, l.g, l.b, r.r, r.g, r.b));
}

#endif
