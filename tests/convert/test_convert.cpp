// luster-convert in-process tests: option parsing, known-answer conversions (a fronto-parallel
// plane shifts by the requested disparity; a highlight moves by w_b against its surface), the
// round trip layers -> files -> convert against the direct library run, and GPU against --cpu.
// GPU tests use the shared validated device fixture (tests/support: validation + synchronization
// validation on, requireValidation; TearDown fails the test on any validation error).
#include "convert.h"
#include "convert_test_util.h"
#include "example.h"
#include "inputs.h"
#include "options.h"
#include "stereo/frame_runner.h"
#include "synthetic.h"
#include "validated_device.h"
#include "worst_diff.h"

#include <algorithm>
#include <cmath>

namespace luster::test {
namespace {

using convert::Options;

Options parse(const std::vector<std::string>& args) {
  Options o;
  std::string err;
  EXPECT_TRUE(convert::parseOptions(args, o, err)) << err;
  return o;
}

TEST(ConvertOptions, DefaultsAndRequiredFlags) {
  const Options o = parse(
      {"--diffuse", "d.png", "--specular", "s.png", "--depth", "z.png", "--near", "1", "--far", "5", "--out", "o"});
  EXPECT_EQ(o.depthKind, convert::DepthKind::Linear);
  EXPECT_EQ(o.mode, DibrMode::Exact);
  EXPECT_FLOAT_EQ(o.wb, 1.5f);
  EXPECT_FLOAT_EQ(o.cmax, 0.03f);
  EXPECT_FLOAT_EQ(o.hfovDeg, 60.0f);
  EXPECT_FALSE(o.cpu);
  EXPECT_FALSE(o.maxDisparity.has_value());
  Options h;
  std::string err;
  ASSERT_TRUE(convert::parseOptions({"--help"}, h, err));
  EXPECT_TRUE(h.help);
  EXPECT_NE(convert::usage().find("--max-disparity"), std::string::npos);
}

TEST(ConvertOptions, RejectsBadCombinations) {
  const std::vector<std::string> base = {"--diffuse", "d", "--specular", "s", "--depth", "z", "--out", "o"};
  struct Case {
    std::vector<std::string> extra;
    const char* message;
  } cases[] = {
      {{"--near", "1", "--far", "2", "--max-disparity", "4", "--interaxial", "0.1"}, "alternatives"},
      {{"--depth-kind", "disparity", "--near", "1"}, "no meaning with --depth-kind disparity"},
      {{"--near", "1", "--far", "2", "--steps", "4"}, "--steps applies only to --mode search"},
      {{"--near", "1", "--far", "2", "--mode", "search", "--steps", "65"}, "--steps must be in 1..64"},
      {{"--near", "1", "--far", "2", "--hfov", "180"}, "--hfov must be in (0, 180)"},
      {{"--near", "1", "--far", "2", "--exposure", "0"}, "--exposure must be > 0"},
      {{"--near", "1", "--far", "2", "--edge-threshold", "-1"}, "--edge-threshold must be > 0"},
      {{"--near", "1", "--far", "2", "--wb", "nan"}, "--wb needs a finite number"},
      {{"--near", "1", "--far", "2", "--wb", "1x"}, "--wb needs a finite number"},
      {{"--near", "1"}, "missing required flag --far"},
      {{"--near", "1", "--far", "2", "--batch", "l.txt"}, "--batch cannot be combined"},
  };
  for (const Case& c : cases) {
    std::vector<std::string> args = base;
    args.insert(args.end(), c.extra.begin(), c.extra.end());
    Options o;
    std::string err;
    EXPECT_FALSE(convert::parseOptions(args, o, err)) << c.message;
    EXPECT_NE(err.find(c.message), std::string::npos) << "got: " << err;
  }
}

// ---- known answers ----------------------------------------------------------------------------

constexpr uint32_t kW = 64, kH = 32;

/// x of the first rising crossing of 0.5 in channel c of row y (pixel centres at +0.5).
double risingEdge(const std::vector<cpu::Vec4>& img, uint32_t y, size_t c) {
  for (uint32_t x = 0; x + 1 < kW; ++x) {
    const float a = img[size_t(y) * kW + x][c], b = img[size_t(y) * kW + x + 1][c];
    if (a < 0.5f && b >= 0.5f) return x + 0.5 + (0.5 - a) / (b - a);
  }
  return -1.0;
}

/// Intensity-weighted centroid x of channel c over rows [y0, y1) and columns [x0, x1).
double centroidX(const std::vector<cpu::Vec4>& img, size_t c, uint32_t x0, uint32_t x1, uint32_t y0, uint32_t y1) {
  double sw = 0, sx = 0;
  for (uint32_t y = y0; y < y1; ++y)
    for (uint32_t x = x0; x < x1; ++x) {
      const double v = img[size_t(y) * kW + x][c];
      sw += v;
      sx += v * (x + 0.5);
    }
  return sw > 0 ? sx / sw : -1.0;
}

/// A fronto-parallel plane: linear depth 0.5 with near 1, far 3 (z = 2), zero parallax at 4.
/// Diffuse: a dark/bright vertical edge at x = 32 (red) and a red dot at (24, 16); specular: a
/// green dot at the same place. Written as EXR (colours) and 16-bit PNG (depth).
std::vector<std::string> writePlaneScene(const std::string& dir) {
  std::vector<float> diffuse(size_t(kW) * kH * 3, 0.0f), specular(size_t(kW) * kH * 3, 0.0f);
  for (uint32_t y = 0; y < kH; ++y)
    for (uint32_t x = 0; x < kW; ++x) {
      const size_t i = size_t(y) * kW + x;
      const double r2 = (x + 0.5 - 24.0) * (x + 0.5 - 24.0) + (y + 0.5 - 16.0) * (y + 0.5 - 16.0);
      const float dot = float(std::exp(-r2 / (2.0 * 1.5 * 1.5)));
      diffuse[i * 3 + 0] = y < 8 ? (x < 32 ? 0.1f : 0.9f) : 0.0f;  // edge rows 0..7
      diffuse[i * 3 + 1] = y >= 8 ? dot : 0.0f;                    // diffuse dot in green
      specular[i * 3 + 2] = y >= 8 ? dot : 0.0f;                   // specular dot in blue
    }
  writeExrOrDie(dir + "/diffuse.exr", kW, kH, 3, diffuse);
  writeExrOrDie(dir + "/specular.exr", kW, kH, 3, specular);
  writeDepthPng16(dir + "/depth.png", kW, kH, std::vector<float>(size_t(kW) * kH, 0.5f));
  return {"--diffuse",       dir + "/diffuse.exr",
          "--specular",      dir + "/specular.exr",
          "--depth",         dir + "/depth.png",
          "--near",          "1",
          "--far",           "3",
          "--zero-parallax", "4",
          "--out",           dir + "/out"};
}

void checkPlane(convert::Runner& runner, const std::vector<std::string>& args, double d, double wb) {
  const Options o = parse(args);
  convert::PreparedSet set;
  std::string err;
  ASSERT_TRUE(convert::prepareSet(o, {}, {o.diffuse, o.specular, o.depth, o.normals}, set, err)) << err;
  EXPECT_NEAR(set.camera.maxAbsDisparityPx, d, 1e-3);
  convert::RunResult r;
  ASSERT_TRUE(runner.run(set, true, r, err)) << err;
  ASSERT_EQ(r.width, kW);
  // The plane shifts by +d in the left eye and -d in the right (the library's sign convention).
  for (uint32_t y = 2; y < 6; ++y) {
    EXPECT_NEAR(risingEdge(r.left, y, 0), 32.0 + d, 0.25) << "row " << y;
    EXPECT_NEAR(risingEdge(r.right, y, 0), 32.0 - d, 0.25) << "row " << y;
  }
  // Constant normal field: w = w_b everywhere away from the image border.
  EXPECT_NEAR(r.maps[3][size_t(16) * kW + 32], wb, 1e-4);
  // The diffuse dot moves with the plane; the highlight moves by w_b against it, to the left in the
  // left eye and to the right in the right eye (it appears behind the surface).
  const uint32_t cl = uint32_t(24 + d), cr = uint32_t(24 - d);
  const double dl = centroidX(r.left, 1, cl - 8, cl + 8, 9, 24), sl = centroidX(r.left, 2, cl - 8, cl + 8, 9, 24);
  const double dr = centroidX(r.right, 1, cr - 8, cr + 8, 9, 24), sr = centroidX(r.right, 2, cr - 8, cr + 8, 9, 24);
  EXPECT_NEAR(dl, 24.0 + d, 0.05);
  EXPECT_NEAR(dr, 24.0 - d, 0.05);
  EXPECT_NEAR(sl - dl, -wb, 0.05);
  EXPECT_NEAR(sr - dr, +wb, 0.05);
}

TEST(ConvertKnownAnswer, PlaneShiftsAndHighlightMovesCpu) {
  const std::string dir = tempDir();
  std::vector<std::string> args = writePlaneScene(dir);
  convert::Runner cpu(true);
  args.insert(args.end(), {"--max-disparity", "5"});
  checkPlane(cpu, args, 5.0, 1.5);
  args.insert(args.end(), {"--wb", "2.5"});
  checkPlane(cpu, args, 5.0, 2.5);
}

TEST(ConvertKnownAnswer, InteraxialGivesTheRigDisparity) {
  // d = f_px * b / 2 * (1/z - 1/z_c) with f_px = W / 2 / tan(hfov / 2): choose b for d = 3 px.
  const std::string dir = tempDir();
  std::vector<std::string> args = writePlaneScene(dir);
  const double fpx = kW * 0.5 / std::tan(0.5 * 50.0 * M_PI / 180.0);
  const double b = 2.0 * 3.0 / (fpx * (0.5 - 0.25));
  args.insert(args.end(), {"--hfov", "50", "--interaxial", std::to_string(b)});
  convert::Runner cpu(true);
  checkPlane(cpu, args, 3.0, 1.5);
}

TEST(ConvertKnownAnswer, DisparityKindReproducesTheFile) {
  const std::string dir = tempDir();
  std::vector<std::string> args = writePlaneScene(dir);
  writeExrOrDie(dir + "/disp.exr", kW, kH, 1, std::vector<float>(size_t(kW) * kH, 4.0f));
  std::vector<std::string> a = {"--diffuse", dir + "/diffuse.exr", "--specular",   dir + "/specular.exr",
                                "--depth",   dir + "/disp.exr",    "--depth-kind", "disparity",
                                "--out",     dir + "/out"};
  convert::Runner cpu(true);
  checkPlane(cpu, a, 4.0, 1.5);
}

/// A validated device of the default kind (LUSTER_DEVICE, else a GPU if any, else lavapipe).
class ConvertGpu : public ValidatedDeviceTest {
 protected:
  engine::DevicePreference devicePreference() const override { return engine::DevicePreference::Auto; }
};

TEST_F(ConvertGpu, PlaneShiftsAndHighlightMovesGpu) {
  const std::string dir = tempDir();
  std::vector<std::string> args = writePlaneScene(dir);
  args.insert(args.end(), {"--max-disparity", "5"});
  convert::Runner gpu(false, dev.get());
  checkPlane(gpu, args, 5.0, 1.5);
}

// ---- round trip ---------------------------------------------------------------------------------

/// Renders the passes' synthetic scene, saves its layers as EXR (depth as --depth-kind inverse
/// with near = the projection's 0.1 and far 1000, normals signed), and returns the frame and the
/// settings the direct run uses, plus the luster-convert arguments that describe the same camera.
struct RoundTrip {
  cpu::Frame frame;
  cpu::Settings settings;
  std::vector<std::string> args;
};

RoundTrip writeRoundTrip(const std::string& dir) {
  RoundTrip rt;
  const uint32_t W = 96, H = 64;
  float proj[16];
  projection(0.9f, float(W) / float(H), proj);
  rt.frame = render(defaultScene(), W, H, proj);
  rt.settings = defaultSettings(proj);
  rt.settings.stereo.interaxial = 0.3f;
  rt.settings.maxDisparityPx = 512.0f;  // as luster-convert sets it (nothing is clamped)
  const size_t n = size_t(W) * H;
  std::vector<float> dif, spe, nor, dep(n);
  for (size_t i = 0; i < n; ++i) {
    for (size_t c = 0; c < 4; ++c) dif.push_back(rt.frame.diffuse[i][c]);
    for (size_t c = 0; c < 4; ++c) spe.push_back(rt.frame.specular[i][c]);
    for (size_t c = 0; c < 3; ++c) nor.push_back(rt.frame.normal[i][c]);
    // reversed-Z depth = 0.1 / z = 0.1 q; inverse kind: q = 1/far + v (1/near - 1/far).
    const double q = double(rt.frame.depth[i]) / 0.1;
    dep[i] = float((q - 1.0 / 1000.0) / (1.0 / 0.1 - 1.0 / 1000.0));
  }
  writeExrOrDie(dir + "/diffuse.exr", W, H, 4, dif);
  writeExrOrDie(dir + "/specular.exr", W, H, 4, spe);
  writeExrOrDie(dir + "/normals.exr", W, H, 3, nor);
  writeExrOrDie(dir + "/depth.exr", W, H, 1, dep);
  const double hfov = 2.0 * std::atan(1.0 / double(proj[0])) * 180.0 / M_PI;
  char b[64];
  std::snprintf(b, sizeof(b), "%.9g", hfov);
  rt.args = {"--diffuse",       dir + "/diffuse.exr",
             "--specular",      dir + "/specular.exr",
             "--depth",         dir + "/depth.exr",
             "--normals",       dir + "/normals.exr",
             "--depth-kind",    "inverse",
             "--near",          "0.1",
             "--far",           "1000",
             "--hfov",          b,
             "--interaxial",    "0.3",
             "--zero-parallax", "3"};
  return rt;
}

// The converted frame differs from the rendered one only by float rounding (depth through
// v and back: ~1e-7 relative; the projection rebuilt from hfov: ~1e-7), i.e. disparities agree to
// ~1e-5 px. Images can differ only where a source choice sits on an exact tie; we require
// >= 60 dB on tonemapped sRGB (a single flipped sample in 6144 pixels still passes) and the maps
// to 1e-3.
TEST_F(ConvertGpu, RoundTripMatchesTheDirectLibraryRun) {
  const std::string dir = tempDir();
  RoundTrip rt = writeRoundTrip(dir);
  rt.args.insert(rt.args.end(), {"--out", dir + "/out", "--dump"});
  const Options o = parse(rt.args);
  convert::PreparedSet set;
  std::string err;
  ASSERT_TRUE(convert::prepareSet(o, {}, {o.diffuse, o.specular, o.depth, o.normals}, set, err)) << err;
  for (size_t i = 0; i < rt.frame.depth.size(); ++i) ASSERT_NEAR(set.frame.depth[i], rt.frame.depth[i], 1e-6f) << i;
  for (int k = 0; k < 16; ++k) EXPECT_NEAR(set.settings.projection[k], rt.settings.projection[k], 1e-5f) << k;

  convert::Runner gpu(false, dev.get());
  convert::RunResult viaFiles;
  ASSERT_TRUE(gpu.run(set, true, viaFiles, err)) << err;
  const std::unique_ptr<engine::FrameRunner> direct = engine::FrameRunner::create(*dev, 512, 512, 128.0f, err);
  ASSERT_TRUE(direct) << err;
  engine::GpuFrameResult g;
  ASSERT_EQ(direct->run(rt.frame, rt.settings, OutputForm::StereoPair, OutputEncoding::Linear, 1.0f, true, g, err),
            Result::Success)
      << err;
  EXPECT_GE(psnrSrgb(viaFiles.left, g.outputs[0]), 60.0);
  EXPECT_GE(psnrSrgb(viaFiles.right, g.outputs[1]), 60.0);
  const size_t n = rt.frame.depth.size();
  ASSERT_GE(g.debug.size(), 6 * n) << "the direct run returned no debug maps";
  for (size_t p = 0; p < 6; ++p) {
    ASSERT_EQ(viaFiles.maps[p].size(), n) << convert::kMapNames[p];
    const WorstDiff d = worstAbsDiff(viaFiles.maps[p].data(), g.debug.data() + p * n, n);
    EXPECT_LE(d.worst, 1e-3f) << convert::kMapNames[p] << " at " << d.at;
  }
  // And the CPU path against the direct CPU reference run.
  convert::Runner cpuRunner(true);
  convert::RunResult viaFilesCpu;
  ASSERT_TRUE(cpuRunner.run(set, false, viaFilesCpu, err)) << err;
  cpu::Maps maps;
  cpu::StereoResult ref;
  const char* why = nullptr;
  ASSERT_TRUE(cpu::run(rt.frame, rt.settings, maps, ref, &why)) << why;
  std::vector<cpu::Vec4> refLeft(n);
  for (size_t i = 0; i < n; ++i) refLeft[i] = cpu::composite(ref.diffuseLeft[i], ref.specularLeft[i]);
  EXPECT_GE(psnrSrgb(viaFilesCpu.left, refLeft), 60.0);
}

// ---- GPU against --cpu ------------------------------------------------------------------------

// Same prepared frame on both paths. The GPU passes are tested against the CPU reference at
// >= 50 dB (tests/passes): both evaluate the same fp32 formulas, and the only image differences
// come from source-choice ties flipping by < 1 px; the file path adds nothing (identical inputs),
// so the same bar holds here, on the example scene with 8-bit PNG colour and normals (quantised,
// noisy curvature: a harder case for w_c than the analytic scene).
TEST_F(ConvertGpu, GpuMatchesCpuReference) {
  const std::string dir = tempDir();
  std::string err;
  ASSERT_TRUE(convert::writeExample(dir, err)) << err;
  const Options o = parse({"--diffuse", dir + "/diffuse.png", "--specular", dir + "/specular.exr", "--depth",
                           dir + "/depth.png", "--normals", dir + "/normals.png", "--near", "1", "--far", "8",
                           "--zero-parallax", "3", "--max-disparity", "6", "--out", dir + "/out"});
  convert::PreparedSet set;
  ASSERT_TRUE(
      convert::prepareSet(o, {{60.0f, 60.0f, 1.0f, 0.01f}}, {o.diffuse, o.specular, o.depth, o.normals}, set, err))
      << err;
  for (DibrMode mode : {DibrMode::Exact, DibrMode::Search, DibrMode::Fast}) {
    set.settings.mode = mode;
    convert::Runner gpu(false, dev.get()), cpuRunner(true);
    convert::RunResult a, b;
    ASSERT_TRUE(gpu.run(set, true, a, err)) << err;
    ASSERT_TRUE(cpuRunner.run(set, true, b, err)) << err;
    EXPECT_GE(psnrSrgb(a.left, b.left), 50.0) << int(mode);
    EXPECT_GE(psnrSrgb(a.right, b.right), 50.0) << int(mode);
    for (size_t p = 0; p < 6; ++p) {
      ASSERT_EQ(a.maps[p].size(), set.frame.depth.size()) << convert::kMapNames[p];
      const WorstDiff d = worstAbsDiff(a.maps[p], b.maps[p]);
      EXPECT_LE(d.worst, 1e-4f) << convert::kMapNames[p] << " at " << d.at;
    }
  }
}

}  // namespace
}  // namespace luster::test
