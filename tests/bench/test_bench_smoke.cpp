// A short smoke run of luster-bench: the report is complete, every error is finite, every error's
// default reference is the 4x4 anti-aliased one (the 1-spp one in error.aliased), the references
// compared with themselves give infinite PSNR (written as 999) and zero holes, the two-view-render
// baseline reproduces two-view-physical's composite, the regions, ghost count and temporal error
// are reported, the ratios are the documented quotients of the medians, and with b = 0 every
// single-sampled performance-path mode and every peer reproduces its 1-spp reference exactly. No
// assertion on times.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <sys/wait.h>

namespace fs = std::filesystem;

namespace {

fs::path smokeOut(const std::string& name) { return fs::temp_directory_path() / ("luster-bench-smoke-" + name); }

nlohmann::json runBench(const std::string& name, const std::string& extra) {
  const fs::path out = smokeOut(name);
  fs::remove_all(out);
  const std::string cmd = std::string(LUSTER_BENCH_EXE) +
                          " --size 96x54 --frames 2 --error-frames 1 --quick --device cpu --out " + out.string() + " " +
                          extra + " > " + (out.string() + ".log") + " 2>&1";
  const int rc = std::system(cmd.c_str());
  EXPECT_EQ(rc, 0) << cmd;
  std::ifstream f(out / "bench.json");
  EXPECT_TRUE(f.good()) << "no bench.json in " << out;
  EXPECT_TRUE(fs::exists(out / "bench.csv"));
  EXPECT_TRUE(fs::exists(out / "speed_vs_error.svg"));
  nlohmann::json j;
  if (f.good()) f >> j;
  return j;
}

}  // namespace

