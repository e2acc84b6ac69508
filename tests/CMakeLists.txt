find_package(GTest REQUIRED)
include(GoogleTest)

# Tests that need ../shared/assets read it from here and skip with a message when it is missing.
set(LUSTER_TEST_ENV "LUSTER_ASSETS_DIR=${LUSTER_ASSETS_DIR}")

# luster_add_test(name SOURCES ... LIBS ...): one gtest executable, each TEST a ctest entry.
function(luster_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  luster_target_warnings(${name})
  # gtest_discover_tests flattens a label list into separate property words, so several labels
  # are joined into one ("gpu-passes"); ctest -L matches labels by regex, so -L gpu and -L passes
  # both select it.
  string(REPLACE ";" "-" labels "${ARG_LABELS}")
  gtest_discover_tests(${name} PROPERTIES ENVIRONMENT "${LUSTER_TEST_ENV}" LABELS "${labels}"
                       DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(shaders)
if(LUSTER_BUILD_ENGINE)
  add_subdirectory(support)
  add_subdirectory(scene)
  add_subdirectory(engine)
  add_subdirectory(metrics)
  add_subdirectory(convert)
  add_subdirectory(bench)
  add_subdirectory(demo)
endif()
add_subdirectory(passes)
add_subdirectory(consumer)

# Robustness (docs/robustness.md): Vulkan failure paths and input limits (tests/robustness), and the fuzz
# targets' regression replays (tests/fuzz; the libFuzzer binaries only with -DLUSTER_FUZZ=ON).
if(LUSTER_BUILD_ENGINE)
  add_subdirectory(robustness)
  add_subdirectory(fuzz)
endif()
