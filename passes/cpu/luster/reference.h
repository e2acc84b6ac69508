// Luster CPU reference: a plain C++ implementation of every stage of luster::passes.
//
// What it is: a line-for-line C++ transcription of the shader cores, in float like the shaders,
// sharing their limits and display transforms through luster_shared.h. It makes the GPU = CPU
// checks possible (weights and warp maps to 1e-4, source choice on >= 99.9 % of samples, images to
// >= 50 dB) and is the engine of `luster-convert --cpu`. Being a transcription, it cannot show
// that the algorithm is right; the independent checks are elsewhere: the analytic disparity of a
// plane, the exact w_b shift on a constant normal field, and the brute-force forward splat that
// the exact mode is compared with (tests/passes).
//
// Inputs are already-decoded floats (what a sampler returns): depth in [0,1], view-space normals
// (any length), linear RGBA radiance. Conventions are those of luster/passes.h.
#pragma once

#include <luster/passes.h>

#include <array>
#include <cstdint>
#include <vector>

namespace luster::cpu {

using Vec3 = std::array<float, 3>;
using Vec4 = std::array<float, 4>;

/// One cyclopean frame at input resolution, row-major, top row first.
struct Frame {
  uint32_t width = 0, height = 0;
  std::vector<float> depth;    ///< width * height
  std::vector<Vec3> normal;    ///< view space, decoded
  std::vector<Vec4> diffuse;   ///< linear
  std::vector<Vec4> specular;  ///< linear
  /// Optional perceptual roughness (what DispatchDesc::roughness samples to); empty: absent (no w_g).
  std::vector<float> roughness;
  /// Optional first-person mask (what DispatchDesc::firstPersonMask samples to: >= 0.5 marks a
  /// first-person pixel); empty: absent (one rig for every pixel, exactly as without the layer).
  std::vector<float> firstPersonMask;
};

/// The subset of DispatchDesc the algorithm depends on (no Vulkan handles).
struct Settings {
  uint32_t supersample = 1;
  /// DispatchDesc::guardBand: G output px on each side; the frame is s * (W + 2 G) wide and the
  /// outputs W wide (output pixel o at input columns s * (o.x + G) + i). 0: no guard band.
  uint32_t guardBand = 0;
  float projection[16] = {};
  DepthConvention depthConvention = DepthConvention::ReversedZ;
  float maxDisparityPx = 128.0f;  ///< output px (the context's value)
  /// The rig and the microdisparity settings, as in DispatchDesc::stereo. Its constraint pointer
  /// and count are not read: the reference owns its constraints in `constraints`.
  StereoParams stereo;
  /// The first-person layer's rig (DispatchDesc::firstPerson), used where Frame::firstPersonMask
  /// marks a pixel. Always checked by deriveConstants (its defaults are valid).
  StereoParams firstPerson = DispatchDesc{}.firstPerson;
  std::vector<Constraint> constraints;
  DibrMode mode = DibrMode::Exact;
  uint32_t searchSteps = 8;
  SpecularMode specular = SpecularMode::Microdisparity;
  /// The format the normals were stored in before decoding (ContextDesc::normalFormat on the GPU):
  /// its quantisation is the curvature noise floor. Decoded exact floats: R32G32B32A32_SFLOAT (0).
  VkFormat normalFormat = VK_FORMAT_R32G32B32A32_SFLOAT;
};

/// Derived per-frame constants (the host side of the GPU path derives the same numbers in
/// passes/src/frame_constants.cpp from the same formulas).
struct FrameConstants {
  float qScale = 0, qBias = 0, qFar = 0;    ///< q = 1/z = depth * qScale + qBias
  float dispScale = 0;                      ///< input px per unit of q: f_px(input) * b / 2
  float qZeroParallax = 0;                  ///< 1 / z_c
  float maxDisparity = 0;                   ///< input px
  float wb = 0, wMax = 0;                   ///< input px
  int searchRadius = 0;                     ///< ceil(wMax)
  float fadeScale = 0, fadeBias = 1;        ///< w_z = smoothstep(clamp(q * fadeScale + fadeBias, 0, 1))
  float glossInvKnee4 = 0, glossFloor = 0;  ///< w_g = floor + (1 - floor) / sqrt(1 + r^4 * invKnee4)
  float slopeNoise = 0;                     ///< w_c's noise floor (rad), from Settings::normalFormat
  float rayScale = 0, rayBias = 0;          ///< w_c's view-ray frame: u = (x + 1/2) * rayScale + rayBias
  /// The first-person layer's dispScale, qZeroParallax, wb (input px), fadeScale and fadeBias.
  float fpDispScale = 0, fpQZeroParallax = 0, fpWb = 0, fpFadeScale = 0, fpFadeBias = 1;
};

/// Validates the projection and derives the constants. false: `error` names the problem.
bool deriveConstants(const Settings& settings, uint32_t inputWidth, FrameConstants& out, const char** error);

/// Per-pixel maps of the centre view (input resolution).
struct Maps {
  uint32_t width = 0, height = 0;
  std::vector<float> disparity;  ///< left-eye disparity d, input px (right eye: -d)
  std::vector<float> wc, we, wa, w;
  std::vector<float> wg, wz;  ///< glossiness term (1 without roughness), distance term (1 with the fade off)
  std::vector<float> wbarLeft, wbarRight;
  uint32_t clamped = 0, nonFinite = 0;
};

void computeMaps(const Frame& frame, const Settings& settings, const FrameConstants& k, Maps& maps);

/// Per 8x8 tile: the disparity range [lo, hi] an eye sample of that tile must search. With the
/// first-person layer the lowest bit of loLeft / loRight says whether a first-person source can
/// reach the tile in that eye (as the GPU's tiles pass writes it).
struct TileRanges {
  uint32_t tilesX = 0, tilesY = 0;
  std::vector<float> tileMin, tileMax;      ///< disparity over the tile's own pixels
  std::vector<std::array<float, 4>> range;  ///< (loLeft, hiLeft, loRight, hiRight)
};

/// `firstPersonLayer`: the maps' disparities carry the layer bit (the frame has a first-person mask).
void computeTileRanges(const Maps& maps, TileRanges& tiles, bool firstPersonLayer = false);

/// One eye sample (input resolution) after source selection.
struct EyeSample {
  float source = 0;  ///< sigma: continuous source x in the centre row (pixel centres at integers)
  bool hole = false;
  bool outOfRange = false;
  Vec4 diffuse{}, specular{};
  /// Input depth of the chosen texel (the nearer of the fetch's two; clamped, non-finite as the far
  /// plane): what DispatchDesc::depthOutputs receive (see the contract in luster/passes.h).
  float depth = 0;
};

/// Source selection and colour for eye sign g (+1 left, -1 right) at eye sample (x, y).
EyeSample reprojectSample(const Frame& frame, const Maps& maps, const TileRanges& tiles, const Settings& settings,
                          int g, int x, int y);

/// Output images at W x H (input / supersample, less the guard band 2 G): per eye, diffuse and specular (linear, alpha
/// = 1 - hole fraction), plus the per-sample source and hole maps at input resolution.
struct StereoResult {
  uint32_t width = 0, height = 0;
  std::vector<Vec4> diffuseLeft, diffuseRight, specularLeft, specularRight;
  std::vector<float> sourceLeft, sourceRight;  ///< input resolution
  std::vector<float> holeLeft, holeRight;      ///< input resolution, 0 or 1
  /// Per-eye depth at W x H: the nearest of each pixel's s x s sample depths (DispatchDesc::depthOutputs).
  std::vector<float> depthLeft, depthRight;
  uint32_t holesLeft = 0, holesRight = 0, outOfRange = 0;
};

/// The whole pipeline: maps, tile ranges, reprojection, supersample box filter. The source and
/// hole maps of the guard band's columns stay 0. false when deriveConstants fails or the frame is
/// not s * (W + 2 G) wide with W >= 1 and G <= kMaxGuardBandPx (`error` set).
bool run(const Frame& frame, const Settings& settings, Maps& maps, StereoResult& result, const char** error);

/// Composite and present like the GPU's output forms: L = D_L + S_L (alpha from diffuse).
Vec4 composite(const Vec4& diffuse, const Vec4& specular);
/// Dubois least-squares red-cyan anaglyph of two display-linear colours.
Vec3 anaglyphDubois(const Vec3& left, const Vec3& right);
/// Exposure, ACES fit, sRGB encoding (same functions as the shaders, from luster/display.h).
Vec4 encodeSrgb(const Vec4& linear, float exposure);

}  // namespace luster::cpu
