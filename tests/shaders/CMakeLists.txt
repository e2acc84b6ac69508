# Every SPIR-V module the build embeds must pass spirv-val (Vulkan 1.3 rules).
find_program(LUSTER_SPIRV_VAL spirv-val REQUIRED)
get_property(spv_files GLOBAL PROPERTY LUSTER_SPV_FILES)
foreach(spv IN LISTS spv_files)
  get_filename_component(name "${spv}" NAME)
  add_test(NAME spirv_val.${name} COMMAND ${LUSTER_SPIRV_VAL} --target-env vulkan1.3 "${spv}")
endforeach()
