// luster-convert: command-line flags, parsed and range-checked without touching any file
// (so that every check is testable without running a conversion). See docs/convert.md.
#pragma once

#include <luster/passes.h>

#include <optional>
#include <string>
#include <vector>

namespace luster::convert {

enum class DepthKind { Linear, Inverse, Disparity, Metric };

/// Extra output formats (--formats), each a file in the set's output folder.
enum class Format : uint32_t { HalfSbs, HalfTb, Cross, Mpo, Jps, Count };
/// The --formats names ("half-sbs", ...) and their files ("sbs_half.png", ...), by Format.
extern const char* const kFormatNames[size_t(Format::Count)];
extern const char* const kFormatFiles[size_t(Format::Count)];
/// The suffixed names written with --player-names (`<stem>_Half_SBS.png`, ...), by Format.
extern const char* const kFormatPlayerSuffixes[size_t(Format::Count)];

/// Limits on input images (documented in docs/convert.md).
constexpr uint32_t kMaxImageSide = 16384;         ///< the library's own maximum per side
constexpr uint64_t kMaxImagePixels = 1ull << 26;  ///< 64 Mpx: ~7 GB of frame + outputs in memory
/// Largest per-eye disparity, in pixels (the library's maxDisparityPx ceiling).
constexpr float kMaxDisparityPx = 512.0f;
/// Metric depth at or beyond which a pixel is sky (Cycles writes 1e10 for the background).
constexpr float kDefaultSkyDepth = 1.0e9f;

struct Options {
  // One input set, or a batch list.
  std::string diffuse, specular, depth, normals;
  std::string layers;      ///< --layers FILE.exr: a renderer's multi-layer EXR instead of the four files
  std::string cameraJson;  ///< --camera-json FILE: world-to-view matrix and hfov for --layers
  std::string batch;
  std::string out;
  std::vector<Format> formats;  ///< --formats, in the order given, no repeats
  bool playerNames = false;     ///< --player-names: name the formats with the suffixes players detect
  bool force = false;           ///< --force: convert batch sets whose outputs are up to date too
  std::string report;           ///< --report FILE: the batch summary as JSON
  // Depth interpretation and camera.
  DepthKind depthKind = DepthKind::Linear;
  std::optional<float> nearZ, farZ;   ///< linear / inverse
  std::optional<float> skyDepth;      ///< metric: values >= it (and +inf) are sky; default kDefaultSkyDepth
  bool hfovSet = false;               ///< --hfov given (else --camera-json's, or 60)
  std::optional<float> zeroParallax;  ///< z_c; default 2 / (1/near + 1/far)
  std::optional<float> maxDisparity;  ///< P, px; default kDefaultMaxDisparity
  std::optional<float> interaxial;    ///< b, the units of near/far
  float hfovDeg = 60.0f;
  // Microdisparity and reprojection.
  float wb = 1.5f, cmax = 0.03f, edgeThreshold = 0.02f;
  std::string constraintsFile;
  DibrMode mode = DibrMode::Exact;
  uint32_t steps = 8;
  float exposure = 1.0f;
  bool cpu = false;
  bool dump = false;
  bool dumpPreviews = false;  ///< hidden: --dump-previews (PNG previews of the maps, for the docs)
  std::string makeExample;    ///< hidden: --make-example DIR (writes the example scene's inputs)
  std::string mpoInfo;        ///< hidden: --mpo-info FILE (prints an MPO's MP index, for the docs)
  bool help = false;
};

constexpr float kDefaultMaxDisparity = 8.0f;

/// Parses argv[1..] into `out` and checks every value's range and the flags' combinations.
/// false: `error` is one sentence naming the flag. `--help` sets out.help and returns true.
bool parseOptions(const std::vector<std::string>& args, Options& out, std::string& error);

/// The --help text.
std::string usage();

/// Reads a --constraints JSON file: {"constraints": [{"x":..,"y":..,"h":..,"eps":..}, ...]}
/// (x, y in output px, pixel centres at +0.5; h = strength, |h| <= 16; eps > 0, 1/px^2, default 1e-3).
bool loadConstraints(const std::string& path, std::vector<Constraint>& out, std::string& error);

}  // namespace luster::convert
