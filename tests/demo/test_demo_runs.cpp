// luster-demo end to end: the headless walkthrough is deterministic, and the viewer under Xvfb
// opens, presents every view mode, survives a resize, and its swapchain screenshot matches the
// headless render of the same frame, all with zero validation errors (LUSTER_VALIDATION=1: the
// demo exits 3 when the layer reported an error).
#include "constraints.h"
#include "io/image_io.h"
#include "scene/scene_description.h"
#include "stereo.h"
#include "test_files.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <vector>

#include <sys/wait.h>

namespace fs = std::filesystem;

namespace {

const std::string kDemo = LUSTER_DEMO_BIN;
// Small frames keep lavapipe fast; the size is not a multiple of the 8x8 tiles on purpose.
const std::string kCommon = " --size 148x92 --frames 3 --device cpu";

fs::path outDir(const std::string& name) {
  fs::path d = fs::path(LUSTER_TEST_OUT) / "out" / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

/// Runs `args` in `dir` with validation on; returns the exit code, output in `log`.
int run(const fs::path& dir, const std::string& args, std::string& log, bool xvfb = false) {
  // Under xvfb-run the demo's own exit code is written to run.rc: xvfb-run sometimes fails its
  // own clean-up when several servers start at once (-j2) and then exits 5 whatever the demo did.
  const std::string demo = "'" + kDemo + "' " + args;
  const std::string body =
      xvfb ? "xvfb-run -a -s '-screen 0 1280x1024x24' sh -c \"" + demo + "; echo \\$? > run.rc\"" : demo;
  const std::string cmd =
      "cd '" + dir.string() + "' && rm -f run.rc && LUSTER_VALIDATION=1 timeout 300 " + body + " > run.log 2>&1";
  const int status = std::system(cmd.c_str());
  log = luster::test::readText(dir / "run.log");
  if (xvfb) {
    std::ifstream rc(dir / "run.rc");
    int code = -1;
    if (rc >> code) return code;
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

bool haveXvfb() { return std::system("command -v xvfb-run > /dev/null 2>&1 && command -v Xvfb > /dev/null 2>&1") == 0; }

// ./luster installs xvfb and xauth, so in CI (CI set) a missing Xvfb is a failure, not a skip.
#define REQUIRE_XVFB()                                                                                         \
  if (!haveXvfb()) {                                                                                           \
    if (std::getenv("CI")) FAIL() << "xvfb-run/Xvfb not installed in CI (./luster deps installs xvfb, xauth)"; \
    GTEST_SKIP() << "xvfb-run/Xvfb not installed (Debian: xvfb, xauth): window tests skipped";                 \
  }

/// Max and >1-LSB share of |a - b| over RGB bytes; false when sizes differ.
bool compare(const fs::path& a, const fs::path& b, int& maxDiff, double& over1, std::string& error) {
  luster::engine::FloatImage x, y;
  if (!luster::engine::readPng(a.string(), x, error) || !luster::engine::readPng(b.string(), y, error)) return false;
  if (x.width != y.width || x.height != y.height) return error = "sizes differ", false;
  maxDiff = 0;
  size_t n1 = 0, n = size_t(x.width) * x.height * 3;
  for (size_t i = 0; i < size_t(x.width) * x.height; ++i)
    for (uint32_t c = 0; c < 3; ++c) {
      const int d = std::abs(int(std::lround(x.pixels[i * x.channels + c] * 255.0f)) -
                             int(std::lround(y.pixels[i * y.channels + c] * 255.0f)));
      maxDiff = std::max(maxDiff, d);
      n1 += d > 1;
    }
  over1 = double(n1) / double(n);
  return true;
}

/// Not blank: the RGB values spread (a cleared or black frame has none).
double spread(const fs::path& p) {
  luster::engine::FloatImage x;
  std::string error;
  if (!luster::engine::readPng(p.string(), x, error)) return 0.0;
  double s = 0, s2 = 0;
  const size_t n = x.pixels.size();
  for (float v : x.pixels) s += v, s2 += double(v) * v;
  return std::sqrt(std::max(0.0, s2 / double(n) - (s / double(n)) * (s / double(n))));
}

/// The one anchor a scripted click (--click-at, --save-at-exit) saved to dir/placed.json.
bool savedAnchor(const fs::path& dir, luster::demo::Anchor& anchor, std::string& error) {
  std::vector<luster::demo::Anchor> anchors;
  if (!luster::demo::loadConstraints((dir / "placed.json").string(), anchors, error)) return false;
  if (anchors.size() != 1) return error = std::to_string(anchors.size()) + " anchors saved, not 1", false;
  anchor = anchors[0];
  return true;
}

/// Where a world point lands in frame 1 of kCommon's 3-frame walkthrough (t = 0.5, 148 x 92), through
/// the demo's camera: the frame a --click-at 1 reads.
bool projectInFrame1(const glm::vec3& world, luster::demo::ProjectedAnchor& p, std::string& error) {
  luster::engine::Scene scene;
  luster::engine::CameraPath path;
  if (!luster::engine::loadAnyScene("", scene, path, error)) return false;
  const glm::mat4 proj = luster::engine::perspectiveReversedZ(path.yfov, 148.0f / 92.0f, 0.05f);
  p = luster::demo::projectAnchor(world, path.at(0.5f).world(), proj, 148, 92);
  return true;
}

TEST(DemoHeadless, SameWalkthroughSameImagesRunToRun) {
  const fs::path a = outDir("headless_a"), b = outDir("headless_b");
  std::string log;
  ASSERT_EQ(run(a, "--headless" + kCommon + " --out .", log), 0) << log;
  ASSERT_EQ(run(b, "--headless" + kCommon + " --out .", log), 0) << log;
  int files = 0;
  for (const auto& e : fs::directory_iterator(a)) {
    const std::string name = e.path().filename().string();
    if (e.path().extension() != ".png" && e.path().extension() != ".exr") continue;
    ++files;
    EXPECT_EQ(luster::test::readText(e.path()), luster::test::readText(b / name))
        << name << " differs between two runs";
  }
  EXPECT_EQ(files, 3 * 2 + 4);  // anaglyph + sbs per frame, left/right PNG + EXR
}

// The rig flags: auto is the default and is recorded with its budget; --interaxial implies manual
// (every frame keeps the given numbers, the images equal an explicit --rig manual run); conflicting
// or out-of-range flags are refused with a message naming them, before anything is written.
TEST(DemoHeadless, RigFlagsAutoManualAndRefusals) {
  std::string log;
  const fs::path a = outDir("rig_auto");
  ASSERT_EQ(run(a, "--headless" + kCommon + " --out . --comfort-crossed 3", log), 0) << log;
  const std::string autoJson = luster::test::readText(a / "frametimes.json");
  EXPECT_NE(autoJson.find("\"mode\": \"auto\""), std::string::npos) << autoJson;
  EXPECT_NE(autoJson.find("\"comfort_crossed_pct\": 3,"), std::string::npos) << autoJson;
  EXPECT_EQ(autoJson.find("\"interaxial\": 0.065,"), std::string::npos) << "auto kept the manual interaxial";

  const fs::path m = outDir("rig_manual"), i = outDir("rig_interaxial");
  ASSERT_EQ(run(m, "--headless" + kCommon + " --out . --rig manual", log), 0) << log;
  ASSERT_EQ(run(i, "--headless" + kCommon + " --out . --interaxial 0.065 --zero-parallax 3", log), 0) << log;
  const std::string manualJson = luster::test::readText(i / "frametimes.json");
  EXPECT_NE(manualJson.find("\"mode\": \"manual\""), std::string::npos) << manualJson;
  EXPECT_NE(manualJson.find("\"interaxial\": {\"min\": 0.065, \"max\": 0.065}"), std::string::npos) << manualJson;
  EXPECT_NE(manualJson.find("\"zero_parallax\": {\"min\": 3, \"max\": 3}"), std::string::npos) << manualJson;
  for (const char* name : {"left.exr", "right.exr", "frame_0001_anaglyph.png"})
    EXPECT_EQ(luster::test::readText(m / name), luster::test::readText(i / name)) << name;

  const std::pair<const char*, const char*> refused[] = {
      {"--interaxial 0.1 --rig auto", "--rig auto"},
      {"--rig manual --comfort-crossed 3", "--comfort-crossed"},
      {"--comfort-crossed 0", "--comfort-crossed"},
      {"--comfort-uncrossed 10.5", "--comfort-uncrossed"},
      {"--comfort-crossed two", "--comfort-crossed"},
      {"--rig sideways", "--rig must be auto or manual"},
      {"--hud-depth 0", "--hud-depth"},
      {"--hud-depth far", "--hud-depth"},
  };
  for (const auto& [args, message] : refused) {
    const fs::path d = outDir("rig_refused");
    EXPECT_EQ(run(d, "--headless" + kCommon + " --out out " + args, log), 2) << args;
    EXPECT_NE(log.find(message), std::string::npos) << args << ": " << log;
    EXPECT_FALSE(fs::exists(d / "out")) << args << ": wrote output";
  }
}

// --guard-band G: the centre view is rendered G output px wider on each side and the eyes are
// cropped to its middle (the library's guard band). The eyes keep their size, the maps the input's
// (W + 2G) columns; the automatic rig measures the eyes' middle columns only, so it is the band-less
// run's, frame for frame; the left eye's screen-edge disocclusions (holes whose source lies beyond
// the left border) get real content; G = 0 is the band-less run byte for byte.
TEST(DemoHeadless, GuardBandKeepsTheRigAndFillsTheScreenEdges) {
  std::string log;
  const fs::path a = outDir("guard_none"), b = outDir("guard_16"), z = outDir("guard_0");
  ASSERT_EQ(run(a, "--headless" + kCommon + " --out . --dump dump", log), 0) << log;
  ASSERT_EQ(run(b, "--headless" + kCommon + " --out . --dump dump --guard-band 16", log), 0) << log;
  ASSERT_EQ(run(z, "--headless" + kCommon + " --out . --guard-band 0", log), 0) << log;
  const std::string jsonA = luster::test::readText(a / "frametimes.json"),
                    jsonB = luster::test::readText(b / "frametimes.json");
  EXPECT_NE(jsonA.find("\"guard_band_px\": 0,"), std::string::npos) << jsonA;
  EXPECT_NE(jsonB.find("\"guard_band_px\": 16,"), std::string::npos) << jsonB;
  EXPECT_EQ(jsonA.substr(jsonA.find("\"rig\"")), jsonB.substr(jsonB.find("\"rig\""))) << "the rig measured the band";
  for (const char* name : {"left.exr", "right.exr", "frame_0001_anaglyph.png"})
    EXPECT_EQ(luster::test::readText(a / name), luster::test::readText(z / name)) << name << ": G = 0 changed it";

  luster::engine::FloatImage la, lb, ha, hb;
  std::string error;
  ASSERT_TRUE(luster::engine::readExr((a / "left.exr").string(), la, error)) << error;
  ASSERT_TRUE(luster::engine::readExr((b / "left.exr").string(), lb, error)) << error;
  EXPECT_EQ(lb.width, 148u);
  EXPECT_EQ(lb.height, 92u);
  ASSERT_TRUE(luster::engine::readExr((a / "dump" / "hole_L.exr").string(), ha, error)) << error;
  ASSERT_TRUE(luster::engine::readExr((b / "dump" / "hole_L.exr").string(), hb, error)) << error;
  EXPECT_EQ(ha.width, 148u);
  ASSERT_EQ(hb.width, 148u + 2 * 16u);  // the input's planes
  // Left-eye holes in the first columns: the band-less view has screen-edge disocclusions there
  // (their sources lie left of its border); the band holds those sources.
  auto edgeHoles = [](const luster::engine::FloatImage& h, uint32_t first) {
    int n = 0;
    for (uint32_t y = 0; y < h.height; ++y)
      for (uint32_t x = first; x < first + 4; ++x) n += h.pixels[(size_t(y) * h.width + x) * h.channels] > 0.5f;
    return n;
  };
  const int holesA = edgeHoles(ha, 0), holesB = edgeHoles(hb, 16);
  EXPECT_GT(holesA, 0) << "the walkthrough's last frame should show a screen-edge disocclusion in the left eye";
  EXPECT_EQ(holesB, 0) << "with a 16 px band, " << holesB
                       << " of the left eye's first 4 columns' pixels are still holes";
  std::printf("left eye, first 4 columns: %d hole pixels without the band, %d with it\n", holesA, holesB);

  const std::pair<const char*, const char*> refused[] = {{"--guard-band 513", "--guard-band must be an integer"},
                                                         {"--guard-band -1", "--guard-band must be an integer"},
                                                         {"--guard-band 2.5", "--guard-band must be an integer"},
                                                         {"--guard-band wide", "--guard-band must be an integer"}};
  for (const auto& [args, message] : refused) {
    const fs::path d = outDir("guard_refused");
    EXPECT_EQ(run(d, "--headless" + kCommon + " --out out " + args, log), 2) << args;
    EXPECT_NE(log.find(message), std::string::npos) << args << ": " << log;
    EXPECT_FALSE(fs::exists(d / "out")) << args << ": wrote output";
  }
}

TEST(DemoHeadless, TheCrosshairLandsAtTheHudDepthsOffsetInEachEye) {
  // With the manual rig (b 0.065) each eye shifts the crosshair by +-(f_px b / 2)(1/Z - 1/z_c) px:
  // --hud-depth 1 at z_c 3, and the automatic depth (Z = 0.75 z_c) at z_c 0.5 (a near screen plane,
  // so that its smaller shift, f_px b / (6 z_c), is still larger than the tolerance). The crosshair
  // is the only difference between a run with and without the HUD; the middle of the changed
  // columns is its centre.
  struct Case {
    std::string name, args;
    float zeroParallax, depth;
  };
  const Case cases[] = {{"hud_depth_1", "--hud-depth 1", 3.0f, 1.0f},
                        {"hud_depth_auto", "--zero-parallax 0.5 --hud-depth auto", 0.5f, 0.375f}};
  luster::engine::Scene scene;
  luster::engine::CameraPath path;
  std::string loadError;
  ASSERT_TRUE(luster::engine::loadAnyScene("", scene, path, loadError)) << loadError;
  const float yfov = path.yfov;  // the built-in walkthrough's field of view
  const float fx = 1.0f / (std::tan(0.5f * yfov) * (148.0f / 92.0f));
  for (const Case& c : cases) {
    const fs::path on = outDir(c.name + "_on"), off = outDir(c.name + "_off");
    std::string log;
    ASSERT_EQ(run(on, "--headless --rig manual --hud on " + c.args + kCommon + " --out .", log), 0) << log;
    ASSERT_EQ(run(off, "--headless --rig manual --hud off " + c.args + kCommon + " --out .", log), 0) << log;
    const float shift = fx * 148.0f * 0.5f * 0.065f * 0.5f * (1.0f / c.depth - 1.0f / c.zeroParallax);
    ASSERT_GT(shift, 1.0f) << c.name << ": the test needs an offset larger than its tolerance";
    for (int eye = 0; eye < 2; ++eye) {
      luster::engine::FloatImage a, b;
      std::string error;
      const std::string name = eye == 0 ? "left.exr" : "right.exr";
      ASSERT_TRUE(luster::engine::readExr((on / name).string(), a, error)) << error;
      ASSERT_TRUE(luster::engine::readExr((off / name).string(), b, error)) << error;
      int lo = 1 << 30, hi = -1;
      for (uint32_t y = 0; y < a.height; ++y)
        for (uint32_t x = 0; x < a.width; ++x)
          for (uint32_t ch = 0; ch < 3; ++ch)
            if (a.at(x, y, ch) != b.at(x, y, ch)) lo = std::min(lo, int(x)), hi = std::max(hi, int(x));
      ASSERT_GE(hi, lo) << c.name << ": no crosshair in " << name;
      const float expected = 74.0f + (eye == 0 ? shift : -shift);
      // The touched columns (the 12 px arm and its 1 px black rim) run from floor(c - 7) to
      // ceil(c + 7) - 1: their middle is c within half a pixel.
      EXPECT_NEAR(0.5f * float(lo + hi + 1), expected, 0.51f) << c.name << " " << name;
    }
  }
}

TEST(DemoViewer, ScreenshotsMatchTheHeadlessFrame) {
  REQUIRE_XVFB();
  const fs::path h = outDir("viewer_headless");
  std::string log;
  // Both draw the HUD crosshair per eye (the viewer in its display pass, headless on the CPU).
  ASSERT_EQ(run(h, "--headless" + kCommon + " --out .", log), 0) << log;
  // Frame 2 of 3 (the last) in each view that has a headless counterpart; window = canvas size,
  // so window pixels are output pixels (no scaling) and --no-ui leaves the panel out.
  const std::vector<std::pair<std::string, std::string>> views = {{"anaglyph", "frame_0002_anaglyph.png"},
                                                                  {"sbs", "frame_0002_sbs.png"},
                                                                  {"left", "left.png"},
                                                                  {"right", "right.png"}};
  for (const auto& [view, ref] : views) {
    const fs::path d = outDir("viewer_" + view);
    ASSERT_EQ(run(d, "--view " + view + kCommon + " --quit-after 3 --no-ui --screenshot shot.png", log, true), 0)
        << log;
    EXPECT_NE(log.find("presented 3 frames"), std::string::npos) << log;
    int maxDiff = 0;
    double over1 = 0;
    std::string error;
    ASSERT_TRUE(compare(d / "shot.png", h / ref, maxDiff, over1, error)) << view << ": " << error;
    // Same layers (the renderer is deterministic, see above); only the display transform differs:
    // the shader's fp32 tonemap/pow vs the CPU's, then UNORM rounding vs lround. That moves a byte
    // by at most 1 where a value sits near a rounding boundary; allow 2 and a 0.1 % tail over 1.
    std::printf("%s: screenshot vs headless: max |diff| %d LSB, %.3f %% of bytes over 1 LSB\n", view.c_str(), maxDiff,
                100.0 * over1);
    EXPECT_LE(maxDiff, 2) << view;
    EXPECT_LE(over1, 0.001) << view;
    EXPECT_GT(spread(d / "shot.png"), 0.03) << view << " screenshot looks blank";
  }
}

/// Bounding box of the pixels of columns [x0, x1) where two same-sized images differ by more than
/// `threshold` in some channel (empty: hi < lo).
struct Box {
  int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1;
};
Box changedBox(const luster::engine::FloatImage& a, const luster::engine::FloatImage& b, uint32_t x0, uint32_t x1,
               float threshold) {
  Box box;
  for (uint32_t y = 0; y < a.height; ++y)
    for (uint32_t x = x0; x < x1; ++x)
      for (uint32_t c = 0; c < 3; ++c)
        if (std::abs(a.at(x, y, c) - b.at(x, y, c)) > threshold) {
          box.x0 = std::min(box.x0, int(x - x0)), box.x1 = std::max(box.x1, int(x - x0));
          box.y0 = std::min(box.y0, int(y)), box.y1 = std::max(box.y1, int(y));
        }
  return box;
}

// The ImGui panel is drawn into each eye after the reprojection, at --hud-depth: shifted by +s px in
// the left eye and -s in the right (s = (f_px b / 2)(1/Z - 1/z_c), as the crosshair), so in a
// side-by-side screenshot the left half's panel sits 2s px right of the right half's. --no-ui
// leaves it out (the shot equals the headless frame, which has no panel).
TEST(DemoViewer, ThePanelIsDrawnPerEyeAtTheHudDepth) {
  REQUIRE_XVFB();
  const fs::path d = outDir("viewer_panel_per_eye");
  const uint32_t w = 320, h = 180;
  const std::string args =
      " --size 320x180 --frames 3 --device cpu --view sbs --rig manual --hud-depth 1 --constraints none.json";
  std::string log;
  ASSERT_EQ(run(d, "--headless --out ." + args, log), 0) << log;
  ASSERT_EQ(run(d, args + " --quit-after 3 --screenshot ui.png", log, true), 0) << log;
  ASSERT_EQ(run(d, args + " --quit-after 3 --no-ui --screenshot noui.png", log, true), 0) << log;
  int maxDiff = 0;
  double over1 = 0;
  std::string error;
  ASSERT_TRUE(compare(d / "noui.png", d / "frame_0002_sbs.png", maxDiff, over1, error)) << error;
  EXPECT_LE(maxDiff, 2) << "--no-ui: the screenshot is not the panel-free headless frame";  // as ScreenshotsMatch...
  luster::engine::FloatImage ui, noui;
  ASSERT_TRUE(luster::engine::readPng((d / "ui.png").string(), ui, error)) << error;
  ASSERT_TRUE(luster::engine::readPng((d / "noui.png").string(), noui, error)) << error;
  ASSERT_EQ(ui.width, 2 * w);
  ASSERT_EQ(ui.height, h);

  luster::engine::Scene scene;
  luster::engine::CameraPath path;
  ASSERT_TRUE(luster::engine::loadAnyScene("", scene, path, error)) << error;
  const float fx = 1.0f / (std::tan(0.5f * path.yfov) * (float(w) / float(h)));
  const float shift = fx * float(w) * 0.5f * 0.065f * 0.5f * (1.0f / 1.0f - 1.0f / 3.0f);
  ASSERT_GT(2.0f * shift, 3.0f) << "the test needs an offset well over its tolerance";
  ASSERT_LT(shift, 7.0f) << "the right eye's panel (at x = 8 - s) must not leave the eye";

  // The panel is there in each half: a large changed region (it fills most of a 320 x 180 eye),
  // and nowhere else than where the panel starts (x = 8 +- s, y = 8) in each eye.
  const Box l = changedBox(ui, noui, 0, w, 0.02f), r = changedBox(ui, noui, w, 2 * w, 0.02f);
  ASSERT_GT(l.x1 - l.x0, 100) << "no panel in the left eye";
  ASSERT_GT(r.x1 - r.x0, 100) << "no panel in the right eye";
  EXPECT_GT(l.y1 - l.y0, 60);
  EXPECT_GT(r.y1 - r.y0, 60);
  EXPECT_NEAR(float(l.x0), 8.0f + shift, 1.5f);
  EXPECT_NEAR(float(r.x0), 8.0f - shift, 1.5f);

  // The offset, sub-pixel: the horizontal shift d that best maps the right half's panel onto the
  // left half's (least squares over the panel's inside, then a parabola through the minimum). The
  // panel's content is the same in both eyes; only its 20 % see-through background differs (the
  // scene's own disparity), so the minimum is sharp. Expected 2s; +-1 px allows for that
  // background and the parabola's bias on bilinearly resampled text.
  const int rows0 = std::max(l.y0, r.y0) + 2, rows1 = std::min(l.y1, r.y1) - 2;
  const int cols0 = r.x0 + 12, cols1 = std::min(l.x1, r.x1) - 24;
  ASSERT_GT(cols1 - cols0, 100);
  auto ssd = [&](int dx) {
    double sum = 0;
    for (int y = rows0; y < rows1; ++y)
      for (int x = cols0; x < cols1; ++x)
        for (uint32_t c = 0; c < 3; ++c) {
          const double e = double(ui.at(uint32_t(x + dx), uint32_t(y), c)) - ui.at(w + uint32_t(x), uint32_t(y), c);
          sum += e * e;
        }
    return sum;
  };
  std::vector<double> cost(25);
  size_t best = 0;
  for (size_t dx = 0; dx < cost.size(); ++dx) {
    cost[dx] = ssd(int(dx));
    if (cost[dx] < cost[best]) best = dx;
  }
  ASSERT_GT(best, 0u) << "no minimum inside the searched shifts";
  ASSERT_LT(best, cost.size() - 1) << "no minimum inside the searched shifts";
  const double cm = cost[best - 1], c0 = cost[best], cp = cost[best + 1];
  const double measured = double(best) + 0.5 * (cm - cp) / (cm - 2.0 * c0 + cp);
  std::printf(
      "panel offset between the eyes: measured %.3f px, expected 2s = %.3f px (s = %.3f); left edges %d / %d"
      " (expected %.2f / %.2f)\n",
      measured, 2.0 * double(shift), double(shift), l.x0, r.x0, 8.0 + double(shift), 8.0 - double(shift));
  EXPECT_NEAR(measured, 2.0 * double(shift), 1.0);
}

TEST(DemoViewer, EveryViewModeAndAResizeWithoutValidationErrors) {
  REQUIRE_XVFB();
  const fs::path d = outDir("viewer_cycle");
  std::string log;
  // 13 views (5 images + 8 maps) x 3 frames on the performance path, the panel on, a resize
  // after frame 5.
  const int rc =
      run(d, "--view-cycle 3 --quit-after 42 --resize-at 5 300x200" + kCommon + " --screenshot shot.png", log, true);
  ASSERT_EQ(rc, 0) << (rc == 3 ? "validation errors:\n" : "") << log;
  EXPECT_NE(log.find("presented 42 frames"), std::string::npos) << log;
  EXPECT_NE(log.find("final window 300x200"), std::string::npos) << log;
  EXPECT_EQ(log.find(" 0 swapchain recreations"), std::string::npos) << "the resize rebuilt nothing:\n" << log;
  EXPECT_GT(spread(d / "shot.png"), 0.03);
  // The two-view references (no maps: the view shows its "performance path only" colour).
  for (const char* method : {"two-view-physical", "two-view-microdisparity"}) {
    ASSERT_EQ(run(d, std::string("--method ") + method + " --view-cycle 2 --quit-after 12" + kCommon, log, true), 0)
        << log;
  }
}

// The viewer with a guard band: its rig and frames are the headless run's (the left eye's
// screenshot equals the headless left.png, the rig measuring the eyes' middle columns in both),
// a map shows the eyes' columns of the wider planes, every view and map presents without
// validation errors, and a click places its anchor on the surface under the clicked output pixel
// (the depth read at the band-shifted column).
TEST(DemoViewer, AGuardBandMatchesHeadlessAndPlacesAnchorsWhereClicked) {
  REQUIRE_XVFB();
  const std::string band = " --guard-band 8";
  std::string log;
  const fs::path h = outDir("viewer_guard_headless"), d = outDir("viewer_guard_left");
  ASSERT_EQ(run(h, "--headless" + kCommon + band + " --out .", log), 0) << log;
  ASSERT_EQ(run(d, "--view left" + kCommon + band + " --quit-after 3 --no-ui --screenshot shot.png", log, true), 0)
      << log;
  int maxDiff = 0;
  double over1 = 0;
  std::string error;
  ASSERT_TRUE(compare(d / "shot.png", h / "left.png", maxDiff, over1, error)) << error;
  EXPECT_LE(maxDiff, 2);  // the display transform's rounding only, as ScreenshotsMatchTheHeadlessFrame
  EXPECT_LE(over1, 0.001);
  // A map of the banded view shows the eyes' columns of its wider planes: the band-less map.
  const fs::path m0 = outDir("viewer_guard_map_none"), m8 = outDir("viewer_guard_map");
  for (const auto& [dir, flags] : {std::pair{m0, std::string()}, std::pair{m8, band}})
    ASSERT_EQ(run(dir, "--view w_e" + kCommon + flags + " --quit-after 3 --no-ui --screenshot shot.png", log, true), 0)
        << log;
  ASSERT_TRUE(compare(m8 / "shot.png", m0 / "shot.png", maxDiff, over1, error)) << error;
  EXPECT_LE(maxDiff, 2) << "the w_e map with the band is not the band-less one";
  EXPECT_LE(over1, 0.001);

  const fs::path c = outDir("viewer_guard_cycle");
  const int rc = run(c,
                     "--view-cycle 2 --quit-after 28" + kCommon + band +
                         " --click-at 1 103,69 --constraints placed.json --save-at-exit",
                     log, true);
  ASSERT_EQ(rc, 0) << (rc == 3 ? "validation errors:\n" : "") << log;
  luster::demo::Anchor banded;
  ASSERT_TRUE(savedAnchor(c, banded, error)) << error << log;
  luster::demo::ProjectedAnchor p;
  ASSERT_TRUE(projectInFrame1(banded.position, p, error)) << error;
  ASSERT_TRUE(p.onScreen);
  EXPECT_NEAR(p.x, 103.5f, 0.05f);
  EXPECT_NEAR(p.y, 69.5f, 0.05f);
  // The same click without the band lands on the same surface point: the depth was read at the
  // clicked pixel's own column of the wider view (projecting back alone cannot tell, any depth on
  // the pixel's ray projects to it). Pixel (103, 69) of frame 1 is a far surface whose neighbour
  // 8 px to the left (the band's shift) is a near one, so a depth read from the unshifted column
  // lands elsewhere.
  const fs::path n = outDir("viewer_guard_none");
  ASSERT_EQ(
      run(n, "--quit-after 3" + kCommon + " --click-at 1 103,69 --constraints placed.json --save-at-exit", log, true),
      0)
      << log;
  luster::demo::Anchor plain;
  ASSERT_TRUE(savedAnchor(n, plain, error)) << error << log;
  EXPECT_LT(glm::length(banded.position - plain.position), 1e-3f * glm::length(plain.position))
      << "band (" << banded.position.x << ", " << banded.position.y << ", " << banded.position.z << ") against none ("
      << plain.position.x << ", " << plain.position.y << ", " << plain.position.z << ")";
}

TEST(DemoViewer, ConstraintFilesLoadOrAreRefused) {
  REQUIRE_XVFB();
  const fs::path d = outDir("viewer_constraints");
  std::ofstream(d / "good.json") << R"({"version": 1, "constraints": [
      {"position": [0, 1, 0], "strength": 4, "falloff": 0.002}, {"position": [1, 0.5, -1], "strength": -2, "falloff": 0.01}]})";
  std::ofstream(d / "bad.json")
      << R"({"version": 1, "constraints": [{"position": [0, 1, 0], "strength": 40, "falloff": 0.002}]})";
  std::string log;
  ASSERT_EQ(run(d, "--constraints good.json --quit-after 3" + kCommon + " --screenshot shot.png", log, true), 0) << log;
  EXPECT_NE(log.find("loaded 2 constraints"), std::string::npos) << log;
  EXPECT_EQ(run(d, "--constraints bad.json --quit-after 3" + kCommon, log, true), 1) << log;
  EXPECT_NE(log.find("refused"), std::string::npos) << log;
  EXPECT_NE(log.find("strength"), std::string::npos) << log;
}

TEST(DemoViewer, AClickPlacesAnAnchorOnTheSurfaceUnderIt) {
  REQUIRE_XVFB();
  const fs::path d = outDir("viewer_click");
  std::string log;
  // Frame 1 of 3 follows the walkthrough at t = 0.5; the click reads that frame's cyclopean depth.
  ASSERT_EQ(run(d, "--click-at 1 70,50 --constraints placed.json --save-at-exit --quit-after 3" + kCommon, log, true),
            0)
      << log;
  luster::demo::Anchor anchor;
  std::string error;
  ASSERT_TRUE(savedAnchor(d, anchor, error)) << error << log;
  luster::demo::ProjectedAnchor p;
  ASSERT_TRUE(projectInFrame1(anchor.position, p, error)) << error;
  ASSERT_TRUE(p.onScreen);
  EXPECT_NEAR(p.x, 70.5f, 0.05f);  // the clicked pixel's centre, back through the same camera
  EXPECT_NEAR(p.y, 50.5f, 0.05f);
}

}  // namespace

