# luster::passes tests: CPU reference properties, GPU against CPU, hard cases, validation.
if(LUSTER_BUILD_ENGINE)
  add_library(luster_pass_test_support STATIC synthetic.cpp gpu_fixture.cpp)
  target_include_directories(luster_pass_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(luster_pass_test_support PUBLIC luster_stereo luster::reference GTest::gtest)
  luster_target_warnings(luster_pass_test_support)

  luster_add_test(passes_gpu_tests
    SOURCES test_gpu_vs_cpu.cpp
    LIBS luster_pass_test_support
    LABELS gpu passes)
endif()
