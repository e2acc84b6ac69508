# GLSL sources, compiled at build time into embedded SPIR-V (see cmake/LusterShaders.cmake).
set(LUSTER_SHADER_HEADERS ${CMAKE_CURRENT_SOURCE_DIR}/luster_shared.h ${PROJECT_SOURCE_DIR}/passes/include/luster/display.h
    ${PROJECT_SOURCE_DIR}/passes/include/luster/octahedral.h)
add_subdirectory(passes)
add_subdirectory(engine)
