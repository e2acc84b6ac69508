// Argument validation of createContext / validateDispatch / recordDispatch: every invalid argument
// returns InvalidArgument (UnsupportedFormat for formats), the message callback names the field,
// nothing is recorded, and the context still works afterwards.
#include "gpu_fixture.h"
#include "synthetic.h"

#include <cmath>
#include <cstring>
#include <functional>
#include <limits>

namespace luster::test {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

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

struct DispatchCase {
  const char* name;
  std::function<void(DispatchDesc&, std::vector<Constraint>&)> mutate;
  const char* field;  // must appear in the message
};

TEST_F(Validation, EveryInvalidDispatchArgumentIsRejectedAndNamed) {
  ASSERT_EQ(validateDispatch(ctx_, validDesc()), Result::Success) << (msgs_.all.empty() ? "" : msgs_.all.back());
  const VkImageView view = depth_.view;
  const std::vector<DispatchCase> cases = {
      {"null command buffer", [](DispatchDesc& d, auto&) { d.commandBuffer = VK_NULL_HANDLE; }, "commandBuffer"},
      {"zero width", [](DispatchDesc& d, auto&) { d.depth.width = 0; }, "depth"},
      {"zero height", [](DispatchDesc& d, auto&) { d.depth.height = 0; }, "depth"},
      {"larger than the context", [](DispatchDesc& d, auto&) { d.depth.width = 128; }, "maxInputWidth"},
      {"normal size mismatch", [](DispatchDesc& d, auto&) { d.normal.width = 16; }, "normal"},
      {"diffuse size mismatch", [](DispatchDesc& d, auto&) { d.diffuse.height = 31; }, "diffuse"},
      {"output size mismatch", [](DispatchDesc& d, auto&) { d.outputs[1].width = 16; }, "outputs[1]"},
      {"side-by-side output not 2W", [](DispatchDesc& d, auto&) { d.form = OutputForm::SideBySide; }, "outputs[0]"},
      {"specular format mismatch", [](DispatchDesc& d, auto&) { d.specular.format = VK_FORMAT_R16G16B16A16_SFLOAT; },
       "specular.format"},
      {"depth format mismatch", [](DispatchDesc& d, auto&) { d.depth.format = VK_FORMAT_D32_SFLOAT; }, "depth.format"},
      {"null diffuse view", [](DispatchDesc& d, auto&) { d.diffuse.view = VK_NULL_HANDLE; }, "diffuse.view"},
      {"null output view", [](DispatchDesc& d, auto&) { d.outputs[0].view = VK_NULL_HANDLE; }, "outputs[0]"},
      {"supersample 3", [](DispatchDesc& d, auto&) { d.supersample = 3; }, "supersample"},
      {"supersample 0", [](DispatchDesc& d, auto&) { d.supersample = 0; }, "supersample"},
      {"odd input with ss 2",
       [view](DispatchDesc& d, auto&) {
         d.supersample = 2;
         for (ImageRef* r : {&d.depth, &d.normal, &d.diffuse, &d.specular}) r->width = 31;
         (void)view;
       },
       "supersample"},
      {"cmax 0", [](DispatchDesc& d, auto&) { d.stereo.microdisparity.cmax = 0.0f; }, "cmax"},
      {"cmax negative", [](DispatchDesc& d, auto&) { d.stereo.microdisparity.cmax = -1.0f; }, "cmax"},
      {"edge threshold 0", [](DispatchDesc& d, auto&) { d.stereo.microdisparity.edgeThreshold = 0.0f; },
       "edgeThreshold"},
      {"wb negative", [](DispatchDesc& d, auto&) { d.stereo.microdisparity.wb = -0.1f; }, "wb"},
      {"wb above kMaxShiftPx", [](DispatchDesc& d, auto&) { d.stereo.microdisparity.wb = kMaxShiftPx + 0.01f; }, "wb"},
      {"wb NaN", [](DispatchDesc& d, auto&) { d.stereo.microdisparity.wb = kNaN; }, "wb"},
      {"NaN interaxial", [](DispatchDesc& d, auto&) { d.stereo.interaxial = kNaN; }, "interaxial"},
      {"negative interaxial", [](DispatchDesc& d, auto&) { d.stereo.interaxial = -0.1f; }, "interaxial"},
      {"zero z_c", [](DispatchDesc& d, auto&) { d.stereo.zeroParallaxDistance = 0.0f; }, "zeroParallaxDistance"},
      {"Inf z_c", [](DispatchDesc& d, auto&) { d.stereo.zeroParallaxDistance = kInf; }, "zeroParallaxDistance"},
      {"Inf in projection", [](DispatchDesc& d, auto&) { d.projection[5] = kInf; }, "projection"},
      {"NaN in projection", [](DispatchDesc& d, auto&) { d.projection[14] = kNaN; }, "projection"},
      {"orthographic projection",
       [](DispatchDesc& d, auto&) {
         std::memset(d.projection, 0, sizeof(d.projection));
         d.projection[0] = 1.0f;
         d.projection[5] = -1.0f;
         d.projection[10] = -0.1f;
         d.projection[14] = 1.0f;
         d.projection[15] = 1.0f;
       },
       "projection"},
      {"negative focal length", [](DispatchDesc& d, auto&) { d.projection[0] = -d.projection[0]; }, "projection"},
      {"projection vs depth convention", [](DispatchDesc& d, auto&) { d.depthConvention = DepthConvention::Standard; },
       "depthConvention"},
      {"depth convention 99", [](DispatchDesc& d, auto&) { d.depthConvention = DepthConvention(99); },
       "depthConvention"},
      {"constraintCount 257",
       [](DispatchDesc& d, std::vector<Constraint>& c) {
         c.assign(kMaxConstraints + 1, Constraint{1, 1, 1, 0.01f});
         d.stereo.microdisparity.constraints = c.data();
         d.stereo.microdisparity.constraintCount = kMaxConstraints + 1;
       },
       "constraintCount"},
      {"constraints null with a count", [](DispatchDesc& d, auto&) { d.stereo.microdisparity.constraintCount = 3; },
       "constraints"},
      {"NaN constraint position",
       [](DispatchDesc& d, std::vector<Constraint>& c) {
         c = {{1, 1, 1, 0.01f}, {kNaN, 1, 1, 0.01f}};
         d.stereo.microdisparity.constraints = c.data();
         d.stereo.microdisparity.constraintCount = 2;
       },
       "constraints[1]"},
      {"NaN constraint strength",
       [](DispatchDesc& d, std::vector<Constraint>& c) {
         c = {{1, 1, kNaN, 0.01f}};
         d.stereo.microdisparity.constraints = c.data();
         d.stereo.microdisparity.constraintCount = 1;
       },
       "constraints[0].strength"},
      {"constraint strength 17",
       [](DispatchDesc& d, std::vector<Constraint>& c) {
         c = {{1, 1, 17.0f, 0.01f}};
         d.stereo.microdisparity.constraints = c.data();
         d.stereo.microdisparity.constraintCount = 1;
       },
       "strength"},
      {"constraint eps 0",
       [](DispatchDesc& d, std::vector<Constraint>& c) {
         c = {{1, 1, 1.0f, 0.0f}};
         d.stereo.microdisparity.constraints = c.data();
         d.stereo.microdisparity.constraintCount = 1;
       },
       "falloff"},
      {"constraint eps negative",
       [](DispatchDesc& d, std::vector<Constraint>& c) {
         c = {{1, 1, 1.0f, -1.0f}};
         d.stereo.microdisparity.constraints = c.data();
         d.stereo.microdisparity.constraintCount = 1;
       },
       "falloff"},
      {"searchSteps 0",
       [](DispatchDesc& d, auto&) {
         d.mode = DibrMode::Search;
         d.searchSteps = 0;
       },
       "searchSteps"},
      {"searchSteps 65",
       [](DispatchDesc& d, auto&) {
         d.mode = DibrMode::Search;
         d.searchSteps = 65;
       },
       "searchSteps"},
      {"mode 99", [](DispatchDesc& d, auto&) { d.mode = DibrMode(99); }, "mode"},
      {"specular mode 99", [](DispatchDesc& d, auto&) { d.specularMode = SpecularMode(99); }, "specularMode"},
      {"form 99", [](DispatchDesc& d, auto&) { d.form = OutputForm(99); }, "form"},
      {"encoding 99", [](DispatchDesc& d, auto&) { d.encoding = OutputEncoding(99); }, "encoding"},
      {"exposure 0",
       [](DispatchDesc& d, auto&) {
         d.encoding = OutputEncoding::TonemappedSrgb;
         d.exposure = 0.0f;
       },
       "exposure"},
      {"exposure NaN",
       [](DispatchDesc& d, auto&) {
         d.encoding = OutputEncoding::TonemappedSrgb;
         d.exposure = kNaN;
       },
       "exposure"},
      {"debugMapsOffset 100", [](DispatchDesc& d, auto&) { d.debugMapsOffset = 100; }, "debugMapsOffset"},
      {"depth layout GENERAL", [](DispatchDesc& d, auto&) { d.depthLayout = VK_IMAGE_LAYOUT_GENERAL; }, "depthLayout"},
      // The glossiness and distance terms (docs/passes.md).
      {"roughness without a context format",
       [view](DispatchDesc& d, auto&) {
         d.roughness = {view, VK_FORMAT_R8_UNORM, kW, kH};
       },
       "roughnessFormat"},
      {"first-person mask without a context format",
       [view](DispatchDesc& d, auto&) {
         d.firstPersonMask = {view, VK_FORMAT_R8_UNORM, kW, kH};
       },
       "firstPersonMaskFormat"},
      {"glossRoughness 0", [](DispatchDesc& d, auto&) { d.stereo.microdisparity.glossRoughness = 0.0f; },
       "glossRoughness"},
      {"glossRoughness negative", [](DispatchDesc& d, auto&) { d.stereo.microdisparity.glossRoughness = -0.3f; },
       "glossRoughness"},
      {"glossRoughness NaN", [](DispatchDesc& d, auto&) { d.stereo.microdisparity.glossRoughness = kNaN; },
       "glossRoughness"},
      {"glossFloor negative", [](DispatchDesc& d, auto&) { d.stereo.microdisparity.glossFloor = -0.01f; },
       "glossFloor"},
      {"glossFloor above 1", [](DispatchDesc& d, auto&) { d.stereo.microdisparity.glossFloor = 1.5f; }, "glossFloor"},
      {"glossFloor NaN", [](DispatchDesc& d, auto&) { d.stereo.microdisparity.glossFloor = kNaN; }, "glossFloor"},
      {"fadeDistance negative", [](DispatchDesc& d, auto&) { d.stereo.microdisparity.fadeDistance = -1.0f; },
       "fadeDistance"},
      {"fadeDistance NaN", [](DispatchDesc& d, auto&) { d.stereo.microdisparity.fadeDistance = kNaN; }, "fadeDistance"},
      {"fadeDistance Inf",
       [](DispatchDesc& d, auto&) {
         d.stereo.microdisparity.distanceFade = true;
         d.stereo.microdisparity.fadeDistance = kInf;
       },
       "fadeDistance"},
  };
  for (const DispatchCase& c : cases) {
    SCOPED_TRACE(c.name);
    DispatchDesc d = validDesc();
    std::vector<Constraint> storage;
    c.mutate(d, storage);
    msgs_.all.clear();
    EXPECT_EQ(validateDispatch(ctx_, d), Result::InvalidArgument);
    ASSERT_EQ(msgs_.all.size(), 1u) << "exactly one message per failed call";
    EXPECT_NE(msgs_.all[0].find(c.field), std::string::npos)
        << "message \"" << msgs_.all[0] << "\" should name " << c.field;
  }
}

TEST_F(Validation, InvalidRecordDispatchRecordsNothingAndTheContextStillWorks) {
  // Invalid descriptions recorded into a real command buffer: each returns InvalidArgument; the
  // command buffer, submitted, contains nothing the validation layer (with sync validation)
  // objects to. A recording with an unbound pipeline, pushed descriptors with a missing view, or
  // a dispatch beyond the images would be reported (and fail this test via GpuTest::TearDown).
  std::vector<Result> results;
  const double ms = device_->submitAndWait([&](VkCommandBuffer cmd) {
    DispatchDesc d = validDesc(cmd);
    d.outputs[0].view = VK_NULL_HANDLE;
    results.push_back(recordDispatch(ctx_, d));
    d = validDesc(cmd);
    d.supersample = 3;
    results.push_back(recordDispatch(ctx_, d));
    d = validDesc(cmd);
    d.stereo.microdisparity.constraintCount = kMaxConstraints + 1;
    results.push_back(recordDispatch(ctx_, d));
    d = validDesc(cmd);
    d.form = OutputForm(99);
    results.push_back(recordDispatch(ctx_, d));
    d = validDesc(cmd);
    d.projection[11] = 0.0f;  // not perspective
    results.push_back(recordDispatch(ctx_, d));
  });
  EXPECT_GE(ms, 0.0);
  for (Result r : results) EXPECT_EQ(r, Result::InvalidArgument);
  EXPECT_EQ(validateDispatch(nullptr, validDesc()), Result::InvalidArgument);
  EXPECT_EQ(recordDispatch(nullptr, validDesc()), Result::InvalidArgument);
  expectValidDispatchWorks();
  // The shared runner's context is unaffected too.
  float proj[16];
  projection(0.9f, 1.5f, proj);
  const cpu::Frame f = render(defaultScene(), 24, 16, proj);
  engine::GpuFrameResult out;
  std::string error;
  EXPECT_EQ(
      runner().run(f, defaultSettings(proj), OutputForm::StereoPair, OutputEncoding::Linear, 1.0f, false, out, error),
      Result::Success)
      << error;
}

struct ContextCase {
  const char* name;
  std::function<void(ContextDesc&)> mutate;
  Result expected;
  const char* field;
};

TEST_F(Validation, EveryInvalidContextArgumentIsRejectedAndNamed) {
  const std::vector<ContextCase> cases = {
      {"null device", [](ContextDesc& c) { c.device = VK_NULL_HANDLE; }, Result::InvalidArgument, "device"},
      {"null physical device", [](ContextDesc& c) { c.physicalDevice = VK_NULL_HANDLE; }, Result::InvalidArgument,
       "physicalDevice"},
      {"maxInputWidth 0", [](ContextDesc& c) { c.maxInputWidth = 0; }, Result::InvalidArgument, "maxInputWidth"},
      {"maxInputWidth 20000", [](ContextDesc& c) { c.maxInputWidth = 20000; }, Result::InvalidArgument,
       "maxInputWidth"},
      {"maxInputHeight 0", [](ContextDesc& c) { c.maxInputHeight = 0; }, Result::InvalidArgument, "maxInputHeight"},
      {"maxDisparityPx 0", [](ContextDesc& c) { c.maxDisparityPx = 0.0f; }, Result::InvalidArgument, "maxDisparityPx"},
      {"maxDisparityPx NaN", [](ContextDesc& c) { c.maxDisparityPx = kNaN; }, Result::InvalidArgument,
       "maxDisparityPx"},
      {"maxDisparityPx 513", [](ContextDesc& c) { c.maxDisparityPx = 513.0f; }, Result::InvalidArgument,
       "maxDisparityPx"},
      {"depth format R8", [](ContextDesc& c) { c.depthFormat = VK_FORMAT_R8_UNORM; }, Result::UnsupportedFormat,
       "depthFormat"},
      {"normal format for the wrong encoding",
       [](ContextDesc& c) {
         c.normalEncoding = NormalEncoding::Octahedral;
         c.normalFormat = VK_FORMAT_R32G32B32A32_SFLOAT;
       },
       Result::UnsupportedFormat, "normalFormat"},
      {"normal encoding 99", [](ContextDesc& c) { c.normalEncoding = NormalEncoding(99); }, Result::InvalidArgument,
       "normalEncoding"},
      {"colour format R8G8B8A8", [](ContextDesc& c) { c.colorFormat = VK_FORMAT_R8G8B8A8_UNORM; },
       Result::UnsupportedFormat, "colorFormat"},
      {"output format B8G8R8A8 sRGB", [](ContextDesc& c) { c.outputFormat = VK_FORMAT_B8G8R8A8_SRGB; },
       Result::UnsupportedFormat, "outputFormat"},
      {"roughness format R32", [](ContextDesc& c) { c.roughnessFormat = VK_FORMAT_R32_SFLOAT; },
       Result::UnsupportedFormat, "roughnessFormat"},
      {"depth output format D32 (not a storage format)",
       [](ContextDesc& c) { c.depthOutputFormat = VK_FORMAT_D32_SFLOAT; }, Result::UnsupportedFormat,
       "depthOutputFormat"},
      {"first-person mask format R8_UINT", [](ContextDesc& c) { c.firstPersonMaskFormat = VK_FORMAT_R8_UINT; },
       Result::UnsupportedFormat, "firstPersonMaskFormat"},
  };
  for (const ContextCase& c : cases) {
    SCOPED_TRACE(c.name);
    ContextDesc cd = baseContext();
    c.mutate(cd);
    msgs_.all.clear();
    Context* out = reinterpret_cast<Context*>(uintptr_t(0x1));
    EXPECT_EQ(createContext(cd, &out), c.expected);
    ASSERT_EQ(msgs_.all.size(), 1u);
    EXPECT_NE(msgs_.all[0].find(c.field), std::string::npos)
        << "message \"" << msgs_.all[0] << "\" should name " << c.field;
    if (out != reinterpret_cast<Context*>(uintptr_t(0x1)) && out != nullptr) {
      ADD_FAILURE() << "a failed createContext returned a context";
      destroyContext(out);
    }
  }
  EXPECT_EQ(createContext(baseContext(), nullptr), Result::InvalidArgument);
  EXPECT_STREQ(toString(Result::InvalidArgument), "InvalidArgument");
  EXPECT_STREQ(toString(Result::Success), "Success");
}

TEST_F(Validation, DocumentedFormatsCreateAndDispatchCleanly) {
  // Every documented output format must work with the shaders' storage-image declarations (a
  // declared format that differs from the image's is a validation error).
  int exercised = 0;
  for (VkFormat of : {VK_FORMAT_R16G16B16A16_SFLOAT, VK_FORMAT_R8G8B8A8_UNORM}) {
    ContextDesc cd = baseContext();
    cd.outputFormat = of;
    Context* c = nullptr;
    if (!engine::formatSupports(*device_, of, VK_FORMAT_FEATURE_STORAGE_IMAGE_BIT)) continue;
    ++exercised;
    ASSERT_EQ(createContext(cd, &c), Result::Success);
    engine::Image o[2];
    for (auto& im : o) im = engine::createImage(*device_, kW, kH, of, VK_IMAGE_USAGE_STORAGE_BIT);
    Result r = Result::VulkanError;
    device_->submitAndWait([&](VkCommandBuffer cmd) {
      for (engine::Image* im : {&depth_, &normal_, &diffuse_, &specular_}) {
        engine::imageBarrier(cmd, *im, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                             VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                             VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
      }
      for (auto& im : o) {
        engine::imageBarrier(cmd, im, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_2_NONE,
                             VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                             VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
      }
      DispatchDesc d = validDesc(cmd);
      d.outputs[0] = {o[0].view, of, kW, kH};
      d.outputs[1] = {o[1].view, of, kW, kH};
      r = recordDispatch(c, d);
    });
    EXPECT_EQ(r, Result::Success);
    vkDeviceWaitIdle(device_->device());
    for (auto& im : o) engine::destroyImage(*device_, im);
    destroyContext(c);
  }
  EXPECT_GT(exercised, 0) << "the device supports none of the documented output formats as storage images";
}

}  // namespace
}  // namespace luster::test
