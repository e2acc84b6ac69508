// luster-convert: one set end to end (checks, reading, the run, writing) and the single-set driver.
#include "convert.h"

#include "checks.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

namespace luster::convert {

namespace fs = std::filesystem;

namespace {

std::string describe(const PreparedSet& set, const Runner& runner, double ms) {
  std::ostringstream s;
  s << set.frame.width << "x" << set.frame.height << ", f_px " << set.camera.fPx << ", interaxial "
    << set.camera.interaxial << ", zero parallax " << set.camera.zeroParallax << ", largest disparity "
    << set.camera.maxAbsDisparityPx << " px; " << std::lround(ms) << " ms on " << runner.deviceName();
  return s.str();
}

}  // namespace

SetOutcome convertSet(const Options& o, const std::vector<Constraint>& constraints, const InputSet& in,
                      const std::string& outDir, const std::string& stem, Runner& runner) {
  SetOutcome r;
  const auto t0 = std::chrono::steady_clock::now();
  PreparedSet set;
  RunResult result;
  if (prepareSet(o, constraints, in, set, r.error)) {
    r.warnings = set.warnings;
    r.largestDisparityPx = set.camera.maxAbsDisparityPx;
    if (runner.run(set, o.dump, result, r.error)) {
      r.holePercent = result.holePercent();
      r.ok = writeOutputs(outDir, result, o, stem, r.error);
      r.description = describe(set, runner, result.ms);
    }
  }
  r.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

int runSingle(const Options& o, const std::vector<Constraint>& constraints, Runner& runner) {
  InputSet in{o.diffuse, o.specular, o.depth, o.normals, o.layers};
  const std::string stem = fs::path(o.layers.empty() ? o.diffuse : o.layers).stem().string();
  // Before anything is read or run: the inputs are files, no output would replace one of them,
  // and the output folder can be written.
  std::vector<NamedPath> inputs = namedInputs(in);
  if (!o.constraintsFile.empty()) inputs.push_back({"--constraints", o.constraintsFile});
  if (!o.cameraJson.empty()) inputs.push_back({"--camera-json", o.cameraJson});
  std::string error;
  if (!checkInputsExist(inputs, error) ||
      !checkOutputsSpareInputs(inputs, o.out, outputFileNames(o, stem), {}, error) ||
      !checkOutputFolder(o.out, error)) {
    std::fprintf(stderr, "luster-convert: error: %s\n", error.c_str());
    return 1;
  }
  const SetOutcome r = convertSet(o, constraints, in, o.out, stem, runner);
  for (const std::string& w : r.warnings) std::fprintf(stderr, "luster-convert: warning: %s\n", w.c_str());
  if (!r.ok) {
    std::fprintf(stderr, "luster-convert: error: %s\n", r.error.c_str());
    return 1;
  }
  std::printf("luster-convert: %s -> %s\n", r.description.c_str(), o.out.c_str());
  return 0;
}

}  // namespace luster::convert
