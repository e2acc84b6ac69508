# luster-figures: the weight maps of one frame (Fig. 7 of the paper) as PNGs. See docs/passes.md.
add_executable(luster-figures main.cpp options.cpp panels.cpp)
target_link_libraries(luster-figures PRIVATE luster_stereo luster_metrics luster_scene luster_image_io)
luster_target_warnings(luster-figures)
