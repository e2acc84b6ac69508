// luster-convert as a subprocess: every kind of bad input gives a clear message, a non-zero exit
// and no output file; a good run writes every output; a batch mixing good and bad sets converts the
// good ones and names the bad one in its summary.
#include "convert_test_util.h"
#include "synthetic.h"

#include <cmath>
#include <fstream>

namespace luster::test {
namespace {

constexpr uint32_t W = 32, H = 24;

/// A small valid set: linear EXR colours, 16-bit PNG depth, 8-bit PNG normals.
struct Inputs {
  std::string dir, diffuse, specular, depth, normals;
};

Inputs writeGoodSet(const std::string& dir, const std::string& stem = "scene") {
  Inputs in{dir, dir + "/" + stem + "_diffuse.exr", dir + "/" + stem + "_specular.exr", dir + "/" + stem + "_depth.png",
            dir + "/" + stem + "_normals.png"};
  std::vector<float> d(size_t(W) * H * 3), s(size_t(W) * H * 3, 0.0f), z(size_t(W) * H), n(size_t(W) * H * 3);
  for (uint32_t y = 0; y < H; ++y)
    for (uint32_t x = 0; x < W; ++x) {
      const size_t i = size_t(y) * W + x;
      d[i * 3 + 0] = x < W / 2 ? 0.2f : 0.7f;
      d[i * 3 + 1] = 0.3f;
      d[i * 3 + 2] = 0.1f;
      if (x == 10 && y == 12) s[i * 3 + 0] = s[i * 3 + 1] = s[i * 3 + 2] = 4.0f;
      z[i] = x < 20 ? 0.3f : 0.6f;
      n[i * 3 + 0] = 0.5f;
      n[i * 3 + 1] = 0.5f;
      n[i * 3 + 2] = 1.0f;
    }
  writeExrOrDie(in.diffuse, W, H, 3, d);
  writeExrOrDie(in.specular, W, H, 3, s);
  writeDepthPng16(in.depth, W, H, z);
  engine::FloatImage im;
  im.width = W;
  im.height = H;
  im.channels = 3;
  im.pixels = n;
  std::string err;
  EXPECT_TRUE(engine::writePngDirect(in.normals, im, err)) << err;
  return in;
}

std::string setArgs(const Inputs& in) {
  return "--diffuse '" + in.diffuse + "' --specular '" + in.specular + "' --depth '" + in.depth + "' --normals '" +
         in.normals + "'";
}

const char* kCamera = " --near 1 --far 10 --max-disparity 3";

TEST(ConvertCli, GoodRunWritesEveryOutput) {
  const std::string dir = tempDir();
  const Inputs in = writeGoodSet(dir);
  for (const char* device : {" --cpu", ""}) {
    const std::string out = dir + "/out" + (device[0] ? "cpu" : "gpu");
    const ToolRun r = runTool(setArgs(in) + kCamera + device + " --dump --out '" + out + "'", dir);
    ASSERT_EQ(r.rc, 0) << r.err;
    EXPECT_NE(r.out.find("largest disparity 3 px"), std::string::npos) << r.out;
    for (const char* f : {"left.exr", "right.exr", "left.png", "right.png", "sbs.png", "anaglyph.png", "w_c.exr",
                          "w_e.exr", "w_a.exr", "w.exr", "wbar_L.exr", "wbar_R.exr", "hole_L.exr", "hole_R.exr"})
      EXPECT_TRUE(fs::exists(out + "/" + f)) << f;
    size_t count = 0;
    for (const auto& e : fs::directory_iterator(out)) {
      ++count;
      EXPECT_EQ(e.path().string().find(".tmp-"), std::string::npos) << e.path();
    }
    EXPECT_EQ(count, 14u);
    engine::FloatImage sbs, left;
    std::string err;
    ASSERT_TRUE(engine::readPng(out + "/sbs.png", sbs, err)) << err;
    EXPECT_EQ(sbs.width, 2 * W);
    ASSERT_TRUE(engine::readExr(out + "/left.exr", left, err)) << err;
    EXPECT_EQ(left.channels, 4u);
  }
  // GPU (default device) against --cpu on the files the tool wrote: >= 50 dB on tonemapped sRGB
  // (the bar of the passes' GPU-vs-CPU tests; see test_convert.cpp).
  EXPECT_GE(psnrSrgb(readRgba(dir + "/outgpu/left.exr"), readRgba(dir + "/outcpu/left.exr")), 50.0);
  EXPECT_GE(psnrSrgb(readRgba(dir + "/outgpu/right.exr"), readRgba(dir + "/outcpu/right.exr")), 50.0);
}

/// Expects a failure with `message` in stderr, exit code `rc`, and no file under the out folder.
void expectRefused(const std::string& args, const std::string& message, int rc, const std::string& dir) {
  const std::string out = dir + "/out";
  fs::remove_all(out);
  const ToolRun r = runTool(args + " --out '" + out + "'", dir);
  EXPECT_EQ(r.rc, rc) << args << "\nstderr: " << r.err;
  EXPECT_NE(r.err.find(message), std::string::npos) << args << "\nexpected: " << message << "\nstderr: " << r.err;
  EXPECT_TRUE(noFiles(out)) << args;
}

void truncateFile(const std::string& from, const std::string& to, double fraction) {
  const std::string bytes = readText(from);
  std::ofstream(to, std::ios::binary).write(bytes.data(), std::streamsize(double(bytes.size()) * fraction));
}

/// A PNG whose IHDR claims w x h (no image data: the size check must come first).
void writeFakePngHeader(const std::string& path, uint32_t w, uint32_t h) {
  std::string b = "\x89PNG\r\n\x1a\n";
  auto be = [&](uint32_t v) {
    for (int s = 24; s >= 0; s -= 8) b.push_back(char((v >> s) & 0xff));
  };
  be(13);
  b += "IHDR";
  be(w);
  be(h);
  b += std::string("\x10\x00\x00\x00\x00", 5);
  be(0);  // CRC (not checked before the size)
  std::ofstream(path, std::ios::binary) << b;
}

TEST(ConvertCli, BadInputFilesAreRefused) {
  const std::string dir = tempDir();
  const Inputs in = writeGoodSet(dir);
  const std::string cam = kCamera;
  auto with = [&](const char* role, const std::string& path) {
    Inputs x = in;
    if (std::string(role) == "diffuse") x.diffuse = path;
    if (std::string(role) == "specular") x.specular = path;
    if (std::string(role) == "depth") x.depth = path;
    if (std::string(role) == "normals") x.normals = path;
    return setArgs(x) + cam;
  };
  // Mismatched sizes.
  writeExrOrDie(dir + "/small.exr", W, H - 1, 3, std::vector<float>(size_t(W) * (H - 1) * 3, 0.5f));
  expectRefused(with("specular", dir + "/small.exr"), "is 32x23 but diffuse", 1, dir);
  // Missing / unreadable.
  expectRefused(with("diffuse", dir + "/nope.exr"), "diffuse " + dir + "/nope.exr cannot be opened", 1, dir);
  std::ofstream(dir + "/text.png") << "hello, not an image";
  expectRefused(with("diffuse", dir + "/text.png"), "neither a PNG nor an OpenEXR", 1, dir);
  // Truncated PNG and EXR.
  truncateFile(in.depth, dir + "/cut.png", 0.5);
  expectRefused(with("depth", dir + "/cut.png"), "truncated or corrupt PNG", 1, dir);
  truncateFile(in.specular, dir + "/cut.exr", 0.6);
  expectRefused(with("specular", dir + "/cut.exr"),
                "specular " + dir + "/cut.exr could not be decoded: truncated or corrupt EXR", 1, dir);
  truncateFile(in.specular, dir + "/cut2.exr", 0.95);  // header intact, pixel data cut
  expectRefused(with("specular", dir + "/cut2.exr"),
                "specular " + dir + "/cut2.exr could not be decoded: truncated or corrupt EXR", 1, dir);
  std::ofstream(dir + "/empty.png").flush();
  expectRefused(with("depth", dir + "/empty.png"), "(it is empty or truncated)", 1, dir);
  // Wrong channel counts: a 2-channel diffuse, a 3-channel depth, a 1-channel normal map.
  writeExrOrDie(dir + "/rg.exr", W, H, 2, std::vector<float>(size_t(W) * H * 2, 0.5f));
  expectRefused(with("diffuse", dir + "/rg.exr"), "has 2 channels; a colour layer needs 1 (grey), 3 (RGB) or 4", 1,
                dir);
  writeExrOrDie(dir + "/z3.exr", W, H, 3, std::vector<float>(size_t(W) * H * 3, 0.5f));
  expectRefused(with("depth", dir + "/z3.exr"), "has 3 channels; a depth map needs exactly 1", 1, dir);
  writeExrOrDie(dir + "/n1.exr", W, H, 1, std::vector<float>(size_t(W) * H, 0.5f));
  expectRefused(with("normals", dir + "/n1.exr"), "has 1 channels; a normal map needs 3", 1, dir);
  // NaN / Inf pixels, named by file and pixel.
  std::vector<float> bad(size_t(W) * H * 3, 0.5f);
  bad[(size_t(2) * W + 3) * 3 + 1] = std::nanf("");
  writeExrOrDie(dir + "/nan.exr", W, H, 3, bad);
  expectRefused(with("diffuse", dir + "/nan.exr"), "diffuse " + dir + "/nan.exr: pixel (3, 2) channel G is NaN", 1,
                dir);
  std::vector<float> inf(size_t(W) * H, 0.5f);
  inf[size_t(5) * W + 7] = INFINITY;
  writeExrOrDie(dir + "/inf.exr", W, H, 1, inf);
  expectRefused(with("depth", dir + "/inf.exr"), "depth " + dir + "/inf.exr: pixel (7, 5) channel Y is Inf", 1, dir);
  std::vector<float> nn(size_t(W) * H * 3, 0.0f);
  nn[0] = -INFINITY;
  writeExrOrDie(dir + "/ninf.exr", W, H, 3, nn);
  expectRefused(with("normals", dir + "/ninf.exr"), "pixel (0, 0) channel R is Inf", 1, dir);
  // Depth values outside [0, 1] for linear / inverse; a PNG for the disparity kind.
  std::vector<float> far(size_t(W) * H, 0.5f);
  far[size_t(1) * W + 2] = 1.5f;
  writeExrOrDie(dir + "/z15.exr", W, H, 1, far);
  expectRefused(with("depth", dir + "/z15.exr"), "pixel (2, 1) is 1.5, outside [0, 1]", 1, dir);
  expectRefused(setArgs(in) + " --depth-kind disparity", "--depth-kind disparity needs a float EXR", 1, dir);
  // Zero-size and absurdly large images (the size is checked from the header, before decoding).
  writeFakePngHeader(dir + "/zero.png", 0, 16);
  expectRefused(with("diffuse", dir + "/zero.png"), "is a zero-size image (0x16)", 1, dir);
  writeFakePngHeader(dir + "/huge.png", 20000, 16);
  expectRefused(with("diffuse", dir + "/huge.png"), "is 20000x16, over the limit of 16384 px per side", 1, dir);
  writeFakePngHeader(dir + "/many.png", 16384, 16384);
  expectRefused(with("diffuse", dir + "/many.png"), "over the limit", 1, dir);
  // Interaxial too large for the disparity limit.
  expectRefused(setArgs(in) + " --near 1 --far 10 --interaxial 100", "over the 512 px limit", 1, dir);
  // Constraints file problems.
  std::ofstream(dir + "/c1.json") << R"({"constraints": [{"x": 3, "y": 4, "h": 20}]})";
  expectRefused(setArgs(in) + cam + " --constraints '" + dir + "/c1.json'", "\"h\" must be in [-16, 16]", 1, dir);
  std::ofstream(dir + "/c2.json") << R"({"constraints": [{"x": 3, "y": 4, "h": 1, "eps": 0}]})";
  expectRefused(setArgs(in) + cam + " --constraints '" + dir + "/c2.json'", "\"eps\" must be > 0", 1, dir);
  std::ofstream(dir + "/c3.json") << "{ not json";
  expectRefused(setArgs(in) + cam + " --constraints '" + dir + "/c3.json'", "is not valid JSON", 1, dir);
}

TEST(ConvertCli, BadParametersAreRefused) {
  const std::string dir = tempDir();
  const Inputs in = writeGoodSet(dir);
  const std::string s = setArgs(in);
  struct Case {
    std::string args, message;
  } cases[] = {
      {s + " --near 0 --far 10", "--near must be > 0, got 0"},
      {s + " --near -1 --far 10", "--near must be > 0"},
      {s + " --near 2 --far 2", "--far must be > --near (2), got 2"},
      {s + " --near 1 --far 10 --zero-parallax 0", "--zero-parallax must be > 0"},
      {s + " --near 1 --far 10 --cmax 0", "--cmax must be > 0"},
      {s + " --near 1 --far 10 --wb 4.5", "--wb must be in [0, 4] px, got 4.5"},
      {s + " --near 1 --far 10 --wb -0.1", "--wb must be in [0, 4]"},
      {s + " --near 1 --far 10 --max-disparity 0", "--max-disparity must be in (0, 512] px, got 0"},
      {s + " --near 1 --far 10 --max-disparity 600", "--max-disparity must be in (0, 512]"},
      {s + " --near 1 --far 10 --mode slow", "--mode must be fast, search or exact, got 'slow'"},
      {s + " --depth-kind log --near 1 --far 10",
       "--depth-kind must be linear, inverse, disparity or metric, got 'log'"},
      {s + " --near 1 --far 10 --frobnicate", "unknown flag '--frobnicate'"},
      {s + " --near 1 --far 10 --wb", "--wb needs a value"},
      {"--specular '" + in.specular + "' --depth '" + in.depth + "' --near 1 --far 10",
       "missing required flag --diffuse"},
      {s + " --far 10", "missing required flag --near"},
  };
  for (const Case& c : cases) expectRefused(c.args, c.message, 2, dir);
  const ToolRun r = runTool(s + " --near 1 --far 10", dir);  // no --out
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.err.find("missing required flag --out"), std::string::npos) << r.err;
}

TEST(ConvertCli, BatchConvertsGoodSetsAndNamesTheBadOne) {
  const std::string dir = tempDir();
  fs::create_directories(dir + "/in");
  writeGoodSet(dir + "/in", "alpha");
  writeGoodSet(dir + "/in", "gamma");
  // Set 2: a NaN in its diffuse layer. Set 4: a line with too few names.
  std::vector<float> bad(size_t(W) * H * 3, 0.5f);
  bad[7] = std::nanf("");
  writeExrOrDie(dir + "/in/beta_diffuse.exr", W, H, 3, bad);
  {
    std::ofstream list(dir + "/list.txt");
    list << "# diffuse specular depth [normals]\n"
         << "in/alpha_diffuse.exr in/alpha_specular.exr in/alpha_depth.png in/alpha_normals.png\n\n"
         << "in/beta_diffuse.exr in/alpha_specular.exr in/alpha_depth.png   # bad: NaN\n"
         << dir << "/in/gamma_diffuse.exr in/gamma_specular.exr in/gamma_depth.png\n"
         << "in/alpha_diffuse.exr in/alpha_specular.exr\n";
  }
  const std::string out = dir + "/out";
  const ToolRun r = runTool("--batch '" + dir + "/list.txt'" + kCamera + " --cpu --out '" + out + "'", dir);
  EXPECT_EQ(r.rc, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("[1/4] 1_alpha_diffuse ... ok ("), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("[2/4] 2_beta_diffuse ... FAILED: diffuse"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("is NaN"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("[3/4] 3_gamma_diffuse ... ok ("), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("[4/4] 4_alpha_diffuse ... FAILED:"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("batch: 2 of 4 sets converted, 2 failed"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("failed 2_beta_diffuse: diffuse"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("failed 4_alpha_diffuse: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("line 6: expected 3 or 4 file names"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("2 of 4 sets failed"), std::string::npos) << r.err;
  for (const char* f : {"left.exr", "right.exr", "left.png", "right.png", "sbs.png", "anaglyph.png"}) {
    EXPECT_TRUE(fs::exists(out + "/1_alpha_diffuse/" + f)) << f;
    EXPECT_TRUE(fs::exists(out + "/3_gamma_diffuse/" + f)) << f;
  }
  EXPECT_TRUE(noFiles(out + "/2_beta_diffuse"));
  EXPECT_TRUE(noFiles(out + "/4_alpha_diffuse"));

  // An all-good batch exits 0.
  std::ofstream(dir + "/good.txt") << "in/alpha_diffuse.exr in/alpha_specular.exr in/alpha_depth.png\n";
  const ToolRun g = runTool("--batch '" + dir + "/good.txt'" + kCamera + " --cpu --out '" + dir + "/out2'", dir);
  EXPECT_EQ(g.rc, 0) << g.out << g.err;
  EXPECT_NE(g.out.find("batch: 1 of 1 sets converted, 0 failed"), std::string::npos) << g.out;
  // A missing list.
  expectRefused("--batch '" + dir + "/none.txt'" + kCamera, "cannot open the batch list", 1, dir);
}

}  // namespace
}  // namespace luster::test
