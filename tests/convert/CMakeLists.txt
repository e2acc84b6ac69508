# luster-convert tests: options, known-answer conversions, round trip against the library,
# GPU against --cpu, every bad input (the binary run as a subprocess) and batches.
luster_add_test(convert_tests
  SOURCES test_convert.cpp test_convert_cli.cpp test_convert_inputs.cpp test_convert_layers.cpp test_convert_outputs.cpp
  LIBS luster_convert_lib luster_pass_test_support luster_test_support
  LABELS convert)
target_compile_definitions(convert_tests PRIVATE LUSTER_CONVERT_EXE="$<TARGET_FILE:luster-convert>")
add_dependencies(convert_tests luster-convert)
