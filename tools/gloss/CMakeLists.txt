# luster-gloss-study: highlight disparity per roughness and the temporal stability of w-bar. See docs/passes.md.
add_executable(luster-gloss-study main.cpp highlights.cpp temporal.cpp)
target_link_libraries(luster-gloss-study PRIVATE luster_stereo luster_scene luster_image_io)
luster_target_warnings(luster-gloss-study)
