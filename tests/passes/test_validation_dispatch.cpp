// Argument validation of validateDispatch / recordDispatch: every invalid dispatch argument returns
// InvalidArgument, the message callback names the field, nothing is recorded, and the context still
// works afterwards.
#include "synthetic.h"
#include "validation_fixture.h"

#include <cstring>
#include <functional>

namespace luster::test::validation {
namespace {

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
      // A guard band needs inputs s * (W + 2 G) wide: these 32-wide inputs match 32-wide outputs only at G = 0.
      {"guard band with an input of the output's width", [](DispatchDesc& d, auto&) { d.guardBand = 4; }, "guardBand"},
      {"guard band above kMaxGuardBandPx", [](DispatchDesc& d, auto&) { d.guardBand = kMaxGuardBandPx + 1; },
       "kMaxGuardBandPx"},
      {"guard band input wider than the context",
       [](DispatchDesc& d, auto&) {
         d.guardBand = 20;  // 32 + 2 * 20 = 72 > the context's 64
         for (ImageRef* r : {&d.depth, &d.normal, &d.diffuse, &d.specular}) r->width = 72;
       },
       "maxInputWidth"},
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

}  // namespace
}  // namespace luster::test::validation
