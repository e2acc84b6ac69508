// ContextDesc::preparePixelsPerInvocation: `prepare` computes runs of 1, 2, 4 or 8 pixels of one row
// of its 8 x 8 tile per invocation (workgroups of 8 x 8/run), carrying the taps a pixel shares with
// its right neighbour. The layout changes only which invocation fetches a tap (a carried one is the
// same texel) and how a tile's disparity bounds, its first-person flag and the counters are reduced
// (min, max, sums and "any" are order-free), so every layout must give the same frame bit for bit:
// outputs, debug maps (weights, warp maps, sources, holes) and statistics. A wrong bound would change
// the exact mode's source choice, so the frames have depth edges inside tiles, an input size that
// is not a multiple of 8 (partial tiles) and, in one case, the first-person layer (its per-tile
// flag). Each layout also meets the GPU = CPU bars of test_gpu_vs_cpu.cpp against the CPU
// reference. Values outside 0, 1, 2, 4, 8 are refused.
#include "gpu_fixture.h"
#include "synthetic.h"

#include <cstring>
#include <string>
#include <vector>

namespace luster::test {
namespace {

struct LayoutCase {
  const char* name;
  DibrMode mode;
  SpecularMode specular;
  uint32_t supersample;
  bool firstPerson;
};

class PrepareLayout : public GpuTest, public ::testing::WithParamInterface<LayoutCase> {};

bool sameBits(const std::vector<cpu::Vec4>& a, const std::vector<cpu::Vec4>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(cpu::Vec4)) == 0;
}

TEST_P(PrepareLayout, EveryRunLengthGivesTheSameFrame) {
  const LayoutCase c = GetParam();
  // 101 x 69 output pixels: neither side a multiple of the 8-px tile.
  const uint32_t W = 101 * c.supersample, H = 69 * c.supersample;
  float proj[16];
  projection(0.9f, float(W) / float(H), proj);
  cpu::Frame frame = render(defaultScene(), W, H, proj);
  cpu::Settings s = defaultSettings(proj);
  s.mode = c.mode;
  s.specular = c.specular;
  s.supersample = c.supersample;
  s.stereo.interaxial = 0.3f;  // large, so that the tiles' disparity ranges matter
  if (c.firstPerson) {
    // A held object over a rectangle that is not tile-aligned, with its own rig.
    frame.firstPersonMask.assign(frame.depth.size(), 0.0f);
    for (uint32_t y = H / 2 + 3; y < H; ++y)
      for (uint32_t x = W / 2 + 5; x < W; ++x) frame.firstPersonMask[size_t(y) * W + x] = 1.0f;
    s.firstPerson.interaxial = 0.06f;
    s.firstPerson.zeroParallaxDistance = 0.4f;
  }
  cpu::Maps maps;
  cpu::StereoResult ref;
  const char* why = nullptr;
  ASSERT_TRUE(cpu::run(frame, s, maps, ref, &why)) << why;

  struct Run {
    engine::GpuFrameResult withMaps, plain;
  };
  std::vector<Run> frames;  // one per run length
  for (uint32_t run : {1u, 2u, 4u, 8u}) {
    std::string error;
    engine::FrameRunnerOptions options;
    options.preparePixelsPerInvocation = run;
    auto runner = engine::FrameRunner::create(*device_, 512, 512, 128.0f, error, options);
    ASSERT_TRUE(runner) << error;
    Run r;
    ASSERT_EQ(runner->run(frame, s, OutputForm::Layers, OutputEncoding::Linear, 1.0f, true, r.withMaps, error),
              Result::Success)
        << "run " << run << ": " << error;
    // Without debug maps: the pipelines a frame runs in production.
    ASSERT_EQ(runner->run(frame, s, OutputForm::Layers, OutputEncoding::Linear, 1.0f, false, r.plain, error),
              Result::Success)
        << "run " << run << ": " << error;
    expectLayersMatchCpu(r.withMaps, ref);
    EXPECT_EQ(r.withMaps.statistics.clampedDisparity, maps.clamped) << "run " << run;
    EXPECT_EQ(r.withMaps.statistics.nonFinite, maps.nonFinite) << "run " << run;
    frames.push_back(std::move(r));
  }
  if (c.mode == DibrMode::Exact) {  // (fast does not detect holes)
    ASSERT_GT(frames[0].withMaps.statistics.holesLeft + frames[0].withMaps.statistics.holesRight, 0u)
        << "the frame must have disocclusions, or the tile ranges are not exercised";
  }
  auto expectSame = [](const engine::GpuFrameResult& a, const engine::GpuFrameResult& b, const std::string& what) {
    ASSERT_EQ(a.outputs.size(), b.outputs.size()) << what;
    for (size_t i = 0; i < b.outputs.size(); ++i)
      EXPECT_TRUE(sameBits(a.outputs[i], b.outputs[i])) << what << ": output " << i;
    EXPECT_EQ(a.statistics.holesLeft, b.statistics.holesLeft) << what;
    EXPECT_EQ(a.statistics.holesRight, b.statistics.holesRight) << what;
    EXPECT_EQ(a.statistics.outOfRange, b.statistics.outOfRange) << what;
    EXPECT_EQ(a.statistics.clampedDisparity, b.statistics.clampedDisparity) << what;
    EXPECT_EQ(a.statistics.nonFinite, b.statistics.nonFinite) << what;
    ASSERT_EQ(a.debug.size(), b.debug.size()) << what;
    EXPECT_TRUE(a.debug.empty() || std::memcmp(a.debug.data(), b.debug.data(), a.debug.size() * sizeof(float)) == 0)
        << what << ": debug maps";
  };
  const uint32_t runLengths[4] = {1, 2, 4, 8};
  for (size_t k = 1; k < frames.size(); ++k) {
    const std::string what = "run " + std::to_string(runLengths[k]) + " against run 1";
    expectSame(frames[k].withMaps, frames[0].withMaps, what + ", debug maps on");
    expectSame(frames[k].plain, frames[0].plain, what + ", debug maps off");
  }
}

INSTANTIATE_TEST_SUITE_P(
    Modes, PrepareLayout,
    ::testing::Values(LayoutCase{"exact_micro_ss1", DibrMode::Exact, SpecularMode::Microdisparity, 1, false},
                      LayoutCase{"fast_onsurface_ss1", DibrMode::Fast, SpecularMode::OnSurface, 1, false},
                      LayoutCase{"exact_micro_ss2", DibrMode::Exact, SpecularMode::Microdisparity, 2, false},
                      LayoutCase{"exact_micro_first_person", DibrMode::Exact, SpecularMode::Microdisparity, 1, true}),
    [](const ::testing::TestParamInfo<LayoutCase>& i) { return std::string(i.param.name); });

class PrepareRunValidation : public GpuTest {};

TEST_F(PrepareRunValidation, RefusesRunLengthsThatDoNotDivideTheTile) {
  struct Messages {
    std::string last;
    static void callback(Result, const char* message, void* user) {
      static_cast<Messages*>(user)->last = message ? message : "";
    }
  } msgs;
  for (uint32_t run : {3u, 5u, 6u, 16u, 0xFFFFFFFFu}) {
    ContextDesc cd = engine::exactFloatContextDesc(*device_, 64, 64);
    cd.preparePixelsPerInvocation = run;
    cd.onMessage = &Messages::callback;
    cd.messageUser = &msgs;
    Context* ctx = nullptr;
    EXPECT_EQ(createContext(cd, &ctx), Result::InvalidArgument) << "run " << run;
    EXPECT_EQ(ctx, nullptr);
    EXPECT_NE(msgs.last.find("ContextDesc.preparePixelsPerInvocation"), std::string::npos) << msgs.last;
  }
}

}  // namespace
}  // namespace luster::test
