# Glue between the engine and luster::passes: run the passes on in-memory frames; the benchmark's
# peers (the field's published post-process stereo methods, engine-side: not in luster::passes).
add_library(luster_stereo STATIC
  frame_runner.cpp
  stereo_renderer.cpp
  stereo_renderer_methods.cpp
  auto_rig.cpp
  rig_controller.cpp
  peer_reproject.cpp
  peer_reference.cpp
)
target_include_directories(luster_stereo PUBLIC ${PROJECT_SOURCE_DIR}/engine)
target_link_libraries(luster_stereo PUBLIC luster_engine luster_gbuffer luster_image_io luster::passes luster::reference
                      PRIVATE luster_peer_shaders)
luster_target_warnings(luster_stereo)
