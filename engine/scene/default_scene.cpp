// Luster engine: the procedural default scene (see default_scene.h and docs/scenes.md).
//
// Object choices follow what stereo highlight rendering gets wrong: small and large glossy
// spheres (view-dependent highlights whose disparity differs from the surface's), a
// roughness sweep (highlight sharpness), sharp box edges and creases (normal
// discontinuities), thin rods (sub-pixel-wide highlights) and a near-mirror panel
// (reflections at the reflected depth, the paper's Fig. 8 case).
#include "scene/default_scene.h"

#include "scene/mesh_utils.h"
#include "scene/scene_builder.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <string>

namespace luster::engine {

namespace {

struct Builder {
  Scene scene;

  int material(const char* name, glm::vec3 color, float metallic, float roughness) {
    return addMaterial(scene, name, color, metallic, roughness);
  }

  // Every placement gets its own Mesh because the material lives on the mesh; the default
  // scene is small enough that sharing geometry is not worth an extra indirection.
  void add(Mesh geometry, int mat, const glm::mat4& transform, bool firstPerson = false) {
    geometry.material = mat;
    scene.meshes.push_back(std::move(geometry));
    scene.instances.push_back(Instance{static_cast<int>(scene.meshes.size()) - 1, transform, false, firstPerson});
  }

  void box(glm::vec3 size, glm::vec3 centre, int mat, float yawDeg = 0.0f) {
    const glm::mat4 t = glm::rotate(glm::translate(glm::mat4(1.0f), centre), yawDeg * kDegree, glm::vec3(0, 1, 0));
    add(makeBox(size), mat, t);
  }

  void sphere(float radius, glm::vec3 centre, int mat) {
    add(makeUvSphere(radius, 64, 32), mat, glm::translate(glm::mat4(1.0f), centre));
  }

