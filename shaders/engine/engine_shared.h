// Luster engine: the header shared by the engine's GLSL shaders and its C++ code.
//
// Same pattern as shaders/luster_shared.h: GLSL includes it with GL_GOOGLE_include_directive,
// C++ includes it with __cplusplus defined (types map to glm) and static_asserts the layouts
// (engine/gbuffer/gbuffer.cpp). Every symbol is prefixed LUSTER_ENG_ / LusterEng / luster_eng_.
// Structs use vec4/mat4 members at 16-byte offsets only, so std140, std430 and C++ agree.
#ifndef LUSTER_ENGINE_SHARED_H
#define LUSTER_ENGINE_SHARED_H

#include "luster/octahedral.h"

#ifdef __cplusplus
#include <cstdint>
#include <glm/glm.hpp>
namespace luster::engine::shader {
using namespace luster::octahedral;
using uint = uint32_t;
using vec2 = glm::vec2;
using vec3 = glm::vec3;
using vec4 = glm::vec4;
using mat4 = glm::mat4;
using glm::abs;
using glm::acos;
using glm::atan;
using glm::clamp;
using glm::cos;
using glm::dot;
using glm::max;
using glm::normalize;
using glm::pow;
using glm::sin;
using glm::sqrt;
#define LUSTER_ENG_CONST static constexpr
#define LUSTER_ENG_INLINE inline
#else
#define LUSTER_ENG_CONST const
#define LUSTER_ENG_INLINE
#endif

// ---------------------------------------------------------------------------
// G-buffer pass: one push-descriptor set
// ---------------------------------------------------------------------------
LUSTER_ENG_CONST uint LUSTER_ENG_BIND_VIEW = 0;         // uniform LusterEngView
LUSTER_ENG_CONST uint LUSTER_ENG_BIND_MATERIALS = 1;    // readonly buffer LusterEngMaterial[]
LUSTER_ENG_CONST uint LUSTER_ENG_BIND_BASECOLOR = 2;    // sampler2D, sRGB (or a 1x1 white texture)
LUSTER_ENG_CONST uint LUSTER_ENG_BIND_METALROUGH = 3;   // sampler2D, G = roughness, B = metallic
LUSTER_ENG_CONST uint LUSTER_ENG_BIND_NORMALMAP = 4;    // sampler2D, tangent space (or flat)
LUSTER_ENG_CONST uint LUSTER_ENG_BIND_EMISSIVE = 5;     // sampler2D, sRGB (or a 1x1 white texture)
LUSTER_ENG_CONST uint LUSTER_ENG_BIND_ENVIRONMENT = 6;  // sampler2D: the prefiltered equirect mip chain (or 1x1)
LUSTER_ENG_CONST uint LUSTER_ENG_BIND_BRDF_LUT = 7;     // sampler2D: the split-sum BRDF LUT, rg = (A, B)
LUSTER_ENG_CONST uint LUSTER_ENG_BIND_CLEARCOAT = 8;    // sampler2D, R = clearcoat (or 1x1 white)
LUSTER_ENG_CONST uint LUSTER_ENG_BIND_CLEARCOAT_ROUGHNESS = 9;  // sampler2D, G = clearcoat roughness
// The eye's opaque depth the transparent variant tests against (texelFetch at the fragment; the
// other variants get a 1x1 stand-in): the library's per-eye depth output (R32F, GENERAL) or an
// eye's own G-buffer depth (D32, SHADER_READ_ONLY). Reversed-Z like every depth here.
LUSTER_ENG_CONST uint LUSTER_ENG_BIND_SCENE_DEPTH = 10;
LUSTER_ENG_CONST uint LUSTER_ENG_BINDING_COUNT = 11;

// Specialization constant of gbuffer.frag: 0 = the G-buffer (normal, diffuse, specular targets),
// 1 = its forward variant (one RGBA16F colour = diffuse + specular), the two-view-render baseline.
// One shader for both keeps the shading of the baseline and of the G-buffer the same code.
LUSTER_ENG_CONST uint LUSTER_ENG_SPEC_FORWARD = 0;
// Specialization constant of gbuffer.frag: true = alpha-tested (glTF alphaMode MASK) draws, which
// discard fragments with alpha < cutoff. A pipeline of its own, so that opaque draws keep a shader
// without discard (early depth test).
LUSTER_ENG_CONST uint LUSTER_ENG_SPEC_ALPHA_TEST = 1;
// Specialization constant of gbuffer.frag: true = the transparent variant (BLEND and
// KHR_materials_transmission draws, per eye after the passes): forward shading as premultiplied
// colour (location 0) and the coverage alpha alone (location 1), fragments behind the eye's
// opaque depth (LUSTER_ENG_BIND_SCENE_DEPTH) discarded. See docs/gbuffer.md, "Transparency".
LUSTER_ENG_CONST uint LUSTER_ENG_SPEC_TRANSPARENT = 2;
// Specialization constant of gbuffer.frag (G-buffer variant): true = also write the R8 roughness
// target (colour target 3, the passes' optional w_g input). The lean variant leaves the store out and
// its target 3 has no image: a frame whose passes do not read roughness does not pay its clear and stores.
LUSTER_ENG_CONST uint LUSTER_ENG_SPEC_ROUGHNESS = 3;
// background.frag has the LUSTER_ENG_SPEC_FORWARD constant too: the environment drawn where the
// depth is still the cleared sky (0), into the diffuse target (or the forward colour).

LUSTER_ENG_CONST uint LUSTER_ENG_MAX_LIGHTS = 16;  // lights past the 16th are ignored (logged)

LUSTER_ENG_CONST int LUSTER_ENG_LIGHT_POINT = 0;
LUSTER_ENG_CONST int LUSTER_ENG_LIGHT_SPOT = 1;
LUSTER_ENG_CONST int LUSTER_ENG_LIGHT_DIRECTIONAL = 2;

LUSTER_ENG_CONST float LUSTER_ENG_MIN_ROUGHNESS = 0.03f;    // keeps GGX D finite (alpha >= 9e-4)
LUSTER_ENG_CONST float LUSTER_ENG_AMBIENT_SPECULAR = 0.5f;  // ambient specular = ambient * F0 * this

// KHR_lights_punctual, world space.
struct LusterEngLight {
  vec4 positionRange;  // xyz position, w range (0 = infinite)
  vec4 directionType;  // xyz direction the light points to (unit), w type (LUSTER_ENG_LIGHT_*)
  vec4 radiance;       // rgb color * intensity (cd or lux), w unused
  vec4 spot;           // x angle scale, y angle offset (spec: 1/(cos inner - cos outer), -cos outer * scale)
};

// Per view (uniform buffer, std140).
struct LusterEngView {
  mat4 view;        // world to view
  mat4 viewProj;    // world to Vulkan clip (reversed-Z)
  vec4 shadingEye;  // xyz world position the specular layer is shaded from
  vec4 ambient;     // rgb ambient radiance, w light count (as float)
  LusterEngLight lights[LUSTER_ENG_MAX_LIGHTS];
  mat4 invViewProj;  // Vulkan clip to world (the background's view directions)
  vec4 environment;  // x 1 = image-based lighting on (replaces the ambient terms), y the chain's last lod, zw unused
  vec4 sh[9];        // irradiance SH: rgb = cosine-convolved coefficients (luster_eng_sh_irradiance), w unused
};

// Texture slots of a material, in the order of LusterEngMaterial::uvRows (engine Material::uvTransform).
LUSTER_ENG_CONST int LUSTER_ENG_SLOT_BASECOLOR = 0;
LUSTER_ENG_CONST int LUSTER_ENG_SLOT_METALROUGH = 1;
LUSTER_ENG_CONST int LUSTER_ENG_SLOT_NORMAL = 2;
LUSTER_ENG_CONST int LUSTER_ENG_SLOT_EMISSIVE = 3;
LUSTER_ENG_CONST int LUSTER_ENG_SLOT_CLEARCOAT = 4;
LUSTER_ENG_CONST int LUSTER_ENG_SLOT_CLEARCOAT_ROUGHNESS = 5;
LUSTER_ENG_CONST int LUSTER_ENG_SLOT_COUNT = 6;
// KHR_materials_clearcoat: the coat's Fresnel at normal incidence (IOR 1.5), and its cosine-weighted
// hemispherical average F0 + (1 - F0) / 21, which attenuates the (view-independent) diffuse layer.
LUSTER_ENG_CONST float LUSTER_ENG_CLEARCOAT_F0 = 0.04f;
LUSTER_ENG_CONST float LUSTER_ENG_CLEARCOAT_F_AVG = 0.04f + 0.96f / 21.0f;

// Per material (storage buffer, std430).
struct LusterEngMaterial {
  vec4 baseColorFactor;
  vec4 factors;    // x metallic, y roughness, z normal scale, w 1 = has a normal map
  vec4 emissive;   // rgb emissive radiance (factor * strength), w alpha cutoff (MASK draws)
  vec4 clearcoat;  // x clearcoat factor, y clearcoat roughness factor, zw unused
  // KHR_texture_transform per slot s: uv' = (dot(uvRows[2s].xyz, (uv, 1)), dot(uvRows[2s+1].xyz,
  // (uv, 1))) with uv = TEXCOORD_1 when uvRows[2s].w > 0.5, else TEXCOORD_0.
  vec4 uvRows[2 * LUSTER_ENG_SLOT_COUNT];
};

// Per draw (push constants, 128 bytes: the guaranteed minimum).
struct LusterEngDraw {
  mat4 model;    // object to world
  vec4 normal0;  // columns of inverse-transpose(mat3(model)), xyz; normal0.w 1 = first-person draw, else 0
  vec4 normal1;
  vec4 normal2;
  vec4 params;  // x material index (as float), y bitangent sign factor (-1 if mirrored),
                // z transmission factor, w 1 = alphaMode BLEND (base alpha is coverage), else 0
};

// ---------------------------------------------------------------------------
// Image-based lighting (engine/gbuffer/environment.h): an equirectangular environment, its GGX
// prefiltered mip chain (level k holds roughness k / (levels - 1)), the split-sum BRDF LUT
// (Karis 2013, "Real Shading in Unreal Engine 4") and 9 SH coefficients of irradiance
// (Ramamoorthi & Hanrahan 2001). The math below is shared by the shaders and the CPU references.
// ---------------------------------------------------------------------------
LUSTER_ENG_CONST float LUSTER_ENG_PI = 3.14159265358979f;
LUSTER_ENG_CONST uint LUSTER_ENG_ENV_WG = 8;  // environment.comp: 8x8 invocations per workgroup
LUSTER_ENG_CONST int LUSTER_ENG_ENV_MODE_PREFILTER = 0;
LUSTER_ENG_CONST int LUSTER_ENG_ENV_MODE_LUT = 1;
LUSTER_ENG_CONST uint LUSTER_ENG_BIND_ENV_SOURCE = 0;  // environment.comp: sampler2D, the source with mips
LUSTER_ENG_CONST uint LUSTER_ENG_BIND_ENV_OUT = 1;     // environment.comp: image2D rgba16f, one level

// Push constants of environment.comp (8 scalars, 32 bytes, no padding).
struct LusterEngEnvFilterParams {
  int mode;  // LUSTER_ENG_ENV_MODE_*
  int outWidth;
  int outHeight;
  int sampleCount;
  float roughness;         // perceptual roughness of this level (prefilter)
  float sourceLod;         // lod of the source whose texels match this level's (roughness 0)
  float sourceTexelOmega;  // solid angle of a source level-0 texel at the equator: 2 pi^2 / (w h)
  float unused;
};

// Equirectangular map: u = 0.5 at -Z, increasing towards +X; v = 0 at +Y (top row), 1 at -Y.
LUSTER_ENG_INLINE vec2 luster_eng_equirect_uv(vec3 d) {
  return vec2(0.5f + atan(d.x, -d.z) * (0.5f / LUSTER_ENG_PI), acos(clamp(d.y, -1.0f, 1.0f)) * (1.0f / LUSTER_ENG_PI));
}
LUSTER_ENG_INLINE vec3 luster_eng_equirect_dir(vec2 uv) {
  float phi = (uv.x - 0.5f) * 2.0f * LUSTER_ENG_PI;
  float theta = uv.y * LUSTER_ENG_PI;
  return vec3(sin(theta) * sin(phi), cos(theta), -sin(theta) * cos(phi));
}

// Hammersley point i of n (radical inverse in base 2 by bit reversal).
LUSTER_ENG_INLINE vec2 luster_eng_hammersley(uint i, uint n) {
  uint b = i;
  b = (b << 16u) | (b >> 16u);
  b = ((b & 0x55555555u) << 1u) | ((b & 0xAAAAAAAAu) >> 1u);
  b = ((b & 0x33333333u) << 2u) | ((b & 0xCCCCCCCCu) >> 2u);
  b = ((b & 0x0F0F0F0Fu) << 4u) | ((b & 0xF0F0F0F0u) >> 4u);
  b = ((b & 0x00FF00FFu) << 8u) | ((b & 0xFF00FF00u) >> 8u);
  return vec2(float(i) / float(n), float(b) * 2.3283064365386963e-10f);
}

// A GGX-distributed half vector (alpha = roughness^2) around +Z, tangent space; pdf(H) = D * NH.
LUSTER_ENG_INLINE vec3 luster_eng_ggx_half(vec2 xi, float alpha) {
  float phi = 2.0f * LUSTER_ENG_PI * xi.x;
  float cosTheta = sqrt((1.0f - xi.y) / (1.0f + (alpha * alpha - 1.0f) * xi.y));
  float sinTheta = sqrt(max(1.0f - cosTheta * cosTheta, 0.0f));
  return vec3(sinTheta * cos(phi), sinTheta * sin(phi), cosTheta);
}

// An orthonormal frame around n: column vectors t, b with (t, b, n) right-handed.
LUSTER_ENG_INLINE vec3 luster_eng_tangent(vec3 n) {
  vec3 up = abs(n.y) < 0.999f ? vec3(0.0f, 1.0f, 0.0f) : vec3(1.0f, 0.0f, 0.0f);
  vec3 c = vec3(up.y * n.z - up.z * n.y, up.z * n.x - up.x * n.z, up.x * n.y - up.y * n.x);
  return normalize(c);
}

// GGX D and the height-correlated Smith visibility (the G-buffer's point-light formulas).
LUSTER_ENG_INLINE float luster_eng_ggx_d(float NH, float a2) {
  float dd = NH * NH * (a2 - 1.0f) + 1.0f;
  return a2 / (LUSTER_ENG_PI * dd * dd);
}
LUSTER_ENG_INLINE float luster_eng_smith_vis(float NL, float NV, float a2) {
  return 0.5f / (NL * sqrt(NV * NV * (1.0f - a2) + a2) + NV * sqrt(NL * NL * (1.0f - a2) + a2));
}

// The split-sum BRDF integral at (N.V, roughness): specular albedo = F0 * A + B (Karis 2013),
// `n` GGX importance samples.
LUSTER_ENG_INLINE vec2 luster_eng_brdf_lut(float NV, float roughness, uint n) {
  float alpha = roughness * roughness;
  float a2 = alpha * alpha;
  vec3 V = vec3(sqrt(max(1.0f - NV * NV, 0.0f)), 0.0f, NV);
  float A = 0.0f;
  float B = 0.0f;
  for (uint i = 0u; i < n; ++i) {
    vec3 H = luster_eng_ggx_half(luster_eng_hammersley(i, n), alpha);
    float VH = dot(V, H);
    vec3 L = 2.0f * VH * H - V;
    float NL = L.z;
    float NH = H.z;
    if (NL > 0.0f && VH > 0.0f) {
      // f * NL / pdf(L) with pdf(L) = D NH / (4 VH): Vis * 4 VH NL / NH.
      float g = luster_eng_smith_vis(NL, NV, a2) * 4.0f * VH * NL / NH;
      float fc = pow(1.0f - VH, 5.0f);
      A += (1.0f - fc) * g;
      B += fc * g;
    }
  }
  return vec2(A, B) / float(n);
}

// Specular from the environment by the split sum, with the multiple-scattering energy
// compensation of Fdez-Aguera 2019 / Filament (1 + F0 (1 / (A + B) - 1)): a white metal in a
// uniform environment reflects it all (the white furnace).
LUSTER_ENG_INLINE vec3 luster_eng_env_specular(vec3 prefiltered, vec3 F0, vec2 ab) {
  vec3 single = F0 * ab.x + vec3(ab.y);
  float e = max(ab.x + ab.y, 1e-4f);
  return prefiltered * single * (vec3(1.0f) + F0 * (1.0f / e - 1.0f));
}

// The lod of the prefiltered chain for a roughness: level k holds roughness k / lastLod.
LUSTER_ENG_INLINE float luster_eng_env_lod(float roughness, float lastLod) { return roughness * lastLod; }

// Real SH basis (bands 0..2) at unit d, coefficient i in the usual order (00, 1-1, 10, 11, 2-2, 2-1, 20, 21, 22).
LUSTER_ENG_INLINE float luster_eng_sh_basis(int i, vec3 d) {
  if (i == 0) return 0.282095f;
  if (i == 1) return 0.488603f * d.y;
  if (i == 2) return 0.488603f * d.z;
  if (i == 3) return 0.488603f * d.x;
  if (i == 4) return 1.092548f * d.x * d.y;
  if (i == 5) return 1.092548f * d.y * d.z;
  if (i == 6) return 0.315392f * (3.0f * d.z * d.z - 1.0f);
  if (i == 7) return 1.092548f * d.x * d.z;
  return 0.546274f * (d.x * d.x - d.y * d.y);
}
// The cosine lobe's SH factors per band (A_0 = pi, A_1 = 2 pi / 3, A_2 = pi / 4).
LUSTER_ENG_INLINE float luster_eng_sh_cosine(int i) {
  return i == 0 ? LUSTER_ENG_PI : (i < 4 ? 2.0f * LUSTER_ENG_PI / 3.0f : LUSTER_ENG_PI / 4.0f);
}
// Irradiance at normal n from the cosine-convolved coefficients (radiance coefficients * A_l).
LUSTER_ENG_INLINE vec3 luster_eng_sh_irradiance(vec4 sh[9], vec3 n) {
  vec3 e = vec3(0.0f);
  for (int i = 0; i < 9; ++i) e += vec3(sh[i]) * luster_eng_sh_basis(i, n);
  return max(e, vec3(0.0f));
}

// ---------------------------------------------------------------------------
// Octahedral normal encoding (Cigolle et al. 2014, "A Survey of Efficient Representations
// for Independent Unit Vectors", JCGT 3(2)): the unit sphere folded onto [-1,1]^2.
// The G-buffer stores view-space normals this way in R16G16_SNORM.
// ---------------------------------------------------------------------------
LUSTER_ENG_INLINE float luster_eng_sign_nz(float v) { return v >= 0.0f ? 1.0f : -1.0f; }

LUSTER_ENG_INLINE vec2 luster_eng_oct_encode(vec3 n) {
  float inv = 1.0f / (abs(n.x) + abs(n.y) + abs(n.z));
  float px = n.x * inv;
  float py = n.y * inv;
  if (n.z <= 0.0f) {
    float fx = (1.0f - abs(py)) * luster_eng_sign_nz(px);
    float fy = (1.0f - abs(px)) * luster_eng_sign_nz(py);
    px = fx;
    py = fy;
  }
  return vec2(px, py);
}

// The library's decode (luster/octahedral.h), normalised.
LUSTER_ENG_INLINE vec3 luster_eng_oct_decode(vec2 e) {
  vec3 v;
  luster_decode_octahedral(e.x, e.y, v.x, v.y, v.z);
  return normalize(v);
}

// ---------------------------------------------------------------------------
// Viewer display pass (present.frag): push constants, 16 scalars (64 bytes, no padding)
// ---------------------------------------------------------------------------
// The debug planes the map view colours specially (luster::DebugPlane values; static_asserted in
// engine/window/present_pass.cpp).
LUSTER_ENG_CONST int LUSTER_ENG_PLANE_WA = 2;
LUSTER_ENG_CONST int LUSTER_ENG_PLANE_W = 3;
LUSTER_ENG_CONST int LUSTER_ENG_PLANE_WBAR_L = 4;
LUSTER_ENG_CONST int LUSTER_ENG_PLANE_WBAR_R = 5;

// The HUD crosshair's shape, output px, shared by demo/hud.cpp (headless, CPU) and present.frag (the
// viewer): two white bars of ARM x THICKNESS through the centre over a black halo, the same bars
// grown by OUTLINE on every side, so the cross reads on bright walls (black rim) and on dark ones
// (white core) alike.
LUSTER_ENG_CONST float LUSTER_ENG_HUD_ARM_PX = 12.0f;
LUSTER_ENG_CONST float LUSTER_ENG_HUD_THICKNESS_PX = 2.0f;
LUSTER_ENG_CONST float LUSTER_ENG_HUD_OUTLINE_PX = 1.0f;

struct LusterEngPresentParams {
  int view;        // DisplayView: 0 anaglyph, 1 side-by-side, 2 top-bottom, 3 left, 4 right, 5 map
  int plane;       // luster::DebugPlane shown by the map view
  int outW, outH;  // per-eye layer size
  int inW, inH;    // debug-map plane size (supersampled input)
  int hasMaps;
  float exposure;
  float offsetX, offsetY;  // canvas origin, framebuffer px
  float scale;             // framebuffer px per canvas px
  float shiftScale;        // |w|, |wbar| (input px) drawn at full colour
  // The HUD crosshair (demo/hud.h), drawn into each eye after the reprojection: at the eye image's
  // centre shifted by +hudShift (left) / -hudShift (right) output px; hud 0: none.
  int hud;
  float hudShift;
  // The UI layer (binding 5: the demo's ImGui panel, premultiplied display colour, eye output px)
  // composited over each eye at the same +-hudShift; ui 0: none.
  int ui;
  // The debug maps' plane width (0: inW). With a guard band the planes are the wider centre view's,
  // s (W + 2G) columns, and the map view shows their middle inW = s W, the eyes' columns.
  int mapStride;
};

// ---------------------------------------------------------------------------
// Peer reprojection (engine/stereo/peer_reproject.h, peer_range.comp + peer_reproject.comp): the
// field's published post-process stereo methods, run by the benchmark next to Luster's passes.
// Not part of luster::passes. Disparity from depth by the library's formulas (luster/passes.h):
// q = 1/z = clamp(depth, 0, 1) * qScale + qBias (non-finite depth: qFar), left-eye disparity
// d = clamp(dispScale * (q - qZeroParallax), -maxDisparity, maxDisparity), eye g (+1 left, -1
// right) sees centre pixel sigma at sigma + g * d(sigma).
// ---------------------------------------------------------------------------
LUSTER_ENG_CONST uint LUSTER_ENG_PEER_WG = 8;  // 8x8 invocations per workgroup (both passes)

// Specialization constants of peer_reproject.comp.
LUSTER_ENG_CONST uint LUSTER_ENG_SPEC_PEER_KIND = 0;  // LUSTER_ENG_PEER_*
LUSTER_ENG_CONST uint LUSTER_ENG_SPEC_PEER_PAIR = 1;  // 0: four layers (D_L, D_R, S_L, S_R); 1: composites L, R

LUSTER_ENG_CONST uint LUSTER_ENG_PEER_CRYENGINE = 0;  // 4 taps at fixed fractions of the max separation
LUSTER_ENG_CONST uint LUSTER_ENG_PEER_INSOMNIAC = 1;  // uniform steps over the frame's range, first crossing
LUSTER_ENG_CONST uint LUSTER_ENG_PEER_KIND_COUNT = 2;
LUSTER_ENG_CONST uint LUSTER_ENG_PEER_INSOMNIAC_STEPS = 16;  // samples of the Insomniac search

// peer_range.comp: the frame's disparity range (min, max), ordered-float uints (atomicMin/Max).
LUSTER_ENG_CONST uint LUSTER_ENG_BIND_RANGE_DEPTH = 0;  // sampler2D (texelFetch)
LUSTER_ENG_CONST uint LUSTER_ENG_BIND_RANGE_OUT = 1;    // buffer uint[2]
// peer_reproject.comp
LUSTER_ENG_CONST uint LUSTER_ENG_BIND_PEER_DEPTH = 0;       // sampler2D (texelFetch)
LUSTER_ENG_CONST uint LUSTER_ENG_BIND_PEER_DIFFUSE = 1;     // sampler2D (texelFetch)
LUSTER_ENG_CONST uint LUSTER_ENG_BIND_PEER_SPECULAR_L = 2;  // sampler2D: the specular the left eye reprojects
LUSTER_ENG_CONST uint LUSTER_ENG_BIND_PEER_SPECULAR_R = 3;  // sampler2D: the right eye's
LUSTER_ENG_CONST uint LUSTER_ENG_BIND_PEER_RANGE = 4;       // readonly buffer uint[2] from peer_range.comp
LUSTER_ENG_CONST uint LUSTER_ENG_BIND_PEER_OUT0 = 5;        // image2D: diffuse L, or composite L
LUSTER_ENG_CONST uint LUSTER_ENG_BIND_PEER_OUT1 = 6;        // image2D: diffuse R, or composite R
LUSTER_ENG_CONST uint LUSTER_ENG_BIND_PEER_OUT2 = 7;        // image2D: specular L (layers only)
LUSTER_ENG_CONST uint LUSTER_ENG_BIND_PEER_OUT3 = 8;        // image2D: specular R (layers only)

// Push constants of both peer passes (8 scalars, 32 bytes, no padding).
struct LusterEngPeerParams {
  int width;  // input = output size (peers run at 1x)
  int height;
  float qScale;  // q = 1/z = depth * qScale + qBias
  float qBias;
  float qFar;           // q of a non-finite depth (the far plane)
  float dispScale;      // f_px * b / 2
  float qZeroParallax;  // 1 / z_c
  float maxDisparity;   // px, the context's clamp
};

// Ordered encoding of a float as a uint whose unsigned order is the float's order.
LUSTER_ENG_INLINE uint luster_eng_order_bits(uint u) { return (u & 0x80000000u) != 0u ? ~u : (u | 0x80000000u); }
LUSTER_ENG_INLINE uint luster_eng_unorder_bits(uint e) { return (e & 0x80000000u) != 0u ? (e & 0x7FFFFFFFu) : ~e; }

#ifdef __cplusplus
}  // namespace luster::engine::shader
#undef LUSTER_ENG_CONST
#undef LUSTER_ENG_INLINE
#endif

#endif  // LUSTER_ENGINE_SHARED_H
