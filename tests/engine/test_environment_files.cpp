// The environment on the CPU: .hdr/.exr files read or refused with an error naming the file and
// the problem, and the SH irradiance exact where 9 coefficients are exact (bands 0 and 1).
#include "environment_test_util.h"
#include "test_files.h"

#include <gtest/gtest.h>

#include <stb/stb_image_write.h>

#include <cmath>
#include <limits>

using namespace luster::engine;
using namespace luster::test;

namespace {

void expectRefused(const std::string& path, const std::string& problem) {
  EnvironmentImage env;
  std::string err;
  EXPECT_FALSE(loadEnvironmentFile(path, env, err)) << path;
  EXPECT_NE(err.find(path), std::string::npos) << "the error must name the file: " << err;
  EXPECT_NE(err.find(problem), std::string::npos) << "expected '" << problem << "' in: " << err;
}

}  // namespace

TEST(EnvironmentFiles, ReadsHdrAndExr) {
  const auto dir = freshTestDir("engine");
  std::vector<float> rgb(16 * 8 * 3);
  for (size_t i = 0; i < rgb.size(); ++i) rgb[i] = 0.25f + float(i % 7);
  const std::string hdr = (dir / "small.hdr").string();
  ASSERT_NE(stbi_write_hdr(hdr.c_str(), 16, 8, 3, rgb.data()), 0);
  EnvironmentImage env;
  std::string err;
  ASSERT_TRUE(loadEnvironmentFile(hdr, env, err)) << err;
  ASSERT_EQ(env.width, 16u);
  ASSERT_EQ(env.height, 8u);
  for (size_t i = 0; i < env.texels.size(); ++i)
    for (int k = 0; k < 3; ++k)  // RGBE: 8-bit mantissas with a shared exponent, < 1 % of the largest channel
      EXPECT_NEAR(env.texels[i][k], rgb[3 * i + size_t(k)], 0.01f * 7.0f);
  const std::string exr = (dir / "small.exr").string();
  ASSERT_TRUE(writeEnvironmentExr(exr, 32, [](const glm::vec3& d) { return glm::vec3(d.y + 1.0f); }));
  ASSERT_TRUE(loadEnvironmentFile(exr, env, err)) << err;
  EXPECT_EQ(env.width, 32u);
  EXPECT_GT(env.at(0, 0).x, 1.9f);   // top row: +Y
  EXPECT_LT(env.at(0, 15).x, 0.1f);  // bottom row: -Y
}

TEST(EnvironmentFiles, BadInputIsRefusedNamingFileAndProblem) {
  const auto dir = freshTestDir("engine");
  expectRefused((dir / "missing.hdr").string(), "not found");
  writeText(dir / "sky.png", "not an environment");
  expectRefused((dir / "sky.png").string(), "expected an equirectangular .hdr or .exr");
  writeText(dir / "garbage.hdr", "#?RADIANCE\nthis is not a picture\n");
  expectRefused((dir / "garbage.hdr").string(), "not a readable Radiance .hdr");
  writeText(dir / "garbage.exr", "not an exr");
  expectRefused((dir / "garbage.exr").string(), "not a readable EXR");
  // Not 2:1.
  std::vector<float> square(16 * 16 * 3, 1.0f);
  const std::string sq = (dir / "square.hdr").string();
  ASSERT_NE(stbi_write_hdr(sq.c_str(), 16, 16, 3, square.data()), 0);
  expectRefused(sq, "must be 2:1");
  // NaN, infinite and negative texels (EXR holds them; RGBE cannot).
  const float bad[3] = {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(), -1.0f};
  const char* words[3] = {"NaN", "infinite", "negative"};
  for (int b = 0; b < 3; ++b) {
    const std::string p = (dir / ("bad" + std::to_string(b) + ".exr")).string();
    ASSERT_TRUE(writeEnvironmentExr(
        p, 16, [&](const glm::vec3& d) { return d.x > 0.9f ? glm::vec3(bad[b]) : glm::vec3(1.0f); }));
    expectRefused(p, words[b]);
  }
}

TEST(EnvironmentSh, IrradianceIsExactForBandsZeroAndOne) {
  // L(d) = a + b . d has irradiance E(n) = pi a + (2 pi / 3) b . n exactly: 9 SH coefficients
  // hold it; the projection's quadrature (64x32 midpoint rule) is good to ~1e-3.
  const glm::vec3 b(0.3f, -0.5f, 0.2f);
  EnvironmentImage env;
  env.width = 64;
  env.height = 32;
  for (uint32_t y = 0; y < env.height; ++y)
    for (uint32_t x = 0; x < env.width; ++x) {
      const glm::vec3 d = shader::luster_eng_equirect_dir(
          glm::vec2((float(x) + 0.5f) / float(env.width), (float(y) + 0.5f) / float(env.height)));
      env.texels.push_back(glm::vec3(1.0f + glm::dot(b, d)));
    }
  glm::vec4 sh[9];
  projectIrradianceSh(env, sh);
  const float pi = 3.14159265f;
  for (const glm::vec3 n : {glm::vec3(0, 1, 0), glm::vec3(0, -1, 0), glm::normalize(glm::vec3(1, 0.3f, -0.7f))}) {
    const float want = pi + 2.0f * pi / 3.0f * glm::dot(b, n);
    EXPECT_NEAR(shader::luster_eng_sh_irradiance(sh, n).x, want, 5e-3f * pi);
  }
}

TEST(EnvironmentStudio, IsHdrFiniteAndHasItsLights) {
  const EnvironmentImage env = makeStudioEnvironment();
  ASSERT_EQ(env.width, 2 * env.height);
  float peak = 0.0f, darkest = 1e9f;
  for (const glm::vec3& c : env.texels) {
    ASSERT_TRUE(std::isfinite(c.x) && c.x >= 0.0f);
    peak = std::max(peak, c.x);
    darkest = std::min(darkest, c.x);
  }
  EXPECT_GT(peak, 100.0f);  // the sun disc: HDR, far above the backdrop
  EXPECT_LT(darkest, 0.1f);
  glm::vec4 sh[9];
  projectIrradianceSh(env, sh);
  // More light from above than from below (the ground is darker than the sky and the softboxes).
  EXPECT_GT(shader::luster_eng_sh_irradiance(sh, glm::vec3(0, 1, 0)).x,
            2.0f * shader::luster_eng_sh_irradiance(sh, glm::vec3(0, -1, 0)).x);
}
