// Luster engine: the in-memory scene every loader produces and every renderer consumes.
//
// Conventions (glTF's): right-handed world, +Y up, metres; a camera looks down its local -Z.
// Loaders flatten the node hierarchy into instances with world transforms, so the
// renderer never walks a graph.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace luster::engine {

/// One decoded image, RGBA8, top row first. Mipmaps are built on upload.
struct Texture {
  uint32_t width = 0;
  uint32_t height = 0;
  std::vector<uint8_t> rgba8;  ///< width * height * 4 bytes
  bool srgb = false;           ///< base colour textures are sRGB; data textures (normal, MR) are not
};

/// Which UV set a texture reads and how (KHR_texture_transform): uv' = T(offset) * R(rotation) *
/// S(scale) * uv, i.e. u' = cos(r) sx u + sin(r) sy v + ox, v' = -sin(r) sx u + cos(r) sy v + oy
/// (the rotation turns the UVs counter-clockwise in the image's y-down frame).
struct TextureTransform {
  glm::vec2 offset{0.0f};
  float rotation = 0.0f;  ///< radians
  glm::vec2 scale{1.0f};
  int texCoord = 0;  ///< 0 = Vertex::uv (TEXCOORD_0), 1 = Vertex::uv1 (TEXCOORD_1)

  /// The 2x3 affine map as two rows (a, b, c): u' = row0 . (u, v, 1), v' = row1 . (u, v, 1).
  void rows(glm::vec3& row0, glm::vec3& row1) const;
};

/// How a material's alpha (base colour factor alpha * texture alpha) is used (glTF alphaMode).
enum class AlphaMode {
  Opaque,  ///< alpha ignored
  Mask,    ///< alpha-tested against alphaCutoff in the G-buffer
  Blend,   ///< not in the G-buffer: forward-shaded per eye after the passes, blended over (docs/gbuffer.md)
};

/// glTF metallic-roughness material (core), factors multiplied with textures.
struct Material {
  glm::vec4 baseColorFactor{1.0f};
  float metallicFactor = 1.0f;
  float roughnessFactor = 1.0f;
  float normalScale = 1.0f;
  glm::vec3 emissiveFactor{0.0f};     ///< linear radiance, KHR_materials_emissive_strength applied
  int baseColorTexture = -1;          ///< index into Scene::textures, -1 = none
  int metallicRoughnessTexture = -1;  ///< glTF packing: G = roughness, B = metallic
  int normalTexture = -1;             ///< tangent-space normal map
  int emissiveTexture = -1;           ///< sRGB, multiplies emissiveFactor
  /// KHR_materials_clearcoat: a second, dielectric (F0 0.04) GGX lobe over the material.
  float clearcoatFactor = 0.0f;           ///< 0 = no coat
  float clearcoatRoughnessFactor = 0.0f;  ///< perceptual roughness of the coat
  int clearcoatTexture = -1;              ///< R multiplies clearcoatFactor
  int clearcoatRoughnessTexture = -1;     ///< G multiplies clearcoatRoughnessFactor
  /// Per texture slot (TextureSlot order).
  TextureTransform uvTransform[6];
  AlphaMode alphaMode = AlphaMode::Opaque;
  float alphaCutoff = 0.5f;  ///< Mask only: alpha < cutoff is cut out
  /// KHR_materials_transmission's transmissionFactor in [0, 1] (its texture is not read). > 0: the
  /// material is transparent like BLEND, with the IOR-free approximation of docs/gbuffer.md.
  float transmission = 0.0f;
  /// Drawn per eye after the passes (BLEND or transmission), not in the G-buffer.
  bool transparent() const { return alphaMode == AlphaMode::Blend || transmission > 0.0f; }
  bool doubleSided = false;
  std::string name;
};

/// Index of a texture slot in Material::uvTransform.
enum TextureSlot : int {
  kSlotBaseColor = 0,
  kSlotMetallicRoughness = 1,
  kSlotNormal = 2,
  kSlotEmissive = 3,
  kSlotClearcoat = 4,
  kSlotClearcoatRoughness = 5,
};

struct Vertex {
  glm::vec3 position{0.0f};
  glm::vec3 normal{0.0f, 0.0f, 1.0f};
  glm::vec4 tangent{1.0f, 0.0f, 0.0f, 1.0f};  ///< xyz tangent, w = bitangent sign
  glm::vec2 uv{0.0f};                         ///< TEXCOORD_0
  glm::vec2 uv1{0.0f};                        ///< TEXCOORD_1 (0 when the mesh has none)
};

