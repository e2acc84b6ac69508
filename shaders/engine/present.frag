#version 460
// Luster viewer display pass: composes the window image from the stereo renderer's four layers
// (L = D_L + S_L, R = D_R + S_R) or from one debug-map plane of the library.
// The display transform is luster/display.h's tonemap + sRGB encode, written into a UNORM
// swapchain image: the same bytes as the headless PNGs, so a screenshot compares with them.
#extension GL_GOOGLE_include_directive : require
#include "engine/engine_shared.h"
#include "luster/display.h"

layout(set = 0, binding = 0) uniform sampler2D diffuseL;
layout(set = 0, binding = 1) uniform sampler2D diffuseR;
layout(set = 0, binding = 2) uniform sampler2D specularL;
layout(set = 0, binding = 3) uniform sampler2D specularR;
layout(set = 0, binding = 4, std430) readonly buffer Maps { float maps[]; };

layout(push_constant, std430) uniform Params { LusterEngPresentParams P; };

layout(location = 0) out vec4 outColor;

vec3 tonemap3(vec3 c) {
  c *= P.exposure;
  return vec3(luster_tonemap(c.r), luster_tonemap(c.g), luster_tonemap(c.b));
}
vec3 srgb3(vec3 c) { return vec3(luster_srgb_encode(c.r), luster_srgb_encode(c.g), luster_srgb_encode(c.b)); }
// The HUD crosshair over an eye's linear radiance, after the reprojection (never reprojected):
// demo/hud.cpp's drawCrosshair (12 x 2 px bars, white, blended by the exact area each pixel
// shares with them), centred on the eye image's centre shifted by `shift`.
float overlapArea(vec4 r, vec2 px) {  // r = (x0, x1, y0, y1)
  vec2 s = max(min(r.yw, px + 1.0) - max(r.xz, px), vec2(0.0));
  return s.x * s.y;
}
vec3 withHud(vec3 c, ivec2 p, float shift) {
  if (P.hud == 0) return c;
  vec2 ctr = vec2(0.5 * float(P.outW) + shift, 0.5 * float(P.outH));
  const float ha = 6.0, ht = 1.0;
  vec2 px = vec2(p);
  float a = overlapArea(vec4(ctr.x - ha, ctr.x + ha, ctr.y - ht, ctr.y + ht), px);
  float b = overlapArea(vec4(ctr.x - ht, ctr.x + ht, ctr.y - ha, ctr.y + ha), px);
  float m = overlapArea(vec4(ctr.x - ht, ctr.x + ht, ctr.y - ht, ctr.y + ht), px);
  float cover = min(a + b - m, 1.0);
  return cover > 0.0 ? c * (1.0 - cover) + cover : c;
}
vec3 leftEye(ivec2 p) {
  return withHud(texelFetch(diffuseL, p, 0).rgb + texelFetch(specularL, p, 0).rgb, p, P.hudShift);
}
vec3 rightEye(ivec2 p) {
  return withHud(texelFetch(diffuseR, p, 0).rgb + texelFetch(specularR, p, 0).rgb, p, -P.hudShift);
}

// Dubois (2001) least-squares red-cyan: the library's own definition (luster/display.h).
vec3 anaglyph(vec3 l, vec3 r) {
  return vec3(luster_anaglyph_r(l.r, l.g, l.b, r.r, r.g, r.b), luster_anaglyph_g(l.r, l.g, l.b, r.r, r.g, r.b),
              luster_anaglyph_b(l.r, l.g, l.b, r.r, r.g, r.b));
}

// Signed values: black at 0, warm (red to yellow) for +, cool (blue to cyan) for -.
vec3 signedMap(float t) {
  float a = sqrt(clamp(abs(t), 0.0, 1.0));
  return t >= 0.0 ? vec3(a, a * a * 0.8, 0.0) : vec3(0.0, a * a * 0.8, a);
}

vec3 mapColour(ivec2 p) {
  if (P.hasMaps == 0) return vec3(0.25, 0.0, 0.25);  // the map needs the performance path
  float v = maps[P.plane * P.inW * P.inH + p.y * P.inW + p.x];
  if (isnan(v) || isinf(v)) return vec3(1.0, 0.0, 1.0);
  if (P.plane == LUSTER_ENG_PLANE_WA) return signedMap(log2(max(v, 1e-6)) / 4.0);  // w_a = 2^s: show s
  if (P.plane == LUSTER_ENG_PLANE_W) return vec3(clamp(v / P.shiftScale, 0.0, 1.0));
  if (P.plane == LUSTER_ENG_PLANE_WBAR_L || P.plane == LUSTER_ENG_PLANE_WBAR_R) return signedMap(v / P.shiftScale);
  return vec3(clamp(v, 0.0, 1.0));  // w_c, w_e, holes: [0, 1]
}

void main() {
  ivec2 canvas = ivec2(P.outW, P.outH);
  if (P.view == 1) canvas.x *= 2;
  if (P.view == 2) canvas.y *= 2;
  if (P.view == 5) canvas = ivec2(P.inW, P.inH);
  vec2 q = (gl_FragCoord.xy - vec2(P.offsetX, P.offsetY)) / P.scale;
  ivec2 p = ivec2(floor(q));
  if (q.x < 0.0 || q.y < 0.0 || p.x >= canvas.x || p.y >= canvas.y) {
    outColor = vec4(0.08, 0.08, 0.09, 1.0);
    return;
  }
  vec3 c;
  if (P.view == 0) {
    c = min(srgb3(anaglyph(tonemap3(leftEye(p)), tonemap3(rightEye(p)))), vec3(1.0));
  } else if (P.view == 1) {
    c = srgb3(tonemap3(p.x < P.outW ? leftEye(p) : rightEye(ivec2(p.x - P.outW, p.y))));
  } else if (P.view == 2) {
    c = srgb3(tonemap3(p.y < P.outH ? leftEye(p) : rightEye(ivec2(p.x, p.y - P.outH))));
  } else if (P.view == 3) {
    c = srgb3(tonemap3(leftEye(p)));
  } else if (P.view == 4) {
    c = srgb3(tonemap3(rightEye(p)));
  } else {
    c = mapColour(p);
  }
  outColor = vec4(c, 1.0);
}
