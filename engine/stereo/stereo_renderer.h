// Luster engine: one stereo frame of a scene, by the performance path or by a two-view reference.
//
// Performance path (what an engine embedding luster::passes does): one cyclopean G-buffer, then
// recordDispatch reprojects it to both eyes. References (the paper's "full rendering" case):
// each eye gets its own G-buffer with its off-axis camera (engine/stereo.h):
//   TwoViewPhysical      specular shaded from each eye;
//   TwoViewOnSurface     specular shaded from the cyclopean eye;
//   TwoViewMicrodisparity as OnSurface, plus each eye's warp computed from that eye's own G-buffer
//                        with the library's weights (a b = 0 dispatch: no reprojection, only w-bar).
// Every method above writes the same four RGBA16F layer images (diffuse L/R, specular L/R, W x H,
// alpha = 1 - hole) so that metrics compare like with like.
// Transparent draws (alphaMode BLEND, KHR_materials_transmission) are in no G-buffer: after the
// layers are written, the performance path, Identity, the two-view references and TwoViewRender
// forward-shade them once per eye with that eye's camera and blend them over that eye's layers,
// depth-tested against that eye's depth (the library's per-eye depth output, or the eye's own
// G-buffer depth for TwoViewRender). The field's peers do not draw them.
//
// Timing baselines (StereoPair form only):
//   TwoViewRender   what an application does for stereo without luster: each eye rendered
//                   forward with its own off-axis camera and the G-buffer's shading (specular from
//                   that eye, i.e. physical) straight into its output, layer(0) = L, layer(1) = R;
//                   no G-buffer split, no library dispatch. Its composite is TwoViewPhysical's.
//   OneViewGBuffer  the cyclopean G-buffer alone (the raster part of the performance path); no
//                   output is written.
//
// The field's baselines (engine/stereo/peer_reproject.h), on the same cyclopean G-buffer as the
// performance path, at 1x, in both forms:
//   PeerCryEngine   CryENGINE 3 post stereo; settings.specular OnSurface reprojects the cyclopean
//                   specular with the diffuse, Microdisparity first runs the library's b = 0
//                   dispatch (Layers) for each eye's centre-space warped specular and reprojects that.
//   PeerInsomniac16 Insomniac's 16-step scanline march (specular as for PeerCryEngine).
//   Identity        the centre view shown to both eyes: the performance path with interaxial 0,
//                   specular on-surface (the library's b = 0 copy).
#pragma once

#include "gbuffer/gbuffer.h"
#include "stereo.h"
#include "vk/device.h"

#include <luster/passes.h>

#include <memory>
#include <string>

namespace luster::engine {

enum class Method {
  Performance,
  TwoViewPhysical,
  TwoViewOnSurface,
  TwoViewMicrodisparity,
  TwoViewRender,
  OneViewGBuffer,
  PeerCryEngine,
  PeerInsomniac16,
  Identity,
};

/// The knobs of one stereo frame.
struct StereoSettings {
  StereoRig rig;  ///< the rig and the microdisparity settings (constraints pointer must outlive record())
  DibrMode mode = DibrMode::Exact;
  uint32_t searchSteps = 8;
  SpecularMode specular = SpecularMode::Microdisparity;
  /// The G-buffer is rendered at s*W x s*H and the library box-filters s x s samples per output
  /// pixel. Performance path: 1 or 2 (the cyclopean G-buffer). Two-view references: 1 or 4 (each
  /// eye's G-buffer; 4 gives the anti-aliased references, the w-bar warp then measured per output
  /// pixel as the pass does). Other values are refused by record().
  uint32_t supersample = 1;
  /// Layers: the four layer images (diffuse L/R, specular L/R). StereoPair: layer(0) and layer(1)
  /// hold the composites L and R, what an engine would present (half the output stores).
  OutputForm form = OutputForm::Layers;
  /// Optional debug-map buffer for the performance path (see DispatchDesc::debugMaps): its planes
  /// are at the cyclopean input size s*W x s*H.
  VkBuffer debugMaps = VK_NULL_HANDLE;
  /// Hand the G-buffer's roughness target to the passes (DispatchDesc::roughness): w gets the
  /// glossiness term w_g (settings in rig.microdisparity). false: no roughness input, no w_g.
  bool roughness = false;
  /// The G-buffer writes its roughness target even when the passes do not read it (for a
  /// readback: luster-demo --dump, luster-gloss-study). Without it and without `roughness` the
  /// G-buffer runs its lean variant (no roughness store).
  bool roughnessTarget = false;
  /// The first-person layer (performance path only): draw the scene's first-person instances
  /// (Instance::firstPerson, held by the camera) into the cyclopean G-buffer and its mask, and give
  /// the passes DispatchDesc::firstPersonMask with `firstPersonRig`. false (the default, what
  /// luster-bench uses): those instances are not drawn at all, the frame is exactly as without them.
  bool firstPerson = false;
  StereoParams firstPersonRig = DispatchDesc{}.firstPerson;
  /// Guard band G, output px on each side (DispatchDesc::guardBand; docs/passes.md "Guard band"):
  /// Method::Performance (copy floor included) and Method::OneViewGBuffer render the cyclopean
  /// G-buffer at s(W + 2G) x sH with the projection widened to match (same focal length in pixels,
  /// same vertical field of view; background and first-person mask cover it) and the passes crop
  /// the eyes to its middle. At most the maxGuardBandPx given to create(). The peers, the identity
  /// and the two-view methods ignore it (G = 0). 0 (the default): exactly the frame without a band.
  /// lastDepth() is then the wide target: a RigController fed from it measures the band too
  /// (luster-bench plans its rig on the band-less view, so only what the eyes show is measured).
  uint32_t guardBandPx = 0;
};

/// Per-pass GPU times of the last performance-path or microdisparity-reference frame, ms.
struct PassTimes {
  double prepare = 0, warpTiles = 0, reproject = 0, total = 0;
};

class StereoRenderer {
 public:
  /// Output size W x H; the cyclopean G-buffer is made for up to 2(W + 2 maxGuardBandPx) x 2H
  /// (StereoSettings::guardBandPx <= maxGuardBandPx <= kMaxGuardBandPx). `layerFormat`: the format
  /// of the layer images, what every method writes (the library's ContextDesc::outputFormat, the
  /// two-view-render baseline's colour target): R16G16B16A16_SFLOAT (alpha = 1 - hole, as the
  /// library writes it), or B10G11R11_UFLOAT_PACK32, an engine's usual 4-byte HDR colour target
  /// (no alpha: readLayers returns 1; 6-bit mantissas for red and green, 5 for blue). The
  /// intermediates are in the same format, so a peer with microdisparity rounds its warped
  /// specular twice (once before its reprojection, once in the output).
  static std::unique_ptr<StereoRenderer> create(Device& device, const Scene& scene, uint32_t width, uint32_t height,
                                                std::string& error, uint32_t maxGuardBandPx = 0,
                                                VkFormat layerFormat = VK_FORMAT_R16G16B16A16_SFLOAT);
  ~StereoRenderer();

