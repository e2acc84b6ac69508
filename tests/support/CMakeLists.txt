# luster_test_support: what the test suites share instead of copying it: a validated lavapipe
# device (helper and fixture) that fails the test on any validation message, worst-difference
# comparisons, and per-test temporary folders with file helpers.
add_library(luster_test_support STATIC validated_device.cpp worst_diff.cpp test_files.cpp)
target_include_directories(luster_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(luster_test_support PUBLIC luster_engine GTest::gtest)
luster_target_warnings(luster_test_support)
