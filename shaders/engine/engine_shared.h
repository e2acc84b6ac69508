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
LUSTER_ENG_CONST uint LUSTER_ENG_BINDING_COUNT = 6;

// Specialization constant of gbuffer.frag: 0 = the G-buffer (normal, diffuse, specular targets),
// 1 = its forward variant (one RGBA16F colour = diffuse + specular), the two-view-render baseline.
// One shader for both keeps the shading of the baseline and of the G-buffer the same code.
LUSTER_ENG_CONST uint LUSTER_ENG_SPEC_FORWARD = 0;
// Specialization constant of gbuffer.frag: true = alpha-tested (glTF alphaMode MASK) draws, which
// discard fragments with alpha < cutoff. A pipeline of its own, so that opaque draws keep a shader
// without discard (early depth test).
LUSTER_ENG_CONST uint LUSTER_ENG_SPEC_ALPHA_TEST = 1;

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
  vec4 normal0;  // columns of inverse-transpose(mat3(model)), xyz
  vec4 normal1;
  vec4 normal2;
  vec4 params;  // x material index (as float), y bitangent sign factor (-1 if mirrored), zw unused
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
};

#ifdef __cplusplus
}  // namespace luster::engine::shader
#undef LUSTER_ENG_CONST
#undef LUSTER_ENG_INLINE
#endif

#endif  // LUSTER_ENGINE_SHARED_H