/// One indexed triangle list with one material (a glTF primitive).
struct Mesh {
  std::vector<Vertex> vertices;
  std::vector<uint32_t> indices;               ///< every index < vertices.size(), count divisible by 3
  int material = -1;                           ///< -1 = the default material
  glm::vec3 boundsMin{0.0f}, boundsMax{0.0f};  ///< object-space AABB
};

/// A mesh placed in the world. flipWinding is set when det(transform) < 0 (glTF spec:
/// a mirrored node reverses the front-face winding).
struct Instance {
  int mesh = 0;
  glm::mat4 transform{1.0f};
  bool flipWinding = false;
  /// First-person geometry (a held tool): `transform` is object to CAMERA, not to world; drawn only
  /// in views that ask for it (ViewParams::firstPerson), into the G-buffer's first-person mask too.
  bool firstPerson = false;
};

/// KHR_lights_punctual, resolved to world space. Intensity in glTF units
/// (candela for point/spot, lux for directional).
struct Light {
  enum class Type { Point, Spot, Directional };
  Type type = Type::Point;
  glm::vec3 position{0.0f};
  glm::vec3 direction{0.0f, 0.0f, -1.0f};  ///< world-space direction the light points to
  glm::vec3 color{1.0f};
  float intensity = 1.0f;
  float range = 0.0f;  ///< 0 = infinite
  float innerConeAngle = 0.0f;
  float outerConeAngle = 0.7853982f;
};

/// A perspective camera resolved to world space.
struct Camera {
  glm::mat4 world{1.0f};  ///< camera-to-world
  float yfov = 0.8f;      ///< radians
  float znear = 0.05f;
  float zfar = 0.0f;  ///< 0 = infinite far plane
  std::string name;
};

/// The near plane as a fraction of the scene's bounding-box diagonal (Scene::nearPlane).
inline constexpr float kNearPlaneOfDiagonal = 0.005f;
/// The largest near plane (the fixed value of earlier versions), and that of a scene without extent.
inline constexpr float kMaxNearPlane = 0.05f;
/// Image-based lighting (engine/gbuffer/environment.h): an HDR environment that lights the scene
/// (irradiance SH into the diffuse layer, GGX prefiltered radiance into the specular layer) and is
/// drawn as the background. Off in a Scene built by hand; loadAnyScene turns it on unless a scene
/// description says "environment": false.
struct EnvironmentSettings {
  bool enabled = false;
  std::string file;  ///< equirectangular .hdr or .exr (2:1); empty = the procedural studio
};

struct Scene {
  std::string name;
  std::vector<Mesh> meshes;
  std::vector<Material> materials;
  std::vector<Texture> textures;
  std::vector<Instance> instances;
  std::vector<Light> lights;
  std::vector<Camera> cameras;
  glm::vec3 boundsMin{0.0f}, boundsMax{0.0f};  ///< world-space AABB of all instances
  glm::vec3 ambient{0.03f};                    ///< small constant ambient radiance (unused with an environment)
  EnvironmentSettings environment;

  /// Recomputes boundsMin/boundsMax from the instances' mesh bounds.
  void updateBounds();
  /// The near plane every renderer of this scene uses: kNearPlaneOfDiagonal x the bounds'
  /// diagonal, at most kMaxNearPlane (kMaxNearPlane for empty or degenerate bounds). Small scenes
  /// get a near plane in proportion to their size, so a tightly framed small object does not clip;
  /// scenes over 10 units across keep the 0.05 of before (their images are unchanged). With the
  /// reversed-Z infinite projection (engine/stereo.h) float depth keeps its relative precision at
  /// any distance, so a near plane far in front of any geometry costs nothing; the far plane is at
  /// infinity (docs/stereo.md, "Near plane").
  float nearPlane() const;
  size_t triangleCount() const;
};

/// A camera pose on a walkthrough.
struct CameraPose {
  glm::vec3 position{0.0f};
  glm::vec3 target{0.0f, 0.0f, -1.0f};
  glm::mat4 world() const;  ///< camera-to-world, +Y up
};

/// A smooth scripted path: Catmull-Rom through key poses, parameterised by t in [0, 1].
struct CameraPath {
  std::vector<CameraPose> keys;
  float yfov = 0.9f;
  CameraPose at(float t) const;
};

}  // namespace luster::engine