// The viewer's auto/manual switch (the R key, here --rig-toggle-at): switched to manual after frame
// 1, the rig keeps the values auto had then (the values an auto run has after the same frame)
// and stays there; without the switch auto keeps adapting.
TEST(DemoViewer, RigToggleKeepsTheAutoValues) {
  REQUIRE_XVFB();
  std::string log;
  auto rigLine = [](const std::string& text) {
    const size_t p = text.find("luster-demo: rig ");
    return p == std::string::npos ? std::string() : text.substr(p, text.find('\n', p) - p);
  };
  const fs::path a = outDir("viewer_rig_auto"), t = outDir("viewer_rig_toggle");
  ASSERT_EQ(run(a, "--no-ui" + kCommon + " --quit-after 2", log, true), 0) << log;
  const std::string autoLine = rigLine(log);
  ASSERT_EQ(run(t, "--no-ui" + kCommon + " --quit-after 3 --rig-toggle-at 1", log, true), 0) << log;
  const std::string toggled = rigLine(log);
  ASSERT_EQ(autoLine.rfind("luster-demo: rig auto, ", 0), 0u) << autoLine;
  ASSERT_EQ(toggled.rfind("luster-demo: rig manual, ", 0), 0u) << toggled;
  // The same numbers after the mode word: manual started from auto's values after frame 1.
  EXPECT_EQ(autoLine.substr(std::string("luster-demo: rig auto").size()),
            toggled.substr(std::string("luster-demo: rig manual").size()));
}
