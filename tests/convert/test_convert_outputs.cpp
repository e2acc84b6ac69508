// luster-convert outputs: the --formats files (half-width SBS, half-height TB, cross-eyed, MPO
// parsed back by its MP index, JPS in its cross-eyed half order), --player-names, and a batch that
// resumes (up-to-date sets skipped unless --force) and reports (--report JSON).
#include "convert_test_util.h"
#include "formats.h"
#include "jpeg.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <thread>

namespace luster::test {
namespace {

/// Mean absolute difference (8-bit levels) between a region of decoded RGB and a PNG's pixels.
double meanDiff(const std::vector<uint8_t>& rgb, uint32_t stride, uint32_t x0, const engine::FloatImage& png) {
  double sum = 0.0;
  for (uint32_t y = 0; y < png.height; ++y)
    for (uint32_t x = 0; x < png.width; ++x)
      for (uint32_t c = 0; c < 3; ++c)
        sum += std::fabs(double(rgb[(size_t(y) * stride + x0 + x) * 3 + c]) - 255.0 * double(png.at(x, y, c)));
  return sum / (double(png.width) * png.height * 3);
}

engine::FloatImage png(const std::string& path) {
  engine::FloatImage im;
  std::string err;
  EXPECT_TRUE(engine::readPng(path, im, err)) << err;
  return im;
}

engine::FloatImage exr(const std::string& path) {
  engine::FloatImage im;
  std::string err;
  EXPECT_TRUE(engine::readExr(path, im, err)) << err;
  return im;
}

/// The example scene (192x128, two spheres at 6 px largest disparity) converted from its
/// multi-layer EXR with every format.
std::string convertExample(const std::string& dir, const std::string& extra = "") {
  const ToolRun m = runTool("--make-example '" + dir + "/in'", dir);
  EXPECT_EQ(m.rc, 0) << m.err;
  const ToolRun r = runTool("--layers '" + dir + "/in/scene.exr' --camera-json '" + dir +
                                "/in/camera.json' --max-disparity 6 --formats half-sbs,half-tb,cross,mpo,jps --cpu "
                                "--out '" +
                                dir + "/out'" + extra,
                            dir);
  EXPECT_EQ(r.rc, 0) << r.err;
  return dir + "/out";
}

TEST(ConvertFormats, PngLayoutsAreTheEyesArranged) {
  const std::string out = convertExample(tempDir());
  const engine::FloatImage L = exr(out + "/left.exr"), R = exr(out + "/right.exr");
  const engine::FloatImage left = png(out + "/left.png"), right = png(out + "/right.png");
  // Each PNG is the display transform of the arrangement, exactly (same function, same bytes).
  struct Case {
    const char* file;
    engine::FloatImage expected;
  } cases[] = {{"sbs_half.png", convert::sideBySide(convert::halfWidth(L), convert::halfWidth(R))},
               {"tb_half.png", convert::topBottom(convert::halfHeight(L), convert::halfHeight(R))},
               {"cross.png", convert::sideBySide(R, L)}};
  for (const Case& c : cases) {
    const engine::FloatImage got = png(out + "/" + c.file);
    ASSERT_EQ(got.width, c.expected.width) << c.file;
    ASSERT_EQ(got.height, c.expected.height) << c.file;
    const std::vector<uint8_t> want = convert::displayRgb(c.expected, 1.0f);
    size_t off = 0;
    for (size_t i = 0; i < want.size(); ++i)
      off += std::lround(got.pixels[i / 3 * got.channels + i % 3] * 255.0f) != want[i] ? 1 : 0;
    EXPECT_EQ(off, 0u) << c.file;
  }
  // Sizes as players expect: half SBS and half TB keep the eye's W x H; cross is [right | left].
  EXPECT_EQ(png(out + "/sbs_half.png").width, left.width);
  EXPECT_EQ(png(out + "/tb_half.png").height, left.height);
  const engine::FloatImage cross = png(out + "/cross.png");
  EXPECT_EQ(cross.at(10, 40, 0), right.at(10, 40, 0));
  EXPECT_EQ(cross.at(left.width + 10, 40, 0), left.at(10, 40, 0));
}

TEST(ConvertFormats, HalfResizeAveragesAreas) {
  // An odd width (5 -> 2): each output pixel averages 2.5 source pixels; the mean is preserved.
  engine::FloatImage im{5, 1, 1, {1, 2, 3, 4, 5}};
  const engine::FloatImage h = convert::halfWidth(im);
  ASSERT_EQ(h.width, 2u);
  EXPECT_NEAR(h.pixels[0], (1 + 2 + 0.5 * 3) / 2.5, 1e-6);
  EXPECT_NEAR(h.pixels[1], (0.5 * 3 + 4 + 5) / 2.5, 1e-6);
  const engine::FloatImage v = convert::halfHeight(engine::FloatImage{1, 4, 1, {0, 2, 4, 8}});
  ASSERT_EQ(v.height, 2u);
  EXPECT_NEAR(v.pixels[0], 1.0, 1e-6);
  EXPECT_NEAR(v.pixels[1], 6.0, 1e-6);
}

TEST(ConvertFormats, MpoParsesBackWithTheLeftViewFirst) {
  const std::string out = convertExample(tempDir());
  const std::vector<uint8_t> file = readBytes(out + "/stereo.mpo");
  std::vector<convert::MpoImage> images;
  std::string err;
  ASSERT_TRUE(convert::parseMpo(file, images, err)) << err;
  ASSERT_EQ(images.size(), 2u);
  // The entries tile the file: image 1 from byte 0, image 2 right after it, to the end.
  EXPECT_EQ(images[0].offset, 0u);
  EXPECT_EQ(images[1].offset, images[0].size);
  EXPECT_EQ(images[1].offset + images[1].size, file.size());
  // Type "multi-frame image, disparity" (0x020002), JPEG; the first is the representative image.
  EXPECT_EQ(images[0].attribute, 0x20020002u);
  EXPECT_EQ(images[1].attribute, 0x00020002u);
  // MPIndividualNum counts viewpoints from the left: the first image is the left view.
  EXPECT_EQ(images[0].individualNum, 1u);
  EXPECT_EQ(images[1].individualNum, 2u);
  // Each image decodes, and is its eye: much closer to that eye's PNG than to the other's
  // (JPEG q95 with 4:2:0 chroma is ~1.7 levels off on average; the eyes differ far more).
  const engine::FloatImage left = png(out + "/left.png"), right = png(out + "/right.png");
  for (size_t k = 0; k < 2; ++k) {
    uint32_t w = 0, h = 0;
    std::vector<uint8_t> rgb;
    ASSERT_TRUE(convert::decodeJpeg(file.data() + images[k].offset, images[k].size, w, h, rgb, err)) << err;
    ASSERT_EQ(w, left.width);
    ASSERT_EQ(h, left.height);
    const double own = meanDiff(rgb, w, 0, k == 0 ? left : right), other = meanDiff(rgb, w, 0, k == 0 ? right : left);
    EXPECT_LT(own, 3.0) << k;
    EXPECT_LT(own * 2.0, other) << k << " own " << own << " other " << other;
  }
  // A corrupted size is caught.
  std::vector<uint8_t> bad = file;
  bad.resize(bad.size() - 10);
  EXPECT_FALSE(convert::parseMpo(bad, images, err));
  EXPECT_NE(err.find("does not span a JPEG from SOI to EOI"), std::string::npos) << err;
}

TEST(ConvertFormats, JpsHoldsTheRightEyeInItsLeftHalf) {
  const std::string out = convertExample(tempDir());
  const std::vector<uint8_t> file = readBytes(out + "/stereo.jps");
  uint32_t w = 0, h = 0;
  std::vector<uint8_t> rgb;
  std::string err;
  ASSERT_TRUE(convert::decodeJpeg(file.data(), file.size(), w, h, rgb, err)) << err;
  const engine::FloatImage left = png(out + "/left.png"), right = png(out + "/right.png");
  ASSERT_EQ(w, 2 * left.width);
  ASSERT_EQ(h, left.height);
  // JPS is cross-eyed: [right | left].
  const double rightInLeftHalf = meanDiff(rgb, w, 0, right), leftInRightHalf = meanDiff(rgb, w, left.width, left);
  EXPECT_LT(rightInLeftHalf, 3.0);
  EXPECT_LT(leftInRightHalf, 3.0);
  EXPECT_LT(rightInLeftHalf * 2.0, meanDiff(rgb, w, 0, left));
}

TEST(ConvertFormats, PlayerNamesUseTheSuffixesPlayersDetect) {
  const std::string out = convertExample(tempDir(), " --player-names");
  for (const char* f : {"scene_Half_SBS.png", "scene_Half_TB.png", "scene_RL.png", "scene_MPO.mpo", "scene_RL.jps"})
    EXPECT_TRUE(fs::exists(out + "/" + f)) << f;
  EXPECT_FALSE(fs::exists(out + "/sbs_half.png"));
  const ToolRun r = runTool("--layers x.exr --formats jps,mpo,jps --out o", tempDir());
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.err.find("--formats names 'jps' twice"), std::string::npos) << r.err;
  const ToolRun u = runTool("--layers x.exr --formats sbs --out o", tempDir());
  EXPECT_NE(u.err.find("--formats: unknown format 'sbs'"), std::string::npos) << u.err;
}

TEST(ConvertBatch, ResumesAndReports) {
  const std::string dir = tempDir();
  ASSERT_EQ(runTool("--make-example '" + dir + "/in'", dir).rc, 0);
  std::vector<float> nan(size_t(192) * 128 * 3, 0.5f);
  nan[11] = std::nanf("");
  writeExrOrDie(dir + "/in/bad.exr", 192, 128, 3, nan);
  // Two sets from the multi-layer EXR (metric depth) and one with a NaN in its diffuse layer.
  std::ofstream(dir + "/list.txt") << "in/scene.exr\nin/scene.exr\nin/bad.exr in/specular.exr in/depth.png\n";
  const std::string cmd = "--batch '" + dir + "/list.txt' --depth-kind metric --camera-json '" + dir +
                          "/in/camera.json' --max-disparity 6 --formats mpo --cpu --out '" + dir + "/out' --report '" +
                          dir + "/report.json'";
  ToolRun r = runTool(cmd, dir);
  EXPECT_EQ(r.rc, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("[1/3] 1_scene ... ok ("), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("largest disparity 6.00 px, holes "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("[3/3] 3_bad ... FAILED: diffuse"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("1/3 sets done"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("ms per set, ETA 0:0"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("batch: 2 of 3 sets converted, 1 failed, 0 skipped"), std::string::npos) << r.out;
  // The summary lists every set: its time, largest disparity and holes, or why it failed.
  EXPECT_NE(r.out.find("\n  ok      1_scene: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(" ms, largest disparity 6.00 px, holes "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\n  ok      2_scene: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\n  failed 3_bad: diffuse"), std::string::npos) << r.out;
  nlohmann::json rep = nlohmann::json::parse(readText(dir + "/report.json"));
  ASSERT_EQ(rep["sets"].size(), 3u);
  EXPECT_EQ(rep["converted"], 2);
  EXPECT_EQ(rep["failed"], 1);
  const auto& s0 = rep["sets"][0];
  EXPECT_EQ(s0["set"], "1_scene");
  EXPECT_EQ(s0["status"], "ok");
  EXPECT_GT(s0["ms"].get<double>(), 0.0);
  EXPECT_NEAR(s0["largest_disparity_px"].get<double>(), 6.0, 1e-4);
  // exact mode fills disocclusions: some holes beside the spheres, far from all of the image.
  EXPECT_GT(s0["hole_percent"].get<double>(), 0.0);
  EXPECT_LT(s0["hole_percent"].get<double>(), 10.0);
  EXPECT_EQ(rep["sets"][2]["status"], "failed");
  EXPECT_NE(rep["sets"][2]["error"].get<std::string>().find("is NaN"), std::string::npos);

  // Rerun: the two good sets are up to date and skipped (their files untouched); the bad one fails again.
  const auto mtime = fs::last_write_time(dir + "/out/1_scene/left.exr");
  r = runTool(cmd, dir);
  EXPECT_NE(r.out.find("[1/3] 1_scene ... skipped (up to date"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("[2/3] 2_scene ... skipped"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("batch: 0 of 3 sets converted, 1 failed, 2 skipped"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\n  skipped 1_scene: outputs newer than its inputs"), std::string::npos) << r.out;
  EXPECT_EQ(fs::last_write_time(dir + "/out/1_scene/left.exr"), mtime);
  rep = nlohmann::json::parse(readText(dir + "/report.json"));
  EXPECT_EQ(rep["sets"][0]["status"], "skipped");
  // An input newer than the outputs: both sets reading it run again. A missing output: that set runs.
  fs::last_write_time(dir + "/in/scene.exr", fs::file_time_type::clock::now() + std::chrono::seconds(5));
  r = runTool(cmd, dir);
  EXPECT_NE(r.out.find("batch: 2 of 3 sets converted, 1 failed, 0 skipped"), std::string::npos) << r.out;
  fs::last_write_time(dir + "/in/scene.exr",
                      fs::last_write_time(dir + "/out/1_scene/left.exr") - std::chrono::seconds(60));
  fs::remove(dir + "/out/2_scene/stereo.mpo");
  r = runTool(cmd, dir);
  EXPECT_NE(r.out.find("[1/3] 1_scene ... skipped"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("[2/3] 2_scene ... ok"), std::string::npos) << r.out;
  // --force converts everything.
  r = runTool(cmd + " --force", dir);
  EXPECT_NE(r.out.find("batch: 2 of 3 sets converted, 1 failed, 0 skipped"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace luster::test
