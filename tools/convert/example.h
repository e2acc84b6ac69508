// luster-convert: the example scene behind docs/convert.md (hidden flag --make-example DIR).
#pragma once

#include <string>

namespace luster::convert {

/// Ray-casts two glossy spheres in front of a checkered wall (camera: --hfov 60, view distances
/// 1..8) and writes DIR/diffuse.png (8-bit sRGB), DIR/specular.exr (linear HDR),
/// DIR/depth.png (16-bit, --depth-kind linear --near 1 --far 8), DIR/normals.png,
/// DIR/specular_preview.png (the specular layer tonemapped, for the docs), and the same scene as a
/// renderer writes it: DIR/scene.exr (multi-layer, Blender's "ViewLayer.<pass>.<channel>" names,
/// metric depth, world-space normals) with its camera in DIR/camera.json (yawed 25 degrees).
bool writeExample(const std::string& dir, std::string& error);

}  // namespace luster::convert
