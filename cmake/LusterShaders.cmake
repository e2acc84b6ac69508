# luster_embed_shaders(TARGET name SOURCES a.comp b.frag ... DEPENDS headers...)
#
# Compiles each GLSL source with glslangValidator (Vulkan 1.3 target) into
#   ${CMAKE_CURRENT_BINARY_DIR}/spv/<file>.spv     (kept for the spirv-val test)
#   ${CMAKE_CURRENT_BINARY_DIR}/spv/<file>.spv.h   (a uint32_t array named luster_spv_<stem>_<ext>)
# and creates an INTERFACE target whose include path holds the generated headers.
# Every shader depends on the shared GLSL/C++ header and on the listed cores, so
# editing a core recompiles exactly the shaders that include it.
find_program(LUSTER_GLSLANG glslangValidator REQUIRED)

set_property(GLOBAL PROPERTY LUSTER_SPV_FILES "")

function(luster_embed_shaders)
  cmake_parse_arguments(ARG "" "TARGET" "SOURCES;DEPENDS" ${ARGN})
  set(out_dir "${CMAKE_CURRENT_BINARY_DIR}/spv")
  file(MAKE_DIRECTORY "${out_dir}")
  set(headers "")
  foreach(src IN LISTS ARG_SOURCES)
    get_filename_component(name "${src}" NAME)
    string(REPLACE "." "_" var "luster_spv_${name}")
    set(spv "${out_dir}/${name}.spv")
    set(hdr "${out_dir}/${name}.spv.h")
    add_custom_command(
      OUTPUT "${spv}" "${hdr}"
      COMMAND "${LUSTER_GLSLANG}" -V --target-env vulkan1.3
              -I${PROJECT_SOURCE_DIR}/shaders -I${PROJECT_SOURCE_DIR}/passes/include -o "${spv}"
              "${CMAKE_CURRENT_SOURCE_DIR}/${src}"
      COMMAND "${LUSTER_GLSLANG}" -V --target-env vulkan1.3
              -I${PROJECT_SOURCE_DIR}/shaders -I${PROJECT_SOURCE_DIR}/passes/include --vn ${var} -o "${hdr}"
              "${CMAKE_CURRENT_SOURCE_DIR}/${src}"
      DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${src}" ${ARG_DEPENDS}
      COMMENT "glslang ${name}"
      VERBATIM)
    list(APPEND headers "${hdr}")
    set_property(GLOBAL APPEND PROPERTY LUSTER_SPV_FILES "${spv}")
  endforeach()
  add_custom_target(${ARG_TARGET}_spv DEPENDS ${headers})
  add_library(${ARG_TARGET} INTERFACE)
  add_dependencies(${ARG_TARGET} ${ARG_TARGET}_spv)
  target_include_directories(${ARG_TARGET} INTERFACE "$<BUILD_INTERFACE:${out_dir}>")
endfunction()
