// Helpers for the luster-convert tests: temp folders, writing inputs, running the binary.
#pragma once

#include "png16.h"
#include "test_files.h"

#include <io/image_io.h>
#include <luster/reference.h>

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

namespace luster::test {

namespace fs = std::filesystem;

/// A fresh folder per test (left for inspection; the next run of the same test removes it).
inline std::string tempDir() { return freshTestDir("luster_convert").string(); }

struct ToolRun {
  int rc = -1;
  std::string out, err;
};

/// Runs luster-convert with `args` (already shell-quoted where needed).
inline ToolRun runTool(const std::string& args, const std::string& scratch) {
  const std::string o = scratch + "/stdout.txt", e = scratch + "/stderr.txt";
  const std::string cmd = std::string("'") + LUSTER_CONVERT_EXE + "' " + args + " > '" + o + "' 2> '" + e + "'";
  const int status = std::system(cmd.c_str());
  ToolRun r;
  r.rc = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = readText(o);
  r.err = readText(e);
  return r;
}

/// True when `dir` does not exist or holds no files at all (recursively).
inline bool noFiles(const std::string& dir) {
  if (!fs::exists(dir)) return true;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (!e.is_directory()) return false;
  return true;
}

inline void writeExrOrDie(const std::string& path, uint32_t w, uint32_t h, uint32_t channels,
                          const std::vector<float>& px) {
  engine::FloatImage im;
  im.width = w;
  im.height = h;
  im.channels = channels;
  im.pixels = px;
  std::string err;
  ASSERT_TRUE(engine::writeExr(path, im, err)) << err;
}

inline void writeDepthPng16(const std::string& path, uint32_t w, uint32_t h, const std::vector<float>& v01) {
  std::vector<uint16_t> q(v01.size());
  for (size_t i = 0; i < v01.size(); ++i)
    q[i] = uint16_t(std::lround(std::fmin(std::fmax(v01[i], 0.0f), 1.0f) * 65535.0f));
  std::string err;
  ASSERT_TRUE(convert::writePng16(path, w, h, 1, q, err)) << err;
}

inline std::vector<float> rgb(const std::vector<cpu::Vec4>& px) {
  std::vector<float> out;
  for (const cpu::Vec4& p : px) out.insert(out.end(), {p[0], p[1], p[2]});
  return out;
}

inline std::vector<cpu::Vec4> readRgba(const std::string& path) {
  engine::FloatImage im;
  std::string err;
  EXPECT_TRUE(engine::readExr(path, im, err)) << err;
  std::vector<cpu::Vec4> out(size_t(im.width) * im.height);
  for (size_t i = 0; i < out.size(); ++i)
    for (uint32_t c = 0; c < 4; ++c) out[i][c] = c < im.channels ? im.pixels[i * im.channels + c] : 1.0f;
  return out;
}

}  // namespace luster::test
