// luster-convert --layers: a multi-layer EXR in Blender's layout ("ViewLayer.DiffCol.R", ...,
// "ViewLayer.Depth.Z", "ViewLayer.Normal.X"), written by the project's own writer, combined into
// diffuse = DiffCol (DiffDir + DiffInd) + Emit, specular = GlossCol (GlossDir + GlossInd), metric
// depth and view-space normals (rotated with --camera-json or the header's worldToCamera).
#include "convert.h"
#include "convert_test_util.h"
#include "layers.h"
#include "options.h"

#include <array>
#include <cmath>
#include <fstream>

namespace luster::test {
namespace {

constexpr uint32_t W = 20, H = 12;
const std::array<const char*, 9> kPasses = {"DiffCol",  "DiffDir", "DiffInd", "GlossCol", "GlossDir",
                                            "GlossInd", "Emit",    "Normal",  "Depth"};

/// A rotation about y by 30 degrees (world to view) and its transpose (view to world).
const double kC = std::cos(0.5235987755982988), kS = std::sin(0.5235987755982988);
const std::array<float, 16> kWorldToView = {float(kC), 0, float(-kS), 0, 0, 1, 0, 0,
                                            float(kS), 0, float(kC),  0, 0, 0, 0, 1};

/// The value of pass p, component c at pixel i (distinct everywhere so that a mix-up shows).
float passValue(size_t p, size_t c, size_t i) {
  return 0.05f + 0.01f * float(p) + 0.003f * float(c) + 0.0004f * float(i);
}

/// The view-space normal at pixel i (unit, facing the camera), and the world-space one written.
std::array<float, 3> viewNormal(size_t i) {
  const double a = 0.4 * std::sin(0.3 * double(i)), b = 0.3 * std::cos(0.2 * double(i));
  const double l = std::sqrt(a * a + b * b + 1.0);
  return {float(a / l), float(b / l), float(1.0 / l)};
}

/// Writes the passes with `prefix` ("ViewLayer.", "", "RenderLayer.") and the depth channel named
/// `depthName`; `skip` drops one pass; `header` puts the camera into the EXR header.
void writeBlenderExr(const std::string& path, const std::string& prefix, const std::string& depthName,
                     const std::string& skip = "", bool header = false, float nanAt = -1.0f) {
  std::vector<convert::NamedChannel> ch;
  const size_t n = size_t(W) * H;
  for (size_t p = 0; p < kPasses.size(); ++p) {
    const std::string pass = kPasses[p];
    if (pass == skip) continue;
    if (pass == "Depth") {
      std::vector<float> z(n);
      for (size_t i = 0; i < n; ++i) z[i] = 2.0f + 0.1f * float(i % W);
      if (nanAt >= 0.0f) z[size_t(nanAt)] = std::nanf("");
      ch.push_back({depthName, z});
      continue;
    }
    const char* comps = pass == "Normal" ? "XYZ" : "RGB";
    for (size_t c = 0; c < 3; ++c) {
      std::vector<float> v(n);
      for (size_t i = 0; i < n; ++i) {
        if (pass == "Normal") {
          const auto nv = viewNormal(i);  // world = transpose(R) * view
          v[i] = kWorldToView[c] * nv[0] + kWorldToView[4 + c] * nv[1] + kWorldToView[8 + c] * nv[2];
        } else {
          v[i] = passValue(p, c, i);
        }
      }
      ch.push_back({prefix + pass + "." + comps[c], v});
    }
  }
  ch.push_back({prefix + "Combined.R", std::vector<float>(n, 0.5f)});  // present in Blender's files, unused
  std::string err;
  ASSERT_TRUE(convert::writeLayersExr(path, W, H, ch, header ? &kWorldToView : nullptr, err)) << err;
}

void writeCameraJson(const std::string& path, const std::string& hfov = "50") {
  std::ofstream j(path);
  j << "{\"world_to_view\": [";
  for (int r = 0; r < 4; ++r) {
    j << (r ? ", [" : "[");
    for (int c = 0; c < 4; ++c) j << (c ? ", " : "") << kWorldToView[size_t(r) * 4 + size_t(c)];
    j << "]";
  }
  j << "], \"hfov_deg\": " << hfov << "}";
}

bool prepare(const std::vector<std::string>& args, convert::PreparedSet& set, std::string& err) {
  convert::Options o;
  if (!convert::parseOptions(args, o, err)) return false;
  return convert::prepareSet(o, {}, {"", "", "", "", o.layers}, set, err);
}

void expectCombined(const convert::PreparedSet& set, bool normalsRotated) {
  ASSERT_EQ(set.frame.width, W);
  const size_t n = size_t(W) * H;
  double worstColour = 0.0, worstNormal = 0.0;
  for (size_t i = 0; i < n; ++i) {
    for (size_t c = 0; c < 3; ++c) {
      const float d = passValue(0, c, i) * (passValue(1, c, i) + passValue(2, c, i)) + passValue(6, c, i);
      const float s = passValue(3, c, i) * (passValue(4, c, i) + passValue(5, c, i));
      worstColour = std::max({worstColour, double(std::fabs(set.frame.diffuse[i][c] - d)),
                              double(std::fabs(set.frame.specular[i][c] - s))});
      const float want = normalsRotated ? viewNormal(i)[c] : (c == 2 ? 1.0f : 0.0f);
      worstNormal = std::max(worstNormal, double(std::fabs(set.frame.normal[i][c] - want)));
    }
    // Metric depth: z = 2 + 0.1 x, znear = 2 (the nearest pixel), reversed-Z depth = znear / z.
    EXPECT_NEAR(set.frame.depth[i], 2.0 / (2.0 + 0.1 * double(i % W)), 1e-6) << i;
  }
  EXPECT_LT(worstColour, 1e-6);  // the same float products as the formula: exact up to rounding
  EXPECT_LT(worstNormal, 1e-6);  // a rotation and its transpose: float rounding only
  EXPECT_FLOAT_EQ(set.camera.znear, 2.0f);
}

TEST(ConvertLayers, BlenderMultiLayerExrIsCombinedAndNormalsRotated) {
  const std::string dir = tempDir();
  writeBlenderExr(dir + "/render.exr", "ViewLayer.", "ViewLayer.Depth.Z");
  writeCameraJson(dir + "/camera.json");
  convert::PreparedSet set;
  std::string err;
  ASSERT_TRUE(
      prepare({"--layers", dir + "/render.exr", "--camera-json", dir + "/camera.json", "--out", dir + "/o"}, set, err))
      << err;
  expectCombined(set, true);
  EXPECT_NEAR(set.camera.hfovRad, 50.0 * M_PI / 180.0, 1e-6);  // the camera file's hfov_deg
  // The camera from the EXR header's worldToCamera instead of --camera-json (hfov: the default 60).
  writeBlenderExr(dir + "/header.exr", "ViewLayer.", "ViewLayer.Depth.Z", "", true);
  ASSERT_TRUE(prepare({"--layers", dir + "/header.exr", "--out", dir + "/o"}, set, err)) << err;
  expectCombined(set, true);
  EXPECT_NEAR(set.camera.hfovRad, 60.0 * M_PI / 180.0, 1e-6);
  // Without a camera: the world-space normals are not used (warned), the constant normal is.
  ASSERT_TRUE(prepare({"--layers", dir + "/render.exr", "--out", dir + "/o"}, set, err)) << err;
  expectCombined(set, false);
  bool warned = false;
  for (const std::string& w : set.warnings)
    warned = warned || w.find("Normal pass is in world space and no camera was given") != std::string::npos;
  EXPECT_TRUE(warned);
}

TEST(ConvertLayers, CommonChannelNamingVariantsAreAccepted) {
  const std::string dir = tempDir();
  writeCameraJson(dir + "/camera.json");
  struct Variant {
    const char *prefix, *depth;
  } variants[] = {
      {"", "Depth.Z"}, {"RenderLayer.", "RenderLayer.Z.Z"}, {"ViewLayer.", "Z"}, {"Layer 1.", "Layer 1.Depth.V"}};
  for (const Variant& v : variants) {
    const std::string path = dir + "/v.exr";
    writeBlenderExr(path, v.prefix, v.depth);
    convert::PreparedSet set;
    std::string err;
    ASSERT_TRUE(prepare({"--layers", path, "--camera-json", dir + "/camera.json", "--out", dir + "/o"}, set, err))
        << v.prefix << " " << v.depth << ": " << err;
    expectCombined(set, true);
  }
}

TEST(ConvertLayers, MissingPassesAndBadFlagsAreRefused) {
  const std::string dir = tempDir();
  convert::PreparedSet set;
  std::string err;
  writeBlenderExr(dir + "/nogloss.exr", "ViewLayer.", "ViewLayer.Depth.Z", "GlossDir");
  EXPECT_FALSE(prepare({"--layers", dir + "/nogloss.exr", "--out", dir + "/o"}, set, err));
  EXPECT_NE(err.find("lacks the GlossDir pass in layer 'ViewLayer' (it has Depth, DiffCol, DiffDir, DiffInd, Emit, "
                     "GlossCol, GlossInd, Normal)"),
            std::string::npos)
      << err;
  writeBlenderExr(dir + "/noind.exr", "ViewLayer.", "ViewLayer.Depth.Z", "DiffInd");
  ASSERT_TRUE(prepare({"--layers", dir + "/noind.exr", "--out", dir + "/o"}, set, err)) << err;
  EXPECT_NE(set.warnings[0].find("no DiffInd pass: taken as 0"), std::string::npos) << set.warnings[0];
  writeBlenderExr(dir + "/nan.exr", "ViewLayer.", "ViewLayer.Depth.Z", "", false, 7.0f);
  EXPECT_FALSE(prepare({"--layers", dir + "/nan.exr", "--out", dir + "/o"}, set, err));
  EXPECT_NE(err.find("pixel (7, 0) has a non-finite depth"), std::string::npos) << err;
  writeExrOrDie(dir + "/plain.exr", W, H, 3, std::vector<float>(size_t(W) * H * 3, 0.5f));
  EXPECT_FALSE(prepare({"--layers", dir + "/plain.exr", "--out", dir + "/o"}, set, err));
  EXPECT_NE(err.find("has no DiffCol pass"), std::string::npos) << err;
  writeBlenderExr(dir + "/ok.exr", "ViewLayer.", "ViewLayer.Depth.Z");
  writeCameraJson(dir + "/cam.json", "50");
  EXPECT_FALSE(prepare({"--layers", dir + "/ok.exr", "--camera-json", dir + "/cam.json", "--hfov", "40", "--out", "o"},
                       set, err));
  EXPECT_NE(err.find("disagrees with hfov_deg"), std::string::npos) << err;
  std::ofstream(dir + "/bad.json") << R"({"world_to_view": [[1, 0, 0], [0, 1, 0]]})";
  EXPECT_FALSE(prepare({"--layers", dir + "/ok.exr", "--camera-json", dir + "/bad.json", "--out", "o"}, set, err));
  EXPECT_NE(err.find("must be 4 rows of 4 finite numbers"), std::string::npos) << err;
  convert::Options o;
  EXPECT_FALSE(convert::parseOptions({"--layers", "a.exr", "--depth-kind", "linear", "--out", "o"}, o, err));
  EXPECT_NE(err.find("--depth-kind must be metric there"), std::string::npos) << err;
  EXPECT_FALSE(convert::parseOptions({"--layers", "a.exr", "--diffuse", "d.png", "--out", "o"}, o, err));
  EXPECT_NE(err.find("--layers replaces --diffuse"), std::string::npos) << err;
}

TEST(ConvertLayers, LayersConvertLikeTheEquivalentSeparateFiles) {
  // The tool on the multi-layer EXR and on separate files holding the combined layers, the metric
  // depth and the view-space normals: the same eyes (the inputs are the same floats).
  const std::string dir = tempDir();
  writeBlenderExr(dir + "/render.exr", "ViewLayer.", "ViewLayer.Depth.Z");
  writeCameraJson(dir + "/camera.json");
  convert::PreparedSet set;
  std::string err;
  ASSERT_TRUE(prepare({"--layers", dir + "/render.exr", "--camera-json", dir + "/camera.json", "--out", "o"}, set, err))
      << err;
  const size_t n = size_t(W) * H;
  std::vector<float> d, s, z(n), nrm;
  for (size_t i = 0; i < n; ++i) {
    for (size_t c = 0; c < 3; ++c) {
      d.push_back(set.frame.diffuse[i][c]);
      s.push_back(set.frame.specular[i][c]);
      nrm.push_back(viewNormal(i)[c]);
    }
    z[i] = 2.0f + 0.1f * float(i % W);
  }
  writeExrOrDie(dir + "/d.exr", W, H, 3, d);
  writeExrOrDie(dir + "/s.exr", W, H, 3, s);
  writeExrOrDie(dir + "/z.exr", W, H, 1, z);
  writeExrOrDie(dir + "/n.exr", W, H, 3, nrm);
  const std::string common = " --max-disparity 2 --cpu";
  ToolRun a = runTool(
      "--layers '" + dir + "/render.exr' --camera-json '" + dir + "/camera.json' --out '" + dir + "/a'" + common, dir);
  ASSERT_EQ(a.rc, 0) << a.err;
  ToolRun b =
      runTool("--diffuse '" + dir + "/d.exr' --specular '" + dir + "/s.exr' --depth '" + dir + "/z.exr' --normals '" +
                  dir + "/n.exr' --depth-kind metric --hfov 50 --out '" + dir + "/b'" + common,
              dir);
  ASSERT_EQ(b.rc, 0) << b.err;
  const auto la = readRgba(dir + "/a/left.exr"), lb = readRgba(dir + "/b/left.exr");
  const auto ra = readRgba(dir + "/a/right.exr"), rb = readRgba(dir + "/b/right.exr");
  ASSERT_EQ(la.size(), n);
  double worst = 0.0;
  for (size_t i = 0; i < n; ++i)
    for (size_t c = 0; c < 4; ++c)
      worst = std::max({worst, double(std::fabs(la[i][c] - lb[i][c])), double(std::fabs(ra[i][c] - rb[i][c]))});
  EXPECT_LT(worst, 1e-6);  // normals pass through a rotation and back: float rounding at most
}

}  // namespace
}  // namespace luster::test
