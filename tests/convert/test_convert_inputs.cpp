// luster-convert input side: an output never replaces an input; every input and the output folder
// are checked before any work; metric depth (sky at infinity); a renderer's multi-layer EXR
// (Blender's pass names and their common variants) combined into the tool's inputs.
#include "convert.h"
#include "convert_test_util.h"
#include "layers.h"
#include "options.h"

#include <cmath>
#include <fstream>

namespace luster::test {
namespace {

constexpr uint32_t W = 24, H = 16;

struct Files {
  std::string diffuse, specular, depth;
};

/// Linear EXR colours and a one-channel EXR depth (values as given).
Files writeSet(const std::string& dir, const std::string& stem, const std::vector<float>& depth) {
  Files f{dir + "/" + stem + "_d.exr", dir + "/" + stem + "_s.exr", dir + "/" + stem + "_z.exr"};
  std::vector<float> d(size_t(W) * H * 3), s(size_t(W) * H * 3, 0.0f);
  for (size_t i = 0; i < size_t(W) * H; ++i) {
    d[i * 3 + 0] = (i % W) < W / 2 ? 0.2f : 0.8f;
    d[i * 3 + 1] = 0.4f;
    const size_t row = i / W;
    d[i * 3 + 2] = float(row) / float(H);
  }
  s[(size_t(8) * W + 6) * 3 + 1] = 3.0f;
  writeExrOrDie(f.diffuse, W, H, 3, d);
  writeExrOrDie(f.specular, W, H, 3, s);
  writeExrOrDie(f.depth, W, H, 1, depth);
  return f;
}

std::string args(const Files& f) {
  return "--diffuse '" + f.diffuse + "' --specular '" + f.specular + "' --depth '" + f.depth + "'";
}

convert::Options parse(const std::vector<std::string>& a) {
  convert::Options o;
  std::string err;
  EXPECT_TRUE(convert::parseOptions(a, o, err)) << err;
  return o;
}

TEST(ConvertInputs, AnOutputNeverReplacesAnInput) {
  const std::string dir = tempDir();
  const std::string out = dir + "/out";
  fs::create_directories(out);
  // Inputs named like outputs, inside --out: left.exr (diffuse), right.exr (specular), sbs.png.
  const Files f = writeSet(out, "x", std::vector<float>(size_t(W) * H, 0.5f));
  fs::rename(f.diffuse, out + "/left.exr");
  fs::rename(f.specular, out + "/right.exr");
  const std::vector<uint8_t> before = readBytes(out + "/left.exr");
  const std::string camera = " --near 1 --far 4 --cpu --out '" + out + "'";
  ToolRun r = runTool(
      "--diffuse '" + out + "/left.exr' --specular '" + out + "/right.exr' --depth '" + f.depth + "'" + camera, dir);
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.err.find("the output " + out + "/left.exr would replace the input " + out + "/left.exr (diffuse)"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(readBytes(out + "/left.exr"), before);
  EXPECT_FALSE(fs::exists(out + "/left.png"));  // refused before anything was written
  // The same file reached through "..", a symbolic link, and a hard link.
  fs::create_directories(dir + "/elsewhere");
  fs::create_symlink(out, dir + "/link");
  fs::create_hard_link(out + "/right.exr", dir + "/elsewhere/spec_hardlink.exr");
  for (const std::string& via : {out + "/../out/left.exr", dir + "/link/left.exr"}) {
    r = runTool("--diffuse '" + via + "' --specular '" + dir + "/elsewhere/spec_hardlink.exr' --depth '" + f.depth +
                    "'" + camera,
                dir);
    EXPECT_EQ(r.rc, 1) << via;
    EXPECT_NE(r.err.find("would replace the input"), std::string::npos) << r.err;
  }
  r = runTool("--diffuse '" + dir + "/link/left.exr' --specular '" + dir + "/elsewhere/spec_hardlink.exr' --depth '" +
                  f.depth + "' --near 1 --far 4 --cpu --out '" + dir + "/elsewhere'",
              dir);
  EXPECT_EQ(r.rc, 0) << r.err;  // other folder: fine, and the inputs are untouched
  EXPECT_EQ(readBytes(out + "/left.exr"), before);
  // A batch whose set would write onto another set's input is refused as a whole.
  // Set 1 (stem "left") writes into b/1_left/, where set 2's diffuse lives.
  fs::create_directories(dir + "/b/1_left");
  fs::copy_file(out + "/left.exr", dir + "/b/1_left/left.png");
  std::ofstream(dir + "/list.txt") << out << "/left.exr " << out << "/right.exr " << f.depth << "\n"
                                   << dir << "/b/1_left/left.png " << out << "/right.exr " << f.depth << "\n";
  r = runTool("--batch '" + dir + "/list.txt' --near 1 --far 4 --cpu --out '" + dir + "/b'", dir);
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.err.find("would replace the input " + dir + "/b/1_left/left.png (2_left diffuse)"), std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(dir + "/b/1_left/right.png"));
}

TEST(ConvertInputs, FoldersAndInputsAreCheckedBeforeAnyWork) {
  const std::string dir = tempDir();
  std::vector<float> z(size_t(W) * H, 0.5f);
  const Files f = writeSet(dir, "a", z);
  // An unwritable output folder is reported before the inputs' pixels are read: a NaN diffuse
  // would otherwise be the first complaint.
  std::vector<float> nan(size_t(W) * H * 3, 0.5f);
  nan[5] = std::nanf("");
  writeExrOrDie(dir + "/nan.exr", W, H, 3, nan);
  ToolRun r = runTool("--diffuse '" + dir + "/nan.exr' --specular '" + f.specular + "' --depth '" + f.depth +
                          "' --near 1 --far 4 --out /proc/luster_convert_out",
                      dir);
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.err.find("Could not create the output folder /proc/luster_convert_out"), std::string::npos) << r.err;
  std::ofstream(dir + "/file.txt") << "x";
  r = runTool(args(f) + " --near 1 --far 4 --out '" + dir + "/file.txt'", dir);
  EXPECT_NE(r.err.find("--out " + dir + "/file.txt exists and is not a folder"), std::string::npos) << r.err;
  // A directory given as an input says so.
  fs::create_directories(dir + "/adir");
  r = runTool("--diffuse '" + dir + "/adir' --specular '" + f.specular + "' --depth '" + f.depth +
                  "' --near 1 --far 4 --out '" + dir + "/o'",
              dir);
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.err.find("diffuse " + dir + "/adir is a directory, not a file"), std::string::npos) << r.err;
  EXPECT_TRUE(noFiles(dir + "/o"));
  r = runTool("--layers '" + dir + "/adir' --out '" + dir + "/o'", dir);
  EXPECT_NE(r.err.find("--layers " + dir + "/adir is a directory"), std::string::npos) << r.err;
  // A 1x1 input converts, with a warning about the absurd rig (f_px 0.87 px: a huge interaxial).
  writeExrOrDie(dir + "/p_d.exr", 1, 1, 3, {0.5f, 0.5f, 0.5f});
  writeExrOrDie(dir + "/p_z.exr", 1, 1, 1, {0.3f});
  r = runTool("--diffuse '" + dir + "/p_d.exr' --specular '" + dir + "/p_d.exr' --depth '" + dir +
                  "/p_z.exr' --near 1 --far 10 --cpu --out '" + dir + "/o1'",
              dir);
  EXPECT_EQ(r.rc, 0) << r.err;
  EXPECT_NE(r.err.find("warning: the image is only 1x1 px: too small"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("larger than the zero-parallax distance"), std::string::npos) << r.err;
  // A normal-sized set warns about nothing.
  r = runTool(args(f) + " --near 1 --far 4 --max-disparity 1 --cpu --out '" + dir + "/o2'", dir);
  EXPECT_EQ(r.rc, 0) << r.err;
  EXPECT_EQ(r.err.find("warning"), std::string::npos) << r.err;
}

TEST(ConvertInputs, MetricDepthPutsTheSkyAtInfinity) {
  const std::string dir = tempDir();
  // Left part a plane at z = 2, then sky: +inf, and 1e10 (Cycles' background value).
  std::vector<float> z(size_t(W) * H, 2.0f);
  for (uint32_t y = 0; y < H; ++y)
    for (uint32_t x = 16; x < W; ++x) z[size_t(y) * W + x] = x < 20 ? INFINITY : 1e10f;
  const Files f = writeSet(dir, "m", z);
  const convert::Options o = parse({"--diffuse", f.diffuse, "--specular", f.specular, "--depth", f.depth,
                                    "--depth-kind", "metric", "--max-disparity", "5", "--out", dir + "/o"});
  convert::PreparedSet set;
  std::string err;
  ASSERT_TRUE(convert::prepareSet(o, {}, {f.diffuse, f.specular, f.depth}, set, err)) << err;
  EXPECT_EQ(set.camera.skyPixels, uint64_t(8) * H);
  EXPECT_FLOAT_EQ(set.camera.znear, 2.0f);         // the nearest pixel
  EXPECT_FLOAT_EQ(set.camera.zeroParallax, 2.0f);  // 2 / (1/zmin + 1/zmax) of the non-sky pixels
  EXPECT_FLOAT_EQ(set.frame.depth[0], 1.0f);       // reversed-Z: znear / z
  EXPECT_EQ(set.frame.depth[16], 0.0f);            // sky: depth 0, at infinity
  EXPECT_EQ(set.frame.depth[W - 1], 0.0f);
  // The sky's disparity is the largest: d = f b / 2 (0 - 1/z_c) = -P; the plane's is 0.
  const double k = 0.5 * double(set.camera.fPx) * double(set.camera.interaxial);
  EXPECT_NEAR(k * (0.0 - 1.0 / 2.0), -5.0, 1e-4);
  EXPECT_FLOAT_EQ(set.camera.maxAbsDisparityPx, 5.0f);
  // A lower --sky-depth makes the 1e10 pixels sky but not... everything at or beyond it.
  const convert::Options o2 = parse({"--diffuse", f.diffuse, "--specular", f.specular, "--depth", f.depth,
                                     "--depth-kind", "metric", "--sky-depth", "1.5", "--out", dir + "/o"});
  EXPECT_FALSE(convert::prepareSet(o2, {}, {f.diffuse, f.specular, f.depth}, set, err));
  EXPECT_NE(err.find("every pixel is sky (at or beyond --sky-depth 1.5)"), std::string::npos) << err;
  // Bad metric values and flags.
  z[3] = -1.0f;
  const Files bad = writeSet(dir, "neg", z);
  ToolRun r = runTool(args(bad) + " --depth-kind metric --cpu --out '" + dir + "/o3'", dir);
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.err.find("pixel (3, 0) is -1, not a positive view distance"), std::string::npos) << r.err;
  r = runTool(args(f) + " --depth-kind metric --near 1 --cpu --out '" + dir + "/o3'", dir);
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.err.find("--near has no meaning with --depth-kind metric"), std::string::npos) << r.err;
  r = runTool(args(f) + " --near 1 --far 3 --sky-depth 5 --cpu --out '" + dir + "/o3'", dir);
  EXPECT_NE(r.err.find("--sky-depth applies only to --depth-kind metric"), std::string::npos) << r.err;
  // +inf is refused for the other kinds (only metric depth has a sky value).
  r = runTool(args(f) + " --near 1 --far 3 --cpu --out '" + dir + "/o3'", dir);
  EXPECT_NE(r.err.find("is Inf"), std::string::npos) << r.err;
}

