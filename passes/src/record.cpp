// recordDispatch: the barriers and dispatches of one frame, recorded into the app's command buffer.
//
//   fill/update (tile ranges, stats, constraints)
//   prepare   (input px)  disparity d, weight w, tile min/max          [skipped by CopyFloor]
//   warpmap   (input px)  wbar_L, wbar_R                 [only with Microdisparity or debug maps]
//   tiles     (tiles)     per-tile search ranges                       [skipped by CopyFloor]
//   reproject (output px) both eyes, supersample filter, output form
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
  Result r = validateDispatchDesc(*c, d, error);
  if (r != Result::Success) c->message(r, error);
  return r;
}

Result recordDispatch(Context* c, const DispatchDesc& d) {
  if (!c) return Result::InvalidArgument;
  std::string error;
  Result r = validateDispatchDesc(*c, d, error);
  if (r != Result::Success) {
    c->message(r, error);
    return r;
  }
  LusterPrepareParams pp{};
  deriveFrameConstants(d, *c, pp, error);  // validated above

  const bool copyFloor = d.mode == DibrMode::CopyFloor;
  const bool micro = d.specularMode == SpecularMode::Microdisparity && !copyFloor;
  const uint32_t debug = d.debugMaps != VK_NULL_HANDLE ? 1u : 0u;
  const ReprojectKey key{uint32_t(d.mode), d.mode == DibrMode::Search ? d.searchSteps : 1u, d.supersample,
                         uint32_t(d.form), uint32_t(d.encoding), micro ? 1u : 0u, debug};
  VkPipeline reproject = reprojectPipeline(*c, key);
  if (!reproject) {
    c->message(Result::VulkanError, "creating the reproject pipeline variant failed");
    return Result::VulkanError;
  }

  const VkCommandBuffer cmd = d.commandBuffer;
  const uint32_t wi = d.depth.width, hi = d.depth.height;
  const uint32_t wo = wi / d.supersample, ho = hi / d.supersample;
  const uint32_t tilesX = groups(wi, LUSTER_TILE), tilesY = groups(hi, LUSTER_TILE);
  const VkDeviceSize minMaxHalf = VkDeviceSize(tilesX * tilesY + tilesY) * 4;
  const VkDeviceSize debugBytes = debugMapsSize(wi, hi);
  const VkBuffer debugBuffer = debug ? d.debugMaps : c->buffer;
  // Without debug maps the debug binding points at the constraints range; DEBUG = 0 never writes it.
  const VkDeviceSize debugOffset = debug ? d.debugMapsOffset : c->constraints.offset;
  const VkDeviceSize debugSize = debug ? debugBytes : c->constraints.size;

  // Order this frame after the previous frame's use of the intermediates (WAR/WAW) and the host's
  // reads of the statistics.
  bufferBarrier(cmd, {c->buffer, c->statsBuffer},
                VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_TRANSFER_BIT | VK_PIPELINE_STAGE_2_HOST_BIT,
                VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT |
                    VK_ACCESS_2_TRANSFER_WRITE_BIT | VK_ACCESS_2_HOST_READ_BIT,
                VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
  vkCmdFillBuffer(cmd, c->statsBuffer, 0, VK_WHOLE_SIZE, 0u);
  if (!copyFloor) {
    vkCmdFillBuffer(cmd, c->buffer, c->tileMinMax.offset, minMaxHalf, 0xFFFFFFFFu);  // ordered +max
    vkCmdFillBuffer(cmd, c->buffer, c->tileMinMax.offset + minMaxHalf, minMaxHalf, 0u);  // ordered -max
    if (d.microdisparity.constraintCount > 0) {
      float packed[LUSTER_MAX_CONSTRAINTS * 4];
      for (uint32_t i = 0; i < d.microdisparity.constraintCount; ++i) {
        const Constraint& k = d.microdisparity.constraints[i];
        packed[i * 4 + 0] = k.x;
        packed[i * 4 + 1] = k.y;
        packed[i * 4 + 2] = k.strength;
        packed[i * 4 + 3] = k.falloff;
      }
      vkCmdUpdateBuffer(cmd, c->buffer, c->constraints.offset, d.microdisparity.constraintCount * 16, packed);
    }
  }
  bufferBarrier(cmd, {c->buffer, c->statsBuffer}, VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);

  const VkAccessFlags2 rw = VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT;
  // ALL_COMMANDS: each stamp waits for the work before it, so differences are per-pass times.
  auto stamp = [&](uint32_t i) {
    if (d.timestamps) vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, d.timestamps, d.firstTimestamp + i);
  };
  stamp(0);
  if (copyFloor) {
    stamp(1);
    stamp(2);
  }
  if (!copyFloor) {
    Push p;
    p.sampled(LUSTER_BIND_PREPARE_DEPTH, d.depth.view, d.depthLayout);
    p.sampled(LUSTER_BIND_PREPARE_NORMAL, d.normal.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    p.buffer(LUSTER_BIND_PREPARE_DISP, c->buffer, c->disp);
    p.buffer(LUSTER_BIND_PREPARE_WEIGHT, c->buffer, c->weight);
    p.buffer(LUSTER_BIND_PREPARE_TILES, c->buffer, c->tileMinMax);
    p.buffer(LUSTER_BIND_PREPARE_STATS, c->statsBuffer, 0, VK_WHOLE_SIZE);
    p.buffer(LUSTER_BIND_PREPARE_CONSTRAINTS, c->buffer, c->constraints);
    p.buffer(LUSTER_BIND_PREPARE_DEBUG, debugBuffer, debugOffset, debugSize);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, c->prepare[debug]);
    p.record(*c, cmd, c->preparePipeLayout);
    vkCmdPushConstants(cmd, c->preparePipeLayout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(pp), &pp);
    vkCmdDispatch(cmd, tilesX, tilesY, 1);
    bufferBarrier(cmd, {c->buffer, debugBuffer}, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, rw,
                  VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, rw);
    stamp(1);

    if (micro || debug) {
      Push w;
      w.buffer(LUSTER_BIND_WARP_WEIGHT, c->buffer, c->weight);
      w.buffer(LUSTER_BIND_WARP_WBAR, c->buffer, c->wbar);
      w.buffer(LUSTER_BIND_WARP_DEBUG, debugBuffer, debugOffset, debugSize);
      const LusterWarpParams wp{int(wi), int(hi), int(std::ceil(pp.wMax)), 0};
      vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, c->warp[debug]);
      w.record(*c, cmd, c->warpPipeLayout);
      vkCmdPushConstants(cmd, c->warpPipeLayout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(wp), &wp);
      vkCmdDispatch(cmd, tilesX, tilesY, 1);
    }
    Push t;
    t.buffer(LUSTER_BIND_TILES_MINMAX, c->buffer, c->tileMinMax);
    t.buffer(LUSTER_BIND_TILES_RANGE, c->buffer, c->tileRange);
    const LusterTilesParams tp{int(tilesX), int(tilesY), int(wi), 0};
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, c->tiles);
    t.record(*c, cmd, c->tilesPipeLayout);
    vkCmdPushConstants(cmd, c->tilesPipeLayout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(tp), &tp);
    vkCmdDispatch(cmd, groups(tilesX * tilesY, LUSTER_TILE_PASS_WG), 1, 1);
    bufferBarrier(cmd, {c->buffer, debugBuffer}, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, rw,
                  VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, rw);
    stamp(2);
  }

  Push p;
  p.sampled(LUSTER_BIND_REPRO_DEPTH, d.depth.view, d.depthLayout);
  p.sampled(LUSTER_BIND_REPRO_NORMAL, d.normal.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
  p.sampled(LUSTER_BIND_REPRO_DIFFUSE, d.diffuse.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
  p.sampled(LUSTER_BIND_REPRO_SPECULAR, d.specular.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
  p.buffer(LUSTER_BIND_REPRO_DISP, c->buffer, c->disp);
  p.buffer(LUSTER_BIND_REPRO_WBAR, c->buffer, c->wbar);
  p.buffer(LUSTER_BIND_REPRO_RANGE, c->buffer, c->tileRange);
  p.buffer(LUSTER_BIND_REPRO_STATS, c->statsBuffer, 0, VK_WHOLE_SIZE);
  // Slots a form does not use repeat outputs[0]: the shader never writes them.
  const uint32_t outBindings[4] = {LUSTER_BIND_REPRO_OUT0, LUSTER_BIND_REPRO_OUT1, LUSTER_BIND_REPRO_OUT2,
                                   LUSTER_BIND_REPRO_OUT3};
  const uint32_t used = d.form == OutputForm::Layers ? 4u : d.form == OutputForm::StereoPair ? 2u : 1u;
  for (uint32_t i = 0; i < 4; ++i) p.storage(outBindings[i], d.outputs[i < used ? i : 0].view);
  p.buffer(LUSTER_BIND_REPRO_DEBUG, debugBuffer, debugOffset, debugSize);
  const LusterReprojectParams rp{int(wo), int(ho), int(wi), int(hi), int(tilesX), d.exposure, 0.0f, 0};
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, reproject);
  p.record(*c, cmd, c->reprojectPipeLayout);
  vkCmdPushConstants(cmd, c->reprojectPipeLayout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(rp), &rp);
  vkCmdDispatch(cmd, groups(wo, LUSTER_TILE), groups(ho, LUSTER_TILE), 1);
  stamp(3);

  bufferBarrier(cmd, {c->statsBuffer}, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
  return Result::Success;
}

}  // namespace luster
