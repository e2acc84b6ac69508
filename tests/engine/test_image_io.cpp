// Image files: EXR/PNG round trips, atomic writes, clear errors; readback decoding.
#include <gtest/gtest.h>

#include "engine/engine_shared.h"
#include "io/image_io.h"
#include "test_files.h"

#include <glm/glm.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>

using namespace luster::engine;
namespace fs = std::filesystem;

namespace {
fs::path tempDir() { return luster::test::freshTestDir("luster_image_io"); }
}  // namespace

TEST(EngineImageIo, ExrRoundTripsEveryChannelCount) {
  const fs::path dir = tempDir();
  for (uint32_t channels = 1; channels <= 4; ++channels) {
    FloatImage img;
    img.width = 7;
    img.height = 5;
    img.channels = channels;
    for (uint32_t i = 0; i < 7 * 5 * channels; ++i) img.pixels.push_back(0.001f * float(i * i) - 0.3f);
    const std::string path = (dir / ("c" + std::to_string(channels) + ".exr")).string();
    std::string err;
    ASSERT_TRUE(writeExr(path, img, err)) << err;
    FloatImage back;
    ASSERT_TRUE(readExr(path, back, err)) << err;
    EXPECT_EQ(back.channels, channels);
    EXPECT_EQ(back.pixels, img.pixels);  // 32-bit float: exact
  }
  // The four files and no temporaries left behind.
  size_t files = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    EXPECT_EQ(e.path().string().find(".tmp-"), std::string::npos) << e.path();
    ++files;
  }
  EXPECT_EQ(files, 4u);
  fs::remove_all(dir);
}

TEST(EngineImageIo, PngIsTonemappedSrgb) {
  const fs::path dir = tempDir();
  FloatImage img;
  img.width = 2;
  img.height = 1;
  img.channels = 3;
  img.pixels = {0.0f, 0.0f, 0.0f, 100.0f, 0.18f, 1.0f};
  std::string err;
  const std::string path = (dir / "t.png").string();
  ASSERT_TRUE(writePngTonemapped(path, img, 1.0f, err)) << err;
  FloatImage back;
  ASSERT_TRUE(readPng(path, back, err)) << err;
  ASSERT_EQ(back.channels, 3u);
  EXPECT_EQ(back.at(0, 0, 0), 0.0f);
  EXPECT_NEAR(back.at(1, 0, 0), 1.0f, 1.0f / 255.0f);  // 100 saturates the ACES fit
  const float aces = (0.18f * (2.51f * 0.18f + 0.03f)) / (0.18f * (2.43f * 0.18f + 0.59f) + 0.14f);
  const float srgb = 1.055f * std::pow(aces, 1.0f / 2.4f) - 0.055f;
  EXPECT_NEAR(back.at(1, 0, 1), srgb, 1.0f / 255.0f);
  fs::remove_all(dir);
}

TEST(EngineImageIo, ClearErrors) {
  FloatImage back;
  std::string err;
  EXPECT_FALSE(readExr("/nonexistent/luster.exr", back, err));
  EXPECT_NE(err.find("/nonexistent/luster.exr"), std::string::npos) << err;
  EXPECT_FALSE(readPng("/nonexistent/luster.png", back, err));
  EXPECT_NE(err.find("luster.png"), std::string::npos) << err;
  FloatImage bad;
  bad.width = 4;
  bad.height = 4;
  bad.channels = 3;  // but no pixels
  EXPECT_FALSE(writeExr("/tmp/never.exr", bad, err));
  EXPECT_NE(err.find("holds 0 floats"), std::string::npos) << err;
  EXPECT_FALSE(writePngTonemapped("/nonexistent-dir/x.png", FloatImage{1, 1, 1, {0.5f}}, 1.0f, err));
  EXPECT_FALSE(err.empty());
}

TEST(EngineImageIo, DecodesGBufferFormats) {
  // B10G11R11: 1.0 is exponent 15, mantissa 0 in each field; 0.5 in blue is exponent 14.
  const uint32_t packed = (15u << 6) | ((15u << 6) << 11) | ((14u << 5) << 22);
  float rgb[3];
  unpackB10G11R11(packed, rgb);
  EXPECT_EQ(rgb[0], 1.0f);
  EXPECT_EQ(rgb[1], 1.0f);
  EXPECT_EQ(rgb[2], 0.5f);
  EXPECT_EQ(halfToFloat(0x3C00), 1.0f);
  EXPECT_EQ(halfToFloat(0xC000), -2.0f);

  // Octahedral encode -> SNORM16 -> decode is within 1e-4 rad for normals all over the sphere.
  std::vector<uint8_t> bytes;
  std::vector<glm::vec3> normals;
  for (int i = 0; i < 200; ++i) {
    const float z = 1.0f - 2.0f * (float(i) + 0.5f) / 200.0f, phi = 2.39996f * float(i);
    const float r = std::sqrt(1.0f - z * z);
    const glm::vec3 n(r * std::cos(phi), r * std::sin(phi), z);
    normals.push_back(n);
    const glm::vec2 e = luster::engine::shader::luster_eng_oct_encode(n);
    const int16_t s[2] = {int16_t(std::lround(e.x * 32767.0f)), int16_t(std::lround(e.y * 32767.0f))};
    bytes.insert(bytes.end(), reinterpret_cast<const uint8_t*>(s), reinterpret_cast<const uint8_t*>(s) + 4);
  }
  FloatImage out;
  std::string err;
  ASSERT_TRUE(decodeToRgba(VK_FORMAT_R16G16_SNORM, 200, 1, bytes, out, err)) << err;
  for (int i = 0; i < 200; ++i) {
    const glm::vec3 d(out.at(uint32_t(i), 0, 0), out.at(uint32_t(i), 0, 1), out.at(uint32_t(i), 0, 2));
    // atan2 of |cross| and dot: acos loses everything below ~3e-4 rad in float.
    const float angle = std::atan2(glm::length(glm::cross(d, normals[size_t(i)])), glm::dot(d, normals[size_t(i)]));
    EXPECT_LT(angle, 1e-4f) << i;
  }
  // Sky (cleared to 0) decodes to +Z: sky must be recognised by depth, not by the normal.
  std::vector<uint8_t> zero(4, 0);
  ASSERT_TRUE(decodeToRgba(VK_FORMAT_R16G16_SNORM, 1, 1, zero, out, err));
  EXPECT_EQ(out.at(0, 0, 2), 1.0f);
  EXPECT_FALSE(decodeToRgba(VK_FORMAT_R8_UNORM, 1, 1, zero, out, err));
  EXPECT_FALSE(decodeToRgba(VK_FORMAT_D32_SFLOAT, 2, 1, zero, out, err));
}
