// luster-convert: a minimal 16-bit PNG writer (stb_image_write only writes 8-bit PNGs).
// Used for 16-bit depth maps by --make-example and the tests. Uncompressed (stored) deflate
// blocks: simple, exact, larger files. Written atomically (tmp + rename) like engine/io.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace luster::convert {

/// `values` holds width * height * channels samples (channels 1 = grey, 2 = grey+alpha, 3 = RGB,
/// 4 = RGBA), top row first. false + `error` on failure.
bool writePng16(const std::string& path, uint32_t width, uint32_t height, uint32_t channels,
                const std::vector<uint16_t>& values, std::string& error);

}  // namespace luster::convert
