# The cyclopean G-buffer pass and the CPU reference of its BRDF.
add_library(luster_gbuffer STATIC
  gbuffer.cpp
  gbuffer_upload.cpp
  gbuffer_pipeline.cpp
  gbuffer_transparent.cpp
  brdf_cpu.cpp
  environment.cpp
  environment_gpu.cpp
)
target_include_directories(luster_gbuffer PUBLIC ${PROJECT_SOURCE_DIR}/engine ${PROJECT_SOURCE_DIR}/shaders
                           ${PROJECT_SOURCE_DIR}/passes/include)
target_link_libraries(luster_gbuffer PUBLIC luster_engine PRIVATE luster_engine_shaders luster_image_io luster_image_checks ${LUSTER_STB_LIB})
target_include_directories(luster_gbuffer SYSTEM PRIVATE ${LUSTER_STB_INCLUDE})
luster_target_warnings(luster_gbuffer)
