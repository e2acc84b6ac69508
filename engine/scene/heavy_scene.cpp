// Luster engine: the procedural heavy scene (see heavy_scene.h and docs/scenes.md).
//
// Built for cost, not for one stereo effect: many finely tessellated curved surfaces (vertex
// work in both the cyclopean and the two-view renders), glossy materials of every roughness and
// ten lights (per-pixel shading work), as a game level would have. Shapes are generated once and
// instanced with transforms, so the generation stays fast and the triangle count stays honest
// (Scene::triangleCount counts every instance).
#include "scene/heavy_scene.h"

#include "scene/mesh_utils.h"
#include "scene/scene_builder.h"

#include <glm/gtc/matrix_transform.hpp>

#include <map>
#include <utility>

namespace luster::engine {

namespace {

struct Builder {
  Scene scene;
  std::vector<Mesh> shapes;                   // unit geometry, material-less
  std::map<std::pair<int, int>, int> meshOf;  // (shape, material) -> scene mesh

  int material(const char* name, glm::vec3 color, float metallic, float roughness) {
    return addMaterial(scene, name, color, metallic, roughness);
  }

  int shape(Mesh m) {
    shapes.push_back(std::move(m));
    return int(shapes.size()) - 1;
  }

  // The material lives on the mesh, so each (shape, material) pair is one mesh, drawn by as
  // many instances as use it.
  void place(int shapeIndex, int mat, const glm::mat4& transform) {
    const auto key = std::make_pair(shapeIndex, mat);
    auto it = meshOf.find(key);
    if (it == meshOf.end()) {
      Mesh m = shapes[size_t(shapeIndex)];
      m.material = mat;
      scene.meshes.push_back(std::move(m));
      it = meshOf.emplace(key, int(scene.meshes.size()) - 1).first;
    }
    scene.instances.push_back(Instance{it->second, transform, false});
  }
};

glm::mat4 at(glm::vec3 p) { return glm::translate(glm::mat4(1.0f), p); }
glm::mat4 scaled(glm::vec3 p, glm::vec3 s) { return glm::scale(at(p), s); }

}  // namespace

Scene makeHeavyScene() {
  Builder b;
  b.scene.name = "heavy";
  b.scene.ambient = glm::vec3(0.03f);
  using H = HeavyHall;
  const float height = H::kMaxY - H::kMinY;

  // Shapes. Tessellation is what a close-up-ready game asset has: silhouettes stay round at 720p
  // from a metre away. Triangles per instance in the comments.
  const int box = b.shape(makeBox(glm::vec3(1.0f)));               // 12
  const int sphere = b.shape(makeUvSphere(1.0f, 96, 48));          // 9024
  const int column = b.shape(makeCylinder(0.4f, height, 96, 24));  // 4800
  const int ring = b.shape(makeTorus(0.42f, 0.08f, 96, 16));       // 3072
  const int torus = b.shape(makeTorus(0.6f, 0.15f, 128, 48));      // 12288

  // Room: a glossy stone floor (broad reflections of the lights), matte walls and ceiling.
  const int floorM = b.material("polished-stone", {0.35f, 0.33f, 0.30f}, 0.0f, 0.25f);
  const int wallM = b.material("plaster", {0.55f, 0.50f, 0.45f}, 0.0f, 0.8f);
  const int ceilM = b.material("ceiling", {0.80f, 0.80f, 0.78f}, 0.0f, 0.9f);
  const int endM = b.material("wall-end", {0.45f, 0.50f, 0.58f}, 0.0f, 0.85f);
  const RoomSlabs hall = roomSlabs({H::kMinX, H::kMinY, H::kMinZ}, {H::kMaxX, H::kMaxY, H::kMaxZ},
                                   0.2f);  // walls 0.2 m thick, outside the hall
  b.place(box, floorM, scaled(hall.floor.centre, hall.floor.size));
  b.place(box, ceilM, scaled(hall.ceiling.centre, hall.ceiling.size));
  b.place(box, wallM, scaled(hall.left.centre, hall.left.size));
  b.place(box, wallM, scaled(hall.right.centre, hall.right.size));
  b.place(box, endM, scaled(hall.back.centre, hall.back.size));
  b.place(box, endM, scaled(hall.front.centre, hall.front.size));

  // Twelve glossy materials: six metals and six dielectrics, roughness 0.05 to 0.7.
  const int glossy[12] = {
      b.material("chrome", {0.95f, 0.95f, 0.95f}, 1.0f, 0.05f),
      b.material("red-lacquer", {0.70f, 0.08f, 0.06f}, 0.0f, 0.10f),
      b.material("gold", {1.00f, 0.78f, 0.34f}, 1.0f, 0.15f),
      b.material("blue-plastic", {0.10f, 0.20f, 0.60f}, 0.0f, 0.25f),
      b.material("copper", {0.95f, 0.64f, 0.54f}, 1.0f, 0.30f),
      b.material("white-ceramic", {0.85f, 0.85f, 0.82f}, 0.0f, 0.40f),
      b.material("steel", {0.80f, 0.80f, 0.82f}, 1.0f, 0.50f),
      b.material("green-rubber", {0.15f, 0.45f, 0.20f}, 0.0f, 0.65f),
      b.material("aluminium", {0.91f, 0.92f, 0.92f}, 1.0f, 0.70f),
      b.material("black-gloss", {0.02f, 0.02f, 0.02f}, 0.0f, 0.05f),
      b.material("bronze", {0.80f, 0.50f, 0.25f}, 1.0f, 0.22f),
      b.material("orange-lacquer", {0.90f, 0.40f, 0.05f}, 0.0f, 0.15f),
  };
  const int marble = b.material("marble", {0.82f, 0.80f, 0.76f}, 0.0f, 0.2f);
  const int plinthM = b.material("dark-plinth", {0.08f, 0.08f, 0.09f}, 0.0f, 0.3f);
  const int ringM = glossy[10];

  // Columns: two rows at x = +-6, every 3 m, floor to ceiling, with a ring at foot and head.
  for (int k = 0; k < 10; ++k) {
    const float z = -2.0f - 3.0f * float(k);
    for (float x : {-6.0f, 6.0f}) {
      b.place(column, marble, at({x, 0.5f * height, z}));
      b.place(ring, ringM, at({x, 0.08f, z}));
      b.place(ring, ringM, at({x, height - 0.08f, z}));
    }
  }

  // Spheres: four rows beside the aisle (|x| 2.2 on the floor, |x| 3.8 on 0.5 m plinths),
  // every 2.8 m; sizes and materials cycle so neighbours differ.
  const float radii[5] = {0.30f, 0.45f, 0.25f, 0.55f, 0.35f};
  for (int k = 0; k < 10; ++k) {
    const float z = -3.2f - 2.8f * float(k);
    const float xs[4] = {-3.8f, -2.2f, 2.2f, 3.8f};
    for (int i = 0; i < 4; ++i) {
      const int n = 4 * k + i;
      const float r = radii[n % 5];
      const bool onPlinth = i == 0 || i == 3;
      const float base = onPlinth ? 0.5f : 0.0f;
      if (onPlinth) b.place(box, plinthM, scaled({xs[i], 0.25f, z}, {1.2f, 0.5f, 1.2f}));
      b.place(sphere, glossy[(n * 5) % 12], scaled({xs[i], base + r, z}, glm::vec3(r)));
    }
  }

  // Tori: upright rings facing the aisle (axis along x) on low blocks at x = +-5, between the
  // sphere rows and the columns.
  for (int k = 0; k < 8; ++k) {
    const float x = k % 2 ? 5.0f : -5.0f, z = -3.5f - 3.5f * float(k);
    b.place(box, plinthM, scaled({x, 0.15f, z}, {0.3f, 0.3f, 0.4f}));
    const glm::mat4 upright = glm::rotate(at({x, 0.3f + 0.75f, z}), 90.0f * kDegree, glm::vec3(0, 0, 1));
    b.place(torus, glossy[(3 * k + 2) % 12], upright);
  }

  // Lights: ten points at 5 m over the aisle, alternating sides, every 3 m. 40 cd at the 3.5 to
  // 5 m to the objects gives 2 to 3 lux from the nearest light and as much again from the others:
  // exposed like the default scene (diffuse radiance ~0.5-1 for light albedos).
  const glm::vec3 colours[3] = {kWarmWhite, glm::vec3(1.0f), kCoolWhite};
  for (int k = 0; k < 10; ++k)
    addPointLight(b.scene, glm::vec3(k % 2 ? 2.5f : -2.5f, 5.0f, -1.5f - 3.0f * float(k)), colours[k % 3], 40.0f);
  b.scene.updateBounds();
  return std::move(b.scene);
}

CameraPath heavyWalkthrough() {
  const float eye = kWalkthroughEyeHeight;
  // Down the aisle (|x| <= 0.4, clear of the objects at |x| >= 1.65), looking at a group each.
  return walkthroughPath({
      {{0.0f, eye, -0.5f}, {0.0f, 1.2f, -8.0f}},     // the hall from the entrance
      {{0.4f, eye, -4.0f}, {-3.0f, 0.6f, -7.0f}},    // left spheres
      {{-0.4f, eye, -8.0f}, {5.0f, 1.1f, -14.0f}},   // a torus on the right
      {{0.3f, eye, -12.0f}, {-3.8f, 0.9f, -14.4f}},  // a sphere on a plinth, columns behind
      {{-0.3f, eye, -16.0f}, {0.0f, 1.5f, -26.0f}},  // down the hall
      {{0.4f, eye, -20.0f}, {-5.0f, 1.1f, -24.5f}},  // a torus on the left
      {{-0.2f, eye, -24.0f}, {3.0f, 0.5f, -26.6f}},  // right spheres
      {{0.0f, eye, -27.0f}, {0.0f, 2.5f, -32.0f}},   // the end wall
  });
}

}  // namespace luster::engine
