// Luster engine: the cyclopean G-buffer pass.
//
// Renders one view of a Scene with dynamic rendering into four targets, exactly what the
// stereo passes read and nothing more:
//   depth     D32_SFLOAT           reversed-Z, infinite far (engine/stereo.h): znear / distance, sky = 0
//   normal    R16G16_SNORM         view-space normal (x right, y up, z towards the viewer),
//                                  octahedral (luster_eng_oct_encode); sky = (0,0) which decodes to
//                                  (0,0,1): recognise sky by depth == 0, never by the normal
//   diffuse   B10G11R11_UFLOAT     linear HDR radiance, view independent (falls back to RGBA16F)
//   specular  B10G11R11_UFLOAT     linear HDR radiance shaded from ViewParams::shadingEye
//   roughness R8_UNORM             perceptual (glTF) roughness of the shading, for the glossiness
//                                  term w_g of the passes (DispatchDesc::roughness); sky = 0;
//                                  written only when record()'s writeRoughness is true
//   first-person mask R8_UNORM     1 where a first-person instance (Instance::firstPerson) is the
//                                  front-most surface, else 0 (DispatchDesc::firstPersonMask); written
//                                  only by views with ViewParams::firstPerson, which also draw those instances
// After record() every target is in SHADER_READ_ONLY_OPTIMAL (depth too), its writes visible
// to compute and fragment sampled reads and to transfer reads.
//
// recordForward() is the same pass as an application renders each eye of a two-view stereo
// frame: the same draws and the same fragment shader (its forward specialization), shading
// diffuse + specular from ViewParams::shadingEye into one RGBA16F colour target, alpha 1.
#pragma once

#include "scene/scene.h"
#include "vk/device.h"

#include <glm/glm.hpp>

#include <memory>
#include <string>

namespace luster::engine {

struct EnvironmentGpu;

struct ViewParams {
  glm::mat4 view{1.0f};        ///< world to view (inverse of the camera's world matrix)
  glm::mat4 projection{1.0f};  ///< perspectiveReversedZ (or an eyeProjection of it)
  glm::vec3 shadingEye{0.0f};  ///< world position the specular layer is shaded from
  /// Draw the first-person instances (placed by inverse(view)) and write the first-person mask.
  /// false: they are not drawn and the mask target is not touched.
  bool firstPerson = false;
};

/// The four targets of one view plus its small per-view uniform buffer. Reusable every frame.
struct GBufferTargets {
  uint32_t width = 0, height = 0;
  Image depth, normal, diffuse, specular;
  Image roughness;        ///< R8_UNORM perceptual roughness (kRoughnessFormat)
  Image firstPersonMask;  ///< R8_UNORM, 1 on first-person pixels (kFirstPersonMaskFormat); see ViewParams::firstPerson
  Buffer viewParams;      ///< LusterEngView, written by record() with vkCmdUpdateBuffer
};

class GBufferPass {
 public:
  /// Uploads the scene's meshes (one merged vertex + index buffer), materials and textures
  /// (with mipmaps) and builds the pipeline; with Scene::environment enabled, also loads and
  /// prefilters the environment (environment_gpu.h) for image-based lighting and the background.
  /// Returns nullptr with `error` filled on failure (e.g. a bad environment file).
  /// `forwardFormat`: the colour format of recordForward's and recordTransparent's targets (the
  /// stereo layers): kForwardFormat, or B10G11R11_UFLOAT_PACK32 (no alpha, 4 bytes per pixel).
  static std::unique_ptr<GBufferPass> create(Device& device, const Scene& scene, std::string& error,
                                             VkFormat forwardFormat = kForwardFormat);
  ~GBufferPass();
  GBufferPass(const GBufferPass&) = delete;
  GBufferPass& operator=(const GBufferPass&) = delete;

  /// Targets for a width x height view (all SAMPLED; depth also TRANSFER_SRC, colour too).
  GBufferTargets createTargets(uint32_t width, uint32_t height);
  void destroyTargets(GBufferTargets& targets);

  /// Records the clears and all draws. Several records (one per view, own targets or the same
  /// ones) may go into one command buffer: each orders itself after the previous readers.
  /// `writeRoughness` false: the lean variant, no roughness store; `targets.roughness` is not
  /// touched (it keeps an earlier record's contents and layout, or stays undefined).
  void record(VkCommandBuffer cmd, GBufferTargets& targets, const ViewParams& params, bool writeRoughness = true);

  /// The forward variant: depth into `targets.depth` (its view buffer too; normal, diffuse and
  /// specular are untouched), colour into `color` (forwardFormat(), the targets' size, usage
  /// COLOR_ATTACHMENT, in GENERAL before and after). Orders itself after earlier accesses of both
  /// and makes the colour visible to sampled, storage and transfer reads. The forward pipeline is
  /// created on the first call; false with `error` if that fails or `color` does not fit.
  bool recordForward(VkCommandBuffer cmd, GBufferTargets& targets, const Image& color, const ViewParams& params,
                     std::string& error);

  /// Whether the scene has transparent draws (alphaMode BLEND or KHR_materials_transmission), which
  /// record() and recordForward() leave out and recordTransparent() draws.
  bool hasTransparent() const;

  /// The transparent draws of one eye, after the passes, over that eye's image (docs/gbuffer.md,
  /// "Transparency"): forward-shaded with `params` (the eye's camera, specular from the eye), back
  /// to front by object, premultiplied over `target.color`; `target.fade` (optional) is only
  /// multiplied by 1 - alpha (the specular layer of the Layers form, so that diffuse + specular is
  /// the composite's over). Fragments behind `target.depth` (the eye's opaque depth, reversed-Z,
  /// same size, read with texelFetch) are discarded. Colour images: forwardFormat(), GENERAL before
  /// and after, usage COLOR_ATTACHMENT. `viewBuffer`: a view uniform buffer (e.g. a GBufferTargets'
  /// viewParams) this call may overwrite. Orders itself after earlier writes of every image and
  /// makes the colours visible to sampled, storage and transfer reads. Nothing to draw: no-op.
  struct TransparentTarget {
    const Image* color = nullptr;
    const Image* fade = nullptr;
    const Image* depth = nullptr;
    VkImageLayout depthLayout = VK_IMAGE_LAYOUT_GENERAL;
  };
  bool recordTransparent(VkCommandBuffer cmd, const TransparentTarget& target, const Buffer& viewBuffer,
                         const ViewParams& params, std::string& error);

  /// The scene's environment on the device (Scene::environment), nullptr when it has none.
  const EnvironmentGpu* environment() const;

  VkFormat radianceFormat() const;  ///< B10G11R11_UFLOAT_PACK32, or R16G16B16A16_SFLOAT where unsupported
  VkFormat forwardFormat() const;   ///< create's forwardFormat
  static constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;
  static constexpr VkFormat kNormalFormat = VK_FORMAT_R16G16_SNORM;
  static constexpr VkFormat kForwardFormat = VK_FORMAT_R16G16B16A16_SFLOAT;
  static constexpr VkFormat kRoughnessFormat = VK_FORMAT_R8_UNORM;
  static constexpr VkFormat kFirstPersonMaskFormat = VK_FORMAT_R8_UNORM;

 private:
  GBufferPass() = default;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The camera of frame `t` in [0,1] of a walkthrough, as ViewParams for a width x height view
/// (shading eye = the camera: the cyclopean view).
ViewParams cyclopeanView(const CameraPath& path, float t, uint32_t width, uint32_t height, float znear = 0.05f);

}  // namespace luster::engine
