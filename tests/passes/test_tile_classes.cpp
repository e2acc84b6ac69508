// ContextDesc::tileClasses: in exact mode at s = 1 the tile pass sorts the output tiles into those
// whose disparity range spans less than the stretch limit in both eyes (no discontinuity anywhere
// their scan reads; with the first-person layer, none a first-person source reaches) and the rest,
// and reproject runs the smooth list with a pipeline that has no silhouette, hole-fill or mirror
// code. That pipeline must give those tiles exactly what the full scan gives them, so a frame with
// classes is bit for bit the frame without: outputs, debug maps (sources, holes) and statistics.
// The frames mix both classes (the test asserts it), include partial tiles and, in two cases, the
// first-person layer and a guard band; Statistics::smoothTiles must equal the count the CPU
// reference's tile ranges give. Frames the classes do not apply to (b = 0, a guard band that is not
// whole tiles, s = 2, fast mode) count no smooth tile and are unchanged too.
#include "gpu_fixture.h"
#include "synthetic.h"

#include <luster_shared.h>

#include <array>
#include <cstring>
#include <string>
#include <vector>

namespace luster::test {
namespace {

struct ClassCase {
  const char* name;
  DibrMode mode;
  SpecularMode specular;
  uint32_t supersample;
  bool firstPerson;
  uint32_t guardBand;
  float interaxial;
  bool classed;  ///< whether the frame runs with tile classes
};

class TileClasses : public GpuTest, public ::testing::WithParamInterface<ClassCase> {};

bool sameBits(const std::vector<cpu::Vec4>& a, const std::vector<cpu::Vec4>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(cpu::Vec4)) == 0;
}

// Output tiles of a classed frame that the CPU reference's ranges make smooth (tiles.comp's rule).
uint32_t cpuSmoothTiles(const cpu::Maps& maps, const cpu::TileRanges& t, uint32_t outWidth, uint32_t outHeight,
                        uint32_t guardBand, bool firstPersonLayer) {
  const uint32_t tile = shader::LUSTER_TILE, outTilesX = (outWidth + tile - 1) / tile;
  const uint32_t outTilesY = (outHeight + tile - 1) / tile, offset = guardBand / tile;
  const uint32_t tilesX = (maps.width + tile - 1) / tile;
  uint32_t n = 0;
  for (uint32_t ty = 0; ty < outTilesY; ++ty) {
    for (uint32_t ox = 0; ox < outTilesX; ++ox) {
      const std::array<float, 4>& r = t.range[size_t(ty) * tilesX + ox + offset];
      const bool spans = r[1] - r[0] < shader::LUSTER_STRETCH_LIMIT_PX && r[3] - r[2] < shader::LUSTER_STRETCH_LIMIT_PX;
      // With the layer, lo's lowest bit says whether a first-person source reaches the tile.
      const bool reach =
          firstPersonLayer && (shader::luster_is_first_person(r[0]) || shader::luster_is_first_person(r[2]));
      n += spans && !reach ? 1u : 0u;
    }
  }
  return n;
}

TEST_P(TileClasses, GiveTheSameFrameBitForBit) {
  const ClassCase c = GetParam();
  // 101 x 69 eye pixels: neither side a multiple of the 8-px tile.
  const uint32_t W = 101, H = 69;
  const uint32_t wi = c.supersample * (W + 2 * c.guardBand), hi = c.supersample * H;
  float proj[16];
  projection(0.9f, float(wi) / float(hi), proj);
  cpu::Frame frame = render(defaultScene(), wi, hi, proj);
  cpu::Settings s = defaultSettings(proj);
  s.mode = c.mode;
  s.specular = c.specular;
  s.supersample = c.supersample;
  s.guardBand = c.guardBand;
  s.stereo.interaxial = c.interaxial;
  if (c.firstPerson) {
    // A held object over a rectangle that is not tile-aligned, with its own rig.
    frame.firstPersonMask.assign(frame.depth.size(), 0.0f);
    for (uint32_t y = hi / 2 + 3; y < hi; ++y)
      for (uint32_t x = wi / 2 + 5; x < wi; ++x) frame.firstPersonMask[size_t(y) * wi + x] = 1.0f;
    s.firstPerson.interaxial = 0.06f;
    s.firstPerson.zeroParallaxDistance = 0.4f;
  }
  cpu::Maps maps;
  cpu::StereoResult ref;
  const char* why = nullptr;
  ASSERT_TRUE(cpu::run(frame, s, maps, ref, &why)) << why;

  engine::GpuFrameResult withMaps[2], plain[2];  // [0] without tile classes, [1] with
  for (int classes = 0; classes < 2; ++classes) {
    std::string error;
    engine::FrameRunnerOptions options;
    options.tileClasses = classes != 0;
    auto runner = engine::FrameRunner::create(*device_, 512, 512, 128.0f, error, options);
    ASSERT_TRUE(runner) << error;
    ASSERT_EQ(runner->run(frame, s, OutputForm::Layers, OutputEncoding::Linear, 1.0f, true, withMaps[classes], error),
              Result::Success)
        << error;
    // Without debug maps: the pipelines a frame runs in production.
    ASSERT_EQ(runner->run(frame, s, OutputForm::Layers, OutputEncoding::Linear, 1.0f, false, plain[classes], error),
              Result::Success)
        << error;
    expectLayersMatchCpu(withMaps[classes], ref);
  }
  const uint32_t tiles = ((W + 7) / 8) * ((H + 7) / 8);
  for (const engine::GpuFrameResult* r : {&withMaps[0], &plain[0]}) EXPECT_EQ(r->statistics.smoothTiles, 0u);
  if (c.classed) {
    cpu::TileRanges ranges;
    cpu::computeTileRanges(maps, ranges, c.firstPerson);
    const uint32_t expected = cpuSmoothTiles(maps, ranges, W, H, c.guardBand, c.firstPerson);
    // Both lists must run, or one pipeline is not exercised.
    ASSERT_GT(expected, 0u) << "no smooth tile in the frame";
    ASSERT_LT(expected, tiles) << "no tile with a discontinuity in reach";
    for (const engine::GpuFrameResult* r : {&withMaps[1], &plain[1]}) EXPECT_EQ(r->statistics.smoothTiles, expected);
    EXPECT_GT(withMaps[1].statistics.holesLeft + withMaps[1].statistics.holesRight, 0u)
        << "the frame must have disocclusions, or the edges list's fill is not exercised";
  } else {
    for (const engine::GpuFrameResult* r : {&withMaps[1], &plain[1]}) EXPECT_EQ(r->statistics.smoothTiles, 0u);
  }
  // Debug planes are input-sized; with a guard band reproject writes its planes (holes, sources)
  // only in the columns the eyes show, so only those columns are compared (the rest is whatever
  // each runner's buffer held).
  const uint32_t x0 = c.supersample * c.guardBand, x1 = wi - x0;
  auto sameDebug = [&](const std::vector<float>& a, const std::vector<float>& b) {
    if (a.size() != b.size()) return false;
    for (size_t row = 0; row < a.size() / wi; ++row)
      if (std::memcmp(&a[row * wi + x0], &b[row * wi + x0], (x1 - x0) * sizeof(float)) != 0) return false;
    return true;
  };
  auto expectSame = [&](const engine::GpuFrameResult& a, const engine::GpuFrameResult& b, const std::string& what) {
    ASSERT_EQ(a.outputs.size(), b.outputs.size()) << what;
    for (size_t i = 0; i < b.outputs.size(); ++i)
      EXPECT_TRUE(sameBits(a.outputs[i], b.outputs[i])) << what << ": output " << i;
    EXPECT_EQ(a.statistics.holesLeft, b.statistics.holesLeft) << what;
    EXPECT_EQ(a.statistics.holesRight, b.statistics.holesRight) << what;
    EXPECT_EQ(a.statistics.outOfRange, b.statistics.outOfRange) << what;
    EXPECT_EQ(a.statistics.clampedDisparity, b.statistics.clampedDisparity) << what;
    EXPECT_EQ(a.statistics.nonFinite, b.statistics.nonFinite) << what;
    ASSERT_EQ(a.debug.size(), b.debug.size()) << what;
    EXPECT_TRUE(sameDebug(a.debug, b.debug)) << what << ": debug maps";
  };
  expectSame(withMaps[1], withMaps[0], "tile classes against none, debug maps on");
  expectSame(plain[1], plain[0], "tile classes against none, debug maps off");
}

INSTANTIATE_TEST_SUITE_P(
    Frames, TileClasses,
    ::testing::Values(
        ClassCase{"exact_micro", DibrMode::Exact, SpecularMode::Microdisparity, 1, false, 0, 0.15f, true},
        ClassCase{"exact_on_surface", DibrMode::Exact, SpecularMode::OnSurface, 1, false, 0, 0.15f, true},
        ClassCase{"exact_micro_first_person", DibrMode::Exact, SpecularMode::Microdisparity, 1, true, 0, 0.15f, true},
        ClassCase{"exact_micro_guard_band_8", DibrMode::Exact, SpecularMode::Microdisparity, 1, false, 8, 0.15f, true},
        // Not classed: a guard band of part of a tile, s = 2, fast mode, b = 0.
        ClassCase{"exact_micro_guard_band_5", DibrMode::Exact, SpecularMode::Microdisparity, 1, false, 5, 0.15f,
                  false},
        ClassCase{"exact_micro_ss2", DibrMode::Exact, SpecularMode::Microdisparity, 2, false, 0, 0.15f, false},
        ClassCase{"fast_micro", DibrMode::Fast, SpecularMode::Microdisparity, 1, false, 0, 0.15f, false},
        ClassCase{"exact_micro_b0", DibrMode::Exact, SpecularMode::Microdisparity, 1, false, 0, 0.0f, false}),
    [](const ::testing::TestParamInfo<ClassCase>& i) { return std::string(i.param.name); });

}  // namespace
}  // namespace luster::test