TEST(BenchSmoke, ReportIsCompleteAndErrorsAreFinite) {
  const nlohmann::json j = runBench("default", "");
  ASSERT_TRUE(j.is_object());
  for (const char* key : {"device", "width", "height", "frames", "scene", "methods", "ratios"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["width"], 96);
  EXPECT_EQ(j["height"], 54);
  EXPECT_EQ(j["output_format"], "rgba16f");  // the default layer format
  // The automatic rig is the default: one rig per walkthrough frame, recorded with its budget.
  ASSERT_TRUE(j.contains("rig"));
  EXPECT_EQ(j["rig"]["mode"], "auto");
  EXPECT_EQ(j["rig"]["comfort_crossed_pct"], 2);
  EXPECT_EQ(j["rig"]["comfort_uncrossed_pct"], 1);
  ASSERT_EQ(j["rig"]["frames"].size(), 2u);
  for (const auto& f : j["rig"]["frames"]) {
    EXPECT_GT(double(f["interaxial"]), 0.0);
    EXPECT_GT(double(f["zero_parallax"]), 0.0);
  }
  EXPECT_GT(double(j["near_plane"]), 0.0);
  std::set<std::string> names;
  std::map<std::string, double> median, passes, psnr;
  std::map<std::string, std::string> reference;
  int ghostCrops = 0;
  for (const auto& m : j["methods"]) {
    const std::string name = m["name"];
    names.insert(name);
    for (const char* k : {"median", "p10", "p90"}) {
      ASSERT_TRUE(m["frame_ms"][k].is_number()) << name << " frame_ms." << k;
      EXPECT_GT(double(m["frame_ms"][k]), 0.0) << name;
    }
    median[name] = m["frame_ms"]["median"];
    ASSERT_TRUE(m.contains("passes_ms")) << name;
    if (m["passes_ms"]["total"].is_number()) passes[name] = m["passes_ms"]["total"];
    ASSERT_TRUE(m["role"].is_string()) << name;
    const std::string role = m["role"];
    EXPECT_TRUE(role == "reference" || role == "baseline" || role == "performance" || role == "floor" ||
                role == "component" || role == "peer")
        << name << " role " << role;
    EXPECT_EQ(m["reference_method"] == true, role == "reference") << name;
    const bool aa = name.size() > 3 && name.compare(name.size() - 3, 3, "-aa") == 0;
    EXPECT_EQ(m["timed_in_rotation"] == true, !aa) << name << ": the -aa references are rendered on error frames only";
    const auto& e = m["error"];
    EXPECT_TRUE(e["reference"].is_string()) << name;
    if (e["reference"].is_string()) reference[name] = e["reference"];
    if (e["psnr_db"].is_number()) psnr[name] = e["psnr_db"];
    if (role == "component") {  // one-view-gbuffer: no images, nothing compared
      EXPECT_TRUE(e["psnr_db"].is_null()) << name;
      EXPECT_EQ(e["frames_compared"], 0) << name;
      continue;
    }
    // The baseline writes composites only: its separate layers are not compared.
    std::vector<const char*> keys = {"psnr_db", "ssim", "hole_percent", "vs_physical_psnr_db"};
    std::vector<const char*> eyeKeys = {"composite_psnr_db", "composite_ssim", "hole_percent"};
    if (role != "baseline") {
      keys.insert(keys.end(), {"diffuse_psnr_db", "specular_psnr_db"});
      eyeKeys.insert(eyeKeys.end(), {"diffuse_psnr_db", "diffuse_ssim", "specular_psnr_db", "specular_ssim"});
    }
    for (const char* k : keys) {
      ASSERT_TRUE(e[k].is_number()) << name << " error." << k << " is not a finite number";
      EXPECT_TRUE(std::isfinite(double(e[k]))) << name << " " << k;
    }
    for (const char* eye : {"left", "right"}) {
      for (const char* k : eyeKeys) {
        ASSERT_TRUE(e["per_eye"][eye][k].is_number()) << name << " per_eye." << eye << "." << k;
      }
    }
    // Every error is against the anti-aliased reference; the 1-spp reading is error.aliased.
    const std::string errorReference = e["reference"];
    EXPECT_TRUE(errorReference.size() > 3 && errorReference.compare(errorReference.size() - 3, 3, "-aa") == 0)
        << name << " reference " << errorReference;
    if (!aa) {
      EXPECT_EQ(e["aliased"]["reference"].get<std::string>() + "-aa", errorReference) << name;
      ASSERT_TRUE(e["aliased"]["psnr_db"].is_number()) << name;
    }
    for (const char* region : {"edge_band", "disocclusion", "thin", "highlight", "interior"}) {
      ASSERT_TRUE(e["regions"].contains(region)) << name << " " << region;
      ASSERT_TRUE(e["regions"][region]["pixel_percent"].is_number()) << name << " " << region;
    }
    // The default scene always has silhouettes and a smooth interior (thin structures and
    // highlights may be absent at 96x54: null PSNR there).
    for (const char* region : {"edge_band", "interior"}) {
      ASSERT_TRUE(e["regions"][region]["psnr_db"].is_number()) << name << " " << region;
      EXPECT_GT(double(e["regions"][region]["pixel_percent"]), 0.0) << name << " " << region;
    }
    ASSERT_TRUE(e["ghosts_per_1000_edge_px"].is_number()) << name;
    EXPECT_GE(double(e["ghosts_per_1000_edge_px"]), 0.0) << name;
    // Each eye's ghost crop is written exactly where that eye has ghosts (one error frame: it is the
    // image frame), for every method but the references.
    for (const char* eye : {"left", "right"}) {
      const auto& g = e["per_eye"][eye]["ghosts_per_1000_edge_px"];
      ASSERT_TRUE(g.is_number()) << name << " " << eye;
      const fs::path crop =
          smokeOut("default") / "images" / (name + "_ghosts_crop_" + (std::string(eye) == "left" ? "L" : "R") + ".png");
      const bool expected = role != "reference" && double(g) > 0.0;
      EXPECT_EQ(fs::exists(crop), expected) << crop;
      ghostCrops += expected ? 1 : 0;
    }
    ASSERT_TRUE(e["temporal_psnr_db"].is_number()) << name;
    ASSERT_TRUE(e["temporal_unstable_fraction"].is_number()) << name;
    EXPECT_TRUE(double(e["temporal_unstable_fraction"]) >= 0.0 && double(e["temporal_unstable_fraction"]) <= 1.0);
    if (role == "baseline") {
      // Same shading as two-view-physical, only stored differently (tests/engine
      // TwoViewRender.* bounds it per pixel): far above any reprojection error.
      EXPECT_EQ(errorReference, "two-view-physical-aa") << name;
      EXPECT_EQ(e["aliased"]["reference"], "two-view-physical") << name;
      EXPECT_GE(double(e["aliased"]["psnr_db"]), 50.0) << name;
      EXPECT_EQ(double(e["hole_percent"]), 0.0) << name;
    }
    if (aa) {
      EXPECT_EQ(errorReference, name);
      EXPECT_EQ(double(e["psnr_db"]), 999.0) << name << " against itself must be identical";
      EXPECT_EQ(double(e["ssim"]), 1.0) << name;
      EXPECT_EQ(double(e["hole_percent"]), 0.0) << name;
      EXPECT_EQ(double(e["ghosts_per_1000_edge_px"]), 0.0) << name;
      EXPECT_EQ(double(e["temporal_psnr_db"]), 999.0) << name;
    } else if (role == "reference") {
      EXPECT_EQ(double(e["aliased"]["psnr_db"]), 999.0) << name << " against itself must be identical";
      // 1 spp against 4x4 of the same view: only the anti-aliasing differs, a real but bounded error.
      EXPECT_LT(double(e["psnr_db"]), 999.0) << name;
      EXPECT_GT(double(e["psnr_db"]), 15.0) << name;
    }
  }
  EXPECT_GT(ghostCrops, 0) << "identity and the peers have ghosts at any b > 0: some crop must be written";
  for (const char* required :
       {"two-view-physical", "two-view-on-surface", "two-view-microdisparity", "two-view-physical-aa",
        "two-view-on-surface-aa", "two-view-microdisparity-aa", "two-view-render", "one-view-gbuffer", "copy-floor",
        "dibr-fast-on-surface", "dibr-search8-microdisparity", "dibr-exact-microdisparity",
        "dibr-exact-microdisparity-ss2", "identity", "peer-cryengine", "peer-cryengine-microdisparity",
        "peer-insomniac16"}) {
    EXPECT_EQ(names.count(required), 1u) << required;
  }
  const auto& r = j["ratios"];
  for (const char* k : {"perf_over_two_view", "perf_over_two_view_render", "perf_over_two_view_microdisparity",
                        "reproject_over_floor", "passes_over_gbuffer"}) {
    ASSERT_TRUE(r[k].is_number()) << k;
  }
  // The ratios are the documented quotients (bench.json rounds every number to 4 decimals).
  const std::string exact = "dibr-exact-microdisparity";
  auto near = [](double a, double b) { return std::abs(a - b) <= 1e-3 * std::max(1.0, std::abs(b)); };
  EXPECT_EQ(double(r["perf_over_two_view"]), double(r["perf_over_two_view_render"]));
  EXPECT_TRUE(near(r["perf_over_two_view"], median[exact] / median["two-view-render"])) << r;
  EXPECT_TRUE(near(r["perf_over_two_view_microdisparity"], median[exact] / median["two-view-microdisparity"])) << r;
  EXPECT_TRUE(near(r["reproject_over_floor"], passes[exact] / passes["copy-floor"])) << r;
  EXPECT_TRUE(near(r["passes_over_gbuffer"], passes[exact] / median["one-view-gbuffer"])) << r;
  // Frame by frame: median and spread of exact / two-view-render; one timed frame here, so all three
  // are that frame's ratio, the quotient of the medians.
  const auto& paired = r["perf_over_two_view_paired"];
  ASSERT_TRUE(paired.is_object()) << r;
  EXPECT_TRUE(near(paired["median"], r["perf_over_two_view"])) << r;
  EXPECT_LE(double(paired["p10"]), double(paired["median"])) << r;
  EXPECT_GE(double(paired["p90"]), double(paired["median"])) << r;
  // Luster's exact mode over CryENGINE's post stereo, both against the anti-aliased on-surface
  // reference, over the whole image and over the edge band.
  const auto& gain = r["exact_gain_over_cryengine_db"];
  ASSERT_TRUE(gain.is_object()) << r;
  ASSERT_TRUE(gain["whole"].is_number()) << r;
  ASSERT_TRUE(gain["edge_band"].is_number()) << r;
  EXPECT_TRUE(near(gain["whole"], psnr["dibr-exact-on-surface"] - psnr["peer-cryengine"])) << r;
  EXPECT_EQ(reference["peer-cryengine"], "two-view-on-surface-aa");
  EXPECT_EQ(reference["peer-cryengine-microdisparity"], "two-view-microdisparity-aa");
  EXPECT_EQ(reference["peer-insomniac16"], "two-view-on-surface-aa");
  EXPECT_EQ(reference["identity"], "two-view-on-surface-aa");
}

TEST(BenchSmoke, ZeroInteraxialGivesZeroErrorForEveryMode) {
  // With b = 0 both eyes see the centre view: the eye G-buffers equal the cyclopean one, so every
  // single-sampled mode reproduces its 1-spp reference (error.aliased) bit for bit. Supersampled
  // (ss2) runs render the centre view at 2x2 and filter it, which the 1x references do not: they
  // are excluded.
  const nlohmann::json j = runBench("b0", "--interaxial 0");
  EXPECT_EQ(j["rig"]["mode"], "manual");  // --interaxial implies the manual rig
  EXPECT_EQ(j["rig"]["interaxial"]["max"], 0);
  ASSERT_TRUE(j.is_object());
  int checked = 0;
  for (const auto& m : j["methods"]) {
    const std::string name = m["name"];
    // The peers and the identity too: with every disparity 0 their one fetch is the own texel.
    const bool peer = m["role"] == "peer";
    if ((name.rfind("dibr-", 0) != 0 && !peer) || name.find("-ss2") != std::string::npos) continue;
    EXPECT_EQ(double(m["error"]["aliased"]["psnr_db"]), 999.0) << name;
    EXPECT_EQ(double(m["error"]["hole_percent"]), 0.0) << name;
    ++checked;
  }
  EXPECT_GE(checked, 10);
}

TEST(BenchSmoke, B10G11R11OutputsAreRecordedAndExactAtZeroInteraxial) {
  // --output-format b10g11r11: every method writes the smaller format (the references too), so at
  // b = 0 each single-sampled mode still equals its 1-spp reference bit for bit; no alpha, so no
  // holes are seen.
  const nlohmann::json j = runBench("b10g11r11", "--interaxial 0 --output-format b10g11r11");
  ASSERT_TRUE(j.is_object());
  EXPECT_EQ(j["output_format"], "b10g11r11");
  int checked = 0;
  for (const auto& m : j["methods"]) {
    const std::string name = m["name"];
    if (name.rfind("dibr-", 0) != 0 || name.find("-ss2") != std::string::npos) continue;
    EXPECT_EQ(double(m["error"]["aliased"]["psnr_db"]), 999.0) << name;
    EXPECT_EQ(double(m["error"]["hole_percent"]), 0.0) << name;
    ++checked;
  }
  EXPECT_GE(checked, 6);
  const std::string cmd = std::string(LUSTER_BENCH_EXE) + " --output-format rgba8 > /dev/null 2>&1";
  const int rc = std::system(cmd.c_str());
  EXPECT_TRUE(WIFEXITED(rc) && WEXITSTATUS(rc) == 2) << "an unknown output format must be refused (exit 2)";
}
