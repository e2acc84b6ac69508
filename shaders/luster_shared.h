// Luster: the one header shared by GLSL and C++.
//
// Bindings, workgroup sizes, specialization-constant ids and push-constant structs
// live here once. C++ includes it with __cplusplus defined and static_asserts the
// layouts (see passes/src/shader_layout_checks.cpp); GLSL includes it through
// GL_GOOGLE_include_directive. Every symbol is prefixed LUSTER_ / Luster so it
// cannot clash with an engine's own names.
//
// Push-constant structs use only 4-byte scalars, so std430 and C++ agree with no
// hidden padding; explicit _pad members round each struct to 16 bytes.
#ifndef LUSTER_SHARED_H
#define LUSTER_SHARED_H

// The display transforms (tonemap, sRGB, Dubois anaglyph) are public: luster/display.h.
#include "luster/display.h"

#ifdef __cplusplus
#include <cstdint>
#include <cstring>
namespace luster::shader {
using uint = uint32_t;
using namespace luster::display;
#define LUSTER_CONST static constexpr
#define LUSTER_INLINE inline
#else
#define LUSTER_CONST const
#define LUSTER_INLINE
#endif

// ---------------------------------------------------------------------------
// Workgroup sizes
// ---------------------------------------------------------------------------
// 8x8 was the fastest workgroup measured on lavapipe and is a fine default on GPUs.
LUSTER_CONST uint LUSTER_TILE = 8;           // per-pixel passes: 8x8 invocations; also the tile size
LUSTER_CONST uint LUSTER_TILE_PASS_WG = 64;  // tile-range pass: 64x1 invocations, one per tile

// ---------------------------------------------------------------------------
// Limits (documented in passes.h)
// ---------------------------------------------------------------------------
LUSTER_CONST uint LUSTER_MAX_CONSTRAINTS = 256;
LUSTER_CONST float LUSTER_MAX_CONSTRAINT_STRENGTH = 16.0f;  // |h_i| and |s| limit: w_a in [2^-16, 2^16]
LUSTER_CONST float LUSTER_MAX_SHIFT_OUTPUT_PX = 4.0f;       // clamp on w, per view, in output pixels
LUSTER_CONST float LUSTER_STRETCH_LIMIT_PX = 1.0f;          // |d(a+1)-d(a)| >= this: a depth discontinuity
LUSTER_CONST float LUSTER_SPHERE_SLOPE_EPS = 1e-4f;         // slope denominator kept >= this * |n|
LUSTER_CONST float LUSTER_MAX_OWN_SLOPE = 5000.0f;  // a pixel whose own |slope| exceeds this is seen edge-on: w_c = 0
// A step to a nearer surface below the stretch limit (a thin rod just in front of a wall): the
// pair's texel on the mirror's side is this much nearer than the other, and this much above the
// line through the other and its own outer neighbour (so a plane's slope is not a step, d being
// affine along a row on a plane, and neither is the far edge of a rod two or more texels wide).
// The disocclusion fill's mirror stops there as at a discontinuity to a nearer surface.
LUSTER_CONST float LUSTER_MIRROR_STEP_PX = 0.25f;
// w-bar is stored as two signed 16-bit fixed-point values per input pixel (left in the low half,
// right in the high half of one uint): q = clamp(roundEven(wbar * SCALE), -LIMIT, LIMIT). A step
// of 1/2048 input px (error <= 2.4e-4 px) over |wbar| <= 16 px = the largest w_max (4 output px at
// s = 4); the scale is a power of two, so the product is exact and GPU and CPU round alike.
LUSTER_CONST float LUSTER_WBAR_SCALE = 2048.0f;
LUSTER_CONST float LUSTER_WBAR_LIMIT = 32767.0f;

// ---------------------------------------------------------------------------
// Specialization-constant ids (passes)
// ---------------------------------------------------------------------------
LUSTER_CONST uint LUSTER_SPEC_MODE = 0;             // LUSTER_MODE_*
LUSTER_CONST uint LUSTER_SPEC_SEARCH_STEPS = 1;     // search mode step count
LUSTER_CONST uint LUSTER_SPEC_SUPERSAMPLE = 2;      // 1, 2 or 4
LUSTER_CONST uint LUSTER_SPEC_OUTPUT_FORM = 3;      // LUSTER_FORM_*
LUSTER_CONST uint LUSTER_SPEC_ENCODING = 4;         // LUSTER_ENCODING_*
LUSTER_CONST uint LUSTER_SPEC_MICRODISPARITY = 5;   // 0 on-surface, 1 microdisparity
LUSTER_CONST uint LUSTER_SPEC_NORMAL_ENCODING = 6;  // LUSTER_NORMALS_*
LUSTER_CONST uint LUSTER_SPEC_DEBUG = 7;            // 1: write the debug maps
LUSTER_CONST uint LUSTER_SPEC_WEIGHTS = 8;          // prepare: 1 computes w (microdisparity or debug maps)
LUSTER_CONST uint LUSTER_SPEC_ROUGHNESS = 9;        // prepare: 1 reads the roughness input, w gets w_g
LUSTER_CONST uint LUSTER_SPEC_FADE = 10;            // prepare: 1 applies the distance fade w_z
LUSTER_CONST uint LUSTER_SPEC_DEPTH_OUTPUT = 11;    // reproject: 1 writes the per-eye depth outputs
LUSTER_CONST uint LUSTER_SPEC_FIRST_PERSON = 12;    // prepare, reproject: 1 with the first-person layer
LUSTER_CONST uint LUSTER_SPEC_STATS = 13;           // prepare, reproject: 1 counts ContextDesc::statistics
// prepare: 1 reduces the per-tile disparity bounds (and first-person flags) the tile pass reads; 0 for
// b = 0 (identity) frames, which run no tile pass.
LUSTER_CONST uint LUSTER_SPEC_TILE_BOUNDS = 14;
// prepare: its workgroup height, 8 / ContextDesc::preparePixelsPerInvocation (1, 2, 4 or 8); each
// invocation computes LUSTER_TILE / height consecutive pixels of one tile row.
LUSTER_CONST uint LUSTER_SPEC_PREPARE_WG_Y = 15;

LUSTER_CONST uint LUSTER_MODE_FAST = 0;
LUSTER_CONST uint LUSTER_MODE_SEARCH = 1;
LUSTER_CONST uint LUSTER_MODE_EXACT = 2;
LUSTER_CONST uint LUSTER_MODE_COPY_FLOOR = 3;
LUSTER_CONST uint LUSTER_MODE_IDENTITY = 4;  // b = 0: every eye sample's source is its own pixel

LUSTER_CONST uint LUSTER_FORM_LAYERS = 0;        // 4 images: diffuse L/R, specular L/R
LUSTER_CONST uint LUSTER_FORM_STEREO_PAIR = 1;   // 2 images: composite L, R
LUSTER_CONST uint LUSTER_FORM_SIDE_BY_SIDE = 2;  // 1 image, 2W x H
LUSTER_CONST uint LUSTER_FORM_TOP_BOTTOM = 3;    // 1 image, W x 2H
LUSTER_CONST uint LUSTER_FORM_ANAGLYPH = 4;      // 1 image, W x H, Dubois red-cyan

LUSTER_CONST uint LUSTER_ENCODING_LINEAR = 0;
LUSTER_CONST uint LUSTER_ENCODING_SRGB = 1;  // tonemapped, sRGB-encoded values in a UNORM image

LUSTER_CONST uint LUSTER_NORMALS_OCTAHEDRAL = 0;  // rg: octahedral, [-1,1]
LUSTER_CONST uint LUSTER_NORMALS_XYZ_SIGNED = 1;  // rgb: n in [-1,1]
LUSTER_CONST uint LUSTER_NORMALS_XYZ_UNORM = 2;   // rgb: n * 0.5 + 0.5

// ---------------------------------------------------------------------------
// Descriptor bindings (one push-descriptor set per pass)
// ---------------------------------------------------------------------------
// prepare.comp
LUSTER_CONST uint LUSTER_BIND_PREPARE_DEPTH = 0;        // sampler2D, nearest
LUSTER_CONST uint LUSTER_BIND_PREPARE_NORMAL = 1;       // sampler2D, nearest
LUSTER_CONST uint LUSTER_BIND_PREPARE_DISP = 2;         // float[] disparity, input px (left eye sign)
LUSTER_CONST uint LUSTER_BIND_PREPARE_WEIGHT = 3;       // float[] w, input px
LUSTER_CONST uint LUSTER_BIND_PREPARE_TILES = 4;        // uint[] tile min/max, ordered-float encoding
LUSTER_CONST uint LUSTER_BIND_PREPARE_STATS = 5;        // uint[] LusterStats
LUSTER_CONST uint LUSTER_BIND_PREPARE_CONSTRAINTS = 6;  // vec4[] constraints (x, y, h, eps)
LUSTER_CONST uint LUSTER_BIND_PREPARE_DEBUG = 7;        // float[] debug planes
LUSTER_CONST uint LUSTER_BIND_PREPARE_ROUGHNESS = 8;    // sampler2D, nearest (the depth view when absent)
LUSTER_CONST uint LUSTER_BIND_PREPARE_FP_MASK = 9;      // sampler2D, nearest: first-person mask (or depth)
LUSTER_CONST uint LUSTER_BIND_PREPARE_FP_TILES = 10;    // uint[] per tile: 1 = holds a first-person pixel
// warpmap.comp
LUSTER_CONST uint LUSTER_BIND_WARP_WEIGHT = 0;  // float[] w
LUSTER_CONST uint LUSTER_BIND_WARP_WBAR = 1;    // uint[] (wbar_L, wbar_R) as 2 x int16, LUSTER_WBAR_SCALE
LUSTER_CONST uint LUSTER_BIND_WARP_DEBUG = 2;   // float[] debug planes
// tiles.comp
LUSTER_CONST uint LUSTER_BIND_TILES_MINMAX = 0;  // uint[] from prepare
LUSTER_CONST uint LUSTER_BIND_TILES_RANGE = 1;   // vec4[] per tile (lo_L, hi_L, lo_R, hi_R)
LUSTER_CONST uint LUSTER_BIND_TILES_FP = 2;      // uint[] per tile from prepare (first-person layer only)
// With the first-person layer, the lowest bit of lo_L / lo_R says whether a first-person source can
// reach the tile in that eye (luster_with_layer): where none can, the exact scan stops at its first
// cover as without the layer.
// reproject.comp
LUSTER_CONST uint LUSTER_BIND_REPRO_DEPTH = 0;         // sampler2D (copy floor only)
LUSTER_CONST uint LUSTER_BIND_REPRO_NORMAL = 1;        // sampler2D (copy floor only)
LUSTER_CONST uint LUSTER_BIND_REPRO_DIFFUSE = 2;       // sampler2D, linear
LUSTER_CONST uint LUSTER_BIND_REPRO_SPECULAR = 3;      // sampler2D, linear
LUSTER_CONST uint LUSTER_BIND_REPRO_DISP = 4;          // float[]
LUSTER_CONST uint LUSTER_BIND_REPRO_WBAR = 5;          // uint[] (2 x int16 fixed point)
LUSTER_CONST uint LUSTER_BIND_REPRO_RANGE = 6;         // vec4[] per tile
LUSTER_CONST uint LUSTER_BIND_REPRO_STATS = 7;         // uint[]
LUSTER_CONST uint LUSTER_BIND_REPRO_OUT0 = 8;          // image2D: L / diffuse L / combined
LUSTER_CONST uint LUSTER_BIND_REPRO_OUT1 = 9;          // image2D: R / diffuse R
LUSTER_CONST uint LUSTER_BIND_REPRO_OUT2 = 10;         // image2D: specular L
LUSTER_CONST uint LUSTER_BIND_REPRO_OUT3 = 11;         // image2D: specular R
LUSTER_CONST uint LUSTER_BIND_REPRO_DEBUG = 12;        // float[] debug planes
LUSTER_CONST uint LUSTER_BIND_REPRO_DEPTH_OUT_L = 13;  // image2D r32f: left-eye depth (outputs[0] when absent)
LUSTER_CONST uint LUSTER_BIND_REPRO_DEPTH_OUT_R = 14;  // image2D r32f: right-eye depth

// Statistics counters (uint each), read back with luster::readStatistics.
LUSTER_CONST uint LUSTER_STAT_CLAMPED = 0;     // input pixels whose disparity was clamped
LUSTER_CONST uint LUSTER_STAT_NONFINITE = 1;   // input pixels with a non-finite depth
LUSTER_CONST uint LUSTER_STAT_HOLES_LEFT = 2;  // eye samples filled from the background (left)
LUSTER_CONST uint LUSTER_STAT_HOLES_RIGHT = 3;
LUSTER_CONST uint LUSTER_STAT_OUT_OF_RANGE = 4;  // eye samples whose source lay outside the search range
LUSTER_CONST uint LUSTER_STAT_COUNT = 8;

// Debug planes: each inputWidth * inputHeight floats, in this order.
LUSTER_CONST uint LUSTER_DEBUG_WC = 0;
LUSTER_CONST uint LUSTER_DEBUG_WE = 1;
LUSTER_CONST uint LUSTER_DEBUG_WA = 2;
LUSTER_CONST uint LUSTER_DEBUG_W = 3;
LUSTER_CONST uint LUSTER_DEBUG_WBAR_L = 4;
LUSTER_CONST uint LUSTER_DEBUG_WBAR_R = 5;
LUSTER_CONST uint LUSTER_DEBUG_HOLE_L = 6;  // per eye sample (input resolution): 1 = hole
LUSTER_CONST uint LUSTER_DEBUG_HOLE_R = 7;
LUSTER_CONST uint LUSTER_DEBUG_SOURCE_L = 8;  // per eye sample: the chosen source x (sigma), input px
LUSTER_CONST uint LUSTER_DEBUG_SOURCE_R = 9;
LUSTER_CONST uint LUSTER_DEBUG_WG = 10;  // glossiness term (1 without a roughness input)
LUSTER_CONST uint LUSTER_DEBUG_WZ = 11;  // distance fade (1 with the fade off)
LUSTER_CONST uint LUSTER_DEBUG_PLANES = 12;

// ---------------------------------------------------------------------------
// Push constants
// ---------------------------------------------------------------------------
// Depth to inverse distance: q = 1/z = depth * qScale + qBias (exact for any perspective).
// Disparity, left eye, input px: d = clamp(dispScale * (q - qZeroParallax), -maxDisparity, maxDisparity).
struct LusterPrepareParams {
  int inputWidth;
  int inputHeight;
  int tilesX;
  int constraintCount;
  float qScale;
  float qBias;
  float qFar;            // q assigned to non-finite depth (the far plane)
  float dispScale;       // f_px(input) * b / 2
  float qZeroParallax;   // 1 / zc
  float maxDisparity;    // input px
  float wb;              // input px
  float cmax;            // per output pixel
  float curvatureScale;  // supersample factor: h_x is measured per output pixel
  float edgeThreshold;   // on |laplacian(q)| / q
  float wMax;            // input px
  float outputPerInput;  // 1 / supersample (constraint positions are in output px)
  float invInputWidth;   // 1 / inputWidth (texture coordinates of the depth gathers)
  float invInputHeight;
  // w_z = smoothstep(t), t = clamp(q * fadeScale + fadeBias, 0, 1): 1 up to the fade distance z_f,
  // 0 from 2 z_f on (fadeScale = 2 z_f, fadeBias = -1); only with LUSTER_SPEC_FADE (off: 0 and 1).
  float fadeScale;
  float fadeBias;
  // w_g = glossFloor + (1 - glossFloor) / sqrt(1 + roughness^4 * glossInvKnee4) (roughness input only).
  float glossInvKnee4;  // 1 / glossRoughness^4
  float glossFloor;
  // w_c: the angular quantisation of the normal format (rad). An error dn of the normal moves the
  // slope g = tan(angle) by (1 + g^2) dn, so |h| below slopeNoise * (1 + (g_l^2 + g_r^2) / 2) is noise
  // and is not counted (0 for 32-bit float normals: h exactly the paper's).
  float slopeNoise;
  // The first-person layer (LUSTER_SPEC_FIRST_PERSON only): the same terms with the layer's own rig,
  // for pixels the mask marks (DispatchDesc::firstPerson; 0 and 1 otherwise).
  float fpDispScale;      // f_px(input) * b_fp / 2
  float fpQZeroParallax;  // 1 / zc_fp
  float fpWb;             // input px
  float fpFadeScale;
  float fpFadeBias;
  // w_c measures the slope in the frame of the centre pixel's view ray (rotated about the vertical
  // axis), not of the view axis: u = tan of the ray's horizontal angle = (x + 1/2) * rayScale + rayBias.
  float rayScale;  // 2 / (inputWidth * m[0][0])
  float rayBias;   // (m[2][0] - 1) / m[0][0]
  float _pad0;     // 32 scalars: a 16-byte multiple, the whole 128 bytes push constants are sure to have
  float _pad1;
};

struct LusterWarpParams {
  int inputWidth;
  int inputHeight;
  int searchRadius;  // ceil(wMax)
  int _pad0;
};

struct LusterTilesParams {
  int tilesX;
  int tilesY;
  int inputWidth;
  int _pad0;
};

struct LusterReprojectParams {
  int outputWidth;
  int outputHeight;
  int inputWidth;
  int inputHeight;
  int tilesX;
  float exposure;     // linear scale before tonemapping (sRGB encoding only)
  float floorKeep;    // copy floor: 0 at run time, keeps the reads alive
  int depthReversed;  // depth outputs: 1 ReversedZ (nearest = largest, far = 0), 0 Standard
  // Guard band (DispatchDesc::guardBand): output pixel o reads input column s * o.x + i + inputOffsetX,
  // inputOffsetX = s * G input px (0 without a guard band).
  int inputOffsetX;
  int _pad0;  // 12 scalars: a 16-byte multiple
  int _pad1;
  int _pad2;
};

// The first-person layer travels with the disparity: the lowest mantissa bit of every stored
// disparity is the pixel's layer (1 = first person) when LUSTER_SPEC_FIRST_PERSON is on, so the
// reprojection's scan reads it with the disparity's own load. The bit moves a disparity by at most
// one ulp (< 1e-5 px below 128 px). Without the layer the disparities are stored untouched.
#ifdef __cplusplus
LUSTER_INLINE float luster_with_layer(float d, bool firstPerson) {
  uint32_t u = 0;
  std::memcpy(&u, &d, 4);
  u = (u & ~1u) | (firstPerson ? 1u : 0u);
  std::memcpy(&d, &u, 4);
  return d;
}
LUSTER_INLINE bool luster_is_first_person(float d) {
  uint32_t u = 0;
  std::memcpy(&u, &d, 4);
  return (u & 1u) != 0u;
}
#else
float luster_with_layer(float d, bool firstPerson) {
  return uintBitsToFloat((floatBitsToUint(d) & ~1u) | (firstPerson ? 1u : 0u));
}
bool luster_is_first_person(float d) { return (floatBitsToUint(d) & 1u) != 0u; }
#endif

// Tile min/max buffer: [0, n) ordered min per tile then per tile row, [n, 2n) ordered max.
LUSTER_INLINE uint luster_minmax_half(uint tilesX, uint tilesY) { return tilesX * tilesY + tilesY; }

#ifdef __cplusplus
}  // namespace luster::shader
#undef LUSTER_CONST
#undef LUSTER_INLINE
#endif

#endif  // LUSTER_SHARED_H
