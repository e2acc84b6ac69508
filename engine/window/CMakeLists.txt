# Luster engine: GLFW window + Vulkan swapchain and the viewer's display pass (luster-demo).
# Added from demo/CMakeLists.txt: only the interactive demo needs GLFW.
find_package(glfw3 3.3 REQUIRED)
add_library(luster_window STATIC window.cpp window_frame.cpp present_pass.cpp)
target_include_directories(luster_window PUBLIC ${PROJECT_SOURCE_DIR}/engine ${PROJECT_SOURCE_DIR}/shaders
                           ${PROJECT_SOURCE_DIR}/passes/include)
target_link_libraries(luster_window PUBLIC luster_engine glfw PRIVATE luster_window_shaders)
luster_target_warnings(luster_window)
