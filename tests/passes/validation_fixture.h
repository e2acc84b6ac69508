// The fixture of the argument-validation tests (test_validation_dispatch.cpp,
// test_validation_context.cpp): a context made with a message callback that records every message,
// the four input images and two outputs of a valid 32 x 32 dispatch, and that dispatch's description.
#pragma once

#include "gpu_fixture.h"
#include "synthetic.h"

#include <limits>
#include <string>
#include <vector>

namespace luster::test::validation {

inline constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
inline constexpr float kInf = std::numeric_limits<float>::infinity();

struct Messages {
  std::vector<std::string> all;
  static void callback(Result, const char* message, void* user) {
    static_cast<Messages*>(user)->all.push_back(message ? message : "");
  }
};

class Validation : public GpuTest {
 protected:
  void SetUp() override {
    GpuTest::SetUp();
    if (HasFatalFailure()) return;
    ContextDesc cd = baseContext();
    ASSERT_EQ(createContext(cd, &ctx_), Result::Success) << (msgs_.all.empty() ? "" : msgs_.all.back());
    const VkImageUsageFlags in = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    depth_ = engine::createImage(*device_, kW, kH, VK_FORMAT_R32_SFLOAT, in);
    normal_ = engine::createImage(*device_, kW, kH, VK_FORMAT_R32G32B32A32_SFLOAT, in);
    diffuse_ = engine::createImage(*device_, kW, kH, VK_FORMAT_R32G32B32A32_SFLOAT, in);
    specular_ = engine::createImage(*device_, kW, kH, VK_FORMAT_R32G32B32A32_SFLOAT, in);
    for (auto& o : out_) {
      o = engine::createImage(*device_, kW, kH, VK_FORMAT_R32G32B32A32_SFLOAT, VK_IMAGE_USAGE_STORAGE_BIT);
    }
  }
  void TearDown() override {
    if (device_) {
      vkDeviceWaitIdle(device_->device());
      for (engine::Image* im : {&depth_, &normal_, &diffuse_, &specular_, &out_[0], &out_[1]}) {
        if (im->image) engine::destroyImage(*device_, *im);
      }
    }
    if (ctx_) destroyContext(ctx_);
    GpuTest::TearDown();
  }

  ContextDesc baseContext() {
    ContextDesc cd = engine::exactFloatContextDesc(*device_, 64, 64);
    cd.onMessage = &Messages::callback;
    cd.messageUser = &msgs_;
    return cd;
  }

  DispatchDesc validDesc(VkCommandBuffer cmd = reinterpret_cast<VkCommandBuffer>(uintptr_t(1))) {
    DispatchDesc d;
    d.commandBuffer = cmd;
    d.depth = {depth_.view, VK_FORMAT_R32_SFLOAT, kW, kH};
    d.normal = {normal_.view, VK_FORMAT_R32G32B32A32_SFLOAT, kW, kH};
    d.diffuse = {diffuse_.view, VK_FORMAT_R32G32B32A32_SFLOAT, kW, kH};
    d.specular = {specular_.view, VK_FORMAT_R32G32B32A32_SFLOAT, kW, kH};
    d.outputs[0] = {out_[0].view, VK_FORMAT_R32G32B32A32_SFLOAT, kW, kH};
    d.outputs[1] = {out_[1].view, VK_FORMAT_R32G32B32A32_SFLOAT, kW, kH};
    projection(0.9f, 1.0f, d.projection);
    d.form = OutputForm::StereoPair;
    return d;
  }

  // Records a valid dispatch of this context and checks it succeeds without validation errors.
  void expectValidDispatchWorks() {
    Result r = Result::VulkanError;
    const double ms = device_->submitAndWait([&](VkCommandBuffer cmd) {
      for (engine::Image* im : {&depth_, &normal_, &diffuse_, &specular_}) {
        engine::imageBarrier(cmd, *im, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                             VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                             VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
      }
      for (engine::Image& o : out_) {
        engine::imageBarrier(cmd, o, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_2_NONE,
                             VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                             VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
      }
      r = recordDispatch(ctx_, validDesc(cmd));
    });
    EXPECT_GE(ms, 0.0);
    EXPECT_EQ(r, Result::Success) << (msgs_.all.empty() ? "" : msgs_.all.back());
  }

  static constexpr uint32_t kW = 32, kH = 32;
  Messages msgs_;
  Context* ctx_ = nullptr;
  engine::Image depth_, normal_, diffuse_, specular_, out_[2];
};

}  // namespace luster::test::validation
