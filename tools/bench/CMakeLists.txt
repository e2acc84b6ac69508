add_executable(luster-bench main.cpp run.cpp errors.cpp error_samples.cpp report.cpp peers.cpp)
target_link_libraries(luster-bench PRIVATE luster_stereo luster_metrics luster_scene)
luster_target_warnings(luster-bench)

# The pass library alone on a rendered G-buffer: per-pass times in copy-floor units.
add_executable(luster-passes-bench passes_bench.cpp passes_bench_gbuffer.cpp passes_bench_formats.cpp)
target_link_libraries(luster-passes-bench PRIVATE luster_stereo luster_scene)
luster_target_warnings(luster-passes-bench)
