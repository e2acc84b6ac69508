// Luster engine: glTF 2.0 loader (.gltf with external or data-URI buffers, and .glb).
//
// Produces a flat Scene: every node that carries a mesh becomes one Instance per primitive,
// with its world transform (flipWinding when the determinant is negative). Lights
// (KHR_lights_punctual) and perspective cameras are resolved to world space.
//
// Supported: TRIANGLES primitives (other modes are skipped with a warning), indexed or not,
// POSITION (required), NORMAL (flat normals generated when missing, as the spec says),
// TANGENT (generated from the UVs when missing), TEXCOORD_0; sparse accessors; the core
// metallic-roughness material; textures decoded to RGBA8.
// Refused, with an error naming the file and the mesh/primitive/accessor/node at fault:
// malformed containers or JSON, out-of-range indices of any kind, accessors that overrun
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

/// Extensions a file may list in extensionsRequired: KHR_lights_punctual and
/// KHR_mesh_quantization (integer vertex attributes, which the accessor reader converts).
const std::vector<std::string>& supportedRequiredGltfExtensions();

/// Loads `path` into `out` (replacing its contents). Returns false with `error` set
/// ("<file name>: <what and where>") on any failure; `out` is then unspecified.
/// Non-fatal issues (skipped primitives, ignored features, undecodable images) are appended
/// to `warnings` when given.
bool loadGltf(const std::string& path, Scene& out, std::string& error, std::vector<std::string>* warnings = nullptr);

}  // namespace luster::engine
