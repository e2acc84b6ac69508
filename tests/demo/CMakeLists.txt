# luster-demo: the constraint files and the HUD's cursor mapping (no GPU), and the demo binary itself,
# headless and in a window under Xvfb (skipped with a message when xvfb-run is missing).
luster_add_test(luster_demo_constraints_test SOURCES test_constraints.cpp LIBS luster_demo_constraints luster_engine LABELS demo)
luster_add_test(luster_demo_hud_test SOURCES test_hud.cpp LIBS luster_demo_hud LABELS demo)
luster_add_test(luster_demo_runs_test SOURCES test_demo_runs.cpp LIBS luster_image_io luster_demo_constraints luster_scene luster_engine luster_test_support LABELS demo)
target_compile_definitions(luster_demo_runs_test PRIVATE
  LUSTER_DEMO_BIN="$<TARGET_FILE:luster-demo>" LUSTER_TEST_OUT="${CMAKE_CURRENT_BINARY_DIR}")
add_dependencies(luster_demo_runs_test luster-demo)