TEST(ConvertInputs, MetricDepthMatchesTheEquivalentLinearDepth) {
  // z = 1 + v * 3 written once as linear v (near 1, far 4) and once as metric z: with the same
  // rig (--interaxial, --zero-parallax) the library must produce the same eyes; only the
  // projection's znear differs (1 vs the nearest pixel), so float rounding alone separates them.
  const std::string dir = tempDir();
  std::vector<float> v(size_t(W) * H), z(size_t(W) * H);
  for (size_t i = 0; i < v.size(); ++i) {
    v[i] = (i % W) < 10 ? 0.2f : 0.7f;
    z[i] = 1.0f + v[i] * 3.0f;
  }
  const Files lin = writeSet(dir, "lin", v), met = writeSet(dir, "met", z);
  convert::Runner cpu(true);
  convert::RunResult rl, rm;
  convert::PreparedSet sl, sm;
  std::string err;
  const std::vector<std::string> rig = {"--interaxial", "0.5", "--zero-parallax", "2.5", "--out", dir + "/o"};
  std::vector<std::string> al = {"--diffuse", lin.diffuse, "--specular", lin.specular, "--depth",
                                 lin.depth,   "--near",    "1",          "--far",      "4"};
  std::vector<std::string> am = {"--diffuse", met.diffuse, "--specular",   met.specular,
                                 "--depth",   met.depth,   "--depth-kind", "metric"};
  al.insert(al.end(), rig.begin(), rig.end());
  am.insert(am.end(), rig.begin(), rig.end());
  ASSERT_TRUE(convert::prepareSet(parse(al), {}, {lin.diffuse, lin.specular, lin.depth}, sl, err)) << err;
  ASSERT_TRUE(convert::prepareSet(parse(am), {}, {met.diffuse, met.specular, met.depth}, sm, err)) << err;
  EXPECT_NEAR(sl.camera.maxAbsDisparityPx, sm.camera.maxAbsDisparityPx, 1e-4);
  EXPECT_GT(sm.camera.maxAbsDisparityPx, 1.0f);
  ASSERT_TRUE(cpu.run(sl, false, rl, err)) << err;
  ASSERT_TRUE(cpu.run(sm, false, rm, err)) << err;
  double worst = 0.0;
  for (size_t i = 0; i < rl.left.size(); ++i)
    for (size_t c = 0; c < 4; ++c)
      worst = std::max({worst, double(std::fabs(rl.left[i][c] - rm.left[i][c])),
                        double(std::fabs(rl.right[i][c] - rm.right[i][c]))});
  EXPECT_LT(worst, 1e-4);
}

}  // namespace
}  // namespace luster::test
