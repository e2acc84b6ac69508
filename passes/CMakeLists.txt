# luster::passes — the product: the embeddable reprojection pass library. Depends on Vulkan alone.
add_library(luster_passes
  src/context.cpp
  src/pipelines.cpp
  src/frame_constants.cpp
  src/record.cpp
  src/validate.cpp
  src/shader_layout_checks.cpp
)
add_library(luster::passes ALIAS luster_passes)
set_target_properties(luster_passes PROPERTIES EXPORT_NAME passes OUTPUT_NAME luster_passes
                      POSITION_INDEPENDENT_CODE ON)
target_include_directories(luster_passes
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${PROJECT_SOURCE_DIR}/shaders)
target_link_libraries(luster_passes PUBLIC Vulkan::Vulkan PRIVATE $<BUILD_INTERFACE:luster_pass_shaders>)
target_compile_features(luster_passes PUBLIC cxx_std_17)
luster_target_warnings(luster_passes)

# luster::reference — the plain C++ CPU reference of every stage (tests, luster-convert --cpu).
add_library(luster_reference STATIC
  cpu/reference_maps.cpp
  cpu/reference_reproject.cpp
)
add_library(luster::reference ALIAS luster_reference)
target_include_directories(luster_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/cpu
                           PRIVATE ${PROJECT_SOURCE_DIR}/shaders ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(luster_reference PUBLIC luster_passes)
luster_target_warnings(luster_reference)

if(LUSTER_INSTALL)
  include(GNUInstallDirs)
  include(CMakePackageConfigHelpers)
  install(TARGETS luster_passes EXPORT lusterTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(EXPORT lusterTargets NAMESPACE luster:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/luster)
  configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/lusterConfig.cmake.in
    ${CMAKE_CURRENT_BINARY_DIR}/lusterConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/luster)
  write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/lusterConfigVersion.cmake
    VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/lusterConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/lusterConfigVersion.cmake
          DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/luster)
endif()
