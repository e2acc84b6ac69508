// luster-convert: the example scene behind docs/convert.md (hidden flag --make-example DIR).
#pragma once

#include <string>

namespace luster::convert {

/// Ray-casts two glossy spheres in front of a checkered wall (camera: --hfov 60, view distances
/// 1..8) and writes DIR/diffuse.png (8-bit sRGB), DIR/specular.exr (linear HDR),
/// DIR/depth.png (16-bit, --depth-kind linear --near 1 --far 8), DIR/normals.png, and
/// DIR/specular_preview.png (the specular layer tonemapped, for the docs).
bool writeExample(const std::string& dir, std::string& error);

}  // namespace luster::convert
