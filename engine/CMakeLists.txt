# The demo/benchmark/test engine. Not part of the luster::passes product.
find_package(glm REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(nlohmann_json REQUIRED)

# --- scene: CPU-side scene model, glTF loading, scene descriptions, default scene
add_subdirectory(scene)

# --- vk: device, resources, G-buffer pass, image output
add_subdirectory(vk)
add_subdirectory(io)  # before gbuffer: the environment reads .hdr with stb_image
add_subdirectory(gbuffer)
add_subdirectory(stereo)
add_subdirectory(metrics)
add_subdirectory(window)
