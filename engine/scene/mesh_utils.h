// Luster engine: mesh helpers shared by the glTF loader and the procedural default scene:
// bounds, generated normals and tangents, and primitive shapes with analytic normals/tangents.
#pragma once

#include "scene/scene.h"

namespace luster::engine {

/// Sets mesh.boundsMin/boundsMax from the vertices (zero box when there are none).
void computeMeshBounds(Mesh& mesh);

/// Flat normals, as the glTF spec asks for when NORMAL is missing: every triangle gets its
/// own three vertices (the mesh is unwelded), so vertex count becomes index count.
void generateFlatNormals(Mesh& mesh);

/// Per-vertex tangents from the UV gradient (accumulated over the triangles, Gram-Schmidt
/// against the normal, w = handedness). Where UVs are degenerate, any unit vector
/// perpendicular to the normal is used, so the TBN frame is always orthonormal.
void generateTangents(Mesh& mesh);

/// A UV sphere centred at the origin. segments around +Y, rings pole to pole.
Mesh makeUvSphere(float radius, int segments = 64, int rings = 32);

/// An axis-aligned box centred at the origin with full extents `size`; 24 vertices so every
/// face has its own normal and the edges stay sharp.
Mesh makeBox(const glm::vec3& size);

/// A capped cylinder along +Y, centred at the origin; sides smooth, caps flat. `stacks` splits
/// the side into that many rings of quads (same shape, more vertices: a column of game-like
/// tessellation).
Mesh makeCylinder(float radius, float height, int segments = 32, int stacks = 1);

/// A torus around +Y centred at the origin: the tube of radius `minor` follows the circle of
/// radius `major` in the XZ plane; `segments` around the ring, `sides` around the tube.
Mesh makeTorus(float major, float minor, int segments = 64, int sides = 24);

}  // namespace luster::engine
