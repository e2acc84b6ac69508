// Luster engine: scene descriptions (a small JSON format composing glTF files, the built-in
// default scene, lights and a walkthrough) and the one entry point tools use to open any
// scene. The format is specified in docs/scenes.md. No exception leaves these functions.
#pragma once

#include "scene/scene.h"

#include <string>

namespace luster::engine {

/// Loads a scene description. Relative "gltf" paths resolve against the description's
/// folder; a leading "${LUSTER_ASSETS_DIR}" is replaced by assetsDir(). Every field is
/// validated; errors read "<file>: <json path>: <what>", e.g. "x.json: items[1].scale: must
/// be > 0". When the composed scene has no light, lights are added from its bounds
/// (addLightsFromBounds). `walkthrough` (optional) receives the description's walkthrough,
/// or, without one, the built-in scene's own walkthrough for a lone {"builtin": ...} item
/// ("default" or "heavy") and walkthroughFromScene otherwise.
bool loadSceneDescription(const std::string& path, Scene& out, CameraPath* walkthrough, std::string& error);

/// Opens whatever a tool is given: "" -> the default scene and walkthrough; ".gltf"/".glb" ->
/// loadGltf, plus lights from the bounds when the file has none and walkthroughFromScene;
/// ".json" -> loadSceneDescription. Anything else is refused.
bool loadAnyScene(const std::string& pathOrEmpty, Scene& scene, CameraPath& walkthrough, std::string& error);

/// The shared assets folder: $LUSTER_ASSETS_DIR if set and non-empty, else the CMake cache
/// variable LUSTER_ASSETS_DIR baked in at build time.
std::string assetsDir();

/// Appends `src` to `dst` with `transform` applied to instances, lights and cameras
/// (flipWinding recomputed from the composed determinant). Material and texture indices are
/// rebased. Light intensities are unchanged (a scaled item keeps its lights' candela).
void appendScene(Scene& dst, const Scene& src, const glm::mat4& transform);

/// A generated walkthrough: from the first camera (a small sideways dolly keeping its view
/// direction and yfov) when the scene has one, else an arc of six keys in front of the
/// bounds at 2.2 bounding radii, a quarter of the height above the centre, looking at it.
CameraPath walkthroughFromScene(const Scene& scene);

/// Adds two point lights inside the bounds (80% of the height, on a diagonal), each giving
/// about 3 lux at the bounds' centre. For glTF files that come without lights.
void addLightsFromBounds(Scene& scene);

}  // namespace luster::engine
