// Radiance .hdr environments that are malformed in their structure: cut off, declaring more pixels
// than the file holds, or run-length codes a decoder cannot finish. Each is refused, promptly and
// before any pixel is allocated, with an error naming the file and the scanline or line at fault.
// (Debian's stb_image loops forever on the first kind and allocates 2 GiB for the second.)
#include "test_files.h"

#include "gbuffer/environment.h"
#include "io/radiance_check.h"

#include <gtest/gtest.h>

#include <stb/stb_image_write.h>

#include <fstream>
#include <iterator>

using namespace luster::engine;
using namespace luster::test;

namespace {

std::vector<uint8_t> readAll(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// An equirectangular test image, run-length encoded as stbi_write_hdr writes 8..32767-wide ones.
std::vector<uint8_t> rleHdr(const std::filesystem::path& dir, int w, int h) {
  std::vector<float> rgb(size_t(w) * h * 3);
  for (size_t i = 0; i < rgb.size(); ++i) rgb[i] = 0.1f + float(i % 11) * 0.4f;
  const auto p = dir / "source.hdr";
  EXPECT_NE(stbi_write_hdr(p.string().c_str(), w, h, 3, rgb.data()), 0);
  return readAll(p);
}

std::string header(int w, int h) {
  return "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y " + std::to_string(h) + " +X " + std::to_string(w) + "\n";
}

/// loadEnvironmentFile on `bytes`: false, with the file's path, the .hdr wording and `problem`.
void expectRefused(const std::filesystem::path& path, const std::vector<uint8_t>& bytes, const std::string& problem) {
  writeBytes(path, bytes.data(), bytes.size());
  EnvironmentImage env;
  env.width = 77;  // the output is left as it was on failure
  std::string err;
  EXPECT_FALSE(loadEnvironmentFile(path.string(), env, err)) << path;
  EXPECT_EQ(env.width, 77u);
  EXPECT_NE(err.find(path.string()), std::string::npos) << err;
  EXPECT_NE(err.find("not a readable Radiance .hdr"), std::string::npos) << err;
  EXPECT_NE(err.find(problem), std::string::npos) << "expected '" << problem << "' in: " << err;
}

std::vector<uint8_t> bytesOf(const std::string& s) { return {s.begin(), s.end()}; }

}  // namespace

TEST(EnvironmentHdr, CutOffAtEveryScanlineIsRefusedNotHung) {
  const auto dir = freshTestDir("engine");
  const std::vector<uint8_t> full = rleHdr(dir, 64, 32);
  RadianceHeader h;
  std::string why;
  ASSERT_TRUE(checkRadianceFile(full.data(), full.size(), h, why)) << why;
  ASSERT_EQ(h.width, 64u);
  ASSERT_EQ(h.height, 32u);
  // Every length from the first pixel byte to one short of the whole file: stb looped forever on
  // these (a zero read past the end is a dump of 0 pixels); a hang here would stop the test at
  // ctest's timeout.
  size_t refused = 0;
  for (size_t n = h.dataOffset; n < full.size(); ++n) {
    RadianceHeader cut;
    std::string reason;
    EXPECT_FALSE(checkRadianceFile(full.data(), n, cut, reason)) << n;
    EXPECT_NE(reason.find("cut off"), std::string::npos) << n << ": " << reason;
    refused += reason.find("cut off") != std::string::npos;
  }
  EXPECT_EQ(refused, full.size() - h.dataOffset);
  // Through the loader, a few lengths (each a file written and read).
  for (size_t n : {h.dataOffset, h.dataOffset + 3, full.size() / 2, full.size() - 1})
    expectRefused(dir / "cut.hdr", std::vector<uint8_t>(full.begin(), full.begin() + long(n)), "cut off");
  // The whole file still loads.
  writeBytes(dir / "whole.hdr", full.data(), full.size());
  EnvironmentImage env;
  ASSERT_TRUE(loadEnvironmentFile((dir / "whole.hdr").string(), env, why)) << why;
  EXPECT_EQ(env.width, 64u);
}

TEST(EnvironmentHdr, DeclaredSizeBeyondTheFileIsRefusedBeforeDecoding) {
  const auto dir = freshTestDir("engine");
  // 16384 x 8192 pixels would be 1.5 GiB of floats; the file holds one scanline's marker.
  std::vector<uint8_t> rle = bytesOf(header(16384, 8192));
  for (uint8_t b : {2, 2, 0x40, 0x00}) rle.push_back(b);
  expectRefused(dir / "huge_rle.hdr", rle, "scanline 0 ends after 0 of 16384 pixels of channel 0");
  // 32768 wide is read flat (4 bytes a pixel): 2 GiB declared, 16 bytes present.
  std::vector<uint8_t> flat = bytesOf(header(32768, 16384));
  flat.resize(flat.size() + 16, 0x80);
  expectRefused(dir / "huge_flat.hdr", flat, "holds 16 bytes of flat RGBE pixels after its header, but 32768x16384");
  // Not 2:1: refused from the header, before stb decodes the pixels.
  std::vector<uint8_t> square = rleHdr(dir, 16, 16);
  writeBytes(dir / "square16.hdr", square.data(), square.size());
  EnvironmentImage env;
  std::string err;
  EXPECT_FALSE(loadEnvironmentFile((dir / "square16.hdr").string(), env, err));
  EXPECT_NE(err.find("must be 2:1 and at least 8x4 pixels, this one is 16x16"), std::string::npos) << err;
}

TEST(EnvironmentHdr, BadHeadersAndRunLengthCodesAreNamed) {
  const auto dir = freshTestDir("engine");
  const auto path = dir / "bad.hdr";
  expectRefused(path, bytesOf("#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n"), "ends inside its header");
  expectRefused(path, bytesOf("#?RADIANCE\nFORMAT=32-bit_rle_xyze\n\n-Y 8 +X 16\n"), "FORMAT=32-bit_rle_rgbe");
  expectRefused(path, bytesOf("#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n+Y 8 +X 16\n"),
                "expected \"-Y <height> +X <width>\"");
  expectRefused(path, bytesOf("#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y -8 +X 16\n"), "expected \"-Y <height>");
  expectRefused(path, bytesOf("#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 99999999 +X 16\n"), "at most 16777216");
  expectRefused(path, bytesOf("#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 0 +X 0\n"), "declares an empty image");
  expectRefused(path, bytesOf("#?RADIANCE\n" + std::string(2000, 'x') + "\n"), "more than the 1023");
  expectRefused(path, bytesOf("#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 8 +X 16"), "resolution line is complete");
  // Run-length codes: take a valid 16 x 8 file and break its first scanline's first code.
  const std::vector<uint8_t> good = rleHdr(dir, 16, 8);
  RadianceHeader h;
  std::string why;
  ASSERT_TRUE(checkRadianceFile(good.data(), good.size(), h, why)) << why;
  const size_t code = h.dataOffset + 4;  // after the scanline marker 2, 2, 0, 16
  std::vector<uint8_t> bad = good;
  bad[code] = 0;  // a dump of 0 pixels: stb would never advance
  expectRefused(path, bad, "scanline 0 channel 0 at byte " + std::to_string(code) + " has a run-length code of 0");
  bad[code] = 17;  // a dump of 17 pixels in a 16-wide scanline
  expectRefused(path, bad, "has a dump of 17 pixels, but only 16 are left in the scanline");
  bad[code] = 128 + 20;  // a run of 20
  expectRefused(path, bad, "has a run of 20 pixels, but only 16 are left");
  bad = good;
  bad[h.dataOffset + 3] = 15;  // the marker's width
  expectRefused(path, bad,
                "scanline 0 at byte " + std::to_string(h.dataOffset) + " declares 15 pixels, the image is 16 wide");
  // A scanline after the first that is not run-length encoded (stb would restart the image).
  bad = good;
  size_t second = 0;
  for (size_t i = h.dataOffset + 4; i + 3 < bad.size(); ++i)
    if (bad[i] == 2 && bad[i + 1] == 2 && bad[i + 2] == 0 && bad[i + 3] == 16) {
      second = i;
      break;
    }
  ASSERT_GT(second, 0u);
  bad[second] = 0x90;
  expectRefused(path, bad, "scanline 1 at byte " + std::to_string(second) + " is not run-length encoded");
}

TEST(EnvironmentHdr, FlatRgbeIsReadExactly) {
  // Flat RGBE (no scanline markers): 4 bytes a pixel, R, G, B mantissas and a shared exponent
  // 128 + 1, so a mantissa m decodes to m / 256 * 2 (stb's ldexp(1, e - 136)).
  const auto dir = freshTestDir("engine");
  std::vector<uint8_t> flat = bytesOf(header(16, 8));
  for (int i = 0; i < 16 * 8; ++i)
    for (uint8_t b : {uint8_t(128 + i % 64), uint8_t(64), uint8_t(200), uint8_t(129)}) flat.push_back(b);
  writeBytes(dir / "flat.hdr", flat.data(), flat.size());
  EnvironmentImage env;
  std::string err;
  ASSERT_TRUE(loadEnvironmentFile((dir / "flat.hdr").string(), env, err)) << err;
  ASSERT_EQ(env.width, 16u);
  ASSERT_EQ(env.height, 8u);
  for (int i = 0; i < 16 * 8; ++i) {
    EXPECT_FLOAT_EQ(env.texels[size_t(i)].x, float(128 + i % 64) / 128.0f);
    EXPECT_FLOAT_EQ(env.texels[size_t(i)].y, 0.5f);
  }
  flat.pop_back();
  expectRefused(dir / "flat_cut.hdr", flat,
                "holds 511 bytes of flat RGBE pixels after its header, but 16x8 pixels need 512");
}
