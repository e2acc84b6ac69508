// recordDispatch: the barriers and dispatches of one frame, recorded into the app's command buffer.
//
//   fill/update (tile ranges, stats, constraints)
//   prepare   (input px)  disparity d, weight w (microdisparity only), tile min/max and flags (not at b = 0)
//   warpmap   (input px)  wbar_L, wbar_R                 [only with Microdisparity or debug maps]
//   tiles     (tiles)     per-tile search ranges
//   reproject (output px) both eyes, supersample filter, output form
// What a frame does not need is not run: CopyFloor runs reproject alone; b = 0 (Identity) skips
// the ranges and tiles, and prepare too unless microdisparity or debug maps need w (then its twin
// without the tile bounds, LUSTER_SPEC_TILE_BOUNDS = 0, runs).
#include "internal.h"

#include <cmath>

namespace luster {
namespace {

using namespace shader;

uint32_t groups(uint32_t n, uint32_t size) { return (n + size - 1) / size; }

void bufferBarrier(VkCommandBuffer cmd, std::initializer_list<VkBuffer> buffers, VkPipelineStageFlags2 srcStage,
                   VkAccessFlags2 srcAccess, VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess) {
  VkBufferMemoryBarrier2 b[4]{};
  uint32_t n = 0;
  for (VkBuffer buf : buffers) {
    b[n] = {VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER_2};
    b[n].srcStageMask = srcStage;
    b[n].srcAccessMask = srcAccess;
    b[n].dstStageMask = dstStage;
    b[n].dstAccessMask = dstAccess;
    b[n].srcQueueFamilyIndex = b[n].dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b[n].buffer = buf;
    b[n].size = VK_WHOLE_SIZE;
    ++n;
  }
  VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  dep.bufferMemoryBarrierCount = n;
  dep.pBufferMemoryBarriers = b;
  vkCmdPipelineBarrier2(cmd, &dep);
}

// Collects the descriptor writes of one push (pointers into fixed arrays stay valid).
struct Push {
  VkWriteDescriptorSet writes[16]{};
  VkDescriptorImageInfo images[16]{};
  VkDescriptorBufferInfo buffers[16]{};
  uint32_t count = 0;
  void image(uint32_t binding, VkDescriptorType type, VkImageView view, VkImageLayout layout) {
    images[count] = {VK_NULL_HANDLE, view, layout};
    writes[count] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    writes[count].dstBinding = binding;
    writes[count].descriptorCount = 1;
    writes[count].descriptorType = type;
    writes[count].pImageInfo = &images[count];
    ++count;
  }
  void sampled(uint32_t binding, VkImageView view, VkImageLayout layout) {
    image(binding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, view, layout);
  }
  void storage(uint32_t binding, VkImageView view) {
    image(binding, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, view, VK_IMAGE_LAYOUT_GENERAL);
  }
  void buffer(uint32_t binding, VkBuffer buf, VkDeviceSize offset, VkDeviceSize size) {
    buffers[count] = {buf, offset, size};
    writes[count] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    writes[count].dstBinding = binding;
    writes[count].descriptorCount = 1;
    writes[count].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    writes[count].pBufferInfo = &buffers[count];
    ++count;
  }
  void buffer(uint32_t binding, VkBuffer buf, const Range& r) { buffer(binding, buf, r.offset, r.size); }
  void record(const Context& c, VkCommandBuffer cmd, VkPipelineLayout layout) const {
    c.cmdPushDescriptorSet(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout, 0, count, writes);
  }
};

}  // namespace

Result validateDispatch(const Context* c, const DispatchDesc& d) {
  if (!c) return Result::InvalidArgument;
  std::string error;
  ValidatedDispatch checked;
  Result r = validateDispatchDesc(*c, d, checked, error);
  if (r != Result::Success) c->message(r, error);
  return r;
}

namespace {

/// What one frame runs, decided once from the description.
struct FramePlan {
  uint32_t wi = 0, hi = 0, wo = 0, ho = 0;
  uint32_t tilesX = 0, tilesY = 0, outTilesX = 0, outTilesY = 0;
  bool copyFloor = false, identity = false, micro = false, weights = false;
  bool runPrepare = false, runWarp = false, runTiles = false;
  uint32_t debug = 0;
  uint32_t mode = 0;  // LUSTER_MODE_*
};

FramePlan planFrame(const DispatchDesc& d) {
  FramePlan f;
  f.wi = d.depth.width;
  f.hi = d.depth.height;
  f.wo = f.wi / d.supersample - 2 * d.guardBand;  // validated: the eyes' width W
  f.ho = f.hi / d.supersample;
  f.tilesX = groups(f.wi, LUSTER_TILE);
  f.tilesY = groups(f.hi, LUSTER_TILE);
  f.outTilesX = groups(f.wo, LUSTER_TILE);
  f.outTilesY = groups(f.ho, LUSTER_TILE);
  f.debug = d.debugMaps != VK_NULL_HANDLE ? 1u : 0u;
  f.copyFloor = d.mode == DibrMode::CopyFloor;
  f.identity = !f.copyFloor && isIdentity(d);
  f.micro = d.specularMode == SpecularMode::Microdisparity && !f.copyFloor;
  f.weights = f.micro || f.debug;
  f.runPrepare = !f.copyFloor && (!f.identity || f.weights);
  f.runWarp = f.runPrepare && f.weights;
  f.runTiles = !f.copyFloor && !f.identity;
  f.mode = f.identity ? LUSTER_MODE_IDENTITY : uint32_t(d.mode);
  return f;
}

/// Fills, constraint upload and the barrier that orders them (and the previous frame) before compute.
void recordClears(const Context& c, const DispatchDesc& d, const FramePlan& f) {
  const VkCommandBuffer cmd = d.commandBuffer;
  // Order this frame after the previous frame's use of the intermediates (WAR/WAW) and the host's
  // reads of the statistics.
  bufferBarrier(
      cmd, {c.buffer, c.statsBuffer},
      VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_TRANSFER_BIT | VK_PIPELINE_STAGE_2_HOST_BIT,
      VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT | VK_ACCESS_2_TRANSFER_WRITE_BIT |
          VK_ACCESS_2_HOST_READ_BIT,
      VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
  vkCmdFillBuffer(cmd, c.statsBuffer, d.frameSlot * c.statsStride, c.statsStride, 0u);
  if (f.runTiles) {  // the tile bounds and flags prepare reduces for the tile pass
    const VkDeviceSize half = VkDeviceSize(luster_minmax_half(f.tilesX, f.tilesY)) * 4;
    vkCmdFillBuffer(cmd, c.buffer, c.tileMinMax.offset, half, 0xFFFFFFFFu);  // ordered +max
    vkCmdFillBuffer(cmd, c.buffer, c.tileMinMax.offset + half, half, 0u);    // ordered -max
    if (hasFirstPerson(d)) vkCmdFillBuffer(cmd, c.buffer, c.firstPersonTiles.offset, c.firstPersonTiles.size, 0u);
  }
  if (f.runPrepare && d.stereo.microdisparity.constraintCount > 0) {
    float packed[kMaxConstraints * 4];
    for (uint32_t i = 0; i < d.stereo.microdisparity.constraintCount; ++i) {
      const Constraint& k = d.stereo.microdisparity.constraints[i];
      // Output px of the eye image -> of the input's columns: the shader measures from the input's edge.
      packed[i * 4 + 0] = k.x + float(d.guardBand);
      packed[i * 4 + 1] = k.y;
      packed[i * 4 + 2] = k.strength;
      packed[i * 4 + 3] = k.falloff;
    }
    vkCmdUpdateBuffer(cmd, c.buffer, c.constraints.offset, d.stereo.microdisparity.constraintCount * 16, packed);
  }
  bufferBarrier(cmd, {c.buffer, c.statsBuffer}, VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
}

}  // namespace

Result recordDispatch(Context* c, const DispatchDesc& d) {
  if (!c) return Result::InvalidArgument;
  std::string error;
  ValidatedDispatch checked;
  Result r = validateDispatchDesc(*c, d, checked, error);
  if (r != Result::Success) {
    c->message(r, error);
    return r;
  }
  const FramePlan f = planFrame(d);
  const LusterPrepareParams& pp = checked.constants;
  const VkPipeline reproject = checked.reproject;  // created up front; nothing is compiled here
  const VkDeviceSize statsOffset = d.frameSlot * c->statsStride;

  const VkCommandBuffer cmd = d.commandBuffer;
  const VkDeviceSize debugBytes = debugMapsSize(f.wi, f.hi);
  const VkBuffer debugBuffer = f.debug ? d.debugMaps : c->buffer;
  // Without debug maps the debug binding points at the constraints range; DEBUG = 0 never writes it.
  const VkDeviceSize debugOffset = f.debug ? d.debugMapsOffset : c->constraints.offset;
  const VkDeviceSize debugSize = f.debug ? debugBytes : c->constraints.size;

  recordClears(*c, d, f);

  const VkAccessFlags2 rw = VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT;
  auto computeBarrier = [&]() {
    bufferBarrier(cmd, {c->buffer, debugBuffer}, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, rw,
                  VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, rw);
  };
  // ALL_COMMANDS: each stamp waits for the work before it, so differences are per-pass times.
  auto stamp = [&](uint32_t i) {
    if (d.timestamps)
      vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, d.timestamps, d.firstTimestamp + i);
  };
  stamp(0);
  if (f.runPrepare) {
    Push p;
    p.sampled(LUSTER_BIND_PREPARE_DEPTH, d.depth.view, d.depthLayout);
    p.sampled(LUSTER_BIND_PREPARE_NORMAL, d.normal.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    p.buffer(LUSTER_BIND_PREPARE_DISP, c->buffer, c->disp);
    p.buffer(LUSTER_BIND_PREPARE_WEIGHT, c->buffer, c->weight);
    p.buffer(LUSTER_BIND_PREPARE_TILES, c->buffer, c->tileMinMax);
    p.buffer(LUSTER_BIND_PREPARE_STATS, c->statsBuffer, statsOffset, c->statsStride);
    p.buffer(LUSTER_BIND_PREPARE_CONSTRAINTS, c->buffer, c->constraints);
    p.buffer(LUSTER_BIND_PREPARE_DEBUG, debugBuffer, debugOffset, debugSize);
    p.buffer(LUSTER_BIND_PREPARE_FP_TILES, c->buffer, c->firstPersonTiles);  // written only with the layer
    // Without a roughness input the binding repeats the depth view: the pipeline never reads it.
    const bool rough = f.weights && d.roughness.view != VK_NULL_HANDLE;
    if (rough)
      p.sampled(LUSTER_BIND_PREPARE_ROUGHNESS, d.roughness.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    else
      p.sampled(LUSTER_BIND_PREPARE_ROUGHNESS, d.depth.view, d.depthLayout);
    const bool fade = f.weights && d.stereo.microdisparity.distanceFade;
    // Without the first-person layer the mask binding repeats the depth view too (never read).
    const bool fp = hasFirstPerson(d);
    if (fp)
      p.sampled(LUSTER_BIND_PREPARE_FP_MASK, d.firstPersonMask.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    else
      p.sampled(LUSTER_BIND_PREPARE_FP_MASK, d.depth.view, d.depthLayout);
    vkCmdBindPipeline(
        cmd, VK_PIPELINE_BIND_POINT_COMPUTE,
        c->prepare[f.runTiles ? 1 : 0][f.weights ? 1 : 0][f.debug][rough ? 1 : 0][fade ? 1 : 0][fp ? 1 : 0]);
    p.record(*c, cmd, c->preparePipeLayout);
    vkCmdPushConstants(cmd, c->preparePipeLayout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(pp), &pp);
    vkCmdDispatch(cmd, f.tilesX, f.tilesY, 1);
    computeBarrier();
  }
  stamp(1);
  if (f.runWarp) {
    Push w;
    w.buffer(LUSTER_BIND_WARP_WEIGHT, c->buffer, c->weight);
    w.buffer(LUSTER_BIND_WARP_WBAR, c->buffer, c->wbar);
    w.buffer(LUSTER_BIND_WARP_DEBUG, debugBuffer, debugOffset, debugSize);
    const LusterWarpParams wp{int(f.wi), int(f.hi), int(std::ceil(pp.wMax)), 0};
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, c->warp[f.debug]);
    w.record(*c, cmd, c->warpPipeLayout);
    vkCmdPushConstants(cmd, c->warpPipeLayout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(wp), &wp);
    vkCmdDispatch(cmd, f.tilesX, f.tilesY, 1);
  }
  if (f.runTiles) {
    Push t;
    t.buffer(LUSTER_BIND_TILES_MINMAX, c->buffer, c->tileMinMax);
    t.buffer(LUSTER_BIND_TILES_RANGE, c->buffer, c->tileRange);
    t.buffer(LUSTER_BIND_TILES_FP, c->buffer, c->firstPersonTiles);  // read only with the layer
    const LusterTilesParams tp{int(f.tilesX), int(f.tilesY), int(f.wi), 0};
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, hasFirstPerson(d) ? c->tilesFirstPerson : c->tiles);
    t.record(*c, cmd, c->tilesPipeLayout);
    vkCmdPushConstants(cmd, c->tilesPipeLayout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(tp), &tp);
    vkCmdDispatch(cmd, groups(f.tilesX * f.tilesY, LUSTER_TILE_PASS_WG), 1, 1);
  }
  if (f.runWarp || f.runTiles) computeBarrier();
  stamp(2);

  Push p;
  p.sampled(LUSTER_BIND_REPRO_DEPTH, d.depth.view, d.depthLayout);
  p.sampled(LUSTER_BIND_REPRO_NORMAL, d.normal.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
  p.sampled(LUSTER_BIND_REPRO_DIFFUSE, d.diffuse.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
  p.sampled(LUSTER_BIND_REPRO_SPECULAR, d.specular.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
  p.buffer(LUSTER_BIND_REPRO_DISP, c->buffer, c->disp);
  p.buffer(LUSTER_BIND_REPRO_WBAR, c->buffer, c->wbar);
  p.buffer(LUSTER_BIND_REPRO_RANGE, c->buffer, c->tileRange);
  p.buffer(LUSTER_BIND_REPRO_STATS, c->statsBuffer, statsOffset, c->statsStride);
  // Slots a form does not use repeat outputs[0]: the shader never writes them.
  const uint32_t outBindings[4] = {LUSTER_BIND_REPRO_OUT0, LUSTER_BIND_REPRO_OUT1, LUSTER_BIND_REPRO_OUT2,
                                   LUSTER_BIND_REPRO_OUT3};
  const uint32_t used = outputCount(d.form);
  for (uint32_t i = 0; i < 4; ++i) p.storage(outBindings[i], d.outputs[i < used ? i : 0].view);
  p.buffer(LUSTER_BIND_REPRO_DEBUG, debugBuffer, debugOffset, debugSize);
  // Without declared depth outputs the bindings repeat outputs[0]: DEPTH_OUTPUT = 0 never writes them.
  const bool depthOut = c->desc.depthOutputFormat != VK_FORMAT_UNDEFINED;
  p.storage(LUSTER_BIND_REPRO_DEPTH_OUT_L, depthOut ? d.depthOutputs[0].view : d.outputs[0].view);
  p.storage(LUSTER_BIND_REPRO_DEPTH_OUT_R, depthOut ? d.depthOutputs[1].view : d.outputs[0].view);
  const int reversed = d.depthConvention == DepthConvention::ReversedZ ? 1 : 0;
  const int inputOffsetX = int(d.guardBand * d.supersample);
  const LusterReprojectParams rp{
      int(f.wo), int(f.ho), int(f.wi), int(f.hi), int(f.tilesX), d.exposure, 0.0f, reversed, inputOffsetX, 0, 0, 0};
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, reproject);
  p.record(*c, cmd, c->reprojectPipeLayout);
  vkCmdPushConstants(cmd, c->reprojectPipeLayout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(rp), &rp);
  vkCmdDispatch(cmd, f.outTilesX, f.outTilesY, 1);
  stamp(3);

  bufferBarrier(cmd, {c->statsBuffer}, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
  return Result::Success;
}

}  // namespace luster
