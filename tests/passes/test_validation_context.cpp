// Argument validation of createContext: every invalid argument returns InvalidArgument
// (UnsupportedFormat for formats) and the message callback names the field; every documented
// output format creates and dispatches cleanly.
#include "validation_fixture.h"

#include <functional>

namespace luster::test::validation {
namespace {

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
  for (VkFormat of : {VK_FORMAT_R16G16B16A16_SFLOAT, VK_FORMAT_R32G32B32A32_SFLOAT, VK_FORMAT_R8G8B8A8_UNORM,
                      VK_FORMAT_B10G11R11_UFLOAT_PACK32}) {
    ContextDesc cd = baseContext();
    cd.outputFormat = of;
    Context* c = nullptr;
    if (!engine::formatSupports(*device_, of, VK_FORMAT_FEATURE_STORAGE_IMAGE_BIT)) continue;
    // The shaders write their outputs without a format qualifier: a format that does not allow it
    // must be refused by name, not dispatched.
    VkFormatProperties3 props3{VK_STRUCTURE_TYPE_FORMAT_PROPERTIES_3};
    VkFormatProperties2 props2{VK_STRUCTURE_TYPE_FORMAT_PROPERTIES_2, &props3};
    vkGetPhysicalDeviceFormatProperties2(device_->physicalDevice(), of, &props2);
    if (!(props3.optimalTilingFeatures & VK_FORMAT_FEATURE_2_STORAGE_WRITE_WITHOUT_FORMAT_BIT)) {
      msgs_.all.clear();
      EXPECT_EQ(createContext(cd, &c), Result::UnsupportedFormat);
      ASSERT_FALSE(msgs_.all.empty());
      EXPECT_NE(msgs_.all.back().find("STORAGE_WRITE_WITHOUT_FORMAT"), std::string::npos) << msgs_.all.back();
      continue;
    }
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
}  // namespace luster::test::validation
