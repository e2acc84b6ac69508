# luster_scene: the CPU-side scene model (no Vulkan): glTF loading, scene descriptions and
# the procedural default and heavy scenes. Every source is listed; no globbing.
add_library(luster_scene STATIC
  scene.cpp
  mesh_utils.cpp
  gltf_accessor.cpp
  gltf_files.cpp
  gltf_materials.cpp
  gltf_draco.cpp
  gltf_primitives.cpp
  gltf_loader.cpp
  default_scene.cpp
  heavy_scene.cpp
  scene_builder.cpp
  scene_description.cpp
  scene_compose.cpp
)
target_include_directories(luster_scene PUBLIC ${PROJECT_SOURCE_DIR}/engine)
# stb_image's own library gives stbi_info_from_memory (tinygltf links it too but does not
# re-export it), used to refuse oversized images before they are decoded.
find_library(LUSTER_STB_LIBRARY NAMES stb REQUIRED)
# KHR_draco_mesh_compression: Debian's libdraco-dev (in ./luster's PACKAGES). Its libdraco bundles
# its own tinygltf and stb_image (other versions); linked into luster_scene, they would interpose
# on libtinygltf's and libstb's symbols. So the decoder is a shared library of its own that links
# libdraco.a privately and exports one function (draco_decode.h).
find_package(draco CONFIG REQUIRED)
add_library(luster_draco SHARED draco_decode.cpp)
target_include_directories(luster_draco PUBLIC ${PROJECT_SOURCE_DIR}/engine)
target_link_libraries(luster_draco PRIVATE draco::draco_static)
set_target_properties(luster_draco PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_link_options(luster_draco PRIVATE "LINKER:--exclude-libs,ALL")
luster_target_warnings(luster_draco)
target_link_libraries(luster_scene
  PUBLIC glm::glm
  PRIVATE TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json ${LUSTER_STB_LIBRARY} luster_draco luster_image_checks)
# Where ${LUSTER_ASSETS_DIR} points when the environment variable of that name is unset.
target_compile_definitions(luster_scene PRIVATE "LUSTER_DEFAULT_ASSETS_DIR=\"${LUSTER_ASSETS_DIR}\"")
luster_target_warnings(luster_scene)
