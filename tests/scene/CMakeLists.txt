# Scene tests: the scene model, glTF loading (real shared assets and generated broken files),
# the default and heavy scenes and scene descriptions. CPU only.
find_package(nlohmann_json REQUIRED)
luster_add_test(scene_tests
  SOURCES test_scene_model.cpp test_gltf_malformed.cpp test_gltf_assets.cpp
          test_default_scene.cpp test_heavy_scene.cpp test_scene_description.cpp
          test_gltf_extensions.cpp test_generated_lights.cpp test_gltf_draco.cpp
  LIBS luster_scene nlohmann_json::nlohmann_json luster_test_support
  LABELS scene)
target_compile_definitions(scene_tests PRIVATE
  "LUSTER_SCENE_DESCRIPTIONS_DIR=\"${PROJECT_SOURCE_DIR}/engine/scene/descriptions\"")
