# Packaging: a consumer project builds and links against luster::passes
#   (a) from an install prefix with find_package(luster CONFIG REQUIRED), and
#   (b) through add_subdirectory(<repo root>) with the engine and tests off.
# (a) installs the build tree first (a ctest fixture); only luster::passes has install rules.
set(LUSTER_CONSUMER_SRC ${CMAKE_CURRENT_SOURCE_DIR}/project)
set(LUSTER_CONSUMER_PREFIX ${CMAKE_BINARY_DIR}/consumer-prefix)
set(LUSTER_CONSUMER_BIN ${CMAKE_CURRENT_BINARY_DIR})

add_test(NAME consumer_install
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${LUSTER_CONSUMER_PREFIX} ${LUSTER_CONSUMER_BIN}/find-package)
add_test(NAME consumer_install_run
  COMMAND ${CMAKE_COMMAND} --install ${CMAKE_BINARY_DIR} --prefix ${LUSTER_CONSUMER_PREFIX} --config $<CONFIG>)
set_tests_properties(consumer_install PROPERTIES FIXTURES_SETUP luster_consumer_clean LABELS packaging)
set_tests_properties(consumer_install_run PROPERTIES FIXTURES_REQUIRED luster_consumer_clean
                     FIXTURES_SETUP luster_consumer_prefix LABELS packaging)

add_test(NAME consumer_find_package
  COMMAND ${CMAKE_CTEST_COMMAND}
    --build-and-test ${LUSTER_CONSUMER_SRC} ${LUSTER_CONSUMER_BIN}/find-package
    --build-generator ${CMAKE_GENERATOR}
    --build-options -DLUSTER_CONSUMER_MODE=package -DCMAKE_PREFIX_PATH=${LUSTER_CONSUMER_PREFIX}
                    -DCMAKE_BUILD_TYPE=Release
    --test-command ${LUSTER_CONSUMER_BIN}/find-package/luster_consumer)
set_tests_properties(consumer_find_package PROPERTIES FIXTURES_REQUIRED luster_consumer_prefix LABELS packaging
                     PASS_REGULAR_EXPRESSION "luster consumer OK")

add_test(NAME consumer_add_subdirectory
  COMMAND ${CMAKE_CTEST_COMMAND}
    --build-and-test ${LUSTER_CONSUMER_SRC} ${LUSTER_CONSUMER_BIN}/add-subdirectory
    --build-generator ${CMAKE_GENERATOR}
    --build-options -DLUSTER_CONSUMER_MODE=subdirectory -DLUSTER_SOURCE_DIR=${PROJECT_SOURCE_DIR}
                    -DCMAKE_BUILD_TYPE=Release
    --test-command ${LUSTER_CONSUMER_BIN}/add-subdirectory/luster_consumer)
set_tests_properties(consumer_add_subdirectory PROPERTIES LABELS packaging TIMEOUT 300
                     PASS_REGULAR_EXPRESSION "luster consumer OK")
