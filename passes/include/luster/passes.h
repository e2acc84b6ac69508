// Luster: stereo reprojection with highlight microdisparity.
//
// One cyclopean (centre) view with separate diffuse and specular layers, plus depth and
// view-space normals, becomes a left and a right eye image:
//   * the diffuse layer is reprojected to each eye by depth (DIBR, gathered per output pixel);
//   * the specular layer uses the same source selection plus the per-pixel microdisparity
//     offset of Templin et al., "Highlight Microdisparity for Improved Gloss Depiction",
//     SIGGRAPH 2012, section 3: w = w_b * w_c * w_e * w_a, gathered into a fold-free warp map.
//
// Ownership: the application owns the VkDevice, the command buffer and every input and output
// image. The library owns its pipelines, layouts, samplers and small intermediate buffers.
// A Context is created once; each frame `recordDispatch` records dispatches and barriers into
// the application's command buffer and touches nothing else of the application's.
//
// ============================ INPUT CONTRACT ===================================
// Sizes. The inputs are W_in x H_in; the outputs are W x H with W_in = s * (W + 2 G), H_in = s * H,
//   s = DispatchDesc::supersample in {1, 2, 4}, G = DispatchDesc::guardBand (0 by default). With
//   s > 1 the pass reprojects and warps at input resolution and box-filters s x s samples into each
//   output pixel (s = 2: the paper's 2x2 supersampling; s = 4: what anti-aliased references use,
//   e.g. luster-bench's two-view-*-aa).
// Guard band (DispatchDesc::guardBand = G output px, 0..kMaxGuardBandPx). The centre view is
//   rendered G output pixels wider on each side than the eyes show (a wider horizontal field of
//   view, same focal length in pixels, same vertical field of view) and the eyes are cropped to its
//   middle: output pixel o (its s x s samples) sits at input columns s * (o.x + G) + i, i < s. What
//   an eye sees beyond the centre view's screen edge then comes from real content instead of the
//   repeated border texel. G = 0 is exactly the behaviour without a guard band. The projection is
//   the INPUTS' (it covers the guard band): f_px = m[0][0] * (W + 2 G) / 2 output px.
// Depth (DispatchDesc::depth). Sampled image, any depth or R32 format listed in ContextDesc,
//   holding post-projection depth in [0,1] of the centre camera whose projection matrix is
//   DispatchDesc::projection. ReversedZ: 1 at the near plane, 0 at the far plane (or infinity);
//   Standard: 0 near, 1 far. Values outside [0,1] are clamped; NaN/Inf are treated as the far
//   plane and counted (Statistics::nonFinite). The sky must be at the far plane.
// Projection (DispatchDesc::projection). 16 floats, COLUMN-MAJOR (m[col * 4 + row], glm layout),
//   mapping view space to Vulkan clip space (depth [0,1]). View space: x right, y up, camera looks
//   down -Z. It must be a perspective projection: m[2][3] = -1, m[3][3] = 0, m[0][0] > 0.
//   A sheared (off-axis) centre projection is allowed; eye frusta are derived from it.
// Normals (DispatchDesc::normal). Sampled image, VIEW-SPACE unit normal (x right, y up, z toward
//   the viewer), encoded as ContextDesc::normalEncoding says. Zero or non-finite normals are
//   allowed: they mean "infinite curvature" and the pixel and its two horizontal neighbours get no
//   microdisparity. The slope n_x / n_z is taken in the frame of the pixel's view ray (the normal
//   turned about the vertical axis; the paper's slope on the view axis) with |n_z| >= 1e-4 |n|, so
//   a silhouette seen edge-on gets w_c = 0 while a floor seen level (n_x = n_z = 0) has slope 0,
//   and a pixel whose slope equals both neighbours' (a plane, e.g. a corridor wall) is not edge-on.
//   Slope differences that the quantisation of ContextDesc::normalFormat can cause are not counted
//   as curvature (none for 32-bit float normals). Front- and back-facing normals are handled alike
//   (the slope does not depend on the normal's sign).
// Diffuse, specular (DispatchDesc::diffuse, ::specular). Sampled images, LINEAR radiance (HDR),
//   same size as depth. The specular layer must be shaded from the centre (cyclopean) eye.
//   A non-finite colour texel is read as 0: it darkens only the eye samples that interpolate it
//   (the colour fetch blends the two texels of the source row, each sanitised first).
// Image layouts. Every input: VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL (depth may also be
//   DEPTH_STENCIL_READ_ONLY_OPTIMAL or DEPTH_READ_ONLY_OPTIMAL; set DispatchDesc::depthLayout).
//   Outputs: VK_IMAGE_LAYOUT_GENERAL with VK_IMAGE_USAGE_STORAGE_BIT.
// Synchronisation. Before the call, the application makes its writes to the inputs visible to
//   VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT / SHADER_SAMPLED_READ and transitions the images. After
//   the call, the outputs have been written by COMPUTE_SHADER with SHADER_STORAGE_WRITE; the
//   application adds its own barrier before reading them. The library orders its own
//   intermediates, including against the previous frame's dispatch on the same queue.
// Stereo rig. Parallel off-axis eyes at -b/2 (left) and +b/2 (right) along view-space x, with
//   zero parallax at distance z_c. A point at distance z moves by
//     +(f_px * b / 2) * (1/z - 1/z_c) output pixels in the left eye and by the negative in the right,
//   f_px = m[0][0] * (W + 2 G) / 2 (m[0][0] * W / 2 without a guard band). b (interaxial) and z_c are in VIEW-SPACE
//   UNITS (the same units as the projection's near plane: metres if the scene is in metres).
// Outputs. Alpha of every output is 1 - hole fraction (1: covered, 0: disocclusion filled from the
//   background). The `fast` and `search` modes do not detect holes (alpha 1). B10G11R11_UFLOAT_PACK32
//   outputs have no alpha (the hole fraction is dropped) and no sign (negative values store as 0);
//   they round each channel to 6 (red, green) or 5 (blue) mantissa bits, relative steps of 1/64 and
//   1/32, and take half the stores of RGBA16F (the cheaper choice where the hole mask is not needed).
// Depth outputs (optional, ContextDesc::depthOutputFormat, DispatchDesc::depthOutputs). One W x H
//   R32_SFLOAT storage image per eye, whatever the OutputForm (depth formats cannot be storage
//   images: copy it into a depth attachment or sample it). Each eye sample writes the INPUT depth
//   (the same convention as DispatchDesc::depth, clamped to [0,1], non-finite as the far plane) of
//   the centre-view texel its reprojection chose: the nearer of the two texels the colour fetch
//   blends (the one with weight >= 1/2). Holes get the depth of the background texel the fill
//   chooses. For the parallel off-axis rig the eyes' depth equals the centre's at the same point
//   (depth depends on view-space z alone), so the value is the eye's own depth of what it shows.
//   With supersample s > 1 each output pixel holds the NEAREST of its s x s samples (the largest
//   value for ReversedZ, the smallest for Standard): a transparent surface depth-tested against it
//   is hidden only where something in front covers part of the pixel.
// Roughness (DispatchDesc::roughness, optional). Sampled image, same size as depth, R8_UNORM or
//   R16_SFLOAT as ContextDesc::roughnessFormat declares: PERCEPTUAL roughness as glTF defines it
//   (GGX alpha = roughness^2), in the red channel; values are clamped to [0, 1], non-finite reads as
//   1 (the most reduced shift, never 0). Given, w gets the glossiness term w_g (docs/passes.md);
//   absent, w is exactly what it is without the term.
// First-person layer (DispatchDesc::firstPersonMask, optional). Sampled image, same size as depth,
//   format ContextDesc::firstPersonMaskFormat (R8_UNORM): a pixel is FIRST PERSON where the red
//   channel is >= 0.5 (write 1 where the app drew its first-person geometry, 0 elsewhere; a stencil
//   bit is copied into such a target). Those pixels get the layer's own rig, DispatchDesc::firstPerson:
//   their disparity is +(f_px * b_fp / 2) * (1/z - 1/z_c,fp) (same units and sign as above), their
//   microdisparity uses firstPerson.microdisparity.wb and its fade distance (fadeDistance, or
//   kFadeZeroParallaxMultiple * z_c,fp; the fade itself is on when stereo.microdisparity.distanceFade
//   is); every other microdisparity setting (c_max, edges, constraints, gloss) is the world's. The
//   depth stays the camera's depth. Ordering rule: a first-person pixel is in front of every world
//   pixel (it covers the world in both eyes wherever it lands, whatever the two disparities say), and
//   a disocclusion is always filled from the world side; within a layer the nearer pixel wins. The
//   microdisparity shift stops at the layer's outline (w = 0 where the mask changes horizontally).
//   Absent (view VK_NULL_HANDLE): exactly today's result. The Exact and Fast modes apply the
//   ordering rule; Search keeps its nearest-disparity march (docs/passes.md).
// Microdisparity units. w_b and the documented clamp are in OUTPUT pixels; constraint positions in
//   output pixels of the eye image (pixel centres at +0.5; with a guard band input column x_in is at
//   output x = (x_in + 0.5) / s - G, so a constraint may lie in the band at x < 0 or x >= W);
//   eps in 1 / output px^2.
// With a guard band the debug maps keep the input's W_in x H_in planes: the centre-view maps cover
//   the band, the eye-sample planes (hole, source) are written only at input columns
//   [s G, s (G + W)); Statistics::clampedDisparity and ::nonFinite count the whole input.
// ===============================================================================
#pragma once

