# luster-demo: the stereo walkthrough, headless (--headless) or in the interactive viewer.
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)  # Debian's static libimgui.a with the GLFW + Vulkan backends
find_package(nlohmann_json 3 REQUIRED)
find_package(glm REQUIRED)

# The constraint model and its JSON file (no Vulkan objects): shared with tests/demo.
add_library(luster_demo_constraints STATIC constraints.cpp)
target_include_directories(luster_demo_constraints PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(luster_demo_constraints PUBLIC luster::passes glm::glm PRIVATE luster_image_io nlohmann_json::nlohmann_json)
luster_target_warnings(luster_demo_constraints)

# The HUD drawn into each eye after the reprojection (no Vulkan objects): shared with tests/demo.
add_library(luster_demo_hud STATIC hud.cpp)
# (engine_shared.h: the display pass's parameters, which the cursor mapping reads).
target_include_directories(luster_demo_hud PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/shaders
                           ${PROJECT_SOURCE_DIR}/passes/include)
target_link_libraries(luster_demo_hud PUBLIC luster_image_io glm::glm)
luster_target_warnings(luster_demo_hud)

add_executable(luster-demo main.cpp headless.cpp viewer.cpp viewer_plan.cpp viewer_ui.cpp viewer_anchors.cpp ui_layer.cpp)
target_link_libraries(luster-demo PRIVATE luster_stereo luster_scene luster_window luster_demo_constraints
                      luster_demo_hud PkgConfig::IMGUI)
luster_target_warnings(luster-demo)
target_include_directories(luster-demo PRIVATE ${PROJECT_SOURCE_DIR}/shaders)
