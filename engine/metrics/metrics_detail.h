// Luster engine metrics: helpers shared by the metrics sources (not installed, not public API).
#pragma once

#include "metrics/metrics.h"

namespace luster::metrics::detail {

/// Throws std::invalid_argument naming `function` unless a and b have equal, consistent sizes
/// (a null pixel pointer is accepted only for an empty image).
void requireSameSize(ImageView a, ImageView b, const char* function);

/// Rec. 709 luma / luminance weights; applied to sRGB-encoded values this is luma (Y'),
/// applied to linear values it is relative luminance (Y).
inline double rec709(double r, double g, double b) { return 0.2126 * r + 0.7152 * g + 0.0722 * b; }

}  // namespace luster::metrics::detail