#include <vulkan/vulkan.h>

#include <cstddef>
#include <cstdint>

/// Library version (semantic versioning: from 1.0 the major changes when this header breaks source
/// compatibility; before 1.0 a minor may, which is why the CMake package accepts only the same
/// minor; the minor changes when the header gains or changes API, e.g. 0.3: per-eye depth outputs,
/// the first-person layer, optional statistics; 0.4: the guard band; 0.5:
/// ContextDesc::prepareRowsPerInvocation; 0.6: that field became preparePixelsPerInvocation, runs
/// along the tile's rows). CMakeLists.txt reads these three lines as the package version.
#define LUSTER_VERSION_MAJOR 0
#define LUSTER_VERSION_MINOR 6
#define LUSTER_VERSION_PATCH 0

namespace luster {

/// The version the library was built as: LUSTER_VERSION_MAJOR * 10000 + MINOR * 100 + PATCH.
/// Compare with the same expression of the macros to detect a header/library mismatch.
uint32_t version();

/// Result of every call. Nothing is recorded or created when the result is not Success.
enum class Result : int32_t {
  Success = 0,
  InvalidArgument,    ///< a description field is out of range, null, non-finite or mismatched
  UnsupportedFormat,  ///< a format is not in the supported lists below, or lacks a needed feature
  UnsupportedDevice,  ///< the device lacks Vulkan 1.3 or VK_KHR_push_descriptor
  OutOfDeviceMemory,  ///< an allocation of the library's own resources failed
  VulkanError,        ///< any other Vulkan failure while creating the context's objects
};

/// A short English name of the result, e.g. "InvalidArgument".
const char* toString(Result result);

/// Optional message callback: receives a sentence naming the argument that is wrong.
using MessageCallback = void (*)(Result result, const char* message, void* user);

enum class DepthConvention : uint32_t {
  ReversedZ = 0,  ///< 1 at the near plane, 0 at the far plane (recommended)
  Standard = 1,   ///< 0 at the near plane, 1 at the far plane
};

enum class NormalEncoding : uint32_t {
  Octahedral = 0,  ///< 2 channels, signed (e.g. R16G16_SNORM): octahedral map (Cigolle et al. 2014)
  XyzSigned = 1,   ///< 3+ channels holding n in [-1, 1] (e.g. R16G16B16A16_SFLOAT, R8G8B8A8_SNORM)
  XyzUnorm = 2,    ///< 3+ channels holding n * 0.5 + 0.5 (e.g. A2B10G10R10_UNORM, R8G8B8A8_UNORM)
};

/// How each output pixel finds its source in the centre view. A speed/accuracy curve.
enum class DibrMode : uint32_t {
  Fast = 0,       ///< CryENGINE-style: 4 disparity taps, the nearest wins, one colour fetch
  Search = 1,     ///< parallax-occlusion-style scanline search of searchSteps steps + a secant refinement
  Exact = 2,      ///< every candidate segment in the tile's range; front-most cover wins; holes filled
  CopyFloor = 3,  ///< reads the same inputs, writes the same outputs, no reprojection (benchmark floor)
};

enum class SpecularMode : uint32_t {
  OnSurface = 0,       ///< specular reprojected with the surface (offset 0)
  Microdisparity = 1,  ///< specular sampled at x + wbar(x) (the paper's warp)
};

enum class OutputForm : uint32_t {
  Layers = 0,      ///< outputs[0..3] = diffuse L, diffuse R, specular L, specular R (W x H each)
  StereoPair = 1,  ///< outputs[0..1] = L = D_L + S_L, R = D_R + S_R (W x H each)
  SideBySide = 2,  ///< outputs[0] = [L | R] (2W x H)
  TopBottom = 3,   ///< outputs[0] = L over R (W x 2H)
  Anaglyph = 4,    ///< outputs[0] = red-cyan anaglyph, Dubois least-squares matrices (W x H)
};

/// Number of output images a form writes (DispatchDesc::outputs[0..n)).
constexpr uint32_t outputCount(OutputForm form) {
  return form == OutputForm::Layers ? 4u : form == OutputForm::StereoPair ? 2u : 1u;
}
/// Size of each output image of a form for W x H eyes (SideBySide doubles the width, TopBottom the height).
constexpr void outputExtent(OutputForm form, uint32_t eyeWidth, uint32_t eyeHeight, uint32_t& width, uint32_t& height) {
  width = form == OutputForm::SideBySide ? 2u * eyeWidth : eyeWidth;
  height = form == OutputForm::TopBottom ? 2u * eyeHeight : eyeHeight;
}

enum class OutputEncoding : uint32_t {
  Linear = 0,          ///< linear radiance (use a float output format)
  TonemappedSrgb = 1,  ///< exposure, ACES fit, sRGB-encoded values (use R8G8B8A8_UNORM or a float format)
};

/// One pipeline variant a context can record. createContext creates every declared variant (and
/// its interaxial = 0 twin), so recordDispatch never compiles a pipeline and never fails on Vulkan;
/// a dispatch whose variant was not declared is refused with InvalidArgument.
struct VariantDesc {
  DibrMode mode = DibrMode::Exact;
  uint32_t searchSteps = 8;  ///< Search only, 1..64 (ignored by the other modes)
  SpecularMode specularMode = SpecularMode::Microdisparity;
  OutputForm form = OutputForm::StereoPair;
  OutputEncoding encoding = OutputEncoding::Linear;
  uint32_t supersample = 1;  ///< 1, 2 or 4
  bool debugMaps = false;    ///< the dispatch sets DispatchDesc::debugMaps
};

/// Created once. The supported formats:
///   depth:   D32_SFLOAT, D16_UNORM, X8_D24_UNORM_PACK32, D24_UNORM_S8_UINT, D32_SFLOAT_S8_UINT, R32_SFLOAT
///   normal:  Octahedral: R16G16_SNORM, R16G16_SFLOAT, R32G32_SFLOAT, R8G8_SNORM;
///            XyzSigned: R16G16B16A16_SFLOAT, R32G32B32A32_SFLOAT, R16G16B16A16_SNORM, R8G8B8A8_SNORM;
///            XyzUnorm: A2B10G10R10_UNORM_PACK32, R8G8B8A8_UNORM, R16G16B16A16_UNORM
///   colour:  R16G16B16A16_SFLOAT, B10G11R11_UFLOAT_PACK32, R32G32B32A32_SFLOAT
///   output:  R16G16B16A16_SFLOAT, R32G32B32A32_SFLOAT, R8G8B8A8_UNORM, B10G11R11_UFLOAT_PACK32 (no alpha)
///            (storage-image capable)
///   depth output (optional): R32_SFLOAT (storage-image capable)
struct ContextDesc {
  VkPhysicalDevice physicalDevice = VK_NULL_HANDLE;
  /// Vulkan 1.3 with VK_KHR_push_descriptor and the shaderStorageImageWriteWithoutFormat feature enabled.
  VkDevice device = VK_NULL_HANDLE;
  uint32_t maxInputWidth = 0;   ///< largest W_in any dispatch will use, 1..16384
  uint32_t maxInputHeight = 0;  ///< largest H_in, 1..16384
  VkFormat depthFormat = VK_FORMAT_D32_SFLOAT;
  VkFormat normalFormat = VK_FORMAT_R16G16_SNORM;
  NormalEncoding normalEncoding = NormalEncoding::Octahedral;
  VkFormat colorFormat = VK_FORMAT_R16G16B16A16_SFLOAT;  ///< diffuse and specular
  VkFormat outputFormat = VK_FORMAT_R16G16B16A16_SFLOAT;
  /// Optional roughness input (DispatchDesc::roughness): VK_FORMAT_R8_UNORM or VK_FORMAT_R16_SFLOAT.
  /// VK_FORMAT_UNDEFINED (the default): dispatches give none, and no roughness pipelines are made.
  VkFormat roughnessFormat = VK_FORMAT_UNDEFINED;
  /// Optional per-eye depth output (DispatchDesc::depthOutputs, see the contract): VK_FORMAT_R32_SFLOAT
  /// (a storage image; depth formats cannot be). VK_FORMAT_UNDEFINED (the default): none, and the
  /// reproject pipelines carry no depth writes. Declared, every dispatch must give both images.
  VkFormat depthOutputFormat = VK_FORMAT_UNDEFINED;
  /// Optional first-person mask (DispatchDesc::firstPersonMask): VK_FORMAT_R8_UNORM.
  /// VK_FORMAT_UNDEFINED (the default): dispatches give none, and no first-person pipelines are made.
  VkFormat firstPersonMaskFormat = VK_FORMAT_UNDEFINED;
  /// Largest |disparity| searched, in output pixels (1..512). Larger disparities (geometry near the
  /// near plane) are clamped to it and counted in Statistics::clampedDisparity.
  float maxDisparityPx = 128.0f;
  /// The variants dispatches will use (see VariantDesc). Empty: one variant, VariantDesc's defaults
  /// (which are DispatchDesc's defaults). More can be added later with createVariants.
  const VariantDesc* variants = nullptr;
  uint32_t variantCount = 0;  ///< <= 256
  /// Frames whose statistics are kept apart (DispatchDesc::frameSlot < this), 1..16.
  uint32_t maxFramesInFlight = 2;
  /// Count the Statistics (subgroup sums and a few atomics per workgroup in prepare and reproject).
  /// false: the pipelines are made without them, and readStatistics returns InvalidArgument (with a
  /// message) and zeroed counters: none are available.
  bool statistics = true;
  /// Consecutive pixels of one row of its 8 x 8 tile that one `prepare` invocation computes: 1, 2, 4
  /// or 8 (workgroups of 8 x 8/run invocations), or 0 (the default): the library chooses. An
  /// invocation carries the taps a pixel shares with its right neighbour (normals, depth), so it
  /// fetches one normal per pixel instead of three. On CPU implementations
  /// (VK_PHYSICAL_DEVICE_TYPE_CPU) it takes 64 / subgroupSize pixels, at most 8 (8 on lavapipe's
  /// 8-lane subgroups): the workgroup is then one subgroup, so a tile's disparity bounds and counts
  /// take one subgroup reduction and one set of atomics instead of eight (measured on lavapipe:
  /// docs/passes.md). Elsewhere 1: GPUs keep 8 x 8 workgroups of one pixel each. Every choice
  /// gives the same outputs, maps and statistics.
  uint32_t preparePixelsPerInvocation = 0;
  MessageCallback onMessage = nullptr;
  void* messageUser = nullptr;
  const VkAllocationCallbacks* allocator = nullptr;
};

/// One artistic constraint (p_i, h_i, eps_i): s(p) = sum_i exp(-eps_i * |p - p_i|^2) * h_i, w_a = 2^s.
struct Constraint {
  float x = 0.0f, y = 0.0f;  ///< p_i, output pixels (pixel centres at +0.5)
  float strength = 0.0f;     ///< h_i: > 0 raises the highlight disparity, < 0 lowers it; |h| <= kMaxConstraintStrength
  float falloff = 1e-3f;     ///< eps_i > 0, 1 / output px^2
};

/// Maximum number of constraints per dispatch.
constexpr uint32_t kMaxConstraints = 256;
/// Largest guard band (DispatchDesc::guardBand), output pixels on each side: the largest disparity
/// clamp (ContextDesc::maxDisparityPx <= 512), beyond which no eye sample's source can lie.
constexpr uint32_t kMaxGuardBandPx = 512;
/// Largest |h_i| of a constraint (and of the sum s, so w_a stays within 2^-16 .. 2^16).
constexpr float kMaxConstraintStrength = 16.0f;
/// Clamp on the per-view microdisparity shift w, in output pixels (twice the paper's 2 px, so
/// artistic boosts keep headroom; the default w_b stays within the paper's 2 px).
constexpr float kMaxShiftPx = 4.0f;

struct MicrodisparitySettings {
  float wb = 1.5f;              ///< basic shift w_b, output pixels, in [0, kMaxShiftPx]
  float cmax = 0.03f;           ///< curvature cut-off c_max > 0 on |h_x| per output pixel (paper: 0.03)
  float edgeThreshold = 0.02f;  ///< edge if |laplacian(1/z)| > edgeThreshold * (1/z); > 0; scale-free
  const Constraint* constraints = nullptr;
  uint32_t constraintCount = 0;  ///< <= kMaxConstraints
  /// Glossiness term w_g (only when DispatchDesc::roughness is given):
  /// w_g = glossFloor + (1 - glossFloor) / sqrt(1 + (roughness / glossRoughness)^4), i.e. the
  /// threshold ratio of a GGX highlight whose lobe width grows with alpha = roughness^2 (docs/passes.md).
  float glossRoughness = 0.3f;  ///< perceptual roughness where the highlight stops counting as sharp; finite, > 0
  float glossFloor = 0.25f;     ///< the shift kept by the blurriest highlight, in [0, 1]
  /// Distance fade w_z: 1 up to fadeDistance, a smoothstep in 1/z to 0 at 2 * fadeDistance.
  bool distanceFade = false;  ///< false: w_z = 1 (w exactly as without the term)
  float fadeDistance = 0.0f;  ///< view-space units, finite, >= 0; 0: kFadeZeroParallaxMultiple * z_c
};

/// The default fade distance of the distance term, as a multiple of the zero-parallax distance z_c
/// (MicrodisparitySettings::fadeDistance = 0): scale-free, so it works at any scene scale.
constexpr float kFadeZeroParallaxMultiple = 4.0f;

/// The stereo rig and the microdisparity settings of a frame: everything about the stereo effect
/// that is not an image, a handle or the camera. Handle-free, so the CPU reference, the engine and
/// the tools hold the same struct the dispatch does. (The disparity clamp is
/// ContextDesc::maxDisparityPx.)
struct StereoParams {
  float interaxial = 0.065f;          ///< b >= 0, view-space units; 0 gives the centre view
  float zeroParallaxDistance = 3.0f;  ///< z_c > 0, view-space units
  MicrodisparitySettings microdisparity;
};

/// An application image handed to a dispatch: its view plus what the library checks it against.
struct ImageRef {
  VkImageView view = VK_NULL_HANDLE;
  VkFormat format = VK_FORMAT_UNDEFINED;  ///< must equal the format declared in ContextDesc
  uint32_t width = 0, height = 0;         ///< the view's size (mip 0 of the view)
};

/// Per frame.
struct DispatchDesc {
  VkCommandBuffer commandBuffer = VK_NULL_HANDLE;  ///< recording, outside a render pass
  uint32_t supersample = 1;  ///< s in {1, 2, 4}: inputs are s*(W+2G) x s*H, outputs W x H (see OutputForm)
  /// Guard band G, OUTPUT pixels on each side, 0..kMaxGuardBandPx (see the contract): the inputs are
  /// W_in = s * (W + 2 G) wide (the context's maxInputWidth must cover it), output pixel o reads input
  /// columns s * (o.x + G) + i, and `projection` is the inputs' (covering the band). 0: no band.
  uint32_t guardBand = 0;
  ImageRef depth;  ///< its size is the input size W_in x H_in (<= the context's maxima)
  VkImageLayout depthLayout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
  ImageRef normal, diffuse, specular;  ///< same size as depth
  /// Optional perceptual roughness (see the contract), same size as depth, format
  /// ContextDesc::roughnessFormat; view VK_NULL_HANDLE: absent (no w_g).
  ImageRef roughness;
  /// Optional first-person mask (see the contract), same size as depth, format
  /// ContextDesc::firstPersonMaskFormat; view VK_NULL_HANDLE: absent (one rig for every pixel).
  ImageRef firstPersonMask;
  ImageRef outputs[4];  ///< see OutputForm for how many and which sizes
  /// Per-eye depth outputs [0] left, [1] right, W x H each for every OutputForm, format
  /// ContextDesc::depthOutputFormat, layout GENERAL, STORAGE usage, synchronised like the outputs.
  /// Required when the context declares depthOutputFormat, refused when it does not.
  ImageRef depthOutputs[2];
  float projection[16] = {};  ///< centre camera, column-major, Vulkan clip space (see contract)
  DepthConvention depthConvention = DepthConvention::ReversedZ;
  StereoParams stereo;  ///< the rig and the microdisparity settings
  /// The first-person layer's rig (only with firstPersonMask): interaxial b_fp >= 0 and z_c,fp > 0
  /// (view-space units), microdisparity.wb and microdisparity.fadeDistance; its other fields are not
  /// read. The defaults put the layer's zero parallax at arm's length with a smaller interaxial.
  StereoParams firstPerson = {0.03f, 0.5f, {}};
  DibrMode mode = DibrMode::Exact;
  uint32_t searchSteps = 8;  ///< Search mode: 1..64
  SpecularMode specularMode = SpecularMode::Microdisparity;
  OutputForm form = OutputForm::StereoPair;
  OutputEncoding encoding = OutputEncoding::Linear;
  float exposure = 1.0f;  ///< TonemappedSrgb only, > 0
  /// Optional: a buffer (STORAGE_BUFFER usage, >= debugMapsSize(W_in, H_in) bytes from the offset,
  /// offset a multiple of 256) receiving the DebugPlane planes of W_in * H_in floats each, row-major:
  /// w_c, w_e, w_a, w, wbar_L, wbar_R (centre view, input px), hole_L, hole_R, source_L, source_R
  /// (eye images at input resolution; source = the chosen centre-view x). Same synchronisation
  /// rules as the outputs.
  VkBuffer debugMaps = VK_NULL_HANDLE;
  VkDeviceSize debugMapsOffset = 0;
  /// Optional: a timestamp query pool with kTimestampCount queries from firstTimestamp, reset by
  /// the application. The library writes: [0] start, [1] after prepare, [2] after warpmap + tiles,
  /// [3] after reproject (a pass the frame does not run leaves its interval empty: CopyFloor and
  /// on-surface frames with interaxial 0 run reproject alone). Differences times timestampPeriod
  /// give the per-pass GPU times.
  VkQueryPool timestamps = VK_NULL_HANDLE;
  uint32_t firstTimestamp = 0;
  /// Which statistics slot this frame writes (< ContextDesc::maxFramesInFlight); e.g. the frame
  /// number modulo the frames in flight. Read it back with readStatistics(context, frameSlot, ...).
  uint32_t frameSlot = 0;
};

/// The variant a dispatch description needs (what ContextDesc::variants must contain).
inline VariantDesc variantOf(const DispatchDesc& d) {
  VariantDesc v;
  v.mode = d.mode;
  v.searchSteps = d.searchSteps;
  v.specularMode = d.specularMode;
  v.form = d.form;
  v.encoding = d.encoding;
  v.supersample = d.supersample;
  v.debugMaps = d.debugMaps != VK_NULL_HANDLE;
  return v;
}

/// The planes of a debug-map buffer (DispatchDesc::debugMaps), in buffer order. Each is W_in x H_in
/// floats, row-major. Centre-view maps (input px): w_c, w_e, w_a, w, wbar_L, wbar_R. Eye samples at
/// input resolution: hole (1 = filled from the background) and source (the chosen centre-view x).
/// wbar_L and wbar_R are the maps before their 16-bit storage (the reprojection reads them rounded
/// to 1/2048 input px).
enum class DebugPlane : uint32_t {
  Wc = 0,
  We = 1,
  Wa = 2,
  W = 3,
  WbarLeft = 4,
  WbarRight = 5,
  HoleLeft = 6,
  HoleRight = 7,
  SourceLeft = 8,
  SourceRight = 9,
  Wg = 10,
  Wz = 11,
  Count = 12,
};
/// Index of the first float of `plane` in a debug-map buffer of a W_in x H_in input.
inline size_t debugPlaneOffset(DebugPlane plane, uint32_t inputWidth, uint32_t inputHeight) {
  return size_t(plane) * size_t(inputWidth) * size_t(inputHeight);
}

/// Number of timestamps a dispatch writes when DispatchDesc::timestamps is set.
constexpr uint32_t kTimestampCount = 4;

/// Bytes a debug-map buffer needs for a W_in x H_in input.
inline VkDeviceSize debugMapsSize(uint32_t inputWidth, uint32_t inputHeight) {
  return VkDeviceSize(inputWidth) * inputHeight * uint32_t(DebugPlane::Count) * sizeof(float);
}

/// Counters of one frame slot's most recent dispatch, once its command buffer has completed.
struct Statistics {
  uint32_t clampedDisparity = 0;  ///< input pixels whose |disparity| exceeded maxDisparityPx
  uint32_t nonFinite = 0;         ///< input pixels with a non-finite depth (treated as the far plane); counted by
                                  ///< prepare, so 0 for frames that skip it (CopyFloor, on-surface with interaxial 0)
  uint32_t holesLeft = 0;         ///< left-eye samples filled from the background (Exact mode)
  uint32_t holesRight = 0;
  uint32_t outOfRange = 0;  ///< eye samples with no candidate in range (clamped sources)
};

struct Context;  ///< opaque

/// Creates the pipelines, layouts, samplers and intermediates for the maxima in `desc`.
Result createContext(const ContextDesc& desc, Context** outContext);
/// Destroys everything the context created. The caller ensures the GPU is done with it.
void destroyContext(Context* context);
/// Creates the pipelines of more variants (e.g. after a quality setting changed). Not while another
/// thread records with the same context. Declared variants are skipped.
Result createVariants(Context* context, const VariantDesc* variants, uint32_t count);
/// Validates `desc` and, on success, records the frame into desc.commandBuffer. Creates nothing and
/// never returns VulkanError: every pipeline it binds was created by createContext/createVariants.
Result recordDispatch(Context* context, const DispatchDesc& desc);
/// Validates `desc` without recording anything (for tools and tests).
Result validateDispatch(const Context* context, const DispatchDesc& desc);
/// Reads the counters of the last dispatch recorded with `frameSlot`. Call only after that
/// dispatch's command buffer completed. InvalidArgument (zeroed counters, a message) on a context
/// created with ContextDesc::statistics = false.
Result readStatistics(const Context* context, uint32_t frameSlot, Statistics* outStatistics);
/// readStatistics of frame slot 0.
Result readStatistics(const Context* context, Statistics* outStatistics);

// Threading. A Context is externally synchronised: calls on one context must not run concurrently
// (record frames for one context from one thread at a time). Different contexts are independent.
// Frames in flight. Any number of recorded frames may be in flight on ONE queue: each dispatch
// orders itself after the previous dispatch's use of the library's intermediates by a barrier at
// its start. Only the statistics are per frame (frameSlot). Using one context from two queues at
// once is not supported.

}  // namespace luster
