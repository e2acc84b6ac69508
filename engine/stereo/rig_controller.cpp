#include "stereo/rig_controller.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace luster::engine {

std::unique_ptr<RigController> RigController::create(Device& device, uint32_t maxDepthWidth, RigMode mode,
                                                     const ComfortBudget& budget, const StereoRig& manual,
                                                     std::string& error) {
  error = validateBudget(budget);
  if (!error.empty()) return nullptr;
  std::unique_ptr<RigController> c(new RigController());
  c->device_ = &device;
  c->maxWidth_ = maxDepthWidth;
  c->manual_ = manual;
  c->state_.mode = mode;
  c->state_.budget = budget;
  c->state_.values = {manual.interaxial, manual.zeroParallaxDistance};
  c->buffer_ = createBuffer(device, VkDeviceSize(maxDepthWidth) * kProbeRows * sizeof(float),
                            VK_BUFFER_USAGE_TRANSFER_DST_BIT, true);
  c->maskBuffer_ =
      createBuffer(device, VkDeviceSize(maxDepthWidth) * kProbeRows, VK_BUFFER_USAGE_TRANSFER_DST_BIT, true);
  if (!c->buffer_.mapped || !c->maskBuffer_.mapped) {
    error = "creating the automatic rig's depth readback buffer failed";
    return nullptr;
  }
  return c;
}

RigController::~RigController() {
  if (device_ && buffer_.buffer) destroyBuffer(*device_, buffer_);
  if (device_ && maskBuffer_.buffer) destroyBuffer(*device_, maskBuffer_);
}

