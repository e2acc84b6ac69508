add_library(luster_engine STATIC
  device.cpp
  render_pass.cpp
  resources.cpp
)
target_include_directories(luster_engine PUBLIC ${PROJECT_SOURCE_DIR}/engine)
target_link_libraries(luster_engine PUBLIC luster_scene Vulkan::Vulkan glm::glm)
luster_target_warnings(luster_engine)
