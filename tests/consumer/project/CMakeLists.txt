# A minimal application consuming luster::passes, in one of two modes:
#   LUSTER_CONSUMER_MODE=package       find_package(luster CONFIG REQUIRED) from an install prefix
#   LUSTER_CONSUMER_MODE=subdirectory  add_subdirectory(LUSTER_SOURCE_DIR) with engine/tests off
cmake_minimum_required(VERSION 3.25)
project(luster_consumer LANGUAGES CXX)

set(LUSTER_CONSUMER_MODE "package" CACHE STRING "package or subdirectory")
if(LUSTER_CONSUMER_MODE STREQUAL "package")
  find_package(luster CONFIG REQUIRED)
elseif(LUSTER_CONSUMER_MODE STREQUAL "subdirectory")
  if(NOT LUSTER_SOURCE_DIR)
    message(FATAL_ERROR "set LUSTER_SOURCE_DIR to the Luster repository root")
  endif()
  set(LUSTER_BUILD_ENGINE OFF CACHE BOOL "" FORCE)
  set(LUSTER_BUILD_TESTS OFF CACHE BOOL "" FORCE)
  add_subdirectory(${LUSTER_SOURCE_DIR} luster)
  if(TARGET luster_engine OR TARGET luster_stereo OR TARGET luster_pass_test_support)
    message(FATAL_ERROR "add_subdirectory(luster) must give only luster::passes (engine/tests were configured)")
  endif()
else()
  message(FATAL_ERROR "unknown LUSTER_CONSUMER_MODE '${LUSTER_CONSUMER_MODE}'")
endif()

if(NOT TARGET luster::passes)
  message(FATAL_ERROR "luster::passes is not defined")
endif()

add_executable(luster_consumer main.cpp)
target_link_libraries(luster_consumer PRIVATE luster::passes)
