# Fuzz targets (docs/robustness.md). Each fuzz_<name>.cpp defines LLVMFuzzerTestOneInput for one input
# format. Two builds of the same sources:
#   * always: fuzz_replay_<name> (replay_main.cpp, no libFuzzer) and the ctest test
#     fuzz_replay.<name>, which runs every file in regressions/<name>/ (inputs that once crashed
#     or hung) and corpus/<name>/ (the hand-made seeds) through the entry;
#   * LUSTER_FUZZ=ON (clang only): fuzz_<name>, a libFuzzer binary. tests/fuzz/run.sh configures
#     such a build (every target compiled with -fsanitize=fuzzer-no-link,address,undefined for
#     coverage) and runs each target for a bounded time.
option(LUSTER_FUZZ "Build the libFuzzer targets in tests/fuzz (clang; see tests/fuzz/run.sh)" OFF)
if(LUSTER_FUZZ AND NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "LUSTER_FUZZ needs clang (libFuzzer); configure with -DCMAKE_CXX_COMPILER=clang++")
endif()

if(LUSTER_FUZZ)
  add_custom_target(luster_fuzz_all)
endif()

# luster_fuzz_target(name LABEL label LIBS ...)
function(luster_fuzz_target name)
  cmake_parse_arguments(ARG "" "LABEL" "LIBS" ${ARGN})
  set(src ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_${name}.cpp)

  add_executable(fuzz_replay_${name} ${src} replay_main.cpp)
  target_link_libraries(fuzz_replay_${name} PRIVATE ${ARG_LIBS})
  target_include_directories(fuzz_replay_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  luster_target_warnings(fuzz_replay_${name})
  add_test(NAME fuzz_replay.${name}
           COMMAND fuzz_replay_${name} ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name}
                   ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  set_tests_properties(fuzz_replay.${name} PROPERTIES LABELS "${ARG_LABEL}" TIMEOUT 300
                       PASS_REGULAR_EXPRESSION "no crash")

  if(LUSTER_FUZZ)
    add_executable(fuzz_${name} ${src})
    target_link_libraries(fuzz_${name} PRIVATE ${ARG_LIBS})
    target_include_directories(fuzz_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    luster_target_warnings(fuzz_${name})
    target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
    add_dependencies(luster_fuzz_all fuzz_${name})
  endif()
endfunction()

luster_fuzz_target(gltf LABEL fuzz LIBS luster_scene)
luster_fuzz_target(scene_description LABEL fuzz LIBS luster_scene)
luster_fuzz_target(constraints LABEL fuzz LIBS luster_convert_lib)
luster_fuzz_target(images LABEL fuzz LIBS luster_convert_lib)
luster_fuzz_target(layers LABEL fuzz LIBS luster_convert_lib)
luster_fuzz_target(camera_json LABEL fuzz LIBS luster_convert_lib)
luster_fuzz_target(environment LABEL fuzz LIBS luster_gbuffer)
# Needs a Vulkan device (lavapipe) for its two contexts, hence the gpu label.
luster_fuzz_target(dispatch LABEL gpu-fuzz LIBS luster_engine luster::passes)
target_include_directories(fuzz_replay_dispatch PRIVATE ${PROJECT_SOURCE_DIR}/shaders)
if(LUSTER_FUZZ)
  target_include_directories(fuzz_dispatch PRIVATE ${PROJECT_SOURCE_DIR}/shaders)
endif()
# tinyexr's own leak on a failed LoadEXRImageFromMemory is suppressed by name in
# tests/sanitizers/lsan.supp, which needs full (slow) unwinding to see that frame.
set_tests_properties(fuzz_replay.images fuzz_replay.layers fuzz_replay.environment PROPERTIES ENVIRONMENT "ASAN_OPTIONS=fast_unwind_on_malloc=0")
