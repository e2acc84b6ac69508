# Robustness: Vulkan failure paths (need lavapipe: gpu label) and input limits with clear errors
# (CPU only). docs/robustness.md summarises what each covers.
find_package(nlohmann_json REQUIRED)
luster_add_test(robustness_vulkan_tests
  SOURCES test_vulkan_failures.cpp
  LIBS luster_engine luster::passes luster_test_support
  LABELS gpu robustness)
luster_add_test(robustness_limit_tests
  SOURCES test_limits.cpp
  LIBS luster_scene luster_convert_lib nlohmann_json::nlohmann_json luster_test_support ${LUSTER_STB_LIB}
  LABELS robustness)
