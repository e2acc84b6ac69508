// luster-convert: the --formats outputs (half-width side-by-side, half-height top-bottom, cross-eyed,
// MPO, JPS) built from the linear left and right eye images. Layouts: docs/convert.md ("Formats").
#pragma once

#include "options.h"

#include <io/image_io.h>

#include <cstdint>
#include <string>
#include <vector>

namespace luster::convert {

/// JPEG quality of stereo.mpo and stereo.jps (high: the highlights' sub-pixel shifts must survive).
constexpr int kJpegQuality = 95;

/// The file name of `f`: kFormatFiles, or with `playerNames` `<stem>` + kFormatPlayerSuffixes.
std::string formatFileName(Format f, bool playerNames, const std::string& stem);

/// The 8-bit sRGB bytes (RGB) of a linear image, by the PNGs' transform (exposure, ACES fit, sRGB).
std::vector<uint8_t> displayRgb(const engine::FloatImage& linear, float exposure);

/// Area-averaged resize of one axis to half its size (rounded down, at least 1 px): what a 3D TV
/// stretches back. Linear values are averaged (before the display transform).
engine::FloatImage halfWidth(const engine::FloatImage& im);
engine::FloatImage halfHeight(const engine::FloatImage& im);
/// [a | b] and a over b; both images of the same size and channel count.
engine::FloatImage sideBySide(const engine::FloatImage& a, const engine::FloatImage& b);
engine::FloatImage topBottom(const engine::FloatImage& a, const engine::FloatImage& b);

/// Writes format `f` of the pair (left, right) to `path` atomically:
///   HalfSbs [L/2 | R/2] (W x H for even W), HalfTb L/2 over R/2, Cross [R | L] (2W x H),
///   Mpo (left image first, then right), Jps [R | L] side-by-side JPEG (the cross-eyed order of the
///   JPS convention: the right eye's image in the left half).
bool writeFormat(Format f, const std::string& path, const engine::FloatImage& left, const engine::FloatImage& right,
                 float exposure, std::string& error);

}  // namespace luster::convert
