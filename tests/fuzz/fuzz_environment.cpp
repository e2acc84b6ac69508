// Fuzz target: the environment loader (luster::engine::loadEnvironmentFile) on bytes written to a
// file in a private temporary folder: sky.exr when they start with OpenEXR's magic number (the
// engine's readExr, tinyexr), otherwise sky.hdr (the Radiance check of engine/io/radiance_check.h,
// then stb_image's decoder). An accepted environment must be 2:1, at least 8x4, at most the loader's
// source width, and hold finite radiance in [0, kMaxRadiance]; a refusal must say why. libFuzzer's
// -timeout catches a decoder that no longer ends, -rss_limit_mb one that allocates from a header.
#include "fuzz_common.h"

#include "gbuffer/environment.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace luster::engine;
  const bool exr = size >= 4 && data[0] == 0x76 && data[1] == 0x2f && data[2] == 0x31 && data[3] == 0x01;
  const std::string path = luster::fuzz::writeInput("environment", exr ? "sky.exr" : "sky.hdr", data, size);
  EnvironmentImage env;
  std::string error;
  const bool ok = loadEnvironmentFile(path, env, error);
  luster::fuzz::countResult(ok, error);
  if (ok) {
    LUSTER_FUZZ_CHECK(env.width >= 8 && env.width == 2 * env.height && env.width <= kMaxSourceWidth);
    LUSTER_FUZZ_CHECK(env.texels.size() == size_t(env.width) * env.height);
    for (const glm::vec3& c : env.texels)
      for (int k = 0; k < 3; ++k) LUSTER_FUZZ_CHECK(std::isfinite(c[k]) && c[k] >= 0.0f && c[k] <= kMaxRadiance);
  } else {
    LUSTER_FUZZ_CHECK(!error.empty() && error.find(path) != std::string::npos);
  }
  return 0;
}