void RigController::record(VkCommandBuffer cmd, const Image* depth, const Image* firstPersonMask,
                           uint32_t middleColumns) {
  recorded_ = false;
  maskRecorded_ = false;
  if (!depth || depth->height == 0) return;
  const uint32_t width = middleColumns == 0 ? depth->width : std::min(middleColumns, depth->width);
  const uint32_t firstColumn = (depth->width - width) / 2;
  if (width > maxWidth_) return;
  const uint32_t rows = std::min(kProbeRows, depth->height);
  constexpr VkPipelineStageFlags2 kReaders = VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT |
                                             VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT |
                                             VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT;
  imageBarrier(cmd, *depth, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, kReaders,
               VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
  std::vector<VkBufferImageCopy> regions(rows);
  for (uint32_t k = 0; k < rows; ++k) {  // row centres of `rows` equal bands
    VkBufferImageCopy& r = regions[k];
    r.bufferOffset = VkDeviceSize(k) * width * sizeof(float);
    r.imageSubresource = {VK_IMAGE_ASPECT_DEPTH_BIT, 0, 0, 1};
    r.imageOffset = {int32_t(firstColumn), int32_t((2 * uint64_t(k) + 1) * depth->height / (2 * uint64_t(rows))), 0};
    r.imageExtent = {width, 1, 1};
  }
  vkCmdCopyImageToBuffer(cmd, depth->image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, buffer_.buffer, rows, regions.data());
  imageBarrier(cmd, *depth, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
               VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_NONE, kReaders,
               VK_ACCESS_2_SHADER_SAMPLED_READ_BIT | VK_ACCESS_2_TRANSFER_READ_BIT);
  bufferBarrier(cmd, buffer_.buffer, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
  if (firstPersonMask && firstPersonMask->width == depth->width && firstPersonMask->height == depth->height) {
    // The same rows of the mask (one byte a pixel), so the measurement can leave the layer out.
    for (uint32_t k = 0; k < rows; ++k) {
      regions[k].bufferOffset = VkDeviceSize(k) * width;
      regions[k].imageSubresource.aspectMask = VK_IMAGE_ASPECT_COLOR_BIT;
    }
    imageBarrier(cmd, *firstPersonMask, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                 kReaders, VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
    vkCmdCopyImageToBuffer(cmd, firstPersonMask->image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, maskBuffer_.buffer, rows,
                           regions.data());
    imageBarrier(cmd, *firstPersonMask, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                 VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_NONE, kReaders,
                 VK_ACCESS_2_SHADER_SAMPLED_READ_BIT | VK_ACCESS_2_TRANSFER_READ_BIT);
    bufferBarrier(cmd, maskBuffer_.buffer, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
    maskRecorded_ = true;
  }
  pending_.width = width;
  pending_.rows = rows;
  recorded_ = true;
}

bool RigController::measure(float znear, float hfov) {
  if (!recorded_) return false;
  recorded_ = false;
  pending_.depth.resize(size_t(pending_.width) * pending_.rows);
  std::memcpy(pending_.depth.data(), buffer_.mapped, pending_.depth.size() * sizeof(float));
  pending_.excluded.clear();
  if (maskRecorded_) {
    // R8_UNORM: the passes' rule, a pixel is first person where the mask is >= 0.5 (byte >= 128).
    const auto* bytes = static_cast<const uint8_t*>(maskBuffer_.mapped);
    pending_.excluded.resize(pending_.depth.size());
    for (size_t i = 0; i < pending_.excluded.size(); ++i) pending_.excluded[i] = bytes[i] >= 128 ? 1 : 0;
  }
  const DepthRange range = measureDepthRange(pending_, znear);
  if (!range.valid) return false;
  state_.range = range;
  state_.target = solveRig(range, hfov, state_.budget);
  return true;
}

bool RigController::update(float znear, float hfov) {
  if (!measure(znear, hfov)) return false;
  if (state_.mode == RigMode::Auto) state_.values = smoother_.step(state_.range, hfov, state_.budget);
  return true;
}

bool RigController::prime(float znear, float hfov) {
  if (!measure(znear, hfov)) return false;
  smoother_.reset();
  if (state_.mode == RigMode::Auto) state_.values = smoother_.step(state_.range, hfov, state_.budget);
  return true;
}

RigFrameRecord frameRecord(const RigValues& used, const DepthRange& measured, uint32_t width, float hfov) {
  RigFrameRecord r;
  r.rig = used;
  r.range = measured;
  if (!measured.valid) return r;
  const float f = 0.5f * float(width) / std::tan(0.5f * hfov);
  const float toPercent = 100.0f / float(width);
  r.crossedPercent = std::max(0.0f, parallaxPx(used, measured.nearZ, f)) * toPercent;
  r.uncrossedPercent = std::max(0.0f, -parallaxPx(used, measured.farZ, f)) * toPercent;
  r.maxCrossedPercent = std::max(0.0f, parallaxPx(used, measured.nearestZ, f)) * toPercent;
  r.maxUncrossedPercent = std::max(0.0f, -parallaxPx(used, measured.farthestZ, f)) * toPercent;
  return r;
}

namespace {
// The range of the rig values and the worst parallax over a run.
struct Totals {
  float lo[2] = {INFINITY, INFINITY}, hi[2] = {0, 0}, worst[4] = {0, 0, 0, 0};
};
Totals totals(const std::vector<RigFrameRecord>& frames) {
  Totals t;
  for (const RigFrameRecord& r : frames) {
    const float v[2] = {r.rig.interaxial, r.rig.zeroParallax};
    for (int k = 0; k < 2; ++k) t.lo[k] = std::min(t.lo[k], v[k]), t.hi[k] = std::max(t.hi[k], v[k]);
    const float p[4] = {r.crossedPercent, r.uncrossedPercent, r.maxCrossedPercent, r.maxUncrossedPercent};
    for (int k = 0; k < 4; ++k) t.worst[k] = std::max(t.worst[k], p[k]);
  }
  return t;
}

std::string num(double v) {
  if (!std::isfinite(v)) return "null";  // JSON has no infinity: a far plane at infinity is null
  char b[32];
  std::snprintf(b, sizeof(b), "%.6g", v);
  return b;
}
}  // namespace

std::string rigJson(const RigOptions& o, const std::vector<RigFrameRecord>& frames, const std::string& indent) {
  std::string j = "{\n" + indent + "  \"mode\": \"" + rigModeName(o.mode) + "\",\n";
  j += indent + "  \"comfort_crossed_pct\": " + num(o.budget.crossedPercent) + ",\n";
  j += indent + "  \"comfort_uncrossed_pct\": " + num(o.budget.uncrossedPercent) + ",\n";
  const Totals t = totals(frames);
  j += indent + "  \"interaxial\": {\"min\": " + num(t.lo[0]) + ", \"max\": " + num(t.hi[0]) + "},\n";
  j += indent + "  \"zero_parallax\": {\"min\": " + num(t.lo[1]) + ", \"max\": " + num(t.hi[1]) + "},\n";
  j += indent + "  \"worst_pct\": {\"crossed\": " + num(t.worst[0]) + ", \"uncrossed\": " + num(t.worst[1]) +
       ", \"crossed_max\": " + num(t.worst[2]) + ", \"uncrossed_max\": " + num(t.worst[3]) + "},\n";
  j += indent + "  \"frames\": [";
  for (size_t i = 0; i < frames.size(); ++i) {
    const RigFrameRecord& r = frames[i];
    j += std::string(i ? "," : "") + "\n" + indent + "    {\"interaxial\": " + num(r.rig.interaxial) +
         ", \"zero_parallax\": " + num(r.rig.zeroParallax) + ", \"near_z\": " + num(r.range.nearZ) +
         ", \"far_z\": " + num(r.range.farZ) + ", \"crossed_pct\": " + num(r.crossedPercent) +
         ", \"uncrossed_pct\": " + num(r.uncrossedPercent) + ", \"crossed_max_pct\": " + num(r.maxCrossedPercent) +
         ", \"uncrossed_max_pct\": " + num(r.maxUncrossedPercent) + "}";
  }
  j += "\n" + indent + "  ]\n" + indent + "}";
  return j;
}

std::string rigSummary(const RigOptions& o, const std::vector<RigFrameRecord>& frames) {
  const Totals t = totals(frames);
  char b[400];
  std::snprintf(b, sizeof(b),
                "rig %s (budget crossed %.3g %%, uncrossed %.3g %% of the width): interaxial %.4g..%.4g, zero parallax "
                "%.4g..%.4g; parallax at the 1 %%/99 %% depths crossed %.2f %%, uncrossed %.2f %%; at the extremes "
                "crossed %.2f %%, uncrossed %.2f %%",
                rigModeName(o.mode), double(o.budget.crossedPercent), double(o.budget.uncrossedPercent),
                double(t.lo[0]), double(t.hi[0]), double(t.lo[1]), double(t.hi[1]), double(t.worst[0]),
                double(t.worst[1]), double(t.worst[2]), double(t.worst[3]));
  return b;
}

StereoRig RigController::rig() const {
  StereoRig r = manual_;
  r.interaxial = state_.values.interaxial;
  r.zeroParallaxDistance = state_.values.zeroParallax;
  return r;
}

void RigController::setMode(RigMode mode) {
  if (mode == state_.mode) return;
  state_.mode = mode;
  recorded_ = false;
  if (mode == RigMode::Manual) {
    manual_.interaxial = state_.values.interaxial;
    manual_.zeroParallaxDistance = state_.values.zeroParallax;
  } else {
    smoother_.start(state_.values);  // from where the manual rig is
  }
}

void RigController::setManual(const StereoRig& manual) {
  manual_ = manual;
  if (state_.mode == RigMode::Manual) state_.values = {manual.interaxial, manual.zeroParallaxDistance};
}

float horizontalFov(float yfov, uint32_t width, uint32_t height) {
  return 2.0f * std::atan(std::tan(0.5f * yfov) * float(width) / float(height));
}

bool resolveRigOptions(RigOptions& o, std::string& error) {
  if (o.manualGiven) {
    if (o.modeGiven && o.mode == RigMode::Auto) {
      error = "--interaxial and --zero-parallax set the manual rig: they cannot go with --rig auto";
      return false;
    }
    o.mode = RigMode::Manual;
  }
  if (o.budgetGiven && o.mode == RigMode::Manual) {
    error =
        "--comfort-crossed and --comfort-uncrossed are the automatic rig's budget: they cannot go with the "
        "manual rig (--rig manual, --interaxial or --zero-parallax)";
    return false;
  }
  error = validateBudget(o.budget);
  return error.empty();
}

bool parseRigMode(const std::string& text, RigMode& out) {
  if (text == "auto") {
    out = RigMode::Auto;
  } else if (text == "manual") {
    out = RigMode::Manual;
  } else {
    return false;
  }
  return true;
}

const char* rigModeName(RigMode mode) { return mode == RigMode::Auto ? "auto" : "manual"; }

}  // namespace luster::engine
