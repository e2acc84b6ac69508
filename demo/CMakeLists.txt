# luster-demo: the stereo walkthrough (headless for now).
add_executable(luster-demo main.cpp headless.cpp)
target_link_libraries(luster-demo PRIVATE luster_stereo luster_scene)
luster_target_warnings(luster-demo)
target_include_directories(luster-demo PRIVATE ${PROJECT_SOURCE_DIR}/shaders)
