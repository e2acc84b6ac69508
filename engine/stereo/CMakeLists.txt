# Glue between the engine and luster::passes: run the passes on in-memory frames.
add_library(luster_stereo STATIC
  frame_runner.cpp
  stereo_renderer.cpp
)
target_include_directories(luster_stereo PUBLIC ${PROJECT_SOURCE_DIR}/engine)
target_link_libraries(luster_stereo PUBLIC luster_engine luster_gbuffer luster_image_io luster::passes luster::reference)
luster_target_warnings(luster_stereo)
