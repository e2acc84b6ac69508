#include "stereo/frame_runner.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <ctime>

namespace luster::engine {

ContextDesc exactFloatContextDesc(const Device& device, uint32_t maxWidth, uint32_t maxHeight) {
  ContextDesc cd;
  cd.physicalDevice = device.physicalDevice();
  cd.device = device.device();
  cd.maxInputWidth = maxWidth;
  cd.maxInputHeight = maxHeight;
  cd.depthFormat = VK_FORMAT_R32_SFLOAT;
  cd.normalFormat = VK_FORMAT_R32G32B32A32_SFLOAT;
  cd.normalEncoding = NormalEncoding::XyzSigned;
  cd.colorFormat = VK_FORMAT_R32G32B32A32_SFLOAT;
  cd.outputFormat = VK_FORMAT_R32G32B32A32_SFLOAT;
  return cd;
}

void applyReferenceSettings(const cpu::Settings& s, DispatchDesc& d) {
  std::memcpy(d.projection, s.projection, sizeof(d.projection));
  d.depthConvention = s.depthConvention;
  d.stereo = s.stereo;  // the reference keeps its constraints in its own vector
  d.stereo.microdisparity.constraints = s.constraints.data();
  d.stereo.microdisparity.constraintCount = uint32_t(s.constraints.size());
  d.mode = s.mode;
  d.searchSteps = s.searchSteps;
  d.specularMode = s.specular;
}

void FrameRunner::onMessage(Result, const char* message, void* user) {
  static_cast<FrameRunner*>(user)->lastMessage_ = message;
}

std::unique_ptr<FrameRunner> FrameRunner::create(Device& device, uint32_t maxWidth, uint32_t maxHeight,
                                                 float maxDisparityPx, std::string& error,
                                                 const FrameRunnerOptions& options) {
  std::unique_ptr<FrameRunner> r(new FrameRunner(device));
  r->depthOutputs_ = options.depthOutputs;
  ContextDesc cd = exactFloatContextDesc(device, maxWidth, maxHeight);
  cd.maxDisparityPx = maxDisparityPx;
  cd.roughnessFormat = VK_FORMAT_R8_UNORM;        // frames with a roughness plane upload it as R8 (k / 255 is exact)
  cd.firstPersonMaskFormat = VK_FORMAT_R8_UNORM;  // frames with a first-person mask upload it as R8
  if (options.depthOutputs) cd.depthOutputFormat = VK_FORMAT_R32_SFLOAT;
  cd.preparePixelsPerInvocation = options.preparePixelsPerInvocation;
  cd.onMessage = &FrameRunner::onMessage;
  cd.messageUser = r.get();
  const Result res = createContext(cd, &r->context_);
  if (res != Result::Success) {
    error = std::string("luster::createContext: ") + toString(res) + ": " + r->lastMessage_;
    return nullptr;
  }
  return r;
}

FrameRunner::~FrameRunner() {
  vkDeviceWaitIdle(device_.device());
  destroyContext(context_);
}

Result FrameRunner::run(const cpu::Frame& f, const cpu::Settings& s, OutputForm form, OutputEncoding encoding,
                        float exposure, bool debugMaps, GpuFrameResult& out, std::string& error, int repeats) {
  const uint32_t wi = f.width, hi = f.height, n = wi * hi;
  const VkImageUsageFlags inUsage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
  Image depth = createImage(device_, wi, hi, VK_FORMAT_R32_SFLOAT, inUsage);
  Image normal = createImage(device_, wi, hi, VK_FORMAT_R32G32B32A32_SFLOAT, inUsage);
  Image diffuse = createImage(device_, wi, hi, VK_FORMAT_R32G32B32A32_SFLOAT, inUsage);
  Image specular = createImage(device_, wi, hi, VK_FORMAT_R32G32B32A32_SFLOAT, inUsage);
  std::vector<cpu::Vec4> normals(n);
  for (uint32_t i = 0; i < n; ++i) normals[i] = {f.normal[i][0], f.normal[i][1], f.normal[i][2], 0.0f};
  bool ok = uploadImage(device_, depth, f.depth.data(), n * 4) &&
            uploadImage(device_, normal, normals.data(), n * 16) &&
            uploadImage(device_, diffuse, f.diffuse.data(), n * 16) &&
            uploadImage(device_, specular, f.specular.data(), n * 16);
  // Optional roughness, quantised to R8_UNORM (values k / 255 reach the GPU unchanged).
  const bool rough = !f.roughness.empty();
  Image roughness{};
  if (rough) {
    roughness = createImage(device_, wi, hi, VK_FORMAT_R8_UNORM, inUsage);
    std::vector<uint8_t> bytes(n);
    for (uint32_t i = 0; i < n; ++i) {
      const float r = std::isfinite(f.roughness[i]) ? std::min(std::max(f.roughness[i], 0.0f), 1.0f) : 1.0f;
      bytes[i] = uint8_t(std::lround(r * 255.0f));
    }
    ok = ok && uploadImage(device_, roughness, bytes.data(), n);
  }

  // Optional first-person mask, R8_UNORM: 255 where the reference's mask is >= 0.5 (what it tests).
  const bool layered = !f.firstPersonMask.empty();
  Image mask{};
  if (layered) {
    mask = createImage(device_, wi, hi, VK_FORMAT_R8_UNORM, inUsage);
    std::vector<uint8_t> bytes(n);
    for (uint32_t i = 0; i < n; ++i) bytes[i] = f.firstPersonMask[i] >= 0.5f ? 255 : 0;
    ok = ok && uploadImage(device_, mask, bytes.data(), n);
  }

  const uint32_t ss = s.supersample ? s.supersample : 1;
  // The eyes' width: the input less the guard band (a band too wide for the input is the library's
  // to refuse, with its message; the images then get a placeholder width of 1).
  const uint32_t band = 2 * s.guardBand;
  const uint32_t wo = wi / ss > band ? wi / ss - band : 1u, ho = hi / ss;
  const uint32_t count = outputCount(form);
  uint32_t ow = 0, oh = 0;
  outputExtent(form, wo, ho, ow, oh);
  std::vector<Image> outs(count);
  for (Image& o : outs) {
    o = createImage(device_, std::max(ow, 1u), std::max(oh, 1u), VK_FORMAT_R32G32B32A32_SFLOAT,
                    VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT);
  }
  // Per-eye depth outputs after the colour outputs: barriers and readback treat them alike.
  const uint32_t depthCount = depthOutputs_ ? 2u : 0u;
  for (uint32_t e = 0; e < depthCount; ++e) {
    outs.push_back(createImage(device_, std::max(wo, 1u), std::max(ho, 1u), VK_FORMAT_R32_SFLOAT,
                               VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT));
  }
  Buffer debug{};
  if (debugMaps) {
    debug = createBuffer(device_, debugMapsSize(wi, hi), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, true);
  }

  DispatchDesc d;
  d.supersample = ss;
  d.guardBand = s.guardBand;
  d.depth = {depth.view, VK_FORMAT_R32_SFLOAT, wi, hi};
  d.normal = {normal.view, VK_FORMAT_R32G32B32A32_SFLOAT, wi, hi};
  d.diffuse = {diffuse.view, VK_FORMAT_R32G32B32A32_SFLOAT, wi, hi};
  d.specular = {specular.view, VK_FORMAT_R32G32B32A32_SFLOAT, wi, hi};
  if (rough) d.roughness = {roughness.view, VK_FORMAT_R8_UNORM, wi, hi};
  if (layered) d.firstPersonMask = {mask.view, VK_FORMAT_R8_UNORM, wi, hi};
  d.firstPerson = s.firstPerson;
  for (uint32_t i = 0; i < count; ++i) d.outputs[i] = {outs[i].view, VK_FORMAT_R32G32B32A32_SFLOAT, ow, oh};
  for (uint32_t e = 0; e < depthCount; ++e) d.depthOutputs[e] = {outs[count + e].view, VK_FORMAT_R32_SFLOAT, wo, ho};
  applyReferenceSettings(s, d);
  d.form = form;
  d.encoding = encoding;
  d.exposure = exposure;
  d.debugMaps = debug.buffer;

  VkQueryPool queries = VK_NULL_HANDLE;
  VkQueryPoolCreateInfo qi{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
  qi.queryType = VK_QUERY_TYPE_TIMESTAMP;
  qi.queryCount = kTimestampCount;
  if (vkCreateQueryPool(device_.device(), &qi, nullptr, &queries) != VK_SUCCESS) ok = false;
  d.timestamps = queries;

  Result result = ok ? Result::Success : Result::VulkanError;
  if (!ok) error = "uploading the frame failed";
  std::vector<double> wall, gpu, pass[3], cpuTime;
  auto processCpuMs = [] {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return double(t.tv_sec) * 1e3 + double(t.tv_nsec) * 1e-6;
  };
  {
    const VariantDesc v = variantOf(d);  // created before recording: recordDispatch never compiles
    const Result vr = createVariants(context_, &v, 1);
    if (ok && vr != Result::Success) {
      result = vr;
      error = lastMessage_;
    }
  }
  for (int rep = 0; ok && result == Result::Success && rep < std::max(repeats, 1); ++rep) {
    lastMessage_.clear();
    const double cpu0 = processCpuMs();
    out.submitMs = device_.submitAndWait([&](VkCommandBuffer cmd) {
      vkCmdResetQueryPool(cmd, queries, 0, kTimestampCount);
      for (Image& o : outs) {
        imageBarrier(cmd, o, rep == 0 ? VK_IMAGE_LAYOUT_UNDEFINED : VK_IMAGE_LAYOUT_GENERAL, VK_IMAGE_LAYOUT_GENERAL,
                     VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, rep == 0 ? VK_ACCESS_2_NONE : VK_ACCESS_2_MEMORY_READ_BIT,
                     VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
      }
      d.commandBuffer = cmd;
      result = recordDispatch(context_, d);
      // The outputs are read back next (copies, then the host).
      memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                    VK_PIPELINE_STAGE_2_HOST_BIT | VK_PIPELINE_STAGE_2_COPY_BIT,
                    VK_ACCESS_2_HOST_READ_BIT | VK_ACCESS_2_TRANSFER_READ_BIT);
    });
    if (result != Result::Success) error = lastMessage_;
    if (out.submitMs < 0.0 && result == Result::Success) {
      result = Result::VulkanError;
      error = "submit failed";
    }
    uint64_t t[kTimestampCount] = {};
    if (result == Result::Success &&
        vkGetQueryPoolResults(device_.device(), queries, 0, kTimestampCount, sizeof(t), t, sizeof(uint64_t),
                              VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT) == VK_SUCCESS) {
      const double tick = double(device_.properties().limits.timestampPeriod) * 1e-6;
      gpu.push_back(double(t[kTimestampCount - 1] - t[0]) * tick);
      for (int i = 0; i < 3; ++i) pass[i].push_back(double(t[i + 1] - t[i]) * tick);
    }
    wall.push_back(out.submitMs);
    cpuTime.push_back(processCpuMs() - cpu0);
  }
  auto median = [](std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  out.submitMs = median(wall);
  out.gpuMs = median(gpu);
  out.cpuMs = median(cpuTime);
  for (int i = 0; i < 3; ++i) out.gpuPassMs[i] = median(pass[i]);
  if (queries) vkDestroyQueryPool(device_.device(), queries, nullptr);
  if (result == Result::Success) {
    out.width = wo;
    out.height = ho;
    out.outputs.assign(count, {});
    out.outputWidths.assign(count, ow);
    out.outputHeights.assign(count, oh);
    for (uint32_t i = 0; i < count; ++i) {
      std::vector<uint8_t> bytes;
      if (!readbackImage(device_, outs[i], VK_IMAGE_LAYOUT_GENERAL, bytes)) {
        result = Result::VulkanError;
        error = "reading back an output failed";
        break;
      }
      out.outputs[i].resize(size_t(ow) * oh);
      std::memcpy(out.outputs[i].data(), bytes.data(), out.outputs[i].size() * sizeof(cpu::Vec4));
    }
    for (uint32_t e = 0; e < depthCount && result == Result::Success; ++e) {
      std::vector<uint8_t> bytes;
      std::vector<float>& z = e == 0 ? out.depthLeft : out.depthRight;
      z.resize(size_t(wo) * ho);
      if (!readbackImage(device_, outs[count + e], VK_IMAGE_LAYOUT_GENERAL, bytes) || bytes.size() < z.size() * 4) {
        result = Result::VulkanError;
        error = "reading back a depth output failed";
        break;
      }
      std::memcpy(z.data(), bytes.data(), z.size() * sizeof(float));
    }
    if (debugMaps) {
      out.debug.resize(debugMapsSize(wi, hi) / sizeof(float));
      std::memcpy(out.debug.data(), debug.mapped, out.debug.size() * sizeof(float));
    }
    readStatistics(context_, &out.statistics);
  }
  for (Image& o : outs) destroyImage(device_, o);
  for (Image* im : {&depth, &normal, &diffuse, &specular}) destroyImage(device_, *im);
  if (rough) destroyImage(device_, roughness);
  if (layered) destroyImage(device_, mask);
  if (debugMaps) destroyBuffer(device_, debug);
  return result;
}

}  // namespace luster::engine