  // A rod from a to b (a cylinder's +Y axis rotated onto b - a).
  void rod(float radius, glm::vec3 a, glm::vec3 b, int mat, bool firstPerson = false) {
    const glm::vec3 d = b - a;
    const float len = glm::length(d);
    const glm::vec3 axis = d / len;
    glm::mat4 r(1.0f);
    const glm::vec3 c = glm::cross(glm::vec3(0, 1, 0), axis);
    if (glm::length(c) > 1e-6f)
      r = glm::rotate(glm::mat4(1.0f), std::acos(glm::clamp(axis.y, -1.0f, 1.0f)), glm::normalize(c));
    add(makeCylinder(radius, len, 24), mat, glm::translate(glm::mat4(1.0f), 0.5f * (a + b)) * r, firstPerson);
  }
};

}  // namespace

Scene makeDefaultScene() {
  Builder b;
  b.scene.name = "default";
  b.scene.ambient = glm::vec3(0.03f);
  using R = DefaultRoom;

  // Room: matte-ish and coloured so that diffuse shading gives a stable, low-disparity-error
  // background against which the highlights' disparity stands out.
  const int floorM = b.material("floor", {0.55f, 0.50f, 0.45f}, 0.0f, 0.7f);
  const int ceilM = b.material("ceiling", {0.80f, 0.80f, 0.78f}, 0.0f, 0.9f);
  const int leftM = b.material("wall-blue", {0.35f, 0.45f, 0.60f}, 0.0f, 0.8f);
  const int rightM = b.material("wall-terracotta", {0.65f, 0.35f, 0.25f}, 0.0f, 0.75f);
  const int endM = b.material("wall-end", {0.70f, 0.70f, 0.65f}, 0.0f, 0.85f);
  const RoomSlabs room = roomSlabs({R::kMinX, R::kMinY, R::kMinZ}, {R::kMaxX, R::kMaxY, R::kMaxZ},
                                   0.1f);  // walls 0.1 m thick, outside the room
  b.box(room.floor.size, room.floor.centre, floorM);
  b.box(room.ceiling.size, room.ceiling.centre, ceilM);
  b.box(room.left.size, room.left.centre, leftM);
  b.box(room.right.size, room.right.centre, rightM);
  b.box(room.back.size, room.back.centre, endM);
  b.box(room.front.size, room.front.centre, endM);

  const int lacquer = b.material("white-lacquer", {0.85f, 0.85f, 0.82f}, 0.0f, 0.15f);
  const int chrome = b.material("chrome", {0.95f, 0.95f, 0.95f}, 1.0f, 0.05f);
  const int blackGloss = b.material("black-gloss", {0.02f, 0.02f, 0.02f}, 0.0f, 0.05f);
  const int redPlastic = b.material("red-plastic", {0.70f, 0.08f, 0.06f}, 0.0f, 0.35f);
  const int gold = b.material("gold", {1.00f, 0.78f, 0.34f}, 1.0f, 0.2f);
  const int blueLacquer = b.material("blue-lacquer", {0.10f, 0.20f, 0.60f}, 0.0f, 0.1f);
  const int orangeLacquer = b.material("orange-lacquer", {0.90f, 0.40f, 0.05f}, 0.0f, 0.12f);
  const int mirror = b.material("panel-mirror", {0.92f, 0.92f, 0.94f}, 1.0f, 0.05f);
  const int steel = b.material("brushed-steel", {0.90f, 0.90f, 0.90f}, 1.0f, 0.15f);
  const int polished = b.material("polished-rod", {0.95f, 0.95f, 0.95f}, 1.0f, 0.08f);
  const int whiteGloss = b.material("white-gloss", {0.90f, 0.90f, 0.90f}, 0.0f, 0.1f);

  // Group A (z = -2.5): small spheres on pedestals at eye-ish height. The 0.08 m black
  // dielectric shows only its highlight (like SpecularTest); the 0.15 m chrome one mirrors
  // the room. Pedestal edges are sharp creases.
  b.box({0.4f, 0.9f, 0.4f}, {-1.3f, 0.45f, -2.5f}, lacquer);
  b.sphere(0.15f, {-1.3f, 0.9f + 0.15f, -2.5f}, chrome);
  b.box({0.3f, 1.1f, 0.3f}, {1.3f, 0.55f, -2.5f}, lacquer, 20.0f);
  b.sphere(0.08f, {1.3f, 1.1f + 0.08f, -2.5f}, blackGloss);

  // Group B (z = -4): big spheres on the floor: a broad dielectric highlight (0.6 m,
  // roughness 0.35) and a tight coloured metal one (0.3 m, roughness 0.2).
  b.sphere(0.6f, {-1.1f, 0.6f, -4.2f}, redPlastic);
  b.sphere(0.3f, {1.0f, 0.3f, -4.0f}, gold);

  // Group C (z = -5.6 .. -7.3): stacked, rotated glossy boxes in front of a near-mirror
  // panel on the right wall (Fig. 8: a planar glossy surface whose reflection lies at the
  // reflected depth, not the panel's), and a railing of thin rods on the left wall.
  b.box({0.5f, 0.5f, 0.5f}, {0.9f, 0.25f, -5.6f}, blueLacquer, 30.0f);
  b.box({0.3f, 0.3f, 0.3f}, {0.9f, 0.65f, -5.6f}, orangeLacquer, -15.0f);
  b.box({0.02f, 1.2f, 1.6f}, {R::kMaxX - 0.03f, 1.2f, -6.5f}, mirror);
  const float railX = R::kMinX + 0.15f;
  b.rod(0.015f, {railX, 1.0f, -5.0f}, {railX, 1.0f, -8.0f}, steel);
  for (float z = -5.0f; z >= -8.01f; z -= 1.0f) b.rod(0.012f, {railX, 0.0f, z}, {railX, 1.0f, z}, steel);

  // Group D (z = -7.7 .. -9.3): a roughness sweep of equal copper spheres on a shelf,
  // from near-mirror to broad (like anisotropy-spheres' rows).
  b.box({0.5f, 0.8f, 2.0f}, {1.65f, 0.4f, -8.5f}, lacquer);
  const float sweep[5] = {0.05f, 0.1f, 0.2f, 0.3f, 0.5f};
  for (int i = 0; i < 5; ++i) {
    const std::string name = "copper-r" + std::to_string(sweep[i]).substr(0, 4);
    const int m = b.material(name.c_str(), {0.95f, 0.64f, 0.54f}, 1.0f, sweep[i]);
    b.sphere(0.1f, {1.65f, 0.9f, -7.7f - 0.4f * static_cast<float>(i)}, m);
  }

  // Group E (z = -10.2 .. -10.5): an L of boxes (inner crease where they meet and along the
  // floor) with a sphere on top, and three free-standing rods of 1, 1.5 and 2 cm radius
  // whose highlights are a pixel or two wide at walkthrough distances.
  b.box({0.6f, 0.6f, 0.6f}, {-1.2f, 0.3f, -10.2f}, whiteGloss);
  b.box({0.35f, 0.35f, 0.35f}, {-0.725f, 0.175f, -10.2f}, whiteGloss);
  b.sphere(0.15f, {-1.2f, 0.6f + 0.15f, -10.2f}, whiteGloss);
  b.rod(0.01f, {-0.4f, 0.0f, -10.8f}, {-0.4f, 2.4f, -10.8f}, polished);
  b.rod(0.015f, {0.0f, 0.0f, -10.8f}, {0.0f, 2.4f, -10.8f}, polished);
  b.rod(0.02f, {0.4f, 0.0f, -10.8f}, {0.4f, 2.4f, -10.8f}, polished);

  // The held tool (first person, in CAMERA space: x right, y up, looking down -z): a polished
  // chrome rod with a glossy ball tip, held low on the right, pointing ahead and inwards, 0.35 to
  // 0.65 m from the eye. Drawn only with the first-person layer on (StereoSettings::firstPerson),
  // so every other use of the scene (tests, luster-bench) is unchanged by it.
  const int toolChrome = b.material("tool-chrome", {0.95f, 0.93f, 0.90f}, 1.0f, 0.1f);
  const int toolGrip = b.material("tool-grip", {0.05f, 0.05f, 0.06f}, 0.0f, 0.3f);
  const glm::vec3 grip0{0.24f, -0.30f, -0.36f}, grip1{0.20f, -0.24f, -0.46f}, tip{0.12f, -0.13f, -0.66f};
  b.rod(0.022f, grip0, grip1, toolGrip, true);
  b.rod(0.012f, grip1, tip, toolChrome, true);
  b.add(makeUvSphere(0.028f, 48, 24), toolChrome, glm::translate(glm::mat4(1.0f), tip), true);
  // Lights: ceiling-height points along the corridor. ~12 cd at 1.5-2.5 m gives 2-5 lux on
  // the objects, i.e. diffuse radiance ~0.5-1 for light albedos: well exposed at exposure
  // 1 under ACES, with glossy highlights well above 1 as they should be.
  const glm::vec3 neutral(1.0f);
  const struct {
    glm::vec3 p, c;
  } lights[4] = {{{-0.8f, 2.7f, -1.5f}, kWarmWhite},
                 {{0.8f, 2.7f, -4.5f}, neutral},
                 {{-0.8f, 2.7f, -7.5f}, kCoolWhite},
                 {{0.8f, 2.7f, -10.5f}, kWarmWhite}};
  for (const auto& l : lights) addPointLight(b.scene, l.p, l.c, 12.0f);
  b.scene.updateBounds();
  return std::move(b.scene);
}

CameraPath defaultWalkthrough() {
  const float eye = kWalkthroughEyeHeight;
  // Each key looks at one object group; positions weave gently so the path is not a line.
  return walkthroughPath({
      {{0.0f, eye, -0.5f}, {0.0f, 1.1f, -3.0f}},    // entrance: both pedestals
      {{0.2f, eye, -1.8f}, {-1.3f, 1.0f, -2.5f}},   // chrome sphere close up
      {{-0.2f, eye, -3.0f}, {1.0f, 0.4f, -4.0f}},   // gold sphere
      {{-0.4f, eye, -4.6f}, {1.7f, 1.1f, -6.3f}},   // boxes and the mirror panel
      {{0.2f, eye, -6.2f}, {-1.85f, 0.9f, -7.0f}},  // railing rods
      {{-0.2f, eye, -7.4f}, {1.65f, 0.9f, -8.6f}},  // roughness sweep
      {{0.3f, eye, -8.8f}, {-0.8f, 0.6f, -10.3f}},  // box crease
      {{0.0f, eye, -9.4f}, {0.0f, 1.3f, -11.5f}},   // thin rods against the end wall
  });
}

}  // namespace luster::engine
