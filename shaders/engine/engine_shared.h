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
using glm::dot;
using glm::normalize;
#define LUSTER_ENG_CONST static constexpr
#define LUSTER_ENG_INLINE inline
#else
#define LUSTER_ENG_CONST const
#define LUSTER_ENG_INLINE
#endif

// ---------------------------------------------------------------------------
// G-buffer pass: one push-descriptor set
// ---------------------------------------------------------------------------
LUSTER_ENG_CONST uint LUSTER_ENG_BIND_VIEW = 0;        // uniform LusterEngView
LUSTER_ENG_CONST uint LUSTER_ENG_BIND_MATERIALS = 1;   // readonly buffer LusterEngMaterial[]
LUSTER_ENG_CONST uint LUSTER_ENG_BIND_BASECOLOR = 2;   // sampler2D, sRGB (or a 1x1 white texture)
LUSTER_ENG_CONST uint LUSTER_ENG_BIND_METALROUGH = 3;  // sampler2D, G = roughness, B = metallic
LUSTER_ENG_CONST uint LUSTER_ENG_BIND_NORMALMAP = 4;   // sampler2D, tangent space (or flat)
LUSTER_ENG_CONST uint LUSTER_ENG_BIND_EMISSIVE = 5;    // sampler2D, sRGB (or a 1x1 white texture)
// The eye's opaque depth the transparent variant tests against (texelFetch at the fragment; the
// other variants get a 1x1 stand-in): the library's per-eye depth output (R32F, GENERAL) or an
// eye's own G-buffer depth (D32, SHADER_READ_ONLY). Reversed-Z like every depth here.
LUSTER_ENG_CONST uint LUSTER_ENG_BIND_SCENE_DEPTH = 6;
LUSTER_ENG_CONST uint LUSTER_ENG_BINDING_COUNT = 7;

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
};

// Texture slots of a material, in the order of LusterEngMaterial::uvRows (engine Material::uvTransform).
LUSTER_ENG_CONST int LUSTER_ENG_SLOT_BASECOLOR = 0;
LUSTER_ENG_CONST int LUSTER_ENG_SLOT_METALROUGH = 1;
LUSTER_ENG_CONST int LUSTER_ENG_SLOT_NORMAL = 2;
LUSTER_ENG_CONST int LUSTER_ENG_SLOT_EMISSIVE = 3;
LUSTER_ENG_CONST int LUSTER_ENG_SLOT_COUNT = 4;

// Per material (storage buffer, std430).
struct LusterEngMaterial {
  vec4 baseColorFactor;
  vec4 factors;   // x metallic, y roughness, z normal scale, w 1 = has a normal map
  vec4 emissive;  // rgb emissive radiance (factor * strength), w alpha cutoff (MASK draws)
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
// Viewer display pass (present.frag): push constants, 12 scalars (48 bytes, no padding)
// ---------------------------------------------------------------------------
// The debug planes the map view colours specially (luster::DebugPlane values; static_asserted in
// engine/window/present_pass.cpp).
LUSTER_ENG_CONST int LUSTER_ENG_PLANE_WA = 2;
LUSTER_ENG_CONST int LUSTER_ENG_PLANE_W = 3;
LUSTER_ENG_CONST int LUSTER_ENG_PLANE_WBAR_L = 4;
LUSTER_ENG_CONST int LUSTER_ENG_PLANE_WBAR_R = 5;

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
  float _pad0, _pad1;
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
