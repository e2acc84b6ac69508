// luster::passes internals: the context object and the helpers its files share.
#pragma once

#include <luster/passes.h>

#include "frame_constants.h"
#include "luster_shared.h"

#include <cstdint>
#include <string>
#include <vector>

namespace luster {

/// The pipeline variants a reproject dispatch can need (specialization constants).
/// mode is a LUSTER_MODE_* value (IDENTITY for b = 0).
struct ReprojectKey {
  uint32_t mode, steps, supersample, form, encoding, micro, debug;
  uint32_t firstPerson = 0;  ///< 1: the first-person layer (only for modes that read disparities)
  bool operator==(const ReprojectKey& o) const {
    return mode == o.mode && steps == o.steps && supersample == o.supersample && form == o.form &&
           encoding == o.encoding && micro == o.micro && debug == o.debug && firstPerson == o.firstPerson;
  }
};

/// Byte ranges of the intermediates inside the one device-local buffer.
struct Range {
  VkDeviceSize offset = 0, size = 0;
};

struct Context {
  ContextDesc desc{};
  VkPhysicalDeviceProperties properties{};
  uint32_t prepareRun = 1;  // ContextDesc::preparePixelsPerInvocation; 0 resolved by device type and subgroup size
  PFN_vkCmdPushDescriptorSetKHR cmdPushDescriptorSet = nullptr;

  VkSampler nearest = VK_NULL_HANDLE, linear = VK_NULL_HANDLE;
  VkDescriptorSetLayout prepareLayout = VK_NULL_HANDLE, warpLayout = VK_NULL_HANDLE, tilesLayout = VK_NULL_HANDLE,
                        reprojectLayout = VK_NULL_HANDLE;
  VkPipelineLayout preparePipeLayout = VK_NULL_HANDLE, warpPipeLayout = VK_NULL_HANDLE,
                   tilesPipeLayout = VK_NULL_HANDLE, reprojectPipeLayout = VK_NULL_HANDLE;
  VkShaderModule prepareModule = VK_NULL_HANDLE, warpModule = VK_NULL_HANDLE, tilesModule = VK_NULL_HANDLE,
                 reprojectModule = VK_NULL_HANDLE;
  // prepare[tileBounds][weights][debug][roughness][fade][firstPerson] (roughness pipelines only with
  // ContextDesc::roughnessFormat, first-person ones only with firstPersonMaskFormat, roughness and fade
  // only where weights are computed; tileBounds 0, the b = 0 twin without the tile-bounds reduction,
  // only with weights: a b = 0 frame runs prepare only for w), warp[debug]
  VkPipeline prepare[2][2][2][2][2][2] = {}, warp[2] = {}, tiles = VK_NULL_HANDLE;
  VkPipeline tilesFirstPerson = VK_NULL_HANDLE;  // tiles with the layer's reach flags (only with the mask format)
  std::vector<std::pair<ReprojectKey, VkPipeline>> reproject;

  VkBuffer buffer = VK_NULL_HANDLE;  // all intermediates
  VkDeviceMemory memory = VK_NULL_HANDLE;
  Range disp, weight, wbar, tileMinMax, tileRange, constraints;
  Range firstPersonTiles;                 // uint per tile: holds a first-person pixel (the layer's early exit)
  VkBuffer statsBuffer = VK_NULL_HANDLE;  // host-visible counters, one slot per frame in flight
  VkDeviceSize statsStride = 0;           // bytes between slots (the storage-buffer offset alignment)
  VkDeviceMemory statsMemory = VK_NULL_HANDLE;
  uint32_t* statsMapped = nullptr;

  void message(Result r, const std::string& text) const {
    if (desc.onMessage) desc.onMessage(r, text.c_str(), desc.messageUser);
  }
};

/// The handle-free inputs of deriveFrameConstants for one dispatch of a context.
FrameInputs frameInputs(const Context& c, const DispatchDesc& d);

Result validateContextDesc(const ContextDesc& desc, std::string& error);

/// The Result of a failed Vulkan call (out of memory, or any other error).
Result fromVk(VkResult r);
/// Layouts, shader modules and the prepare, warpmap, tiles and declared reproject pipelines
/// (pipelines.cpp).
Result createPipelines(Context& c);
/// The reproject pipelines of `count` variants and their b = 0 and first-person twins.
Result createVariantPipelines(Context& c, const VariantDesc* variants, uint32_t count);
/// Destroys what createPipelines and createVariantPipelines made (null handles are skipped).
void destroyPipelines(Context& c);
/// What validation finds out about a dispatch, so recording never derives or looks it up again.
struct ValidatedDispatch {
  shader::LusterPrepareParams constants{};  ///< the frame's derived constants
  VkPipeline reproject = VK_NULL_HANDLE;    ///< the variant's reproject pipeline
};

/// Checks every field; on success `out` holds the frame's constants and pipeline.
Result validateDispatchDesc(const Context& c, const DispatchDesc& d, ValidatedDispatch& out, std::string& error);

/// The reproject pipeline of a variant; `identity` for its interaxial = 0 twin, `firstPerson` for
/// its first-person-layer twin (ignored by the modes that read no disparity).
ReprojectKey reprojectKey(const VariantDesc& v, bool identity, bool firstPerson = false);
/// Whether a dispatch has the first-person layer, and whether it reprojects at all (b = 0 for both layers: no).
inline bool hasFirstPerson(const DispatchDesc& d) { return d.firstPersonMask.view != VK_NULL_HANDLE; }
inline bool isIdentity(const DispatchDesc& d) {
  return d.stereo.interaxial == 0.0f && (!hasFirstPerson(d) || d.firstPerson.interaxial == 0.0f);
}
/// The created pipeline of a key, VK_NULL_HANDLE if it was never created.
VkPipeline findReprojectPipeline(const Context& c, const ReprojectKey& key);
/// false with the reason in `why` (a suffix to the field name) when a variant is out of range.
bool validVariant(const VariantDesc& v, std::string& why);

}  // namespace luster
