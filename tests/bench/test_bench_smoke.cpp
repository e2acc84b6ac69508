// A short smoke run of luster-bench: the report is complete, every error is finite, the references
// compared with themselves give infinite PSNR (written as 999) and zero holes, and with b = 0 every
// single-sampled performance-path mode reproduces its reference exactly. No assertion on times.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

namespace fs = std::filesystem;

namespace {

nlohmann::json runBench(const std::string& name, const std::string& extra) {
  const fs::path out = fs::temp_directory_path() / ("luster-bench-smoke-" + name);
  fs::remove_all(out);
  const std::string cmd = std::string(LUSTER_BENCH_EXE) + " --size 96x54 --frames 2 --error-frames 1 --quick --device cpu --out " +
                          out.string() + " " + extra + " > " + (out.string() + ".log") + " 2>&1";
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
  std::set<std::string> names;
  for (const auto& m : j["methods"]) {
    const std::string name = m["name"];
    names.insert(name);
    for (const char* k : {"median", "p10", "p90"}) {
      ASSERT_TRUE(m["frame_ms"][k].is_number()) << name << " frame_ms." << k;
      EXPECT_GT(double(m["frame_ms"][k]), 0.0) << name;
    }
    ASSERT_TRUE(m.contains("passes_ms")) << name;
    const auto& e = m["error"];
    for (const char* k : {"psnr_db", "ssim", "hole_percent", "diffuse_psnr_db", "specular_psnr_db",
                          "vs_physical_psnr_db"}) {
      ASSERT_TRUE(e[k].is_number()) << name << " error." << k << " is not a finite number";
      EXPECT_TRUE(std::isfinite(double(e[k]))) << name << " " << k;
    }
    EXPECT_TRUE(e["reference"].is_string()) << name;
    for (const char* eye : {"left", "right"}) {
      for (const char* k : {"composite_psnr_db", "composite_ssim", "diffuse_psnr_db", "diffuse_ssim", "specular_psnr_db",
                            "specular_ssim", "hole_percent"}) {
        ASSERT_TRUE(e["per_eye"][eye][k].is_number()) << name << " per_eye." << eye << "." << k;
      }
    }
    if (m["reference_method"] == true) {
      EXPECT_EQ(double(e["psnr_db"]), 999.0) << name << " against itself must be identical";
      EXPECT_EQ(double(e["ssim"]), 1.0) << name;
      EXPECT_EQ(double(e["hole_percent"]), 0.0) << name;
    }
  }
  for (const char* required : {"two-view-physical", "two-view-on-surface", "two-view-microdisparity", "copy-floor",
                               "dibr-fast-on-surface", "dibr-search8-microdisparity", "dibr-exact-microdisparity",
                               "dibr-exact-microdisparity-ss2"}) {
    EXPECT_EQ(names.count(required), 1u) << required;
  }
  EXPECT_TRUE(j["ratios"]["perf_over_two_view"].is_number());
  EXPECT_TRUE(j["ratios"]["reproject_over_floor"].is_number());
}

TEST(BenchSmoke, ZeroInteraxialGivesZeroErrorForEveryMode) {
  // With b = 0 both eyes see the centre view: the eye G-buffers equal the cyclopean one, so every
  // single-sampled mode reproduces its reference bit for bit. Supersampled (ss2) runs render the
  // centre view at 2x2 and filter it, which the 1x references do not: they are excluded.
  const nlohmann::json j = runBench("b0", "--interaxial 0");
  ASSERT_TRUE(j.is_object());
  int checked = 0;
  for (const auto& m : j["methods"]) {
    const std::string name = m["name"];
    if (name.rfind("dibr-", 0) != 0 || name.find("-ss2") != std::string::npos) continue;
    EXPECT_EQ(double(m["error"]["psnr_db"]), 999.0) << name;
    EXPECT_EQ(double(m["error"]["hole_percent"]), 0.0) << name;
    ++checked;
  }
  EXPECT_GE(checked, 6);
}
