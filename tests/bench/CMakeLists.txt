# A short smoke run of luster-bench (no assertion on times).
find_package(nlohmann_json REQUIRED)
luster_add_test(bench_smoke_tests SOURCES test_bench_smoke.cpp LIBS nlohmann_json::nlohmann_json LABELS gpu bench)
target_compile_definitions(bench_smoke_tests PRIVATE LUSTER_BENCH_EXE="$<TARGET_FILE:luster-bench>")
add_dependencies(bench_smoke_tests luster-bench)

# luster-passes-bench: a tiny run under the validation layer (exit 3 on any error message) reports every
# variant in copy-floor units; a bad option is refused.
add_test(NAME passes_bench.smoke
         COMMAND luster-passes-bench --device cpu --size 64x32 --frames 1 --repeats 1)
set_tests_properties(passes_bench.smoke PROPERTIES LABELS "gpu;bench" ENVIRONMENT "LUSTER_VALIDATION=1"
  PASS_REGULAR_EXPRESSION "copy-floor +[0-9.]+.*\n.*exact-microdisparity-b0 +[0-9.]+")
add_test(NAME passes_bench.gbuffer
         COMMAND luster-passes-bench --device cpu --size 64x32 --frames 1 --repeats 1 --gbuffer)
set_tests_properties(passes_bench.gbuffer PROPERTIES LABELS "gpu;bench" ENVIRONMENT "LUSTER_VALIDATION=1"
  PASS_REGULAR_EXPRESSION "gbuffer-lean +[0-9.]+.*\ngbuffer-roughness +[0-9.]+.*\nroughness / lean, paired")
# --formats: whole frames with RGBA16F and B10G11R11 layers, both renderers on one validated device.
add_test(NAME passes_bench.formats
         COMMAND luster-passes-bench --device cpu --size 64x32 --frames 1 --repeats 1 --formats)
set_tests_properties(passes_bench.formats PROPERTIES LABELS "gpu;bench" ENVIRONMENT "LUSTER_VALIDATION=1"
  PASS_REGULAR_EXPRESSION "dibr-exact-microdisparity +b10g11r11 +[0-9.]+.*\n.*two-view-render, b10g11r11 +[0-9.]+")
add_test(NAME passes_bench.bad_option COMMAND luster-passes-bench --frames 0)
set_tests_properties(passes_bench.bad_option PROPERTIES LABELS "bench" WILL_FAIL TRUE)
