# Image files for the demo and tools: PNG (stb), EXR (tinyexr), G-buffer readback decoding.
find_package(tinyexr CONFIG REQUIRED)  # Debian ships tinyexr::tinyexr
find_path(LUSTER_STB_INCLUDE stb/stb_image_write.h REQUIRED)
find_library(LUSTER_STB_LIB stb REQUIRED)  # Debian's libstb holds the implementations
# The file-structure checks alone (no dependencies): PNG chunks and Radiance scanlines before stb
# sees the bytes, an EXR header's pixels against its file's size before tinyexr allocates them.
add_library(luster_image_checks STATIC exr_check.cpp file_bytes.cpp png_check.cpp radiance_check.cpp)
target_include_directories(luster_image_checks PUBLIC ${PROJECT_SOURCE_DIR}/engine)
luster_target_warnings(luster_image_checks)

add_library(luster_image_io STATIC
  image_io.cpp
)
target_include_directories(luster_image_io PUBLIC ${PROJECT_SOURCE_DIR}/engine ${PROJECT_SOURCE_DIR}/shaders
                           ${PROJECT_SOURCE_DIR}/passes/include)
target_include_directories(luster_image_io SYSTEM PRIVATE ${LUSTER_STB_INCLUDE})
target_link_libraries(luster_image_io PUBLIC Vulkan::Vulkan glm::glm PRIVATE tinyexr::tinyexr ${LUSTER_STB_LIB} luster_image_checks)
luster_target_warnings(luster_image_io)
