// Luster engine: the environment on the device (see environment_gpu.h).
#include "gbuffer/environment_gpu.h"

#include "engine/engine_shared.h"
#include "environment.comp.spv.h"

#include <glm/gtc/packing.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace luster::engine {

namespace {

using shader::LusterEngEnvFilterParams;
static_assert(sizeof(LusterEngEnvFilterParams) == 32);

constexpr VkFormat kEnvFormat = VK_FORMAT_R16G16B16A16_SFLOAT;

// The compute pipeline and its per-level storage views, alive for buildEnvironmentGpu only.
struct FilterPipeline {
  VkDevice d = VK_NULL_HANDLE;
  VkDescriptorSetLayout setLayout = VK_NULL_HANDLE;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  VkPipeline pipeline = VK_NULL_HANDLE;
  std::vector<VkImageView> views;
  ~FilterPipeline() {
    if (!d) return;
    for (VkImageView v : views) vkDestroyImageView(d, v, nullptr);
    if (pipeline) vkDestroyPipeline(d, pipeline, nullptr);
    if (layout) vkDestroyPipelineLayout(d, layout, nullptr);
    if (setLayout) vkDestroyDescriptorSetLayout(d, setLayout, nullptr);
  }
  FilterPipeline() = default;
  FilterPipeline(const FilterPipeline&) = delete;
  FilterPipeline& operator=(const FilterPipeline&) = delete;

