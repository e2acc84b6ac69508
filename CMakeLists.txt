cmake_minimum_required(VERSION 3.25)
# One version number: the public header's LUSTER_VERSION_* (what version() returns) is also the
# CMake package's version (luster-config-version.cmake), read from the header here.
file(STRINGS "${CMAKE_CURRENT_LIST_DIR}/passes/include/luster/passes.h" _luster_version_lines
     REGEX "^#define LUSTER_VERSION_(MAJOR|MINOR|PATCH) [0-9]+$")
foreach(_part MAJOR MINOR PATCH)
  string(REGEX MATCH "LUSTER_VERSION_${_part} ([0-9]+)" _match "${_luster_version_lines}")
  if(NOT _match)
    message(FATAL_ERROR "passes/include/luster/passes.h lacks #define LUSTER_VERSION_${_part} N")
  endif()
  set(_luster_version_${_part} ${CMAKE_MATCH_1})
endforeach()
project(luster VERSION ${_luster_version_MAJOR}.${_luster_version_MINOR}.${_luster_version_PATCH} LANGUAGES CXX)

# Options default on only when Luster is the top-level project, so that an
# engine doing add_subdirectory(luster) gets just luster::passes.
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(LUSTER_TOP_LEVEL ON)
else()
  set(LUSTER_TOP_LEVEL OFF)
endif()
option(LUSTER_BUILD_ENGINE "Build the engine, demo and tools (needs GLFW, tinygltf, GLM)" ${LUSTER_TOP_LEVEL})
option(LUSTER_BUILD_TESTS "Build the ctest suite" ${LUSTER_TOP_LEVEL})
option(LUSTER_INSTALL "Generate the install/export rules for luster::passes" ON)
option(LUSTER_WERROR "Treat warnings in Luster's own code as errors" ${LUSTER_TOP_LEVEL})
option(LUSTER_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
set(LUSTER_ASSETS_DIR "${PROJECT_SOURCE_DIR}/../shared/assets" CACHE PATH
    "Folder of the shared glTF scenes (read in place, never copied); tests skip when missing")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")
include(LusterWarnings)
include(LusterShaders)

find_package(Vulkan 1.3 REQUIRED)

add_subdirectory(shaders)
add_subdirectory(passes)

if(LUSTER_BUILD_ENGINE)
  add_subdirectory(engine)
  add_subdirectory(demo)
  add_subdirectory(tools)
endif()

if(LUSTER_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
