#version 460
// Luster viewer display pass: composes the window image from the stereo renderer's four layers
// (L = D_L + S_L, R = D_R + S_R) or from one debug-map plane of the library, with the UI layer
// (the demo's ImGui panel) composited into each eye at the HUD depth.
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
// Premultiplied display (sRGB-encoded) colour at the eye output size; bilinear, transparent outside.
layout(set = 0, binding = 5) uniform sampler2D uiLayer;

layout(push_constant, std430) uniform Params { LusterEngPresentParams P; };

layout(location = 0) out vec4 outColor;

vec3 tonemap3(vec3 c) {
  c *= P.exposure;
  return vec3(luster_tonemap(c.r), luster_tonemap(c.g), luster_tonemap(c.b));
}
vec3 srgb3(vec3 c) { return vec3(luster_srgb_encode(c.r), luster_srgb_encode(c.g), luster_srgb_encode(c.b)); }
// The HUD crosshair over an eye's linear radiance, after the reprojection (never reprojected):
// demo/hud.cpp's drawCrosshair (white bars over a black halo, each blended by the exact area each
// pixel shares with it), centred on the eye image's centre shifted by `shift`.
float overlapArea(vec4 r, vec2 px) {  // r = (x0, x1, y0, y1)
  vec2 s = max(min(r.yw, px + 1.0) - max(r.xz, px), vec2(0.0));
  return s.x * s.y;
}
// The share of pixel `px` covered by the union of a horizontal ha x ht and a vertical ht x ha bar
// (half sizes) through `ctr`: a + b minus the centre square, the only place they overlap.
float crossCover(vec2 ctr, float ha, float ht, vec2 px) {
  float a = overlapArea(vec4(ctr.x - ha, ctr.x + ha, ctr.y - ht, ctr.y + ht), px);
  float b = overlapArea(vec4(ctr.x - ht, ctr.x + ht, ctr.y - ha, ctr.y + ha), px);
  float m = overlapArea(vec4(ctr.x - ht, ctr.x + ht, ctr.y - ht, ctr.y + ht), px);
  return min(a + b - m, 1.0);
}
vec3 withHud(vec3 c, ivec2 p, float shift) {
  if (P.hud == 0) return c;
  vec2 ctr = vec2(0.5 * float(P.outW) + shift, 0.5 * float(P.outH));
  const float ha = 0.5 * LUSTER_ENG_HUD_ARM_PX, ht = 0.5 * LUSTER_ENG_HUD_THICKNESS_PX, o = LUSTER_ENG_HUD_OUTLINE_PX;
  vec2 px = vec2(p);
  float halo = crossCover(ctr, ha + o, ht + o, px);
  if (halo <= 0.0) return c;
  float cover = crossCover(ctr, ha, ht, px);
  return c * (1.0 - halo) * (1.0 - cover) + cover;
}
vec3 leftEye(ivec2 p) {
  return withHud(texelFetch(diffuseL, p, 0).rgb + texelFetch(specularL, p, 0).rgb, p, P.hudShift);
}
vec3 rightEye(ivec2 p) {
  return withHud(texelFetch(diffuseR, p, 0).rgb + texelFetch(specularR, p, 0).rgb, p, -P.hudShift);
}

// The UI layer over one eye's display colour `c` (tonemapped, sRGB-encoded: the panel's colours
// are display colours), premultiplied "over". `e` is the continuous position in the eye (output
// px, pixel centres at +0.5); the eye's layer is drawn shifted by `shift` px like the crosshair,
// so it is sampled at e - shift, bilinear: a sub-pixel shift moves it by exactly that amount.
vec3 withUi(vec3 c, vec2 e, float shift) {
  if (P.ui == 0) return c;
  vec4 u = texture(uiLayer, (e - vec2(shift, 0.0)) / vec2(P.outW, P.outH));
  return u.rgb + c * (1.0 - u.a);
}
float srgbDecode(float c) {  // the inverse of luster_srgb_encode
  return c <= 0.04045 ? c / 12.92 : pow((c + 0.055) / 1.055, 2.4);
}
// The same over a tonemapped linear colour (the anaglyph mixes the eyes in linear light).
vec3 withUiLinear(vec3 c, vec2 e, float shift) {
  if (P.ui == 0) return c;
  vec3 d = withUi(srgb3(c), e, shift);
  return vec3(srgbDecode(d.r), srgbDecode(d.g), srgbDecode(d.b));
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
  int stride = P.mapStride > 0 ? P.mapStride : P.inW;
  float v = maps[P.plane * stride * P.inH + p.y * stride + p.x + (stride - P.inW) / 2];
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
  const float s = P.hudShift;
  if (P.view == 0) {
    vec3 l = withUiLinear(tonemap3(leftEye(p)), q, s), r = withUiLinear(tonemap3(rightEye(p)), q, -s);
    c = min(srgb3(anaglyph(l, r)), vec3(1.0));
  } else if (P.view == 1) {
    bool left = p.x < P.outW;
    ivec2 e = ivec2(left ? p.x : p.x - P.outW, p.y);
    c = withUi(srgb3(tonemap3(left ? leftEye(e) : rightEye(e))), q - vec2(left ? 0 : P.outW, 0), left ? s : -s);
  } else if (P.view == 2) {
    bool left = p.y < P.outH;
    ivec2 e = ivec2(p.x, left ? p.y : p.y - P.outH);
    c = withUi(srgb3(tonemap3(left ? leftEye(e) : rightEye(e))), q - vec2(0, left ? 0 : P.outH), left ? s : -s);
  } else if (P.view == 3) {
    c = withUi(srgb3(tonemap3(leftEye(p))), q, s);
  } else if (P.view == 4) {
    c = withUi(srgb3(tonemap3(rightEye(p))), q, -s);
  } else {  // the maps (input size): one unshifted panel stretched over the canvas
    c = withUi(mapColour(p), q * vec2(P.outW, P.outH) / vec2(P.inW, P.inH), 0.0);
  }
  outColor = vec4(c, 1.0);
}
