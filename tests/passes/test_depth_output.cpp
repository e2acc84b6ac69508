// The optional per-eye depth output (ContextDesc::depthOutputFormat, DispatchDesc::depthOutputs):
//   * the CPU reference's properties: a plane keeps its own depth in both eyes, holes take the
//     background depth the fill chose, supersampled pixels hold the nearest of their samples;
//   * GPU = CPU: the value is a copied input depth, so it is compared for EXACT equality. The only
//     allowed difference is where the source choice itself differs (a tie at a segment end flipped
//     by fp32 rounding order, tests/passes/test_gpu_vs_cpu.cpp): every mismatched output pixel must
//     have a sample whose GPU source differs from the CPU's, and mismatches stay below 0.1 %;
//   * validation: missing, mis-sized, wrongly formatted and undeclared depth outputs are refused.
#include "gpu_fixture.h"
#include "synthetic.h"

#include <cmath>

namespace luster::test {
namespace {

// The synthetic frame in the Standard convention: depth' = 1 - depth for the standard infinite
// projection (m[2][2] = -1, m[3][2] = -znear), the same scene seen by the same camera.
void toStandard(cpu::Frame& f, cpu::Settings& s) {
  for (float& z : f.depth) z = 1.0f - z;
  s.projection[10] = -1.0f;
  s.projection[14] = -0.1f;
  s.depthConvention = DepthConvention::Standard;
}

bool nearer(DepthConvention c, float a, float b) { return c == DepthConvention::ReversedZ ? a > b : a < b; }

TEST(DepthOutputReference, PlaneKeepsItsDepthAndHolesTakeTheBackground) {
  const uint32_t W = 96, H = 64;
  float proj[16];
  projection(0.9f, float(W) / float(H), proj);
  {
    // A fronto-parallel plane: every eye sample shows the plane, at the plane's own depth.
    const cpu::Frame plane = planarFrame(W, H, 4.0f);
    cpu::Settings s = defaultSettings(proj);
    s.stereo.interaxial = 0.3f;
    cpu::Maps maps;
    cpu::StereoResult res;
    const char* why = nullptr;
    ASSERT_TRUE(cpu::run(plane, s, maps, res, &why)) << why;
    for (size_t i = 0; i < res.depthLeft.size(); ++i) {
      ASSERT_EQ(res.depthLeft[i], plane.depth[0]) << "left pixel " << i;
      ASSERT_EQ(res.depthRight[i], plane.depth[0]) << "right pixel " << i;
    }
  }
  // Spheres before a wall: a hole (disocclusion) shows the background, so its depth must be one of
  // the row's background (floor, wall) input depths, never a sphere's.
  const cpu::Frame frame = render(defaultScene(), W, H, proj);
  const std::vector<int> ids = objectIds(defaultScene(), W, H, proj);
  cpu::Settings s = defaultSettings(proj);
  s.stereo.interaxial = 0.3f;
  cpu::Maps maps;
  cpu::StereoResult res;
  const char* why = nullptr;
  ASSERT_TRUE(cpu::run(frame, s, maps, res, &why)) << why;
  size_t holes = 0;
  for (int e = 0; e < 2; ++e) {
    const std::vector<float>& hole = e == 0 ? res.holeLeft : res.holeRight;
    const std::vector<float>& depth = e == 0 ? res.depthLeft : res.depthRight;
    for (uint32_t y = 0; y < H; ++y) {
      for (uint32_t x = 0; x < W; ++x) {
        if (hole[size_t(y) * W + x] == 0.0f) continue;
        ++holes;
        bool background = false;
        for (uint32_t u = 0; u < W && !background; ++u) {
          const size_t i = size_t(y) * W + u;
          background = ids[i] >= kFloorId && frame.depth[i] == depth[size_t(y) * W + x];
        }
        EXPECT_TRUE(background) << (e == 0 ? "left" : "right") << " hole at " << x << "," << y << " has depth "
                                << depth[size_t(y) * W + x] << ", not a background depth of its row";
      }
    }
  }
  EXPECT_GT(holes, 50u) << "the scene should have disocclusions at this interaxial";
}

TEST(DepthOutputReference, SupersampledPixelsHoldTheNearestSample) {
  // b = 0: every sample's source is itself, so the 2x2 pixel must hold the nearest input depth of
  // its block, in each convention.
  const uint32_t W = 64, H = 48;
  float proj[16];
  projection(0.9f, float(W) / float(H), proj);
  for (DepthConvention conv : {DepthConvention::ReversedZ, DepthConvention::Standard}) {
    cpu::Frame frame = render(defaultScene(), W, H, proj);
    cpu::Settings s = defaultSettings(proj);
    if (conv == DepthConvention::Standard) toStandard(frame, s);
    s.stereo.interaxial = 0.0f;
    s.supersample = 2;
    cpu::Maps maps;
    cpu::StereoResult res;
    const char* why = nullptr;
    ASSERT_TRUE(cpu::run(frame, s, maps, res, &why)) << why;
    size_t mixed = 0;
    for (uint32_t y = 0; y < H / 2; ++y) {
      for (uint32_t x = 0; x < W / 2; ++x) {
        float best = frame.depth[size_t(2 * y) * W + 2 * x];
        bool differ = false;
        for (uint32_t j = 0; j < 2; ++j) {
          for (uint32_t i = 0; i < 2; ++i) {
            const float z = frame.depth[size_t(2 * y + j) * W + 2 * x + i];
            differ = differ || z != best;
            if (nearer(conv, z, best)) best = z;
          }
        }
        mixed += differ ? 1 : 0;
        ASSERT_EQ(res.depthLeft[size_t(y) * (W / 2) + x], best) << x << "," << y;
        ASSERT_EQ(res.depthRight[size_t(y) * (W / 2) + x], best) << x << "," << y;
      }
    }
    EXPECT_GT(mixed, 100u);  // the check is not trivial: most blocks hold several depths
  }
}

struct Case {
  DibrMode mode;
  uint32_t supersample;
  float interaxial;
  DepthConvention convention;
  const char* name;
};

class DepthOutputGpuVsCpu : public GpuTest, public ::testing::WithParamInterface<Case> {};

TEST_P(DepthOutputGpuVsCpu, DepthIsTheCpuReferencesCopiedValue) {
  const Case c = GetParam();
  std::string error;
  engine::FrameRunnerOptions options;
  options.depthOutputs = true;
  std::unique_ptr<engine::FrameRunner> runner = engine::FrameRunner::create(*device_, 384, 256, 128.0f, error, options);
  ASSERT_TRUE(runner) << error;
  const uint32_t W = 96 * c.supersample, H = 64 * c.supersample;
  float proj[16];
  projection(0.9f, float(W) / float(H), proj);
  cpu::Frame frame = render(defaultScene(), W, H, proj);
  cpu::Settings s = defaultSettings(proj);
  if (c.convention == DepthConvention::Standard) toStandard(frame, s);
  s.mode = c.mode;
  s.supersample = c.supersample;
  s.stereo.interaxial = c.interaxial;
  cpu::Maps maps;
  cpu::StereoResult ref;
  const char* why = nullptr;
  ASSERT_TRUE(cpu::run(frame, s, maps, ref, &why)) << why;
  engine::GpuFrameResult gpu;
  ASSERT_EQ(runner->run(frame, s, OutputForm::StereoPair, OutputEncoding::Linear, 1.0f, true, gpu, error),
            Result::Success)
      << error;
  ASSERT_EQ(gpu.depthLeft.size(), ref.depthLeft.size());
  const size_t n = size_t(W) * H, wo = W / c.supersample, ss = c.supersample;
  for (int e = 0; e < 2; ++e) {
    const std::vector<float>& g = e == 0 ? gpu.depthLeft : gpu.depthRight;
    const std::vector<float>& r = e == 0 ? ref.depthLeft : ref.depthRight;
    const float* gpuSource = gpu.debug.data() + size_t(e == 0 ? DebugPlane::SourceLeft : DebugPlane::SourceRight) * n;
    const std::vector<float>& cpuSource = e == 0 ? ref.sourceLeft : ref.sourceRight;
    size_t differ = 0;
    for (size_t o = 0; o < g.size(); ++o) {
      if (g[o] == r[o]) continue;
      ++differ;
      bool flipped = false;  // some sample of the pixel chose another source on the GPU
      for (size_t j = 0; j < ss; ++j) {
        for (size_t i = 0; i < ss; ++i) {
          const size_t at = ((o / wo) * ss + j) * W + (o % wo) * ss + i;
          flipped = flipped || std::fabs(gpuSource[at] - cpuSource[at]) > 1e-3f;
        }
      }
      EXPECT_TRUE(flipped) << (e == 0 ? "left" : "right") << " depth differs at " << o % wo << "," << o / wo << " (gpu "
                           << g[o] << ", cpu " << r[o] << ") with the same sources";
    }
    EXPECT_LE(double(differ), 1e-3 * double(g.size())) << (e == 0 ? "left" : "right") << ": " << differ;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Modes, DepthOutputGpuVsCpu,
    ::testing::Values(Case{DibrMode::Exact, 1, 0.3f, DepthConvention::ReversedZ, "exact_ss1"},
                      Case{DibrMode::Exact, 2, 0.3f, DepthConvention::ReversedZ, "exact_ss2"},
                      Case{DibrMode::Exact, 4, 0.3f, DepthConvention::ReversedZ, "exact_ss4"},
                      Case{DibrMode::Exact, 2, 0.3f, DepthConvention::Standard, "exact_ss2_standard"},
                      Case{DibrMode::Fast, 1, 0.3f, DepthConvention::ReversedZ, "fast_ss1"},
                      Case{DibrMode::Search, 1, 0.3f, DepthConvention::ReversedZ, "search_ss1"},
                      Case{DibrMode::Exact, 2, 0.0f, DepthConvention::ReversedZ, "identity_ss2"},
                      Case{DibrMode::CopyFloor, 1, 0.3f, DepthConvention::ReversedZ, "copy_floor_ss1"}),
    [](const ::testing::TestParamInfo<Case>& i) { return std::string(i.param.name); });

class DepthOutputValidation : public GpuTest {
 protected:
  static constexpr uint32_t kW = 32, kH = 32;
  static void callback(Result, const char* message, void* user) { *static_cast<std::string*>(user) = message; }
  ContextDesc contextDesc(VkFormat depthOutput) {
    ContextDesc cd = engine::exactFloatContextDesc(*device_, 64, 64);
    cd.depthOutputFormat = depthOutput;
    variants_[1].form = OutputForm::SideBySide;
    cd.variants = variants_;
    cd.variantCount = 2;
    cd.onMessage = &callback;
    cd.messageUser = &message_;
    return cd;
  }
  // Views are only compared with VK_NULL_HANDLE by validateDispatch: a dummy handle suffices.
  static DispatchDesc desc() {
    const VkImageView v = reinterpret_cast<VkImageView>(uintptr_t(16));
    DispatchDesc d;
    d.commandBuffer = reinterpret_cast<VkCommandBuffer>(uintptr_t(1));
    d.depth = {v, VK_FORMAT_R32_SFLOAT, kW, kH};
    for (ImageRef* r : {&d.normal, &d.diffuse, &d.specular}) *r = {v, VK_FORMAT_R32G32B32A32_SFLOAT, kW, kH};
    d.outputs[0] = d.outputs[1] = {v, VK_FORMAT_R32G32B32A32_SFLOAT, kW, kH};
    projection(0.9f, 1.0f, d.projection);
    return d;
  }
  std::string message_;
  VariantDesc variants_[2];
};

TEST_F(DepthOutputValidation, WrongDepthOutputsAreRefusedAndNamed) {
  Context* declared = nullptr;
  Context* undeclared = nullptr;
  ASSERT_EQ(createContext(contextDesc(VK_FORMAT_R32_SFLOAT), &declared), Result::Success) << message_;
  ASSERT_EQ(createContext(contextDesc(VK_FORMAT_UNDEFINED), &undeclared), Result::Success) << message_;
  const VkImageView v = reinterpret_cast<VkImageView>(uintptr_t(32));
  DispatchDesc ok = desc();
  ok.depthOutputs[0] = ok.depthOutputs[1] = {v, VK_FORMAT_R32_SFLOAT, kW, kH};
  EXPECT_EQ(validateDispatch(declared, ok), Result::Success) << message_;
  EXPECT_EQ(validateDispatch(undeclared, desc()), Result::Success) << message_;
  // The extent is W x H per eye for every form, also side-by-side (whose colour output is 2W x H).
  DispatchDesc sbs = ok;
  sbs.form = OutputForm::SideBySide;
  sbs.outputs[0].width = 2 * kW;
  EXPECT_EQ(validateDispatch(declared, sbs), Result::Success) << message_;

  struct Bad {
    const char* name;
    void (*mutate)(DispatchDesc&);
    const char* field;
  };
  const Bad bad[] = {
      {"missing right", [](DispatchDesc& d) { d.depthOutputs[1].view = VK_NULL_HANDLE; }, "depthOutputs[1]"},
      {"missing both", [](DispatchDesc& d) { d.depthOutputs[0].view = d.depthOutputs[1].view = VK_NULL_HANDLE; },
       "depthOutputs[0]"},
      {"wrong format", [](DispatchDesc& d) { d.depthOutputs[0].format = VK_FORMAT_D32_SFLOAT; },
       "depthOutputs[0] (left).format"},
      {"wrong width", [](DispatchDesc& d) { d.depthOutputs[1].width = 2 * kW; }, "depthOutputs[1]"},
      {"wrong height (input size with ss 2)",
       [](DispatchDesc& d) {
         d.supersample = 2;
         d.outputs[0].width = d.outputs[1].width = kW / 2;
         d.outputs[0].height = d.outputs[1].height = kH / 2;
         d.depthOutputs[0].width = d.depthOutputs[1].width = kW / 2;
       },
       "depthOutputs[0]"},
  };
  for (const Bad& b : bad) {
    SCOPED_TRACE(b.name);
    DispatchDesc d = ok;
    b.mutate(d);
    message_.clear();
    EXPECT_EQ(validateDispatch(declared, d), Result::InvalidArgument);
    EXPECT_NE(message_.find(b.field), std::string::npos) << "message \"" << message_ << "\" should name " << b.field;
  }
  message_.clear();
  EXPECT_EQ(validateDispatch(undeclared, ok), Result::InvalidArgument);
  EXPECT_NE(message_.find("depthOutputFormat"), std::string::npos) << message_;

  Context* refused = reinterpret_cast<Context*>(uintptr_t(0x1));
  message_.clear();
  EXPECT_EQ(createContext(contextDesc(VK_FORMAT_D32_SFLOAT), &refused), Result::UnsupportedFormat);
  EXPECT_NE(message_.find("depthOutputFormat"), std::string::npos) << message_;
  EXPECT_TRUE(refused == nullptr || refused == reinterpret_cast<Context*>(uintptr_t(0x1)));
  destroyContext(declared);
  destroyContext(undeclared);
}

}  // namespace
}  // namespace luster::test
