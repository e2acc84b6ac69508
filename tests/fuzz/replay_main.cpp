// Replays fuzz inputs without libFuzzer: runs LLVMFuzzerInitialize (when the target has one)
// and then LLVMFuzzerTestOneInput on every regular file of every folder (sorted, recursively)
// or file named on the command line. A crash, sanitizer report or failed invariant aborts the
// process, so ctest reports the test as failed. Missing folders are skipped (a target may have
// no regressions yet), but no input at all is a failure. Prints how many inputs ran and how many
// the entry accepted.
#include "fuzz_common.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);
extern "C" int LLVMFuzzerInitialize(int* argc, char*** argv) __attribute__((weak));

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  if (LLVMFuzzerInitialize) LLVMFuzzerInitialize(&argc, &argv);
  std::vector<fs::path> files;
  for (int i = 1; i < argc; ++i) {
    const fs::path p = argv[i];
    std::error_code ec;
    if (fs::is_directory(p, ec)) {
      for (const auto& e : fs::recursive_directory_iterator(p, ec))
        if (e.is_regular_file()) files.push_back(e.path());
    } else if (fs::is_regular_file(p, ec)) {
      files.push_back(p);
    } else {
      std::printf("replay: %s does not exist, skipped\n", p.c_str());
    }
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) {
    std::printf("replay: no inputs found: nothing was replayed\n");
    return 1;
  }
  for (const fs::path& f : files) {
    std::ifstream in(f, std::ios::binary);
    const std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::printf("replay: %s (%zu bytes)\n", f.c_str(), bytes.size());
    std::fflush(stdout);
    LLVMFuzzerTestOneInput(bytes.data(), bytes.size());
  }
  std::printf("replay: %zu inputs, %llu accepted, %llu refused, no crash\n", files.size(),
              static_cast<unsigned long long>(luster::fuzz::acceptedCount()),
              static_cast<unsigned long long>(luster::fuzz::refusedCount()));
  return 0;
}
