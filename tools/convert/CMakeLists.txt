# luster-convert: diffuse + specular layers and a depth map (files) to a stereo pair with
# highlight microdisparity (the paper's 2D-to-3D use case). See docs/convert.md.
find_package(tinyexr CONFIG REQUIRED)        # header checks before decoding (sizes)
find_package(nlohmann_json REQUIRED)         # --constraints FILE
find_path(LUSTER_CONVERT_STB_INCLUDE stb/stb_image.h REQUIRED)
find_library(LUSTER_CONVERT_STB_LIB stb REQUIRED)
find_package(JPEG REQUIRED)                  # libjpeg-turbo (Debian libjpeg62-turbo-dev): MPO and JPS

# Everything but main(): the tests link it to call the steps in-process.
add_library(luster_convert_lib STATIC
  options.cpp
  usage.cpp
  constraints.cpp
  image_files.cpp
  inputs.cpp
  layers.cpp
  checks.cpp
  runner.cpp
  outputs.cpp
  formats.cpp
  jpeg.cpp
  convert.cpp
  batch.cpp
  png16.cpp
  example.cpp
)
target_include_directories(luster_convert_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(luster_convert_lib SYSTEM PRIVATE ${LUSTER_CONVERT_STB_INCLUDE})
target_link_libraries(luster_convert_lib
  PUBLIC luster_stereo luster_image_io luster::reference luster_image_checks
  PRIVATE tinyexr::tinyexr nlohmann_json::nlohmann_json JPEG::JPEG ${LUSTER_CONVERT_STB_LIB})
luster_target_warnings(luster_convert_lib)

add_executable(luster-convert main.cpp)
target_link_libraries(luster-convert PRIVATE luster_convert_lib)
luster_target_warnings(luster-convert)
