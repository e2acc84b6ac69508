# A short smoke run of luster-bench (no assertion on times).
find_package(nlohmann_json REQUIRED)
luster_add_test(bench_smoke_tests SOURCES test_bench_smoke.cpp LIBS nlohmann_json::nlohmann_json LABELS gpu bench)
target_compile_definitions(bench_smoke_tests PRIVATE LUSTER_BENCH_EXE="$<TARGET_FILE:luster-bench>")
add_dependencies(bench_smoke_tests luster-bench)
