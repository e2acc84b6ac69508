// The first-person layer (DispatchDesc::firstPersonMask / firstPerson, docs/passes.md): a marked
// near object lands at the disparity its own rig predicts and stays in front of the world, the
// world keeps its disparities, an absent mask changes nothing, and the GPU matches the reference.
#include "gpu_fixture.h"
#include "luster_shared.h"
#include "synthetic.h"

#include <cmath>
#include <cstring>

namespace luster::test {
namespace {

constexpr uint32_t kW = 128, kH = 64;
// The marked object: a fronto-parallel card over x in [kX0, kX1), y in [kY0, kY1) at kZObject,
// in front of a world plane at kZWorld.
constexpr int kX0 = 48, kX1 = 80, kY0 = 16, kY1 = 48;
constexpr float kZWorld = 1.5f, kZObject = 0.5f;

// A world rig whose disparities are large and positive at the plane (it is nearer than z_c), and a
// first-person rig with its own z_c behind the card (negative disparity): by disparity alone the
// world would be "in front" of the card, so only the layer rule keeps the card visible.
cpu::Settings layerSettings(const float proj[16]) {
  cpu::Settings s = defaultSettings(proj);
  s.stereo.interaxial = 0.3f;
  s.stereo.zeroParallaxDistance = 6.0f;
  s.firstPerson.interaxial = 0.06f;
  s.firstPerson.zeroParallaxDistance = 0.4f;
  return s;
}

// Disparity (left eye, input px) the documented formula predicts, in double.
double predicted(const float proj[16], double b, double zc, double z) {
  return double(proj[0]) * kW / 2.0 * b / 2.0 * (1.0 / z - 1.0 / zc);
}

cpu::Frame cardFrame(bool withMask) {
  cpu::Frame f = planarFrame(kW, kH, kZWorld);
  if (withMask) f.firstPersonMask.assign(f.depth.size(), 0.0f);
  for (int y = kY0; y < kY1; ++y) {
    for (int x = kX0; x < kX1; ++x) {
      f.depth[size_t(y) * kW + x] = 0.1f / kZObject;  // reversed-Z infinite, near 0.1 (projection())
      if (withMask) f.firstPersonMask[size_t(y) * kW + x] = 1.0f;
    }
  }
  return f;
}

// The source maps' expectations: inside the card's eye footprint every source is x - g d_fp, far
// from it x - g d_world (one row, both eyes); and the card keeps its width in each eye.
void expectCardLandsAtItsOwnDisparity(const float* sourceLeft, const float* sourceRight, const float proj[16],
                                      const cpu::Settings& s) {
  const double dFp = predicted(proj, s.firstPerson.interaxial, s.firstPerson.zeroParallaxDistance, kZObject);
  const double dWorld = predicted(proj, s.stereo.interaxial, s.stereo.zeroParallaxDistance, kZWorld);
  ASSERT_LT(dFp, -0.5);    // the card sits just behind the screen plane (its own z_c)
  ASSERT_GT(dWorld, 4.0);  // the world plane in front of it by disparity
  for (int y = kY0 + 2; y < kY1 - 2; ++y) {
    for (int g : {+1, -1}) {
      const float* src = (g > 0 ? sourceLeft : sourceRight) + size_t(y) * kW;
      // Eye positions of the card: sigma + g d_fp for sigma in [kX0, kX1 - 1]; a pixel of margin.
      const int lo = int(std::ceil(kX0 + g * dFp)) + 1, hi = int(std::floor(kX1 - 1 + g * dFp)) - 1;
      for (int x = lo; x <= hi; ++x) {
        // Float formulas against the double prediction: 1e-3 px is ~100 float ulps at 100 px.
        EXPECT_NEAR(src[x], x - g * dFp, 1e-3) << "card, eye " << g << " x " << x << " y " << y;
      }
      int onCard = 0;
      for (uint32_t x = 0; x < kW; ++x) onCard += src[x] >= float(kX0) - 0.5f && src[x] <= float(kX1) - 0.5f ? 1 : 0;
      EXPECT_NEAR(onCard, kX1 - kX0, 1) << "the card keeps its width in eye " << g << ", row " << y;
      for (int x : {10, 20, 30, 105, 115}) {
        EXPECT_NEAR(src[x], x - g * dWorld, 1e-3) << "world, eye " << g << " x " << x << " y " << y;
      }
    }
  }
}

TEST(FirstPersonReference, TheMarkedCardLandsAtItsOwnDisparityInFrontOfTheWorld) {
  float proj[16];
  projection(0.9f, float(kW) / float(kH), proj);
  const cpu::Settings s = layerSettings(proj);
  for (DibrMode mode : {DibrMode::Exact, DibrMode::Fast}) {
    SCOPED_TRACE(mode == DibrMode::Exact ? "exact" : "fast");
    cpu::Settings sm = s;
    sm.mode = mode;
    cpu::Maps maps;
    cpu::StereoResult res;
    const char* why = nullptr;
    ASSERT_TRUE(cpu::run(cardFrame(true), sm, maps, res, &why)) << why;
    if (mode == DibrMode::Exact) {
      expectCardLandsAtItsOwnDisparity(res.sourceLeft.data(), res.sourceRight.data(), proj, sm);
      continue;
    }
    // Fast samples four taps: it finds the card (first person in front) wherever a tap lands on it.
    const double dFp = predicted(proj, s.firstPerson.interaxial, s.firstPerson.zeroParallaxDistance, kZObject);
    const int y = (kY0 + kY1) / 2, x = (kX0 + kX1) / 2;
    EXPECT_NEAR(res.sourceLeft[size_t(y) * kW + x], x - dFp, 1e-3);
    EXPECT_NEAR(res.sourceRight[size_t(y) * kW + x], x + dFp, 1e-3);
  }
}

TEST(FirstPersonReference, TheWorldKeepsItsDisparitiesAndAnEmptyLayerChangesNothing) {
  float proj[16];
  projection(0.9f, float(kW) / float(kH), proj);
  const cpu::Settings s = layerSettings(proj);
  cpu::Maps with, without, empty;
  cpu::StereoResult rWith, rWithout, rEmpty;
  const char* why = nullptr;
  ASSERT_TRUE(cpu::run(cardFrame(true), s, with, rWith, &why)) << why;
  ASSERT_TRUE(cpu::run(cardFrame(false), s, without, rWithout, &why)) << why;
  cpu::Frame none = cardFrame(false);
  none.firstPersonMask.assign(none.depth.size(), 0.0f);  // the layer on, nothing marked
  ASSERT_TRUE(cpu::run(none, s, empty, rEmpty, &why)) << why;
  const double dFp = predicted(proj, s.firstPerson.interaxial, s.firstPerson.zeroParallaxDistance, kZObject);
  const double dCardAsWorld = predicted(proj, s.stereo.interaxial, s.stereo.zeroParallaxDistance, kZObject);
  for (int y = 0; y < int(kH); ++y) {
    for (int x = 0; x < int(kW); ++x) {
      const size_t i = size_t(y) * kW + x;
      const bool card = x >= kX0 && x < kX1 && y >= kY0 && y < kY1;
      // The layer bit moves a disparity by at most one ulp (luster_with_layer).
      const float ulp = std::nextafter(std::fabs(without.disparity[i]), 1e30f) - std::fabs(without.disparity[i]);
      if (card) {
        EXPECT_NEAR(with.disparity[i], dFp, 1e-4) << "card pixel " << x << "," << y;
        EXPECT_NEAR(without.disparity[i], dCardAsWorld, 1e-3) << "unmarked, the card pops out with the world rig";
        EXPECT_TRUE(shader::luster_is_first_person(with.disparity[i]));
      } else {
        EXPECT_LE(std::fabs(with.disparity[i] - without.disparity[i]), ulp) << "world pixel " << x << "," << y;
        EXPECT_FALSE(shader::luster_is_first_person(with.disparity[i]));
      }
      EXPECT_LE(std::fabs(empty.disparity[i] - without.disparity[i]), ulp);
      EXPECT_EQ(empty.w[i], without.w[i]);
    }
  }
  // An empty layer picks the same sources (to float precision) as no layer.
  size_t same = 0;
  for (size_t i = 0; i < rEmpty.sourceLeft.size(); ++i)
    same += std::fabs(rEmpty.sourceLeft[i] - rWithout.sourceLeft[i]) < 1e-4f ? 1 : 0;
  EXPECT_EQ(same, rEmpty.sourceLeft.size());
}

TEST(FirstPersonReference, TheShiftStopsAtTheLayersOutlineAndUsesItsOwnWb) {
  float proj[16];
  projection(0.9f, float(kW) / float(kH), proj);
  cpu::Settings s = layerSettings(proj);
  s.firstPerson.microdisparity.wb = 0.5f;
  cpu::Maps m;
  cpu::StereoResult r;
  const char* why = nullptr;
  ASSERT_TRUE(cpu::run(cardFrame(true), s, m, r, &why)) << why;
  const int y = (kY0 + kY1) / 2;
  EXPECT_FLOAT_EQ(m.w[size_t(y) * kW + (kX0 + kX1) / 2], 0.5f) << "the card: w = its own w_b (plane, w_c = w_e = 1)";
  EXPECT_FLOAT_EQ(m.w[size_t(y) * kW + 10], s.stereo.microdisparity.wb) << "the world keeps its own w_b";
  EXPECT_EQ(m.w[size_t(y) * kW + kX0], 0.0f) << "the card's first column: a layer edge";
  EXPECT_EQ(m.w[size_t(y) * kW + kX0 - 1], 0.0f) << "the world's column beside it";
}

TEST(FirstPersonReference, InvalidLayerSettingsAreRefused) {
  float proj[16];
  projection(0.9f, 2.0f, proj);
  const std::pair<const char*, void (*)(StereoParams&)> cases[] = {
      {"firstPerson.interaxial", [](StereoParams& p) { p.interaxial = std::nanf(""); }},
      {"firstPerson.interaxial", [](StereoParams& p) { p.interaxial = -0.01f; }},
      {"firstPerson.zeroParallaxDistance", [](StereoParams& p) { p.zeroParallaxDistance = 0.0f; }},
      {"firstPerson.zeroParallaxDistance", [](StereoParams& p) { p.zeroParallaxDistance = std::nanf(""); }},
      {"firstPerson.microdisparity.wb", [](StereoParams& p) { p.microdisparity.wb = -1.0f; }},
      {"firstPerson.microdisparity.fadeDistance", [](StereoParams& p) { p.microdisparity.fadeDistance = -1.0f; }},
  };
  for (const auto& [field, mutate] : cases) {
    cpu::Settings s = defaultSettings(proj);
    mutate(s.firstPerson);
    cpu::FrameConstants k;
    const char* why = nullptr;
    EXPECT_FALSE(cpu::deriveConstants(s, kW, k, &why)) << field;
    ASSERT_NE(why, nullptr);
    EXPECT_NE(std::string(why).find(field), std::string::npos) << why;
  }
}

class FirstPersonGpu : public GpuTest {};

TEST_F(FirstPersonGpu, TheCardLandsAtItsOwnDisparityOnTheGpu) {
  float proj[16];
  projection(0.9f, float(kW) / float(kH), proj);
  const cpu::Settings s = layerSettings(proj);
  engine::GpuFrameResult gpu;
  std::string error;
  ASSERT_EQ(runner().run(cardFrame(true), s, OutputForm::Layers, OutputEncoding::Linear, 1.0f, true, gpu, error),
            Result::Success)
      << error;
  expectCardLandsAtItsOwnDisparity(gpu.debug.data() + debugPlaneOffset(DebugPlane::SourceLeft, kW, kH),
                                   gpu.debug.data() + debugPlaneOffset(DebugPlane::SourceRight, kW, kH), proj, s);
}

TEST_F(FirstPersonGpu, MapsAndSourcesMatchTheReference) {
  for (uint32_t ss : {1u, 2u}) {
    for (DibrMode mode : {DibrMode::Exact, DibrMode::Fast, DibrMode::Search}) {
      SCOPED_TRACE("supersample " + std::to_string(ss) + " mode " + std::to_string(uint32_t(mode)));
      const uint32_t W = 96 * ss, H = 64 * ss;
      float proj[16];
      projection(0.9f, float(W) / float(H), proj);
      const SyntheticScene scene = defaultScene();
      cpu::Frame frame = render(scene, W, H, proj);
      // The near blue sphere (z = 3) is the first-person object, with its zero parallax on it.
      const std::vector<int> ids = objectIds(scene, W, H, proj);
      frame.firstPersonMask.assign(frame.depth.size(), 0.0f);
      size_t marked = 0;
      for (size_t i = 0; i < ids.size(); ++i) {
        frame.firstPersonMask[i] = ids[i] == 1 ? 1.0f : 0.0f;
        marked += ids[i] == 1 ? 1 : 0;
      }
      ASSERT_GT(marked, size_t(W) * H / 50);
      cpu::Settings s = defaultSettings(proj);
      s.supersample = ss;
      s.mode = mode;
      s.stereo.interaxial = 0.3f;
      s.firstPerson.interaxial = 0.1f;
      s.firstPerson.zeroParallaxDistance = 2.6f;
      s.firstPerson.microdisparity.wb = 0.75f;
      s.stereo.microdisparity.distanceFade = true;
      cpu::Maps maps;
      cpu::StereoResult ref;
      engine::GpuFrameResult gpu;
      runCpuAndGpu(frame, s, maps, ref, gpu);
      if (HasFatalFailure()) return;
      const size_t n = size_t(W) * H;
      expectDebugPlanesMatch(
          gpu,
          {{DebugPlane::W, &maps.w}, {DebugPlane::WbarLeft, &maps.wbarLeft}, {DebugPlane::WbarRight, &maps.wbarRight}},
          W, H, 1e-4f);
      // Source choice: the same source (to 1e-3 px) on >= 99.9 % of eye samples, as the other
      // GPU = CPU tests require (a tie between two segments can fall either way in float).
      size_t agree = 0;
      const float* gl = gpu.debug.data() + debugPlaneOffset(DebugPlane::SourceLeft, W, H);
      const float* gr = gpu.debug.data() + debugPlaneOffset(DebugPlane::SourceRight, W, H);
      for (size_t i = 0; i < n; ++i) {
        agree += std::fabs(gl[i] - ref.sourceLeft[i]) < 1e-3f ? 1 : 0;
        agree += std::fabs(gr[i] - ref.sourceRight[i]) < 1e-3f ? 1 : 0;
      }
      EXPECT_GE(double(agree), 0.999 * double(2 * n));
      EXPECT_GE(psnrSrgb(gpu.outputs[0], ref.diffuseLeft), 50.0);
      EXPECT_GE(psnrSrgb(gpu.outputs[3], ref.specularRight), 50.0);
    }
  }
}

TEST_F(FirstPersonGpu, AnAbsentMaskNeverReadsTheLayersRig) {
  // Without a mask the dispatch runs the pipelines without the layer: the layer's rig is not read
  // (two very different rigs give the same bits), and the result is the reference's without it.
  float proj[16];
  projection(0.9f, 1.5f, proj);
  const cpu::Frame frame = render(defaultScene(), 96, 64, proj);
  cpu::Settings s = defaultSettings(proj);
  s.stereo.interaxial = 0.3f;
  cpu::Settings other = s;
  other.firstPerson.interaxial = 0.5f;
  other.firstPerson.zeroParallaxDistance = 0.2f;
  other.firstPerson.microdisparity.wb = 3.0f;
  engine::GpuFrameResult a, b;
  std::string error;
  ASSERT_EQ(runner().run(frame, s, OutputForm::Layers, OutputEncoding::Linear, 1.0f, true, a, error), Result::Success)
      << error;
  ASSERT_EQ(runner().run(frame, other, OutputForm::Layers, OutputEncoding::Linear, 1.0f, true, b, error),
            Result::Success)
      << error;
  ASSERT_EQ(a.debug.size(), b.debug.size());
  EXPECT_EQ(std::memcmp(a.debug.data(), b.debug.data(), a.debug.size() * sizeof(float)), 0);
  for (size_t k = 0; k < a.outputs.size(); ++k)
    EXPECT_EQ(std::memcmp(a.outputs[k].data(), b.outputs[k].data(), a.outputs[k].size() * sizeof(cpu::Vec4)), 0);
  // The reference without a mask stores the plain formula's disparity (no layer bit touched).
  cpu::Maps maps;
  cpu::StereoResult ref;
  const char* why = nullptr;
  ASSERT_TRUE(cpu::run(frame, s, maps, ref, &why)) << why;
  cpu::FrameConstants k;
  ASSERT_TRUE(cpu::deriveConstants(s, frame.width, k, &why)) << why;
  for (size_t i = 0; i < maps.disparity.size(); ++i) {
    const float q = std::max(std::min(std::max(frame.depth[i], 0.0f), 1.0f) * k.qScale + k.qBias, 0.0f);
    const float d = std::min(std::max(k.dispScale * (q - k.qZeroParallax), -k.maxDisparity), k.maxDisparity);
    ASSERT_EQ(std::memcmp(&maps.disparity[i], &d, 4), 0) << "pixel " << i;
  }
  size_t agree = 0;
  const float* gl = a.debug.data() + debugPlaneOffset(DebugPlane::SourceLeft, 96, 64);
  for (size_t i = 0; i < ref.sourceLeft.size(); ++i) agree += std::fabs(gl[i] - ref.sourceLeft[i]) < 1e-3f ? 1 : 0;
  EXPECT_GE(double(agree), 0.999 * double(ref.sourceLeft.size()));
}

TEST_F(FirstPersonGpu, InvalidLayerArgumentsAreRejectedAndNamed) {
  struct Messages {
    std::string last;
    static void callback(Result, const char* m, void* user) { static_cast<Messages*>(user)->last = m; }
  } msgs;
  ContextDesc cd = engine::exactFloatContextDesc(*device_, 64, 64);
  cd.firstPersonMaskFormat = VK_FORMAT_R8_UNORM;
  cd.onMessage = &Messages::callback;
  cd.messageUser = &msgs;
  Context* ctx = nullptr;
  ASSERT_EQ(createContext(cd, &ctx), Result::Success) << msgs.last;
  // validateDispatch checks handles for null only: stand-in views are enough (nothing is recorded).
  const VkImageView v = reinterpret_cast<VkImageView>(uintptr_t(0x10));
  DispatchDesc good;
  good.commandBuffer = reinterpret_cast<VkCommandBuffer>(uintptr_t(1));
  good.depth = {v, VK_FORMAT_R32_SFLOAT, 64, 32};
  good.normal = good.diffuse = good.specular = {v, VK_FORMAT_R32G32B32A32_SFLOAT, 64, 32};
  good.outputs[0] = good.outputs[1] = {v, VK_FORMAT_R32G32B32A32_SFLOAT, 64, 32};
  good.firstPersonMask = {v, VK_FORMAT_R8_UNORM, 64, 32};
  projection(0.9f, 2.0f, good.projection);
  EXPECT_EQ(validateDispatch(ctx, good), Result::Success) << msgs.last;
  const std::pair<const char*, void (*)(DispatchDesc&)> cases[] = {
      {"firstPersonMask.format", [](DispatchDesc& d) { d.firstPersonMask.format = VK_FORMAT_R16_SFLOAT; }},
      {"firstPersonMask is 32x32", [](DispatchDesc& d) { d.firstPersonMask.width = 32; }},
      {"firstPerson.interaxial", [](DispatchDesc& d) { d.firstPerson.interaxial = std::nanf(""); }},
      {"firstPerson.interaxial", [](DispatchDesc& d) { d.firstPerson.interaxial = -1.0f; }},
      {"firstPerson.zeroParallaxDistance", [](DispatchDesc& d) { d.firstPerson.zeroParallaxDistance = -0.5f; }},
      {"firstPerson.zeroParallaxDistance", [](DispatchDesc& d) { d.firstPerson.zeroParallaxDistance = std::nanf(""); }},
      {"firstPerson.microdisparity.wb", [](DispatchDesc& d) { d.firstPerson.microdisparity.wb = std::nanf(""); }},
  };
  for (const auto& [field, mutate] : cases) {
    DispatchDesc d = good;
    mutate(d);
    msgs.last.clear();
    EXPECT_EQ(validateDispatch(ctx, d), Result::InvalidArgument) << field;
    EXPECT_NE(msgs.last.find(field), std::string::npos) << "message \"" << msgs.last << "\" should name " << field;
  }
  // Without the mask the layer's rig is not read, so even an invalid one is no error.
  DispatchDesc noMask = good;
  noMask.firstPersonMask = {};
  noMask.firstPerson.interaxial = std::nanf("");
  EXPECT_EQ(validateDispatch(ctx, noMask), Result::Success) << msgs.last;
  destroyContext(ctx);
}

}  // namespace
}  // namespace luster::test