  bool create(VkDevice device, std::string& error) {
    d = device;
    const VkDescriptorSetLayoutBinding b[2] = {
        {shader::LUSTER_ENG_BIND_ENV_SOURCE, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_COMPUTE_BIT,
         nullptr},
        {shader::LUSTER_ENG_BIND_ENV_OUT, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr}};
    if (!createPushDescriptorLayout(d, b, 2, VK_SHADER_STAGE_COMPUTE_BIT, sizeof(LusterEngEnvFilterParams), setLayout,
                                    layout)) {
      error = "Could not create the environment prefilter's pipeline layout.";
      return false;
    }
    VkShaderModuleCreateInfo mci{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
    mci.codeSize = sizeof(luster_spv_environment_comp);
    mci.pCode = luster_spv_environment_comp;
    VkShaderModule module = VK_NULL_HANDLE;
    if (vkCreateShaderModule(d, &mci, nullptr, &module) != VK_SUCCESS) {
      error = "Could not create the environment prefilter's shader module.";
      return false;
    }
    VkComputePipelineCreateInfo pci{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
    pci.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
    pci.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
    pci.stage.module = module;
    pci.stage.pName = "main";
    pci.layout = layout;
    const VkResult r = vkCreateComputePipelines(d, VK_NULL_HANDLE, 1, &pci, nullptr, &pipeline);
    vkDestroyShaderModule(d, module, nullptr);
    if (r != VK_SUCCESS) {
      error = "vkCreateComputePipelines failed for the environment prefilter (VkResult " + std::to_string(r) + ").";
      return false;
    }
    return true;
  }

  VkImageView levelView(const Image& img, uint32_t level) {
    VkImageViewCreateInfo vci{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    vci.image = img.image;
    vci.viewType = VK_IMAGE_VIEW_TYPE_2D;
    vci.format = img.format;
    vci.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, level, 1, 0, 1};
    VkImageView v = VK_NULL_HANDLE;
    if (vkCreateImageView(d, &vci, nullptr, &v) == VK_SUCCESS) views.push_back(v);
    return v;
  }
};

VkSampler makeSampler(VkDevice d, VkSamplerAddressMode u, VkSamplerAddressMode v) {
  VkSamplerCreateInfo sci{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
  sci.magFilter = sci.minFilter = VK_FILTER_LINEAR;
  sci.mipmapMode = VK_SAMPLER_MIPMAP_MODE_LINEAR;
  sci.addressModeU = u;
  sci.addressModeV = v;
  sci.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
  sci.maxLod = VK_LOD_CLAMP_NONE;
  VkSampler s = VK_NULL_HANDLE;
  vkCreateSampler(d, &sci, nullptr, &s);
  return s;
}

uint32_t fullMipCount(uint32_t w, uint32_t h) {
  uint32_t n = 1;
  while ((w | h) >> n) ++n;
  return n;
}

}  // namespace

bool buildEnvironmentGpu(Device& device, const EnvironmentImage& env, EnvironmentGpu& out, std::string& error) {
  VkDevice d = device.device();
  if (env.width < 2 || env.width != 2 * env.height || env.texels.size() != size_t(env.width) * env.height) {
    error = "The environment must be a 2:1 equirect image (got " + std::to_string(env.width) + "x" +
            std::to_string(env.height) + ").";
    return false;
  }
  const VkFormatFeatureFlags need = VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT | VK_FORMAT_FEATURE_STORAGE_IMAGE_BIT |
                                    VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT | VK_FORMAT_FEATURE_BLIT_SRC_BIT |
                                    VK_FORMAT_FEATURE_BLIT_DST_BIT;
  if (!formatSupports(device, kEnvFormat, need)) {
    error = "The device cannot sample, filter, blit and store R16G16B16A16_SFLOAT, which the environment needs.";
    return false;
  }
  PFN_vkCmdPushDescriptorSetKHR push = loadPushDescriptorSet(device, error);
  if (!push) return false;
  out.equirect = makeSampler(d, VK_SAMPLER_ADDRESS_MODE_REPEAT, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE);
  out.clamped = makeSampler(d, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE);
  if (!out.equirect || !out.clamped) {
    error = "vkCreateSampler failed for the environment.";
    return false;
  }
  projectIrradianceSh(env, out.sh);

  // The source as half floats (environment.h clamps files to the half range).
  std::vector<uint16_t> half(env.texels.size() * 4);
  for (size_t i = 0; i < env.texels.size(); ++i) {
    const glm::vec3 c = glm::min(env.texels[i], glm::vec3(kMaxRadiance));
    for (int k = 0; k < 3; ++k) half[4 * i + size_t(k)] = glm::packHalf1x16(c[k]);
    half[4 * i + 3] = glm::packHalf1x16(1.0f);
  }
  const VkImageUsageFlags srcUsage =
      VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
  out.source = createImage(device, env.width, env.height, kEnvFormat, srcUsage, fullMipCount(env.width, env.height));
  if (!out.source.image || !uploadImage(device, out.source, half.data(), half.size() * sizeof(uint16_t))) {
    error = "Could not upload the " + std::to_string(env.width) + "x" + std::to_string(env.height) + " environment.";
    return false;
  }
  const VkImageUsageFlags outUsage =
      VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
  out.chain = createImage(device, kPrefilterWidth, kPrefilterWidth / 2, kEnvFormat, outUsage, kPrefilterLevels);
  out.lut = createImage(device, kBrdfLutSize, kBrdfLutSize, kEnvFormat, outUsage);
  FilterPipeline fp;
  if (!out.chain.image || !out.lut.image || !fp.create(d, error)) {
    if (error.empty()) error = "Could not create the environment's prefiltered chain and BRDF LUT.";
    return false;
  }

  // One submit per level (the LUT last) so a slow device shows progress.
  const auto start = std::chrono::steady_clock::now();
  bool reported = false;
  for (uint32_t job = 0; job <= kPrefilterLevels; ++job) {
    const bool lut = job == kPrefilterLevels;
    const Image& target = lut ? out.lut : out.chain;
    const uint32_t level = lut ? 0 : job;
    const VkImageView view = fp.levelView(target, level);
    if (!view) {
      error = "Could not create a view of the environment's level " + std::to_string(level) + ".";
      return false;
    }
    LusterEngEnvFilterParams p{};
    p.mode = lut ? shader::LUSTER_ENG_ENV_MODE_LUT : shader::LUSTER_ENG_ENV_MODE_PREFILTER;
    p.outWidth = int(lut ? kBrdfLutSize : std::max(kPrefilterWidth >> level, 1u));
    p.outHeight = int(lut ? kBrdfLutSize : std::max((kPrefilterWidth / 2) >> level, 1u));
    p.sampleCount = int(lut ? kBrdfLutSamples : kPrefilterSamples);
    p.roughness = lut ? 0.0f : float(level) / float(kPrefilterLevels - 1);
    p.sourceLod = std::max(std::log2(float(env.width) / float(p.outWidth)), 0.0f);
    p.sourceTexelOmega = 2.0f * 3.14159265f * 3.14159265f / (float(env.width) * float(env.height));
    const double ms = device.submitAndWait([&](VkCommandBuffer cmd) {
      imageBarrier(cmd, target.image, VK_IMAGE_ASPECT_COLOR_BIT, level, 1, VK_IMAGE_LAYOUT_UNDEFINED,
                   VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE,
                   VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
      vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, fp.pipeline);
      const VkDescriptorImageInfo src{out.equirect, out.source.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
      const VkDescriptorImageInfo dst{VK_NULL_HANDLE, view, VK_IMAGE_LAYOUT_GENERAL};
      VkWriteDescriptorSet w[2] = {{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET}, {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET}};
      w[0].dstBinding = shader::LUSTER_ENG_BIND_ENV_SOURCE;
      w[0].descriptorCount = 1;
      w[0].descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
      w[0].pImageInfo = &src;
      w[1].dstBinding = shader::LUSTER_ENG_BIND_ENV_OUT;
      w[1].descriptorCount = 1;
      w[1].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_IMAGE;
      w[1].pImageInfo = &dst;
      push(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, fp.layout, 0, 2, w);
      vkCmdPushConstants(cmd, fp.layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(p), &p);
      const uint32_t wg = shader::LUSTER_ENG_ENV_WG;
      vkCmdDispatch(cmd, (uint32_t(p.outWidth) + wg - 1) / wg, (uint32_t(p.outHeight) + wg - 1) / wg, 1);
      imageBarrier(cmd, target.image, VK_IMAGE_ASPECT_COLOR_BIT, level, 1, VK_IMAGE_LAYOUT_GENERAL,
                   VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                   VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                   VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                   VK_ACCESS_2_SHADER_SAMPLED_READ_BIT | VK_ACCESS_2_TRANSFER_READ_BIT);
    });
    if (ms < 0.0) {
      error = "The environment prefilter's submit failed.";
      return false;
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (seconds > 1.0 || reported) {
      std::fprintf(
          stderr, "luster: environment: %s done (%.1f s)\n",
          lut ? "BRDF LUT"
              : ("prefiltered level " + std::to_string(level + 1) + "/" + std::to_string(kPrefilterLevels)).c_str(),
          seconds);
      reported = true;
    }
  }
  out.prefilterMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return true;
}

void destroyEnvironmentGpu(Device& device, EnvironmentGpu& env) {
  VkDevice d = device.device();
  vkDeviceWaitIdle(d);
  destroyImage(device, env.source);
  destroyImage(device, env.chain);
  destroyImage(device, env.lut);
  if (env.equirect) vkDestroySampler(d, env.equirect, nullptr);
  if (env.clamped) vkDestroySampler(d, env.clamped, nullptr);
  env.equirect = env.clamped = VK_NULL_HANDLE;
}

bool readbackEnvironmentLevel(Device& device, const Image& image, uint32_t level, std::vector<glm::vec4>& out) {
  std::vector<uint8_t> bytes;
  if (image.format != kEnvFormat ||
      !readbackImage(device, image, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, bytes, level))
    return false;
  out.resize(bytes.size() / 8);
  for (size_t i = 0; i < out.size(); ++i) {
    uint16_t h[4];
    std::memcpy(h, bytes.data() + 8 * i, 8);
    out[i] = glm::vec4(glm::unpackHalf1x16(h[0]), glm::unpackHalf1x16(h[1]), glm::unpackHalf1x16(h[2]),
                       glm::unpackHalf1x16(h[3]));
  }
  return true;
}

}  // namespace luster::engine