  /// Records one frame of `method` for the centre camera `cameraWorld` (camera-to-world) with
  /// vertical field of view `yfov`. Leaves the layers in GENERAL, written by compute or transfer,
  /// with a barrier making them visible to transfer reads and compute/fragment reads.
  bool record(VkCommandBuffer cmd, Method method, const glm::mat4& cameraWorld, float yfov,
              const StereoSettings& settings, std::string& error);

  /// The four layer images: 0 diffuse L, 1 diffuse R, 2 specular L, 3 specular R (Layers form),
  /// or 0 = L, 1 = R composites (StereoPair form).
  const Image& layer(int i) const;
  /// The cyclopean G-buffer of the last performance-path frame (for dumps) with `supersample` and
  /// guard band `guardBandPx` (s(W + 2G) x sH; G = 0: the band-less one the peers also use).
  GBufferTargets& cyclopean(uint32_t supersample, uint32_t guardBandPx = 0);
  /// The centre projection widened by a guard band of G output px on each side: m[0][0] and
  /// m[2][0] scaled by W / (W + 2G), the same focal length in pixels over the wider target.
  glm::mat4 guardedProjection(float yfov, uint32_t guardBandPx) const;
  /// The G-buffer of eye 0 (left) or 1 (right) of the last two-view reference frame rendered with
  /// `supersample` (1 or 4): s*W x s*H, depth = near / distance (reversed Z, see projection()).
  GBufferTargets& eyeTargets(int eye, uint32_t supersample);
  /// The centre camera's projection for field of view `yfov` (perspectiveReversedZ, near plane
  /// nearPlane()), the one record() uses.
  glm::mat4 projection(float yfov) const;
  /// The near plane of every projection: the scene's (Scene::nearPlane, from its bounds).
  float nearPlane() const;
  /// The depth target of the last frame (the cyclopean G-buffer's, or the left eye's for the
  /// two-view methods: parallel eyes see the same view distance), for the automatic rig's
  /// measurement (RigController). SHADER_READ_ONLY_OPTIMAL after record(); null before a frame.
  const Image* lastDepth() const;
  /// The first-person mask of the last frame when it used the layer (else null), for the
  /// automatic rig to leave those pixels out. Same size and layout rules as lastDepth().
  const Image* lastFirstPersonMask() const;
  /// Reads back the four layers as RGBA float (after the command buffer completed; alpha 1 for
  /// a layer format without alpha).
  bool readLayers(std::vector<float> out[4]);
  /// Reads the per-pass timestamps of the last frame that dispatched the library.
  bool passTimes(PassTimes& out) const;
  luster::Context* passes() const;
  /// Scenes with transparent draws only (nullptr otherwise): eye 0 (left) or 1 (right)'s depth
  /// that the last frame's transparent draws were tested against, W x H R32_SFLOAT, GENERAL (the
  /// library's per-eye depth output). The passes() context then declares depth outputs, so every
  /// dispatch recorded with it must give two W x H R32_SFLOAT images (DispatchDesc::depthOutputs).
  const Image* eyeDepth(int eye) const;
  uint32_t width() const;
  uint32_t height() const;

 private:
  StereoRenderer() = default;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace luster::engine
