add_executable(luster-bench main.cpp run.cpp report.cpp)
target_link_libraries(luster-bench PRIVATE luster_stereo luster_metrics luster_scene)
luster_target_warnings(luster-bench)
