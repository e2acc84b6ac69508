// luster-convert: reads one input set (PNG 8/16-bit or EXR), validates every pixel, and builds
// the cpu::Frame and cpu::Settings the library runs on (camera model: docs/convert.md).
#pragma once

#include "options.h"

#include <io/image_io.h>
#include <luster/reference.h>

#include <string>
#include <vector>

namespace luster::convert {

/// One set of input files (paths as given or resolved against a batch list's folder).
struct InputSet {
  std::string diffuse, specular, depth, normals;  ///< normals may be empty
  std::string layers;                             ///< a multi-layer EXR instead of the four files
  /// The files of the set that exist as inputs (for the path checks and the batch's up-to-date test).
  std::vector<std::string> files() const;
};

/// A decoded image file. PNG samples are in [0,1] (8- or 16-bit, no sRGB decoding); EXR as stored.
struct LoadedImage {
  engine::FloatImage image;
  bool png = false;
  uint32_t bitDepth = 32;  ///< 8 or 16 for PNG, 32 for EXR (float)
};

/// Reads a PNG or EXR by its magic bytes. Checks the size limits (from the header, before
/// decoding), truncation, channel layout, and that every sample is finite.
/// `role` ("diffuse", ...) prefixes the messages. `allowPlusInf`: +inf samples pass (metric depth: sky).
bool readImageFile(const std::string& role, const std::string& path, LoadedImage& out, std::string& error,
                   bool allowPlusInf = false);

/// Checks that `path` names a readable regular file (a directory, a missing path, a device are
/// refused with a sentence naming `role` and `path`). Reads nothing but the file's status.
bool checkInputPath(const std::string& role, const std::string& path, std::string& error);

/// The camera the set is rendered with and the numbers derived from it (reported by the tool).
struct Camera {
  float hfovRad = 0, fPx = 0;  ///< focal length in output pixels (= m[0][0] * W / 2)
  float znear = 0;             ///< the projection's near plane (depth = znear / z)
  float interaxial = 0, zeroParallax = 0;
  float maxAbsDisparityPx = 0;  ///< over the image's pixels
  uint64_t skyPixels = 0;       ///< metric depth: pixels at or beyond --sky-depth (at infinity)
};

/// Everything the library needs for one set.
struct PreparedSet {
  cpu::Frame frame;
  cpu::Settings settings;
  Camera camera;
  std::vector<std::string> warnings;  ///< an absurd rig and the like: printed, not fatal
};

/// Loads and validates every file of `set`, converts the depth with o.depthKind, builds the
/// projection, derives the interaxial, and fills the settings. Nothing is written.
bool prepareSet(const Options& o, const std::vector<Constraint>& constraints, const InputSet& set, PreparedSet& out,
                std::string& error);

/// sRGB-encoded [0,1] to linear (the standard piecewise curve).
float srgbDecode(float c);

}  // namespace luster::convert
