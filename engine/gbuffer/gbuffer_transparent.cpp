// Luster engine: the transparent draws of one eye (alphaMode BLEND, KHR_materials_transmission),
// forward-shaded after the passes and blended over that eye's image (see gbuffer.h).
#include "gbuffer/gbuffer.h"
#include "gbuffer/gbuffer_impl.h"

#include <glm/gtc/matrix_inverse.hpp>

#include <algorithm>

namespace luster::engine {

namespace {

constexpr VkAccessFlags2 kColorRW = VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT;
constexpr VkPipelineStageFlags2 kReaders = VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT |
                                           VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT |
                                           VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT;
constexpr VkAccessFlags2 kReadAccess =
    VK_ACCESS_2_SHADER_SAMPLED_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_TRANSFER_READ_BIT;

bool fits(const Image* img, uint32_t w, uint32_t h) { return img && img->view && img->width == w && img->height == h; }

}  // namespace

bool GBufferPass::hasTransparent() const { return !impl_->transparentDraws.empty(); }

bool GBufferPass::recordTransparent(VkCommandBuffer cmd, const TransparentTarget& t, const Buffer& viewBuffer,
                                    const ViewParams& params, std::string& error) {
  Impl& p = *impl_;
  if (p.transparentDraws.empty()) return true;
  const uint32_t w = t.color ? t.color->width : 0, h = t.color ? t.color->height : 0;
  if (!fits(t.color, w, h) || t.color->format != p.forwardColor || (t.fade && !fits(t.fade, w, h)) ||
      (t.fade && t.fade->format != p.forwardColor) || !fits(t.depth, w, h)) {
    error =
        "recordTransparent: the colour (and fade) targets must be in the pass's forward format "
        "(GBufferPass::create) and the depth the same size";
    return false;
  }
  if (!p.transparentPipeline) {
    p.transparentPipeline = createGBufferPipeline(p.pipelineDesc(false, false, true), error);
    if (!p.transparentPipeline) return false;
  }
  p.updateView(cmd, viewBuffer, params);

  // Back to front by object: the farthest instance centre from this eye first (no depth writes;
  // the over operator needs the order, intersecting objects are not split).
  std::vector<Impl::DrawItem> sorted = p.transparentDraws;
  const glm::vec3 eye = glm::vec3(glm::inverse(params.view)[3]);
  std::stable_sort(sorted.begin(), sorted.end(), [&](const Impl::DrawItem& a, const Impl::DrawItem& b) {
    return glm::dot(a.centre - eye, a.centre - eye) > glm::dot(b.centre - eye, b.centre - eye);
  });

  // The images were written by the passes (compute), a render or a copy: order after any of them.
  const VkAccessFlags2 earlier = VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT;
  for (const Image* img : {t.color, t.fade}) {
    if (img)
      imageBarrier(cmd, *img, VK_IMAGE_LAYOUT_GENERAL, VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
                   earlier, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, kColorRW);
  }
  imageBarrier(cmd, *t.depth, t.depthLayout, t.depthLayout, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
               VK_ACCESS_2_MEMORY_WRITE_BIT, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
               VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);

  VkRenderingAttachmentInfo color[2] = {{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO},
                                        {VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO}};
  for (int i = 0; i < 2; ++i) {
    const Image* img = i == 0 ? t.color : t.fade;
    color[i].imageView = img ? img->view : VK_NULL_HANDLE;  // no fade target: its writes are discarded
    color[i].imageLayout = VK_IMAGE_LAYOUT_GENERAL;
    color[i].loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
    color[i].storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  }
  VkRenderingInfo ri{VK_STRUCTURE_TYPE_RENDERING_INFO};
  ri.renderArea = {{0, 0}, {w, h}};
  ri.layerCount = 1;
  ri.colorAttachmentCount = 2;
  ri.pColorAttachments = color;
  const VkDescriptorImageInfo depth{p.nearest, t.depth->view, t.depthLayout};
  const VkPipeline pipes[2] = {p.transparentPipeline, p.transparentPipeline};
  vkCmdBeginRendering(cmd, &ri);
  p.drawAll(cmd, sorted, pipes, VK_NULL_HANDLE, viewBuffer, w, h, nullptr, &depth);
  vkCmdEndRendering(cmd);

  for (const Image* img : {t.color, t.fade}) {
    if (img)
      imageBarrier(cmd, *img, VK_IMAGE_LAYOUT_GENERAL, VK_IMAGE_LAYOUT_GENERAL,
                   VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, kReaders,
                   kReadAccess);
  }
  return true;
}

}  // namespace luster::engine
