// Test support: a fresh temporary folder per test and whole-file reads and writes.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace luster::test {

/// A fresh, empty folder <gtest temp dir>/<group>/<suite>.<test> for the running test (what an
/// earlier run of the same test left there is removed first; this run's files stay for inspection).
std::filesystem::path freshTestDir(const std::string& group);

void writeBytes(const std::filesystem::path& path, const void* data, size_t size);
void writeText(const std::filesystem::path& path, const std::string& text);
/// The whole file; empty when it cannot be read.
std::vector<uint8_t> readBytes(const std::filesystem::path& path);
std::string readText(const std::filesystem::path& path);

}  // namespace luster::test
