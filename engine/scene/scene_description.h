// Luster engine: scene descriptions (a small JSON format composing glTF files, the built-in
// default scene, lights and a walkthrough) and the one entry point tools use to open any
// scene. The format is specified in docs/scenes.md. No exception leaves these functions.
#pragma once

#include "scene/scene.h"

#include <string>
#include <vector>

namespace luster::engine {

/// Loads a scene description. Relative "gltf" paths resolve against the description's
/// folder; a leading "${LUSTER_ASSETS_DIR}" is replaced by assetsDir(). Every field is
/// validated; errors read "<file>: <json path>: <what>", e.g. "x.json: items[1].scale: must
/// be > 0". When the composed scene has no light, lights are added from its bounds
/// (addLightsFromBounds). `walkthrough` (optional) receives the description's walkthrough,
/// or, without one, the built-in scene's own walkthrough for a lone {"builtin": ...} item
/// ("default" or "heavy") and walkthroughFromScene otherwise.
/// The glTF loader's warnings for every item are appended to `warnings` when given.
bool loadSceneDescription(const std::string& path, Scene& out, CameraPath* walkthrough, std::string& error,
                          std::vector<std::string>* warnings = nullptr);

/// Opens whatever a tool is given, with the environment (Scene::environment) on, the procedural
/// studio unless a description names a file or says "environment": false: "" -> the default scene and walkthrough;
/// ".gltf"/".glb" -> loadGltf and walkthroughFromScene, plus addLightsFromBounds (for the walkthrough's middle pose)
/// when the file has no light; ".json" -> loadSceneDescription. Anything else is refused. The loader's warnings
/// (dropped primitives, unsupported optional extensions, textures replaced by a default, BLEND drawn opaque, ...) are
/// appended to `warnings` when given: every program that loads a scene prints them (printSceneWarnings).
bool loadAnyScene(const std::string& pathOrEmpty, Scene& scene, CameraPath& walkthrough, std::string& error,
                  std::vector<std::string>* warnings = nullptr);

/// `--environment FILE` of the programs that load scenes: image-based lighting on, from `file`
/// (an equirectangular .hdr or .exr; checked when the G-buffer pass is created).
void setEnvironmentFile(Scene& scene, const std::string& file);

/// Prints each warning as one line "<program>: warning: <text>" on stderr; returns the count
/// (for the program's summary line).
size_t printSceneWarnings(const char* program, const std::vector<std::string>& warnings);

/// The shared assets folder: $LUSTER_ASSETS_DIR if set and non-empty, else the CMake cache
/// variable LUSTER_ASSETS_DIR baked in at build time.
std::string assetsDir();

/// Appends `src` to `dst` with `transform` applied to instances, lights and cameras
/// (flipWinding recomputed from the composed determinant). Material and texture indices are
/// rebased. Light intensities are unchanged (a scaled item keeps its lights' candela).
void appendScene(Scene& dst, const Scene& src, const glm::mat4& transform);

/// A generated walkthrough: from the first camera (a small sideways dolly keeping its view
/// direction and yfov) when the scene has one, else an arc of seven keys from -60 to +60 degrees
/// around the front (+Z), 15 degrees above the bounds' centre (yfov 60 degrees), each key the
/// framingPose of its direction: the scene fills the frame whatever its size.
CameraPath walkthroughFromScene(const Scene& scene);

/// How much of the frame's half-height and half-width the framed scene may use (the rest is a
/// margin, which also absorbs the spline's chord between keys).
constexpr float kFramingMargin = 0.9f;
/// The narrowest output framing plans for: 4:3 (1280x720 and every other 16:9 output have room
/// to spare horizontally; a portrait window crops the sides).
constexpr float kFramingAspect = 4.0f / 3.0f;

/// The camera pose looking down -dir (dir: from the scene towards the camera, unit or not) that
/// frames the scene most tightly with vertical field of view `yfov`: every vertex inside
/// kFramingMargin of a kFramingAspect frame (wider frames have room to spare), the
/// projection centred (the camera is shifted sideways rather than aimed at the bounds' centre,
/// whose projection perspective moves off-centre). Exact vertices, not the bounding box, so a
/// round object is framed as tightly as a box; proportional to the scene's size.
CameraPose framingPose(const Scene& scene, const glm::vec3& dir, float yfov);

/// Generated lights keep to kLightDistance bounding radii from the centre: outside the bounding
/// sphere, hence outside the bounding box, at any scene size.
constexpr float kLightDistance = 3.0f;
/// Irradiance of the generated key light at the bounds' centre (lux).
constexpr float kKeyLux = 3.0f;

/// Adds one point light for a scene that has none (the environment lights the rest), placed
/// relative to the camera pose `view`: a key light above and to the left of the camera,
/// kLightDistance bounding radii from the bounds' centre (outside the bounds, never inside a lone
/// object) and scaled with the squared distance so its irradiance at the centre is kKeyLux at any
/// scene size.
void addLightsFromBounds(Scene& scene, const CameraPose& view);

}  // namespace luster::engine
