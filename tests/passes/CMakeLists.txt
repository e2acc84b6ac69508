# luster::passes tests: CPU reference properties, GPU against CPU, hard cases, validation.
if(LUSTER_BUILD_ENGINE)
  add_library(luster_pass_test_support STATIC synthetic.cpp gpu_fixture.cpp)
  target_include_directories(luster_pass_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(luster_pass_test_support PUBLIC luster_stereo luster::reference luster_test_support GTest::gtest)
  luster_target_warnings(luster_pass_test_support)

  luster_add_test(passes_gpu_tests
    SOURCES test_gpu_vs_cpu.cpp test_prepare_layout.cpp
    LIBS luster_pass_test_support
    LABELS gpu passes)
endif()

# CPU reference behaviour (no GPU, no engine): the paper's section-3 properties on the executable spec.
luster_add_test(passes_reference_tests
  SOURCES test_reference_weights.cpp test_reference_geometry.cpp synthetic.cpp
  LIBS luster::reference
  LABELS passes)

if(LUSTER_BUILD_ENGINE)
  luster_add_test(passes_gpu_behaviour_tests
    SOURCES test_gpu_behaviour.cpp
    LIBS luster_pass_test_support
    LABELS gpu passes)
  luster_add_test(passes_hard_case_tests
    SOURCES test_hard_cases_inputs.cpp test_hard_cases_geometry.cpp
    LIBS luster_pass_test_support
    LABELS gpu passes)
  luster_add_test(passes_gloss_fade_tests
    SOURCES test_gloss_fade.cpp
    LIBS luster_pass_test_support
    LABELS gpu passes)
  luster_add_test(passes_first_person_tests
    SOURCES test_first_person.cpp
    LIBS luster_pass_test_support
    LABELS gpu passes)
  luster_add_test(passes_silhouette_tests
    SOURCES test_silhouettes.cpp
    LIBS luster_pass_test_support
    LABELS gpu passes)
  luster_add_test(passes_validation_tests
    SOURCES test_validation_dispatch.cpp test_validation_context.cpp
    LIBS luster_pass_test_support
    LABELS gpu passes)
  luster_add_test(passes_guard_band_tests
    SOURCES test_guard_band.cpp
    LIBS luster_pass_test_support
    LABELS gpu passes)
  luster_add_test(passes_depth_output_tests
    SOURCES test_depth_output.cpp
    LIBS luster_pass_test_support
    LABELS gpu passes)
endif()

# GPU against the CPU reference on rendered G-buffers (default scene, webxr-garage if present).
if(LUSTER_BUILD_ENGINE)
  luster_add_test(passes_rendered_tests
    SOURCES test_rendered_inputs.cpp rendered_inputs.cpp
    LIBS luster_pass_test_support
    LABELS gpu passes)
endif()
if(TARGET passes_rendered_tests)
  # The real scene's description (engine/scene/descriptions/garage-and-spheres.json) is read from the source tree.
  target_compile_definitions(passes_rendered_tests PRIVATE LUSTER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# Lifecycle: version, variants created up front, statistics per frame slot.
if(LUSTER_BUILD_ENGINE)
  luster_add_test(passes_lifecycle_tests
    SOURCES test_lifecycle.cpp
    LIBS luster_pass_test_support
    LABELS gpu passes)
endif()
