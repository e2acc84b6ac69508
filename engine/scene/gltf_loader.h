// Luster engine: glTF 2.0 loader (.gltf with external or data-URI buffers, and .glb).
//
// Produces a flat Scene: every node that carries a mesh becomes one Instance per primitive,
// with its world transform (flipWinding when the determinant is negative). Lights
// (KHR_lights_punctual) and perspective cameras are resolved to world space.
//
// Supported: TRIANGLES primitives (other modes are dropped with a warning), indexed or not,
// POSITION (required), NORMAL (flat normals generated when missing, as the spec says),
// TANGENT (generated from the UVs when missing), TEXCOORD_0 and TEXCOORD_1; sparse accessors;
// the core metallic-roughness material with emission and alphaMode; textures decoded to RGBA8;
// KHR_lights_punctual, KHR_mesh_quantization, KHR_texture_transform,
// KHR_materials_emissive_strength, KHR_draco_mesh_compression and KHR_materials_clearcoat.
// Refused, with an error naming the file and the mesh/primitive/accessor/node at fault:
// an asset.version other than 2.x or an unmet asset.minVersion, a file with no triangles to
// draw, malformed containers or JSON, out-of-range indices of any kind, accessors that overrun
// their buffer, non-finite vertex data, node cycles, URIs leaving the file's folder, an
// unsupported extension in extensionsRequired, and anything over the limits below.
// No exception leaves these functions. docs/scenes.md has the full rules.
#pragma once

#include "scene/scene.h"

#include <string>
#include <vector>

namespace luster::engine {

/// Limits that keep a hostile or broken file from exhausting memory or the stack.
struct GltfLimits {
  static constexpr size_t kMaxTriangles = size_t(16) << 20;       ///< unique, over all primitives
  static constexpr size_t kMaxDrawnTriangles = size_t(64) << 20;  ///< with instancing
  static constexpr size_t kMaxNodes = 100000;
  static constexpr int kMaxNodeDepth = 256;
  static constexpr int kMaxTextureSize = 8192;  ///< per side
};

/// Extensions a file may list in extensionsRequired (and the optional ones that are used rather
/// than warned about): KHR_lights_punctual, KHR_mesh_quantization (integer vertex attributes,
/// which the accessor reader converts), KHR_texture_transform, KHR_materials_emissive_strength
/// KHR_draco_mesh_compression and KHR_materials_clearcoat (factors and textures).
const std::vector<std::string>& supportedRequiredGltfExtensions();

/// Loads `path` into `out` (replacing its contents). Returns false with `error` set
/// ("<file name>: <what and where>") on any failure; `out` is then unspecified.
/// Non-fatal issues (dropped primitives, unsupported optional extensions, textures replaced by
/// a default, BLEND drawn opaque, ignored features) are appended to `warnings` when given.
bool loadGltf(const std::string& path, Scene& out, std::string& error, std::vector<std::string>* warnings = nullptr);

}  // namespace luster::engine
